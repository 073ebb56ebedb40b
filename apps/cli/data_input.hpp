// SPDX-License-Identifier: MIT
#pragma once
// Data for interpolate and fit: rows of a CSV/JSON point list split into x and y columns
// (--function) or kept as curve points.

#include <fmt/format.h>

#include <string>
#include <vector>

#include "common.hpp"
#include "io/points.hpp"

namespace splinekit::cli {

/// Abscissas and point-major values: x.size() rows of dim values.
struct function_data {
  std::vector<double> x, y;
  std::size_t dim = 0;
};

/// Splits a table into x (column 0) and y (the remaining columns, except `skip` if >= 0).
/// @throws data_error  with fewer than 2 columns, naming the input.
inline function_data split_function(const point_table<double>& t, const std::string& name,
                                    long skip = -1) {
  const std::size_t extra = skip >= 0 ? 1 : 0;
  if (t.dim < 2 + extra)
    throw data_error(
        fmt::format("{}: --function needs x and at least one y column, but the rows "
                    "have {} value(s)",
                    name, t.dim));
  function_data f;
  f.dim = t.dim - 1 - extra;
  for (std::size_t i = 0; i < t.size(); ++i) {
    f.x.push_back(t.at(i, 0));
    for (std::size_t c = 1; c < t.dim; ++c)
      if (static_cast<long>(c) != skip) f.y.push_back(t.at(i, c));
  }
  return f;
}

/// The weights of --weights-column K (none when K < 0), one per row: K must be a column of
/// the rows and, for --function data, not x; each weight > 0 (`positive`: the smoothing
/// systems take W^-1) or >= 0 (least squares), else the message names line and value.
/// @throws usage_error  a column that does not exist or is x
/// @throws data_error   a weight out of range
inline std::vector<double> weights_column(const point_table<double>& t, const std::string& name,
                                          long wc, bool function, bool positive) {
  if (wc >= static_cast<long>(t.dim))
    throw usage_error(
        fmt::format("--weights-column {} does not exist: the rows of {} have {} "
                    "columns (0-based)",
                    wc, name, t.dim));
  if (function && wc == 0)
    throw usage_error("--weights-column 0 is the x column of --function data");
  std::vector<double> weights;
  if (wc >= 0)
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double w = t.at(i, static_cast<std::size_t>(wc));
      if (positive ? !(w > 0) : !(w >= 0))
        throw data_error(fmt::format("{}:{}: weight {} in column {} must be {}", name, t.lines[i],
                                     format_number(w), wc, positive ? "positive" : ">= 0"));
      weights.push_back(w);
    }
  return weights;
}

/// Curve data: each row's coordinates without the weights column wc (< 0: none); dim set to
/// their number.
/// @throws data_error  no coordinate left
inline std::vector<double> curve_coordinates(const point_table<double>& t, const std::string& name,
                                             long wc, std::size_t& dim) {
  dim = t.dim - (wc >= 0 ? 1 : 0);
  if (dim == 0) throw data_error(name + ": no coordinates left besides the weights column");
  std::vector<double> y;
  for (std::size_t i = 0; i < t.size(); ++i)
    for (std::size_t c = 0; c < t.dim; ++c)
      if (static_cast<long>(c) != wc) y.push_back(t.at(i, c));
  return y;
}

}  // namespace splinekit::cli
