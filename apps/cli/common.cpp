// SPDX-License-Identifier: MIT
#include "common.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "io/input.hpp"

namespace splinekit::cli {

void add_format_option(CLI::App* sub, output_format& f, std::vector<std::string> allowed,
                       output_format def) {
  f = def;
  sub->add_option_function<std::string>(
         "--format",
         [&f](const std::string& s) {
           f = s == "text" ? output_format::text
                           : (s == "json" ? output_format::json : output_format::csv);
         },
         "output format: " + join(allowed, "|"))
      ->check(CLI::IsMember(allowed))
      ->default_str(def == output_format::text ? "text"
                                               : (def == output_format::json ? "json" : "csv"));
}

namespace {

template <class Target>
CLI::Option* number_option(CLI::App* sub, const std::string& names, Target& target,
                           const std::string& description) {
  const std::string name = names.substr(0, names.find(','));  // "--at,-u" -> "--at"
  return sub
      ->add_option_function<std::string>(
          names,
          [&target, name](const std::string& s) { target = parse_option_number<double>(s, name); },
          description)
      ->type_name("NUMBER");
}

}  // namespace

CLI::Option* add_number_option(CLI::App* sub, const std::string& names, double& target,
                               const std::string& description) {
  return number_option(sub, names, target, description);
}

CLI::Option* add_number_option(CLI::App* sub, const std::string& names,
                               std::optional<double>& target, const std::string& description) {
  return number_option(sub, names, target, description);
}

void add_output_option(CLI::App* sub, std::string& path) {
  sub->add_option("-o,--output", path, "write the result to FILE instead of stdout")
      ->type_name("FILE");
}

namespace {

/// Writes `content` to a temporary file next to `path` and returns its name.
/// @throws data_error  naming `path` (the temporary file is removed).
std::string write_temporary(const std::string& path, const std::string& content, std::size_t k) {
  const std::string tmp = fmt::format("{}.tmp-{}-{}", path, static_cast<long>(::getpid()), k);
  std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
  if (!f) throw data_error(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
  f.write(content.data(), static_cast<std::streamsize>(content.size()));
  f.flush();
  if (!f) {
    const int err = errno;
    f.close();
    std::remove(tmp.c_str());
    throw data_error(fmt::format("{}: cannot write: {}", path, std::strerror(err)));
  }
  return tmp;
}

}  // namespace

void write_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  std::vector<std::pair<std::string, std::string>> written;  // temporary, target
  const auto remove_temporaries = [&](std::size_t from) {
    for (std::size_t k = from; k < written.size(); ++k) std::remove(written[k].first.c_str());
  };
  std::string to_stdout;
  try {
    for (const auto& [path, content] : outputs) {
      if (path.empty() || path == "-")
        to_stdout += content;
      else
        written.emplace_back(write_temporary(path, content, written.size()), path);
    }
  } catch (...) {
    remove_temporaries(0);
    throw;
  }
  for (std::size_t k = 0; k < written.size(); ++k) {
    if (std::rename(written[k].first.c_str(), written[k].second.c_str()) != 0) {
      const int err = errno;
      remove_temporaries(k);
      throw data_error(fmt::format("{}: cannot write: {}", written[k].second, std::strerror(err)));
    }
  }
  std::cout << to_stdout << std::flush;
}

void write_output(const std::string& path, const std::string& content) {
  write_outputs({{path, content}});
}

void write_directory(const std::string& dir,
                     const std::vector<std::pair<std::string, std::string>>& files) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw data_error(fmt::format("{}: cannot create the directory: {}", dir, ec.message()));
  std::vector<std::pair<std::string, std::string>> outputs;
  for (const auto& [name, content] : files)
    outputs.emplace_back((std::filesystem::path(dir) / name).string(), content);
  write_outputs(outputs);
}

interval<double> curve_domain(const curve& c) {
  return std::visit([](const auto& s) { return s.domain(); }, c);
}

std::size_t curve_dim(const curve& c) {
  return std::visit([](const auto& s) { return s.dim(); }, c);
}

int curve_degree(const curve& c) {
  return std::visit([](const auto& s) { return s.degree(); }, c);
}

std::vector<double> curve_eval(const curve& c, double u, int k, boundary b) {
  return std::visit([&](const auto& s) { return s.derivative(u, k, b); }, c);
}

std::vector<double> curve_control_points(const curve& c) {
  return std::visit(
      [](const auto& s) -> std::vector<double> {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, ppoly<double>>) {
          return {};
        } else {
          const auto cp = s.control_points();
          return {cp.begin(), cp.end()};
        }
      },
      c);
}

std::vector<double> curve_breakpoints(const curve& c) {
  return std::visit(
      [](const auto& s) -> std::vector<double> {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, ppoly<double>>) {
          const auto b = s.breakpoints();
          return {b.begin(), b.end()};
        } else if constexpr (std::is_same_v<T, bezier<double>>) {
          return {0.0, 1.0};
        } else {
          return s.knots().breakpoints();
        }
      },
      c);
}

std::string point_text(std::span<const double> p) {
  if (p.size() == 1) return format_number(p[0]);
  std::string s = "(";
  for (std::size_t i = 0; i < p.size(); ++i) s += (i ? ", " : "") + format_number(p[i]);
  return s + ")";
}

std::string aligned_table(const std::vector<std::vector<std::string>>& cells) {
  std::vector<std::size_t> w;
  for (const auto& row : cells) {
    if (w.size() < row.size()) w.resize(row.size(), 0);
    for (std::size_t c = 0; c < row.size(); ++c) w[c] = std::max(w[c], row[c].size());
  }
  std::string out;
  for (const auto& row : cells) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c)
      line += fmt::format("{}{:>{}}", c ? "  " : "", row[c], w[c]);
    out += line + "\n";
  }
  return out;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

document load_document(const std::string& path) { return read_document(read_input(path)); }

}  // namespace splinekit::cli

namespace splinekit::cli {

double curve_length_tolerance(const curve& c) {
  std::vector<double> pts = curve_control_points(c);
  const std::size_t dim = curve_dim(c);
  if (pts.empty()) {
    const auto d = curve_domain(c);
    for (int i = 0; i <= 64; ++i) {
      const auto p = curve_eval(c, d.lo + (d.hi - d.lo) * i / 64);
      pts.insert(pts.end(), p.begin(), p.end());
    }
  }
  double size = 0;
  for (std::size_t k = 0; k < dim; ++k) {
    double lo = pts[k], hi = pts[k];
    for (std::size_t i = k; i < pts.size(); i += dim) {
      lo = std::min(lo, pts[i]);
      hi = std::max(hi, pts[i]);
    }
    size = std::max(size, hi - lo);
  }
  return std::max(1e-10 * size, 1e-300);
}

std::variant<bspline<double>, nurbs<double>> bspline_form(const curve& c, const std::string& what) {
  if (const auto* b = std::get_if<bspline<double>>(&c)) return *b;
  if (const auto* n = std::get_if<nurbs<double>>(&c)) return *n;
  if (const auto* z = std::get_if<bezier<double>>(&c)) return to_bspline(*z);
  throw data_error(what +
                   " needs a B-spline, NURBS or Bézier curve, but the document is a "
                   "piecewise polynomial (convert it first: splinekit convert --to bspline)");
}

}  // namespace splinekit::cli
