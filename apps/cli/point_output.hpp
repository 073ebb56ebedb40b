// SPDX-License-Identifier: MIT
#pragma once
// The shared output of commands that print points at parameters (eval, sample, segment --at):
// json {"u": [...], "points": [[...], ...]}, csv one row of coordinates per parameter, text a
// table with the parameter first.

#include <fmt/format.h>

#include <string>
#include <vector>

#include "common.hpp"

namespace splinekit::cli {

template <class Real>
[[nodiscard]] std::string format_point_rows(const std::vector<Real>& us,
                                            const std::vector<std::vector<Real>>& points,
                                            output_format f, const std::string& column = "") {
  std::string out;
  if (f == output_format::json) {
    json_t j;
    j["u"] = json_numbers(us);
    json_t ps = json_t::array();
    for (const auto& p : points) ps.push_back(json_numbers(p));
    j["points"] = std::move(ps);
    return dump_json(j);
  }
  if (f == output_format::csv) {
    for (const auto& p : points) {
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (i > 0) out += ',';
        append_number(out, p[i]);
      }
      out += '\n';
    }
    return out;
  }
  const std::size_t dim = points.empty() ? 0 : points.front().size();
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> head{"u"};
  static const char* names[] = {"x", "y", "z", "w"};
  for (std::size_t c = 0; c < dim; ++c)
    head.push_back(column + (dim <= 4 ? std::string(names[c]) : fmt::format("x{}", c)));
  cells.push_back(head);
  for (std::size_t r = 0; r < us.size(); ++r) {
    std::vector<std::string> row{format_number(us[r])};
    for (const auto& x : points[r]) row.push_back(format_number(x));
    cells.push_back(std::move(row));
  }
  return aligned_table(cells);
}

}  // namespace splinekit::cli
