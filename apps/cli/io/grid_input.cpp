// SPDX-License-Identifier: MIT
// Reading the GRID input of `surface interpolate` and `surface fit` (grid_input.hpp).

#include "grid_input.hpp"

#include <fmt/format.h>

#include <cmath>

#include "json_reader.hpp"

namespace splinekit::cli {

point_grid read_point_grid(const input& in) {
  const reader r(in);
  const json_t j = parse_json(r, in);
  if (!j.is_object())
    r.fail("expected a JSON object {\"points\": [[[x, y, z], ...], ...]} (rows of points)");
  r.check_fields(j, {"points", "meta"}, " in a grid of points (--function reads x, y, z)");
  const json_t& p = r.field(j, "points");
  if (!p.is_array() || p.empty()) r.fail("points", "expected a non-empty array of rows of points");
  point_grid g;
  g.rows = p.size();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::string field = fmt::format("points[{}]", i);
    if (!p[i].is_array())
      r.fail(field, fmt::format("expected a row of points, got {}", p[i].type_name()));
    std::size_t d = g.dim;
    auto row = r.points(p[i], field, d);
    if (g.dim == 0) g.dim = d;
    const std::size_t n = row.size() / d;
    if (i == 0) g.cols = n;
    if (n != g.cols) r.fail(field, fmt::format("has {} points, but row 0 has {}", n, g.cols));
    g.points.insert(g.points.end(), row.begin(), row.end());
  }
  return g;
}

std::array<int, 2> parse_int_pair(const std::string& text, const std::string& option, int lo,
                                  int hi) {
  const auto v = parse_option_list<double>(text, option);
  if (v.size() != 2 || v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]) || v[0] < lo ||
      v[1] < lo || v[0] > hi || v[1] > hi)
    throw usage_error(
        fmt::format("{} '{}': expected two integers in [{}, {}], \"A,B\"", option, text, lo, hi));
  return {static_cast<int>(v[0]), static_cast<int>(v[1])};
}

function_grid read_function_grid(const input& in) {
  const reader r(in);
  const json_t j = parse_json(r, in);
  if (!j.is_object())
    r.fail("expected a JSON object {\"x\": [...], \"y\": [...], \"z\": [[...], ...]}");
  r.check_fields(j, {"x", "y", "z", "meta"}, " in a gridded function (without --function: points)");
  function_grid g;
  g.x = r.numbers(r.field(j, "x"), "x");
  g.y = r.numbers(r.field(j, "y"), "y");
  const json_t& z = r.field(j, "z");
  if (!z.is_array()) r.fail("z", fmt::format("expected an array of rows, got {}", z.type_name()));
  if (z.size() != g.x.size())
    r.fail("z", fmt::format("has {} rows, but x has {} values (z[i][j] is at x[i], y[j])", z.size(),
                            g.x.size()));
  for (std::size_t i = 0; i < z.size(); ++i) {
    const std::string field = fmt::format("z[{}]", i);
    const auto row = r.numbers(z[i], field);
    if (row.size() != g.y.size())
      r.fail(field, fmt::format("has {} values, but y has {}", row.size(), g.y.size()));
    g.z.insert(g.z.end(), row.begin(), row.end());
  }
  return g;
}

}  // namespace splinekit::cli
