// SPDX-License-Identifier: MIT
#pragma once
// Interpolating C2 cubic splines through n + 1 points — the scope text's 4n equations — with
// natural, first-derivative, second-derivative, not-a-knot, periodic or mixed end conditions,
// solved in O(n) for the node slopes (tridiagonal; cyclic for periodic). Functions y(x) with
// one or many columns, and parametric curves in N-D. Results are ppoly<Real> (order 4).

#include <cstddef>
#include <ranges>
#include <span>
#include <splinekit/error.hpp>
#include <splinekit/parameterization.hpp>
#include <splinekit/point.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/scalar.hpp>
#include <utility>
#include <vector>

namespace splinekit {

/// The kinds of end condition of a cubic spline.
enum class cubic_end_kind {
  not_a_knot,         ///< s''' continuous at the second (second-to-last) node; SciPy's default
  natural,            ///< s'' = 0 at the end (the scope text's natural spline)
  first_derivative,   ///< s' = value at the end ("clamped"; value 0 is SciPy's 'clamped')
  second_derivative,  ///< s'' = value at the end
  periodic            ///< s', s'' equal at both ends; needs y_0 == y_n; both ends periodic
};

/// One end condition of a cubic spline: a kind and, for the derivative kinds, one value per
/// column (empty means zero in every column).
///
///     auto left = splinekit::cubic_end<double>::first_derivative({1.0});
///     auto right = splinekit::cubic_end<double>::second_derivative({-2.0});
template <scalar Real>
struct cubic_end {
  cubic_end_kind kind = cubic_end_kind::not_a_knot;
  std::vector<Real> value{};

  [[nodiscard]] static cubic_end not_a_knot() { return {cubic_end_kind::not_a_knot, {}}; }
  [[nodiscard]] static cubic_end natural() { return {cubic_end_kind::natural, {}}; }
  [[nodiscard]] static cubic_end periodic() { return {cubic_end_kind::periodic, {}}; }
  /// s' = v (one value per column; empty: zero slope, SciPy's 'clamped').
  [[nodiscard]] static cubic_end first_derivative(std::vector<Real> v = {}) {
    return {cubic_end_kind::first_derivative, std::move(v)};
  }
  /// s'' = v (one value per column; empty: zero, the same as natural()).
  [[nodiscard]] static cubic_end second_derivative(std::vector<Real> v = {}) {
    return {cubic_end_kind::second_derivative, std::move(v)};
  }
};

}  // namespace splinekit

// The construction (it uses cubic_end above and parameterization).
#include <splinekit/detail/cubic_spline.hpp>  // IWYU pragma: export

