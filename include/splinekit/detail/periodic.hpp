// SPDX-License-Identifier: MIT
#pragma once
// The algorithms behind periodic.hpp: periodic knot vectors (SciPy 1.10's _periodic_knots,
// operation for operation), the cyclic collocation system of periodic interpolation and the
// cyclic normal equations of periodic least squares, both solved by cyclic_band_solve in
// O(n p^2). Not API.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/banded.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/scalar.hpp>
#include <utility>
#include <vector>

namespace splinekit::detail {

inline void require_periodic_degree(int degree) {
  if (degree < 1) throw invalid_input(cat("degree = ", degree, " must be >= 1"));
}

/// The knots xc (n >= 2, strictly increasing) with p more on each side continuing the
/// spacing around the circle: t[p + i] = xc[i], t[p - i - 1] = t[p - i] - dx[n - 2 - i mod
/// (n - 1)], t[n + p + i] = t[n + p + i - 1] + dx[i mod (n - 1)] (SciPy's _periodic_knots).
template <scalar Real>
[[nodiscard]] knot_vector<Real> extend_periodic(std::span<const Real> xc, int degree) {
  const auto p = static_cast<std::size_t>(degree);
  const std::size_t n = xc.size();
  std::vector<Real> dx(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) dx[i] = xc[i + 1] - xc[i];
  std::vector<Real> t(n + 2 * p, Real(0));
  std::copy(xc.begin(), xc.end(), t.begin() + static_cast<std::ptrdiff_t>(p));
  for (std::size_t i = 0; i < p; ++i) {
    t[p - i - 1] = t[p - i] - dx[n - 2 - i % (n - 1)];
    t[n + p + i] = t[n + p + i - 1] + dx[i % (n - 1)];
  }
  return knot_vector<Real>(std::move(t), degree);
}

/// SciPy's knots for periodic interpolation at x: the data themselves (odd p) or, for even
/// p, x_0, the points x_i - (x_i - x_{i-1}) / 2 for 0 < i < n - 1, and x_{n-1}.
template <scalar Real>
[[nodiscard]] knot_vector<Real> periodic_interpolation_knots_checked(std::span<const Real> x,
                                                                     int degree) {
  if (degree % 2 == 1) return extend_periodic(x, degree);
  std::vector<Real> xc(x.begin(), x.end());
  for (std::size_t i = 1; i + 1 < x.size(); ++i) xc[i] -= (x[i] - x[i - 1]) / Real(2);
  return extend_periodic(std::span<const Real>(xc), degree);
}

/// The bspline on periodic knots whose N = knots.count() - p independent coefficients c are
/// repeated: coefficient j is c[j mod N].
template <scalar Real>
[[nodiscard]] bspline<Real> wrap_coefficients(knot_vector<Real> knots, std::span<const Real> c,
                                              std::size_t dim) {
  const std::size_t total = knots.count(), n = c.size() / dim;
  std::vector<Real> cp(total * dim);
  for (std::size_t j = 0; j < total; ++j)
    for (std::size_t d = 0; d < dim; ++d) cp[j * dim + d] = c[(j % n) * dim + d];
  return bspline<Real>(std::move(knots), std::move(cp), dim);
}

/// The points of a closed curve (at least min_points, finite) followed by points[0] again.
/// @throws invalid_input  a last point equal to the first (the curve closes by itself)
template <scalar Real>
[[nodiscard]] std::vector<Real> closed_polygon(std::span<const Real> points, std::size_t dim,
                                               std::size_t min_points) {
  const std::size_t m = require_points(points, dim, "points", min_points);
  const auto d = static_cast<std::ptrdiff_t>(dim);
  if (std::equal(points.begin(), points.begin() + d, points.end() - d))
    throw invalid_input(cat("points[0] and points[", m - 1,
                            "] are equal: a closed curve returns to points[0] by itself; "
                            "leave out the repeated last point"));
  std::vector<Real> closed(points.begin(), points.end());
  closed.insert(closed.end(), points.begin(), points.begin() + d);
  return closed;
}

/// y_0 and y_{n-1} agree: exactly for exact types; in floating point as SciPy's np.allclose
/// (|y_0 - y_{n-1}| <= 1e-15 + 1e-5 |y_{n-1}|), so that data SciPy accepts are accepted.
template <scalar Real>
void require_closed_data(std::span<const Real> y, std::size_t n, std::size_t dim) {
  for (std::size_t c = 0; c < dim; ++c) {
    const Real a = y[c], b = y[(n - 1) * dim + c];
    bool same = a == b;
    if constexpr (std::floating_point<Real>)
      same = abs_value(a - b) <= Real(1e-15) + Real(1e-5) * abs_value(b);
    if (!same)
      throw invalid_input(cat("periodic data must end where they start, but y[0][", c, "] = ", a,
                              " and y[", n - 1, "][", c, "] = ", b));
  }
}

/// Periodic interpolation after x (finite, strictly increasing, n >= max(3, p + 1)) and y
/// (finite, n * dim values, first and last equal) have been checked: s(x_i) = y_i for
/// i < n - 1 from the N = n - 1 row cyclic collocation system; s(x_{n-1}) = s(x_0) = y_0.
template <scalar Real>
[[nodiscard]] bspline<Real> interpolate_periodic_checked(std::span<const Real> x,
                                                         std::span<const Real> y, std::size_t dim,
                                                         int degree) {
  const auto p = static_cast<std::size_t>(degree);
  auto knots = periodic_interpolation_knots_checked(x, degree);
  const std::size_t n = x.size() - 1;  // unknowns and rows
  std::vector<std::size_t> first(n);
  std::size_t kl = 0, ku = 0;
  for (std::size_t i = 0; i < n; ++i) {
    first[i] = knots.find_span(x[i]) - p;
    kl = std::max(kl, i > first[i] ? i - first[i] : 0);
    ku = std::max(ku, first[i] + p > i ? first[i] + p - i : 0);
  }
  // Row i holds B_{first_i}..B_{first_i + p}(x_i); unknown z_r is coefficient r + shift, so
  // that the diagonal is the middle basis function (the largest: elimination then stays
  // stable, and the leading block satisfies Schoenberg-Whitney), not the first (an upper
  // triangular band whose back substitution grows like (B_{i+1} / B_i)^n).
  const std::size_t shift = (ku - kl) / 2;
  const auto sh = static_cast<std::ptrdiff_t>(shift);
  cyclic_band<Real> a(n, kl + shift, ku - shift);
  std::vector<Real> nb(p + 1);
  for (std::size_t i = 0; i < n; ++i) {
    basis_functions(knots, first[i] + p, x[i], std::span<Real>(nb));
    for (std::size_t j = 0; j <= p; ++j)
      a.at(i, static_cast<std::ptrdiff_t>(first[i] + j) - static_cast<std::ptrdiff_t>(i) - sh) +=
          nb[j];
  }
  std::vector<Real> b(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(n * dim));
  cyclic_band_solve(a, std::span<Real>(b), dim, "periodic B-spline interpolation");
  std::rotate(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(((n - shift % n) % n) * dim),
              b.end());  // coefficient j = z_{j - shift}
  return wrap_coefficients(std::move(knots), std::span<const Real>(b), dim);
}

/// Periodic least squares on the periodic knots over breakpoints tau (N + 1 values, the
/// period [tau_0, tau_N]): every x_i wrapped into the period, normal equations
/// sum_i w_i^2 B(x_i) B(x_i)^T c = sum_i w_i^2 B(x_i) y_i on the N cyclic coefficients.
/// x, y and weights checked by the caller (finite; weights empty or >= 0).
template <std::floating_point Real>
[[nodiscard]] bspline<Real> fit_periodic_checked(std::span<const Real> x, std::span<const Real> y,
                                                 std::size_t dim, std::span<const Real> tau,
                                                 int degree, std::span<const Real> weights) {
  const auto p = static_cast<std::size_t>(degree);
  auto knots = extend_periodic(tau, degree);
  const std::size_t n = tau.size() - 1;
  const interval<Real> period{tau.front(), tau.back()};
  cyclic_band<Real> ata(n, p, p);
  std::vector<Real> rhs(n * dim, Real(0));
  std::vector<Real> nb(p + 1);
  std::vector<unsigned char> seen(n, 0);  // a datum of positive weight where B_j > 0
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Real w = weights.empty() ? Real(1) : weights[i];
    const Real u = wrap_periodic(x[i], period);
    const std::size_t span = knots.find_span(u), f = span - p;
    basis_functions(knots, span, u, std::span<Real>(nb));
    const Real w2 = w * w;
    for (std::size_t r = 0; r <= p; ++r) {
      const std::size_t row = (f + r) % n;
      if (w > Real(0) && nb[r] > Real(0)) seen[row] = 1;
      const Real wr = w2 * nb[r];
      for (std::size_t s = 0; s <= p; ++s)
        ata.at(row, static_cast<std::ptrdiff_t>(s) - static_cast<std::ptrdiff_t>(r)) += wr * nb[s];
      for (std::size_t c = 0; c < dim; ++c) rhs[row * dim + c] += wr * y[i * dim + c];
    }
  }
  for (std::size_t j = 0; j < n; ++j)
    if (seen[j] == 0)
      throw invalid_input(cat("periodic fit: basis function ", j, " (support [", knots[j], ", ",
                              knots[j + p + 1], "] around the period [", period.lo, ", ", period.hi,
                              "]) has no datum of positive weight where it is nonzero; use "
                              "fewer control points"));
  cyclic_band_solve(ata, std::span<Real>(rhs), dim, "periodic least-squares fit");
  return wrap_coefficients(std::move(knots), std::span<const Real>(rhs), dim);
}

/// N + 1 equally spaced breakpoints over `period` (the ends exact).
template <std::floating_point Real>
[[nodiscard]] std::vector<Real> uniform_breakpoints(interval<Real> period, std::size_t n) {
  std::vector<Real> tau(n + 1);
  const Real width = period.hi - period.lo;
  for (std::size_t j = 0; j < n; ++j)
    tau[j] = period.lo + width * (static_cast<Real>(j) / static_cast<Real>(n));
  tau[n] = period.hi;
  return tau;
}

}  // namespace splinekit::detail
