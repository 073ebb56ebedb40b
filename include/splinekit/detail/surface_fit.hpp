// SPDX-License-Identifier: MIT
#pragma once
// The machinery of surface_fit.hpp (not API): the averaged grid parameters (The NURBS Book
// sec. 9.2.5, eqs. 9.27-9.28 per row and column, then averaged), the transposition of a
// flat net, and the two passes of curve interpolation / fitting across a grid.

#include <cmath>
#include <concepts>
#include <cstddef>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/surface_ops.hpp>  // transpose_net
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/parameterization.hpp>
#include <splinekit/scalar.hpp>
#include <vector>

namespace splinekit::detail {

/// A grid of rows x cols points (flat, rows along u: point (i, j) at (i * cols + j) * dim):
/// sizes and finiteness checked, the message naming the point as points[i][j][c].
template <scalar Real>
void require_grid(std::span<const Real> points, std::size_t rows, std::size_t cols,
                  std::size_t dim) {
  require_dim(dim, "points");
  if (rows == 0 || cols == 0)
    throw invalid_input(cat("a grid of ", rows, " x ", cols, " points is empty"));
  if (points.size() != rows * cols * dim)
    throw invalid_input(cat("points has ", points.size(), " values; a ", rows, " x ", cols,
                            " grid in dim ", dim, " needs ", rows * cols * dim));
  if (all_finite(points)) return;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!is_finite(points[k]))
      throw invalid_input(cat("points[", k / dim / cols, "][", k / dim % cols, "][", k % dim,
                              "] = ", points[k], " is not finite"));
}

/// Parameters along the first index of the grid (across the rows, "u"): for each column j
/// the normalized cumulative chord (or square-root chord) lengths of Q_0j..Q_{rows-1}j, then
/// averaged over the columns whose total length is not zero (The NURBS Book eq. 9.28 and the
/// text after it); uniform: k / (rows - 1). Exact for exact Real with uniform.
/// @throws invalid_input  every column degenerate (all points equal), or averaged parameters
///         that are not strictly increasing (two whole rows equal), or chord / centripetal
///         parameters with an exact Real (they need a square root).
template <scalar Real>
[[nodiscard]] std::vector<Real> grid_parameters(std::span<const Real> points, std::size_t rows,
                                                std::size_t cols, std::size_t dim,
                                                parameterization kind, const char* axis) {
  if (rows < 2)
    throw invalid_input(cat("a grid needs at least 2 points along ", axis, ", got ", rows));
  std::vector<Real> u(rows, Real(0));
  if (kind == parameterization::uniform) {
    for (std::size_t k = 0; k < rows; ++k) u[k] = from_int<Real>(k) / from_int<Real>(rows - 1);
    return u;
  }
  if constexpr (!std::floating_point<Real>) {
    throw invalid_input("chord-length and centripetal grid parameters need a floating-point Real");
  } else {
    std::vector<Real> d(rows, Real(0));
    std::size_t used = 0;
    for (std::size_t j = 0; j < cols; ++j) {
      Real total(0);
      for (std::size_t k = 1; k < rows; ++k) {
        Real big(0), s(0);
        const Real* a = &points[((k - 1) * cols + j) * dim];
        const Real* b = &points[(k * cols + j) * dim];
        for (std::size_t c = 0; c < dim; ++c) big = std::max(big, std::abs(b[c] - a[c]));
        if (big > Real(0))
          for (std::size_t c = 0; c < dim; ++c) {
            const Real r = (b[c] - a[c]) / big;
            s += r * r;
          }
        Real len = big * std::sqrt(s);  // scaled: no overflow or underflow of the squares
        if (kind == parameterization::centripetal) len = std::sqrt(len);
        d[k] = len;
        total += len;
      }
      if (!(total > Real(0))) continue;  // a degenerate column (one point): left out
      ++used;
      Real acc(0);
      for (std::size_t k = 1; k + 1 < rows; ++k) {
        acc += d[k];
        u[k] += acc / total;
      }
    }
    if (used == 0)
      throw invalid_input(cat("every line of the grid along ", axis,
                              " has all its points equal; no parameters along ", axis));
    for (std::size_t k = 1; k + 1 < rows; ++k) u[k] /= from_int<Real>(used);
    u[rows - 1] = Real(1);
    for (std::size_t k = 1; k < rows; ++k)
      if (!(u[k] > u[k - 1]))
        throw invalid_input(cat("the averaged parameters along ", axis, " at ", k - 1, " and ", k,
                                " are equal (", u[k], "): the grid's lines ", k - 1, " and ", k,
                                " along ", axis, " coincide"));
    return u;
  }
}

}  // namespace splinekit::detail
