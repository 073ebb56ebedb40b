// SPDX-License-Identifier: MIT
#pragma once
// The GRID input of `surface interpolate` and `surface fit` (docs/grids.md):
//   {"points": [[[x, y, z], ...], ...]}            rows along u, each row a list along v
//   {"x": [...], "y": [...], "z": [[...], ...]}    (--function) z[i][j] at (x[i], y[j])
// Reading checks the shape (ragged rows named) and the numbers.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "input.hpp"

namespace splinekit::cli {

/// A grid of points: rows x cols points of dim coordinates, flat, point (i, j) at
/// (i * cols + j) * dim.
struct point_grid {
  std::size_t rows = 0, cols = 0, dim = 0;
  std::vector<double> points;
};

/// Gridded function values: z[i * y.size() + j] at (x[i], y[j]).
struct function_grid {
  std::vector<double> x, y, z;
};

/// @throws data_error  "NAME: field 'points[2]': has 3 points, but row 0 has 4", ...
[[nodiscard]] point_grid read_point_grid(const input& in);
/// @throws data_error  "NAME: field 'z[1]': has 3 values, but y has 4", ...
[[nodiscard]] function_grid read_function_grid(const input& in);

/// "P,Q": two integers in [lo, hi] given to `option` (--degree, --control-points).
/// @throws usage_error  naming the option and the text.
[[nodiscard]] std::array<int, 2> parse_int_pair(const std::string& text, const std::string& option,
                                                int lo, int hi);

}  // namespace splinekit::cli