namespace splinekit {

/// The C2 cubic spline through (x_i, y_i), i = 0..n, with the given end conditions.
///
/// Guarantees: interpolates every node (to rounding; exactly for exact Real); C2 on the whole
/// domain (periodic: also where it closes); reproduces cubic data with not-a-knot ends or with
/// the data's own end derivatives, and linear data with natural ends. Columns are independent.
/// Like SciPy's CubicSpline: with 2 points, not-a-knot and periodic ends become the chord's
/// slope (a line; a constant for periodic); with 3 points and not-a-knot at both ends, the
/// parabola through them.
/// Complexity: O(n columns) time and memory; one tridiagonal factorization for all columns.
/// @param x        abscissas: finite, strictly increasing, at least 2 values
/// @param y        ordinates, point-major (y[i * columns + c]): finite, x.size() * columns values
/// @param columns  number of y columns (>= 1)
/// @param left, right  end conditions (default not-a-knot, as SciPy); derivative values: none or
///                 one finite value per column; periodic must be at both ends, with y_0 == y_n
/// @throws invalid_input  a rule above is broken; the message names the argument and index
/// @throws numerical_error  a pivot of the slope system vanishes (not for valid input)
///
///     const std::vector<double> x{0, 1, 3, 4}, y{0, 2, 1, 3};
///     auto s = splinekit::cubic_spline<double>(x, y, 1, splinekit::cubic_end<double>::natural(),
///                                              splinekit::cubic_end<double>::natural());
///     double v = s(2.0)[0], slope = s.derivative(2.0)[0];
///
/// Reference: de Boor, "A Practical Guide to Splines", ch. IV; SciPy's CubicSpline.
template <scalar Real>
[[nodiscard]] ppoly<Real> cubic_spline(std::span<const Real> x, std::span<const Real> y,
                                       std::size_t columns = 1, const cubic_end<Real>& left = {},
                                       const cubic_end<Real>& right = {}) {
  return detail::cubic_spline_impl(x, detail::uninit_vector<Real>{}, y, columns, left, right);
}

/// cubic_spline for std::vector arguments (so that Real is deduced).
template <scalar Real>
[[nodiscard]] ppoly<Real> cubic_spline(const std::vector<Real>& x, const std::vector<Real>& y,
                                       std::size_t columns = 1, const cubic_end<Real>& left = {},
                                       const cubic_end<Real>& right = {}) {
  return cubic_spline(std::span<const Real>(x), std::span<const Real>(y), columns, left, right);
}

/// The scope text's natural cubic spline: cubic_spline with s'' = 0 at both ends.
template <scalar Real>
[[nodiscard]] ppoly<Real> natural_cubic_spline(std::span<const Real> x, std::span<const Real> y,
                                               std::size_t columns = 1) {
  return cubic_spline(x, y, columns, cubic_end<Real>::natural(), cubic_end<Real>::natural());
}
template <scalar Real>
[[nodiscard]] ppoly<Real> natural_cubic_spline(const std::vector<Real>& x,
                                               const std::vector<Real>& y,
                                               std::size_t columns = 1) {
  return natural_cubic_spline(std::span<const Real>(x), std::span<const Real>(y), columns);
}

/// The C2 cubic spline curve through points P_0..P_n in `dim` dimensions (flat, dim values
/// each), at parameters chosen by `kind` (curve_parameters: over [0, 1]).
///
/// Guarantees: passes through every point at its parameter; C2 in the parameter; affine
/// invariant for uniform parameters, invariant under rigid motions for chord-length and
/// centripetal ones. Periodic ends make a closed C2 loop (needs P_0 == P_n).
/// Complexity: O(n dim).
/// @param points  finite, at least 2 points; chord/centripetal: no two consecutive equal
/// @throws invalid_input  a rule above is broken (the message names the points' indices), or
///         the end conditions are invalid (see cubic_spline)
///
///     const std::vector<double> p{0, 0, 1, 1, 2, 0};  // three 2-D points
///     auto c = splinekit::cubic_spline_curve<double>(p, 2,
///         splinekit::parameterization::centripetal);
///
/// Reference: Lee, "Choosing nodes in parametric curve interpolation", CAD 21 (1989).
template <scalar Real>
[[nodiscard]] ppoly<Real> cubic_spline_curve(std::span<const Real> points, std::size_t dim,
                                             parameterization kind,
                                             const cubic_end<Real>& left = {},
                                             const cubic_end<Real>& right = {}) {
  return detail::cubic_spline_curve_impl(points, dim, kind, left, right);
}
template <scalar Real>
[[nodiscard]] ppoly<Real> cubic_spline_curve(const std::vector<Real>& points, std::size_t dim,
                                             parameterization kind,
                                             const cubic_end<Real>& left = {},
                                             const cubic_end<Real>& right = {}) {
  return cubic_spline_curve(std::span<const Real>(points), dim, kind, left, right);
}

/// cubic_spline_curve for a range of point_like points (std::array<Real, N> or a user type).
template <point_range R,
          class Real = typename point_traits<std::ranges::range_value_t<R>>::scalar_type>
requires scalar<Real>
[[nodiscard]] ppoly<Real> cubic_spline_curve(const R& points, parameterization kind,
                                             const cubic_end<Real>& left = {},
                                             const cubic_end<Real>& right = {}) {
  const auto flat = detail::flatten<Real>(points);
  return cubic_spline_curve(std::span<const Real>(flat),
                            point_traits<std::ranges::range_value_t<R>>::dim, kind, left, right);
}

}  // namespace splinekit
