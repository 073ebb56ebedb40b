// SPDX-License-Identifier: MIT
#pragma once
// Surfaces through and near grids of points: global interpolation of an n x m grid by a
// B-spline surface of degrees (p, q), and least-squares fitting of a grid by an N x M net.
// Both run the curve machinery twice (interpolate.hpp, fit.hpp): across the rows, then across
// the columns of the result, each pass one banded solve with many right-hand sides.

#include <concepts>
#include <cstddef>
#include <span>
#include <splinekit/detail/surface_fit.hpp>
#include <splinekit/fit.hpp>
#include <splinekit/interpolate.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/parameterization.hpp>
#include <splinekit/scalar.hpp>
#include <splinekit/surface.hpp>
#include <type_traits>
#include <utility>
#include <vector>

namespace splinekit {

/// The parameters surface interpolation and fitting use for a grid (flat, rows along u:
/// point (i, j) at (i * cols + j) * dim): u from the lines across the rows, v from the lines
/// across the columns, each by `kind` per line and then averaged over the lines (The NURBS
/// Book sec. 9.2.5); lines whose points all coincide (a pole) are left out of the average.
/// @throws invalid_input  see interpolate_surface().
template <scalar Real>
struct grid_parameter_pair {
  std::vector<Real> u, v;
};
template <scalar Real>
[[nodiscard]] grid_parameter_pair<Real> surface_parameters(
    std::span<const Real> points, std::size_t rows, std::size_t cols, std::size_t dim,
    parameterization kind = parameterization::chord_length) {
  detail::require_grid(points, rows, cols, dim);
  auto u = detail::grid_parameters(points, rows, cols, dim, kind, "u");
  const auto t = detail::transpose_net(points, rows, cols, dim);
  auto v = detail::grid_parameters(std::span<const Real>(t), cols, rows, dim, kind, "v");
  return {std::move(u), std::move(v)};
}

/// The B-spline surface of degrees (p, q) through the grid at the given parameters:
/// S(u_k, v_l) = Q_kl, knots by averaging (The NURBS Book eq. 9.8), rows x cols control
/// points. Computed as in The NURBS Book A9.4: curves through each column of points (along u;
/// one banded solve with cols * dim right-hand sides), then curves through each row of
/// their control points (along v). Build O(rows cols (p^2 + q^2) dim). Exact for exact Real.
/// A surface on those knots sampled at (u_k, v_l) is reproduced (to rounding).
/// @param points  rows * cols * dim finite values, point (i, j) at (i * cols + j) * dim
/// @param u, v    rows and cols strictly increasing parameters
/// @throws invalid_input  sizes (the message gives the expected count), a non-finite
///         coordinate (named points[i][j][c]), degree < 1, fewer than degree + 1 points along
///         an axis, parameters not strictly increasing.
/// @throws numerical_error  a singular collocation system (see interpolate()).
///
///     // a 3 x 3 grid of points on z = x y: interpolated bilinearly (degrees 1, 1)
///     std::vector<double> q;
///     for (int i = 0; i < 3; ++i)
///       for (int j = 0; j < 3; ++j) q.insert(q.end(), {double(i), double(j), double(i * j)});
///     auto s = splinekit::interpolate_surface<double>(q, 3, 3, 3, 1, 1,
///                                                     splinekit::parameterization::uniform);
///
/// Reference: Piegl & Tiller, "The NURBS Book", 2nd ed., sec. 9.2.5 (A9.4).
template <scalar Real>
[[nodiscard]] bspline_surface<Real> interpolate_surface(
    std::span<const Real> points, std::size_t rows, std::size_t cols, std::size_t dim,
    std::span<const std::type_identity_t<Real>> u, std::span<const std::type_identity_t<Real>> v,
    int degree_u, int degree_v) {
  detail::require_grid(points, rows, cols, dim);
  if (u.size() != rows || v.size() != cols)
    throw invalid_input(detail::cat("a ", rows, " x ", cols, " grid needs ", rows, " u and ", cols,
                                    " v parameters, got ", u.size(), " and ", v.size()));
  detail::require_increasing(u, "u");
  detail::require_increasing(v, "v");
  interpolation_options<Real> ou{.degree = degree_u}, ov{.degree = degree_v};
  // across the rows: each grid row i is one "point" of cols * dim coordinates
  auto cu = detail::interpolate_checked<Real>(u, points, cols * dim, ou);
  const auto t = detail::transpose_net(cu.control_points(), rows, cols, dim);
  auto cv = detail::interpolate_checked<Real>(v, std::span<const Real>(t), rows * dim, ov);
  auto net = detail::transpose_net(cv.control_points(), cols, rows, dim);
  return bspline_surface<Real>(std::move(cu).knots(), std::move(cv).knots(), std::move(net), dim);
}

/// interpolate_surface() at surface_parameters(points, rows, cols, dim, kind).
///
///     std::vector<double> q;  // 4 x 5 points of a wavy sheet
///     for (int i = 0; i < 4; ++i)
///       for (int j = 0; j < 5; ++j) q.insert(q.end(), {double(i), double(j), double((i + j) %
///       2)});
///     auto s = splinekit::interpolate_surface<double>(q, 4, 5, 3, 3, 3);
///     auto corner = s(1.0, 1.0);  // {3, 4, 1}
template <scalar Real>
[[nodiscard]] bspline_surface<Real> interpolate_surface(
    std::span<const Real> points, std::size_t rows, std::size_t cols, std::size_t dim, int degree_u,
    int degree_v, parameterization kind = parameterization::chord_length) {
  const auto uv = surface_parameters(points, rows, cols, dim, kind);
  return interpolate_surface<Real>(points, rows, cols, dim, std::span<const Real>(uv.u),
                                   std::span<const Real>(uv.v), degree_u, degree_v);
}

/// The B-spline surface with the given knots (count_u x count_v control points) that
/// minimises sum_kl (a_k b_l |Q_kl - S(u_k, v_l)|)^2 with row weights a and column weights b
/// (empty: all 1). On a full grid with such separable weights the least-squares problem
/// factors, (A (x) B) c ~ z, so fitting the columns (along u, fit()) and then the rows of the
/// result (along v) gives its exact solution. Build O(rows cols (p^2 + q^2) dim).
/// @throws invalid_input  as fit() for each axis (Schoenberg-Whitney, sizes, weights) and as
///         interpolate_surface() for the grid.
/// @throws numerical_error  singular normal equations.
///
/// Reference: Piegl & Tiller, "The NURBS Book", 2nd ed., sec. 9.4.3; SciPy's LSQBivariateSpline
/// solves the same problem.
template <std::floating_point Real>
[[nodiscard]] bspline_surface<Real> fit_surface(
    std::span<const Real> points, std::size_t rows, std::size_t cols, std::size_t dim,
    std::span<const std::type_identity_t<Real>> u, std::span<const std::type_identity_t<Real>> v,
    knot_vector<std::type_identity_t<Real>> knots_u,
    knot_vector<std::type_identity_t<Real>> knots_v,
    std::span<const std::type_identity_t<Real>> weights_u = {},
    std::span<const std::type_identity_t<Real>> weights_v = {}) {
  detail::require_grid(points, rows, cols, dim);
  if (u.size() != rows || v.size() != cols)
    throw invalid_input(detail::cat("a ", rows, " x ", cols, " grid needs ", rows, " u and ", cols,
                                    " v parameters, got ", u.size(), " and ", v.size()));
  const std::size_t nu = knots_u.count(), nv = knots_v.count();
  auto cu = fit<Real>(u, points, cols * dim, std::move(knots_u), weights_u);
  const auto t = detail::transpose_net(cu.control_points(), nu, cols, dim);
  auto cv = fit<Real>(v, std::span<const Real>(t), nu * dim, std::move(knots_v), weights_v);
  auto net = detail::transpose_net(cv.control_points(), nv, nu, dim);
  return bspline_surface<Real>(std::move(cu).knots(), std::move(cv).knots(), std::move(net), dim);
}

/// A least-squares surface of degrees (p, q) with count_u x count_v control points through a
/// grid: parameters by surface_parameters(kind), knots by fitting_knots() per axis (The NURBS
/// Book eqs. 9.68-9.69), then fit_surface() above. count_u = rows and count_v = cols give the
/// interpolating surface of those knots.
///
///     std::vector<double> q;  // 20 x 30 samples of a smooth sheet, fitted by 6 x 8 points
///     for (int i = 0; i < 20; ++i)
///       for (int j = 0; j < 30; ++j)
///         q.insert(q.end(), {i / 19.0, j / 29.0, std::sin(i / 5.0) * std::cos(j / 7.0)});
///     auto s = splinekit::fit_surface<double>(q, 20, 30, 3, 6, 8, 3, 3);
template <std::floating_point Real>
[[nodiscard]] bspline_surface<Real> fit_surface(
    std::span<const Real> points, std::size_t rows, std::size_t cols, std::size_t dim,
    std::size_t count_u, std::size_t count_v, int degree_u, int degree_v,
    parameterization kind = parameterization::chord_length,
    std::span<const std::type_identity_t<Real>> weights_u = {},
    std::span<const std::type_identity_t<Real>> weights_v = {}) {
  const auto uv = surface_parameters(points, rows, cols, dim, kind);
  const std::span<const Real> u(uv.u), v(uv.v);
  return fit_surface<Real>(points, rows, cols, dim, u, v, fitting_knots(u, count_u, degree_u),
                           fitting_knots(v, count_v, degree_v), weights_u, weights_v);
}

/// The same functions deducing Real from a std::vector of points (docs/vocabulary.md).
template <scalar Real>
[[nodiscard]] bspline_surface<Real> interpolate_surface(
    const std::vector<Real>& points, std::size_t rows, std::size_t cols, std::size_t dim,
    int degree_u, int degree_v, parameterization kind = parameterization::chord_length) {
  return interpolate_surface(std::span<const Real>(points), rows, cols, dim, degree_u, degree_v,
                             kind);
}
template <std::floating_point Real>
[[nodiscard]] bspline_surface<Real> fit_surface(
    const std::vector<Real>& points, std::size_t rows, std::size_t cols, std::size_t dim,
    std::size_t count_u, std::size_t count_v, int degree_u, int degree_v,
    parameterization kind = parameterization::chord_length) {
  return fit_surface(std::span<const Real>(points), rows, cols, dim, count_u, count_v, degree_u,
                     degree_v, kind);
}

}  // namespace splinekit
