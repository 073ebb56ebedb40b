// SPDX-License-Identifier: MIT
#pragma once
// Periodic B-splines of any degree: interpolation of periodic data y(x) as SciPy 1.10's
// make_interp_spline(bc_type='periodic'), closed interpolating curves, and periodic weighted
// least squares. Each returns a bspline on periodic knots whose coefficients repeat, C^{p-1}
// across the seam; evaluate it with boundary::periodic (docs/periodic.md).

#include <cstddef>
#include <optional>
#include <span>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/periodic.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/parameterization.hpp>
#include <splinekit/scalar.hpp>
#include <type_traits>
#include <vector>

namespace splinekit {

/// Periodic knots over the breakpoints tau_0 < ... < tau_N (one period, N >= 1 spans): tau
/// itself with `degree` knots on each side continuing the spacing around the circle
/// (N + 2 p + 1 knots, domain [tau_0, tau_N], N + p coefficients of which N are free).
/// @throws invalid_input  degree < 1, fewer than 2 breakpoints, not finite or not increasing
template <scalar Real>
[[nodiscard]] knot_vector<Real> periodic_knots(std::span<const Real> breakpoints, int degree) {
  detail::require_periodic_degree(degree);
  if (breakpoints.size() < 2)
    throw invalid_input(
        detail::cat("a period needs at least 2 breakpoints, got ", breakpoints.size()));
  detail::require_increasing(breakpoints, "breakpoints");
  return detail::extend_periodic(breakpoints, degree);
}

/// The knots interpolate_periodic() uses for the abscissas x: SciPy 1.10's _periodic_knots
/// (odd degree: x itself; even degree: x_0, the points halfway back to the previous
/// abscissa for 0 < i < n - 1, and x_{n-1}), extended periodically: n + 2 p knots.
/// @throws invalid_input  degree < 1, fewer than 2 abscissas, x not finite or not increasing
template <scalar Real>
[[nodiscard]] knot_vector<Real> periodic_interpolation_knots(std::span<const Real> x, int degree) {
  detail::require_periodic_degree(degree);
  if (x.size() < 2) throw invalid_input(detail::cat("x has ", x.size(), " values; need 2"));
  detail::require_increasing(x, "x");
  return detail::periodic_interpolation_knots_checked(x, degree);
}

/// The periodic B-spline of the given degree through (x[i], y[i]) (y: dim values per
/// abscissa, the first equal to the last): s(x_i) = y_i, and s and its first p - 1
/// derivatives agree at x_0 and x_{n-1}, so that s extended with period x_{n-1} - x_0
/// (boundary::periodic) is C^{p-1} everywhere.
///
/// Knots periodic_interpolation_knots(x, degree); the N = n - 1 free coefficients solve a
/// cyclic band system (bordered band LU, cyclic_band_solve): O(n p^2 dim) time, O(n p)
/// memory. The result equals SciPy 1.10's make_interp_spline(x, y, k=degree,
/// bc_type='periodic') (its knots and coefficients, k >= 2; for k = 1 SciPy returns the
/// same function on clamped knots). Exact for exact Real. The last y is only checked: in
/// floating point it may differ from y_0 as much as np.allclose lets SciPy accept
/// (1e-15 + 1e-5 |y_{n-1}|); the spline takes y_0 at both ends.
/// @param x  finite, strictly increasing, at least max(3, degree + 1) values
/// @throws invalid_input  sizes, degree < 1, too few points for the degree, y_0 != y_{n-1}
///         (the message names both values)
/// @throws numerical_error  a singular or too ill-conditioned cyclic system
///
///     std::vector<double> x{0, 1, 2, 3, 4}, y{0, 1, 0, -1, 0};
///     auto s = splinekit::interpolate_periodic<double>(x, y, 1, 3);
///     double v = s.value(5.0, 0, splinekit::boundary::periodic);  // s(1) = 1
///
/// Reference: de Boor, "A Practical Guide to Splines", ch. XIII; SciPy
/// scipy.interpolate.make_interp_spline (bc_type='periodic').
template <scalar Real>
[[nodiscard]] bspline<Real> interpolate_periodic(std::span<const Real> x,
                                                 std::span<const std::type_identity_t<Real>> y,
                                                 std::size_t dim, int degree = 3) {
  detail::require_periodic_degree(degree);
  detail::require_dim(dim, "y");
  const std::size_t need = std::max<std::size_t>(3, static_cast<std::size_t>(degree) + 1);
  if (x.size() < need)
    throw invalid_input(detail::cat("periodic interpolation of degree ", degree, " needs at least ",
                                    need, " points (the last repeating the first), got ",
                                    x.size()));
  detail::require_increasing(x, "x");
  if (y.size() != x.size() * dim)
    throw invalid_input(detail::cat("y has ", y.size(), " values; ", x.size(), " abscissas in dim ",
                                    dim, " need ", x.size() * dim));
  detail::require_finite_points(y, dim, "y");
  detail::require_closed_data(y, x.size(), dim);
  return detail::interpolate_periodic_checked(x, y, dim, degree);
}

/// The closed B-spline curve of the given degree through points P_0..P_{m-1} (flat, dim
/// values each; the curve returns to P_0 by itself, so P_0 is not repeated): parameters by
/// `kind` over the closed polygon P_0..P_{m-1}, P_0 (the closing chord included) in [0, 1],
/// then interpolate_periodic(). C^{p-1} everywhere, also at P_0 (boundary::periodic).
/// @throws invalid_input  fewer than max(2, degree) points, non-finite values, equal
///         consecutive points (P_{m-1} = P_0 included) for chord or centripetal parameters
/// @throws numerical_error  as interpolate_periodic()
///
///     std::vector<double> square{0, 0, 1, 0, 1, 1, 0, 1};
///     auto c = splinekit::interpolate_closed_curve<double>(square, 2);  // a rounded square
template <scalar Real>
[[nodiscard]] bspline<Real> interpolate_closed_curve(
    std::span<const Real> points, std::size_t dim,
    parameterization kind = parameterization::chord_length, int degree = 3) {
  detail::require_periodic_degree(degree);
  const std::size_t need = std::max<std::size_t>(2, static_cast<std::size_t>(degree));
  const auto closed = detail::closed_polygon(points, dim, need);
  const auto u = curve_parameters(std::span<const Real>(closed), dim, kind);
  return detail::interpolate_periodic_checked(std::span<const Real>(u),
                                              std::span<const Real>(closed), dim, degree);
}

/// The periodic B-spline on periodic_knots(breakpoints, degree) that minimises
/// sum_i (w_i |y_i - s(x_i)|)^2 (weights multiply the residuals, as in fit()); the period is
/// [breakpoints.front(), breakpoints.back()] and every x_i is first wrapped into it
/// (boundary::periodic), so x may be unsorted and lie outside it. The periodic case of
/// fit(): the N = breakpoints.size() - 1 free coefficients solve the cyclic normal
/// equations (band 2 p + 1, cyclic_band_solve), O(m p^2 + N p^2) time.
/// @param weights  empty (all 1) or one finite w_i >= 0 per abscissa
/// @throws invalid_input  sizes, non-finite values, negative weights, bad breakpoints, or a
///         basis function with no datum of positive weight where it is nonzero (named)
/// @throws numerical_error  numerically singular normal equations
template <std::floating_point Real>
[[nodiscard]] bspline<Real> fit_periodic(std::span<const Real> x,
                                         std::span<const std::type_identity_t<Real>> y,
                                         std::size_t dim,
                                         std::span<const std::type_identity_t<Real>> breakpoints,
                                         int degree,
                                         std::span<const std::type_identity_t<Real>> weights = {}) {
  (void)periodic_knots(breakpoints, degree);  // the checks, with their messages
  detail::require_dim(dim, "y");
  detail::require_finite(x, "x");
  if (y.size() != x.size() * dim)
    throw invalid_input(detail::cat("y has ", y.size(), " values; ", x.size(), " abscissas in dim ",
                                    dim, " need ", x.size() * dim));
  detail::require_finite_points(y, dim, "y");
  if (!weights.empty() && weights.size() != x.size())
    throw invalid_input(detail::cat("weights has ", weights.size(), " values; expected ", x.size(),
                                    " (one per abscissa) or none"));
  detail::require_finite(weights, "weights");
  for (std::size_t i = 0; i < weights.size(); ++i)
    if (!(weights[i] >= Real(0)))
      throw invalid_input(detail::cat("weights[", i, "] = ", weights[i], " must be >= 0"));
  return detail::fit_periodic_checked(x, y, dim, breakpoints, degree, weights);
}

/// A periodic least-squares fit with `count` free coefficients (count equal spans over the
/// period; default period [x_0, x_{m-1}], x non-decreasing then, so that data given at both
/// ends of one period count at one place).
/// @throws invalid_input  as above, count < 1, or an empty period
template <std::floating_point Real>
[[nodiscard]] bspline<Real> fit_periodic(
    std::span<const Real> x, std::span<const std::type_identity_t<Real>> y, std::size_t dim,
    std::size_t count, int degree, std::span<const std::type_identity_t<Real>> weights = {},
    std::optional<interval<std::type_identity_t<Real>>> period = std::nullopt) {
  if (count < 1) throw invalid_input("count = 0: a periodic fit needs at least 1 coefficient");
  if (!period) {
    if (x.empty()) throw invalid_input("x is empty");
    detail::require_non_decreasing(x, "x");
    period = interval<Real>{x.front(), x.back()};
  }
  if (!(period->lo < period->hi) || !detail::is_finite(period->hi - period->lo))
    throw invalid_input(detail::cat("the period [", period->lo, ", ", period->hi,
                                    "] must be finite and non-empty"));
  const auto tau = detail::uniform_breakpoints(*period, count);
  return fit_periodic<Real>(x, y, dim, std::span<const Real>(tau), degree, weights);
}

/// A closed least-squares curve through points P_0..P_{m-1} (flat, dim values each; not
/// repeated) with `count` free coefficients: parameters by `kind` over the closed polygon in
/// [0, 1), period [0, 1], count equal spans.
/// @throws invalid_input  as fit_periodic(), fewer than 2 points, or the last point repeating
///         the first
template <std::floating_point Real>
[[nodiscard]] bspline<Real> fit_closed_curve(
    std::span<const Real> points, std::size_t dim, std::size_t count, int degree,
    parameterization kind = parameterization::chord_length,
    std::span<const std::type_identity_t<Real>> weights = {}) {
  const auto closed = detail::closed_polygon(points, dim, 2);
  auto u = curve_parameters(std::span<const Real>(closed), dim, kind);
  u.pop_back();  // u_m = 1 is P_0 again
  return fit_periodic<Real>(std::span<const Real>(u), points, dim, count, degree, weights,
                            interval<Real>{Real(0), Real(1)});
}

/// The std::vector forms deduce Real as well (docs/vocabulary.md).
template <scalar Real>
[[nodiscard]] bspline<Real> interpolate_periodic(const std::vector<Real>& x,
                                                 std::span<const std::type_identity_t<Real>> y,
                                                 std::size_t dim, int degree = 3) {
  return interpolate_periodic(std::span<const Real>(x), y, dim, degree);
}
template <scalar Real>
[[nodiscard]] bspline<Real> interpolate_closed_curve(
    const std::vector<Real>& points, std::size_t dim,
    parameterization kind = parameterization::chord_length, int degree = 3) {
  return interpolate_closed_curve(std::span<const Real>(points), dim, kind, degree);
}

}  // namespace splinekit
