// SPDX-License-Identifier: MIT
#pragma once
// Weighted least-squares B-spline fitting: with given knots (as SciPy's make_lsq_spline) or a
// given number of control points (knots by The NURBS Book eqs. 9.68-9.69). Banded normal
// equations solved by Cholesky on the band, O(m p^2 + n p^2). Returns bspline<Real>.

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/banded.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interpolate.hpp>
#include <splinekit/knots.hpp>
#include <type_traits>
#include <utility>
#include <vector>

namespace splinekit {

/// Clamped knots for a least-squares fit of `count` control points of degree p to the
/// non-decreasing parameters u_0..u_m (The NURBS Book eqs. 9.68-9.69): d = (m + 1) / (count - p),
/// and for j = 1..count - p - 1, with i = floor(j d) and a = j d - i,
/// t_{p+j} = (1 - a) u_{i-1} + a u_i. Every knot span then holds data (Schoenberg-Whitney).
/// i and a are computed in integer arithmetic, so the knots are exact for exact Real.
/// @throws invalid_input  degree < 1, count < degree + 1, count > number of parameters,
///         parameters not finite or decreasing, or all equal.
template <scalar Real>
[[nodiscard]] knot_vector<Real> fitting_knots(std::span<const Real> u, std::size_t count,
                                              int degree) {
  if (degree < 1) throw invalid_input(detail::cat("degree = ", degree, " must be >= 1"));
  const auto p = static_cast<std::size_t>(degree);
  if (count < p + 1)
    throw invalid_input(
        detail::cat("degree ", degree, " needs at least ", p + 1, " control points, got ", count));
  if (count > u.size())
    throw invalid_input(
        detail::cat(count, " control points need at least as many data points, got ", u.size()));
  detail::require_non_decreasing(u, "x");
  if (!(u.front() < u.back()))
    throw invalid_input(
        detail::cat("x spans the empty interval [", u.front(), ", ", u.back(), "]"));
  const std::size_t m1 = u.size(), q = count - p;  // m + 1 data, n - p + 1 = count - p
  std::vector<Real> t(p + 1, u.front());
  for (std::size_t j = 1; j < q; ++j) {
    const std::size_t i = j * m1 / q, rem = j * m1 % q;
    const Real a = detail::from_int<Real>(rem) / detail::from_int<Real>(q);
    t.push_back((Real(1) - a) * u[i - 1] + a * u[i]);
  }
  t.insert(t.end(), p + 1, u.back());
  return knot_vector<Real>(std::move(t), degree);
}

/// The B-spline with the given knots that minimises sum_i (w_i |y_i - s(x_i)|)^2 — weights
/// multiply the residuals, as in SciPy's make_lsq_spline.
///
/// The normal equations A^T W^2 A c = A^T W^2 y are banded (bandwidth p) and solved by a
/// Cholesky factorisation on the band (SciPy does the same): O(m p^2 + n p^2) time, O(n p)
/// memory for m data and n control points. Exact fits (n = m) reproduce interpolation.
/// @param x        finite, non-decreasing, inside knots.domain()
/// @param y        dim values per abscissa
/// @param weights  empty (all 1) or one finite w_i >= 0 per abscissa
/// @throws invalid_input   sizes, non-finite or negative values, x outside the domain, or a
///         Schoenberg-Whitney violation (a basis function with no data of positive weight in
///         the interior of its support: the message names it and its support).
/// @throws numerical_error  the normal equations are numerically singular: the message gives
///         the Cholesky pivot, its diagonal and their ratio.
///
///     std::vector<double> x{0, 1, 2, 3, 4, 5, 6}, y{0, 1, 0, 1, 0, 1, 0};
///     auto s = splinekit::fit<double>(x, y, 1, splinekit::knot_vector<double>::clamped(5, 3, 0,
///     6));
///
/// Reference: Piegl & Tiller, "The NURBS Book", 2nd ed., sec. 9.4.1; SciPy
/// scipy.interpolate.make_lsq_spline; de Boor, "A Practical Guide to Splines", ch. XIV.
template <std::floating_point Real>
[[nodiscard]] bspline<Real> fit(std::span<const Real> x,
                                std::span<const std::type_identity_t<Real>> y, std::size_t dim,
                                knot_vector<std::type_identity_t<Real>> knots,
                                std::span<const std::type_identity_t<Real>> weights = {}) {
  detail::require_weighted_data(x, y, dim, weights);
  if (knots.degree() < 1)
    throw invalid_input(detail::cat("degree = ", knots.degree(), " must be >= 1"));
  const auto p = static_cast<std::size_t>(knots.degree());
  const std::size_t n = knots.count(), m = x.size();
  const auto dom = knots.domain();
  if (m == 0 || !(dom.lo <= x.front() && x.back() <= dom.hi))
    throw invalid_input(m == 0 ? std::string("x is empty")
                               : detail::cat("x spans [", x.front(), ", ", x.back(),
                                             "], outside the knots' domain [", dom.lo, ", ", dom.hi,
                                             "]"));
  detail::symmetric_band<Real> ata(n, p);
  std::vector<Real> rhs(n * dim, Real(0));
  std::vector<Real> nb(p + 1);
  std::size_t next = 0;  // Schoenberg-Whitney: the next basis function without a datum
  for (std::size_t i = 0; i < m; ++i) {
    const Real w = weights.empty() ? Real(1) : weights[i];
    const std::size_t span = knots.find_span(x[i]);
    basis_functions(knots, span, x[i], std::span<Real>(nb));
    const std::size_t f = span - p;
    if (w > Real(0) && next < n) {
      if (next < f)
        throw invalid_input(detail::cat("Schoenberg-Whitney condition violated: basis function ",
                                        next, " (support [", knots[next], ", ", knots[next + p + 1],
                                        "]) has no datum of positive weight inside "
                                        "its support; use fewer control points or move knots"));
      if (next <= span && nb[next - f] > Real(0)) ++next;
    }
    const Real w2 = w * w;
    for (std::size_t r = 0; r <= p; ++r) {
      const Real wr = w2 * nb[r];
      for (std::size_t s = 0; s <= r; ++s) ata.at(f + r, f + s) += wr * nb[s];
      for (std::size_t c = 0; c < dim; ++c) rhs[(f + r) * dim + c] += wr * y[i * dim + c];
    }
  }
  if (next < n)
    throw invalid_input(detail::cat("Schoenberg-Whitney condition violated: basis function ", next,
                                    " (support [", knots[next], ", ", knots[next + p + 1],
                                    "]) has no datum of positive weight inside its support; use "
                                    "fewer control points or move knots"));
  detail::banded_cholesky_solve(ata, std::span<Real>(rhs), dim, "least-squares fit");
  return bspline<Real>(std::move(knots), std::move(rhs), dim);
}

/// A least-squares fit with `count` control points of degree p, knots by fitting_knots().
template <std::floating_point Real>
[[nodiscard]] bspline<Real> fit(std::span<const Real> x,
                                std::span<const std::type_identity_t<Real>> y, std::size_t dim,
                                std::size_t count, int degree,
                                std::span<const std::type_identity_t<Real>> weights = {}) {
  auto knots = fitting_knots(x, count, degree);
  return fit<Real>(x, y, dim, std::move(knots), weights);
}

/// A least-squares curve through points (flat, dim values each) with `count` control points:
/// parameters by `kind` in [0, 1], knots by fitting_knots().
template <std::floating_point Real>
[[nodiscard]] bspline<Real> fit_curve(std::span<const Real> points, std::size_t dim,
                                      std::size_t count, int degree,
                                      parameterization kind = parameterization::chord_length,
                                      std::span<const std::type_identity_t<Real>> weights = {}) {
  const auto u = curve_parameters(points, dim, kind);
  return fit<Real>(std::span<const Real>(u), points, dim, count, degree, weights);
}

/// fit and fit_curve deduce Real from a std::vector as well (docs/vocabulary.md).
template <std::floating_point Real>
[[nodiscard]] bspline<Real> fit(const std::vector<Real>& x,
                                std::span<const std::type_identity_t<Real>> y, std::size_t dim,
                                knot_vector<std::type_identity_t<Real>> knots,
                                std::span<const std::type_identity_t<Real>> weights = {}) {
  return fit(std::span<const Real>(x), y, dim, std::move(knots), weights);
}
template <std::floating_point Real>
[[nodiscard]] bspline<Real> fit(const std::vector<Real>& x,
                                std::span<const std::type_identity_t<Real>> y, std::size_t dim,
                                std::size_t count, int degree,
                                std::span<const std::type_identity_t<Real>> weights = {}) {
  return fit(std::span<const Real>(x), y, dim, count, degree, weights);
}
template <std::floating_point Real>
[[nodiscard]] bspline<Real> fit_curve(const std::vector<Real>& points, std::size_t dim,
                                      std::size_t count, int degree,
                                      parameterization kind = parameterization::chord_length,
                                      std::span<const std::type_identity_t<Real>> weights = {}) {
  return fit_curve(std::span<const Real>(points), dim, count, degree, kind, weights);
}

}  // namespace splinekit
