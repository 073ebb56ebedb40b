// SPDX-License-Identifier: MIT
#include "reference_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace splinekit_test {

std::vector<reference_line> read_reference(const std::filesystem::path& file) {
  const auto path =
      file.is_absolute() ? file : std::filesystem::path(SPLINEKIT_REFERENCE_DIR) / file;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read reference file " + path.string());
  std::vector<reference_line> lines;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    reference_line r;
    if (!(fields >> r.tag) || r.tag[0] == '#') continue;
    for (std::string token; fields >> token;) {
      char* end = nullptr;
      r.values.push_back(std::strtod(token.c_str(), &end));
      if (end == token.c_str() || *end != '\0')
        throw std::runtime_error(path.string() + ": '" + token + "' in record '" + r.tag +
                                 "' is not a number");
    }
    lines.push_back(std::move(r));
  }
  return lines;
}

records read_records(const std::filesystem::path& file) {
  records out;
  for (auto& r : read_reference(file)) {
    if (r.values.empty() || r.values[0] != static_cast<double>(r.values.size() - 1))
      throw std::runtime_error(file.string() + ": record '" + r.tag +
                               "' does not have the count of values it announces");
    out[r.tag] = std::vector<double>(r.values.begin() + 1, r.values.end());
  }
  return out;
}

std::vector<table> read_cases(const std::filesystem::path& file) {
  std::vector<table> cases;
  for (auto& [tag, v] : read_reference(file)) {
    if (tag == "case")
      cases.emplace_back();
    else if (cases.empty())
      throw std::runtime_error(file.string() + ": record '" + tag + "' before the first case");
    else
      cases.back()[tag] = std::move(v);
  }
  return cases;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double a : v) m = std::max(m, std::abs(a));
  return m;
}

std::vector<std::string> files_with_prefix(const std::string& prefix) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(SPLINEKIT_REFERENCE_DIR))
    if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace splinekit_test
