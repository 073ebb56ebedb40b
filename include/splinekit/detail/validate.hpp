// SPDX-License-Identifier: MIT
#pragma once
// Input checks shared by every constructor and every evaluation: each rule written once, in
// one wording. Each check is written as the positive condition, negated, so that NaN fails it;
// each message names the argument, the index and the value.

#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/scalar.hpp>
#include <string_view>
#include <type_traits>

namespace splinekit::detail {

/// True when every value is finite: one pass without an early exit, so that it vectorizes
/// (the checks below run it first and look for the culprit only when it fails).
template <scalar Real>
[[nodiscard]] bool all_finite(std::span<const Real> x) noexcept {
  if constexpr (std::is_floating_point_v<Real>) {
    bool bad = false;
    for (std::size_t i = 0; i < x.size(); ++i)
      bad |= !(std::fabs(x[i]) <= std::numeric_limits<Real>::max());
    return !bad;
  } else {
    for (std::size_t i = 0; i < x.size(); ++i)
      if (!is_finite(x[i])) return false;
    return true;
  }
}

template <scalar Real>
void require_finite(std::span<const Real> x, std::string_view name) {
  if (all_finite(x)) return;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!is_finite(x[i])) throw invalid_input(cat(name, "[", i, "] = ", x[i], " is not finite"));
}

/// Flat point storage: `dim` values per point; names the point and the coordinate.
template <scalar Real>
void require_finite_points(std::span<const Real> flat, std::size_t dim, std::string_view name) {
  if (all_finite(flat)) return;
  for (std::size_t i = 0; i < flat.size(); ++i)
    if (!is_finite(flat[i]))
      throw invalid_input(
          cat(name, "[", i / dim, "][", i % dim, "] = ", flat[i], " is not finite"));
}

template <scalar Real>
void require_non_decreasing(std::span<const Real> x, std::string_view name) {
  require_finite(x, name);
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] >= x[i - 1]))
      throw invalid_input(cat(name, " must be non-decreasing, but ", name, "[", i - 1,
                              "] = ", x[i - 1], " and ", name, "[", i, "] = ", x[i]));
}

/// Strictly increasing; the message says whether the pair is a duplicate or out of order.
template <scalar Real>
void require_increasing(std::span<const Real> x, std::string_view name) {
  if constexpr (std::is_floating_point_v<Real>) {
    // finite and increasing in one pass without an early exit (it vectorizes); the messages
    // come from the passes below, run only when this one found something
    bool bad = !x.empty() && !(std::fabs(x[0]) <= std::numeric_limits<Real>::max());
    for (std::size_t i = 1; i < x.size(); ++i) {
      bad |= !(x[i] > x[i - 1]);
      bad |= !(std::fabs(x[i]) <= std::numeric_limits<Real>::max());
    }
    if (!bad) return;
  }
  require_finite(x, name);
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (x[i] > x[i - 1]) continue;
    throw invalid_input(cat(name, " must be strictly increasing, but ", name, "[", i - 1,
                            "] = ", x[i - 1], " and ", name, "[", i, "] = ", x[i],
                            x[i] == x[i - 1] ? " (duplicate)" : " (unsorted)"));
  }
}

template <scalar Real>
void require_positive(std::span<const Real> x, std::string_view name) {
  require_finite(x, name);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!(x[i] > Real(0)))
      throw invalid_input(cat(name, "[", i, "] = ", x[i], " must be positive"));
}

/// dim >= 1 (the one wording of the "dim = 0" rule); `name` is the argument holding the points.
inline void require_dim(std::size_t dim, std::string_view name) {
  if (dim == 0) throw invalid_input(cat("dim = 0: ", name, " need at least one coordinate"));
}

/// Flat points: dim >= 1, a positive multiple of dim values (at least `min_points` points),
/// all finite. Returns the number of points.
template <scalar Real>
std::size_t require_points(std::span<const Real> flat, std::size_t dim, std::string_view name,
                           std::size_t min_points = 1) {
  require_dim(dim, name);
  if (flat.size() % dim != 0)
    throw invalid_input(cat(name, " has ", flat.size(), " values, not a multiple of dim = ", dim));
  const std::size_t n = flat.size() / dim;
  if (n < min_points)
    throw invalid_input(cat(name, " has ", n, " points; at least ", min_points, " are needed"));
  require_finite_points(flat, dim, name);
  return n;
}

/// A derivative order k >= 0 (the one copy of that check), as an unsigned count.
inline std::size_t derivative_order(int k) {
  if (k < 0) throw invalid_input(cat("derivative order = ", k, " must be >= 0"));
  return static_cast<std::size_t>(k);
}

/// A finite u wrapped into [d.lo, d.hi) by the period T = d.hi - d.lo (boundary::periodic):
/// u itself when d.lo <= u < d.hi, otherwise d.lo + r with r = (u - d.lo) mod T in [0, T).
/// d.hi maps to d.lo, so every derivative is a periodic function of u, right-continuous at
/// the seam as at every knot. Floating point: r from std::fmod(u, T) - std::fmod(d.lo, T)
/// (both remainders exact), so the result is within a few ulps of max(|d.lo|, |d.hi|) of
/// the exact remainder of the given u however far u lies from the domain (u - d.lo would
/// round at the scale of u first). Exact types: exactly. A domain of length 0 maps to d.lo;
/// one whose length overflows shifts u by hi - lo in two exact-enough steps.
template <scalar Real>
[[nodiscard]] Real wrap_periodic(const Real& u, const interval<Real>& d) {
  if (d.lo <= u && u < d.hi) return u;
  const Real period = d.hi - d.lo;
  if (!(period > Real(0))) return d.lo;
  Real r;
  if constexpr (std::floating_point<Real>) {
    if (!is_finite(period)) {
      // hi - lo overflows (then lo < 0 < hi): every finite u lies within one period, and
      // u - hi (u > hi) or lo - u (u < lo) is finite.
      const Real v = u < d.lo ? d.hi - (d.lo - u) : d.lo + (u - d.hi);
      return d.lo <= v && v < d.hi ? v : d.lo;
    }
    r = std::fmod(std::fmod(u, period) - std::fmod(d.lo, period), period);
  } else {
    const Real q = (u - d.lo) / period;  // rational: numerator / denominator truncates
    r = (u - d.lo) - Real(q.numerator() / q.denominator()) * period;
  }
  if (r < Real(0)) r += period;
  const Real v = d.lo + r;
  return v < d.hi ? v : d.lo;  // r a rounding below T gives d.hi: that is d.lo
}

/// A parameter u checked against a form's domain and mapped by the boundary policy: inside
/// it is returned as is (periodic: d.hi maps to d.lo); NaN and infinities throw; outside,
/// clamp maps to the nearer end, extrapolate returns u, periodic wraps it (wrap_periodic),
/// error throws out_of_domain naming u and the domain.
/// `name` is the parameter's name in the message (a surface's "v").
template <scalar Real>
[[nodiscard]] Real resolve_parameter(const Real& u, const interval<Real>& d, boundary b,
                                     std::string_view name = "u") {
  if (d.lo <= u && u <= d.hi && (u < d.hi || b != boundary::periodic)) return u;
  if (!is_finite(u)) throw out_of_domain(cat(name, " = ", u, " is not finite"));
  if (b == boundary::periodic) return wrap_periodic(u, d);
  if (b == boundary::clamp) return u < d.lo ? d.lo : d.hi;
  if (b == boundary::extrapolate) return u;
  throw out_of_domain(cat(name, " = ", u, " is outside the domain [", d.lo, ", ", d.hi, "]"));
}

/// An output buffer for `points` points of `dim` values: out.size() >= points * dim.
template <scalar Real>
void require_output(std::span<Real> out, std::size_t points, std::size_t dim) {
  if (out.size() / dim < points)
    throw invalid_input(cat("out has ", out.size(), " values; ", points, " points in ", dim,
                            " dimensions need ", points * dim));
}

/// Function data: x finite and strictly increasing with at least `min_points` values,
/// columns >= 1, y finite with x.size() * columns values (point-major: y[i * columns + c]).
/// Shared by cubic_spline, pchip, akima, makima and uniform_cubic_spline.
template <scalar Real>
void require_function_data(std::span<const Real> x, std::span<const Real> y, std::size_t columns,
                           std::size_t min_points, std::string_view method) {
  if (columns == 0) throw invalid_input(cat(method, ": columns = 0; y needs at least one column"));
  if (x.size() < min_points)
    throw invalid_input(cat(method, " needs at least ", min_points, " points, got ", x.size()));
  require_increasing(x, "x");
  if (y.size() != x.size() * columns)
    throw invalid_input(cat(method, ": y has ", y.size(), " values, but ", x.size(), " points of ",
                            columns, " columns need ", x.size() * columns));
  require_finite_points(y, columns, "y");
}

/// The data of a least-squares fit (fit.hpp, fit_auto.hpp): dim >= 1, x finite and
/// non-decreasing, dim finite values of y per abscissa, weights empty or one finite w_i >= 0
/// per abscissa.
template <scalar Real>
void require_weighted_data(std::span<const Real> x, std::span<const Real> y, std::size_t dim,
                           std::span<const Real> weights) {
  require_dim(dim, "y");
  require_non_decreasing(x, "x");
  if (y.size() != x.size() * dim)
    throw invalid_input(cat("y has ", y.size(), " values; ", x.size(), " abscissas in dim ", dim,
                            " need ", x.size() * dim));
  require_finite_points(y, dim, "y");
  if (!weights.empty() && weights.size() != x.size())
    throw invalid_input(cat("weights has ", weights.size(), " values; expected ", x.size(),
                            " (one per abscissa) or none"));
  require_finite(weights, "weights");
  for (std::size_t i = 0; i < weights.size(); ++i)
    if (!(weights[i] >= Real(0)))
      throw invalid_input(cat("weights[", i, "] = ", weights[i], " must be >= 0"));
}

/// A distance tolerance that floating point can meet for data of magnitude `scale` (the
/// largest absolute coordinate): tol > 0, finite, and at least 64 eps scale, about the
/// rounding of one least-squares solve and evaluation at that magnitude (fit_auto.hpp).
template <std::floating_point Real>
void require_reachable_tolerance(Real tol, Real scale, std::string_view name) {
  if (!(tol > Real(0)) || !(tol < std::numeric_limits<Real>::infinity()))
    throw invalid_input(cat(name, " = ", tol, " must be positive and finite"));
  const Real floor = Real(64) * std::numeric_limits<Real>::epsilon() * scale;
  if (!(tol >= floor))
    throw invalid_input(cat(name, " = ", tol, " is below what ",
                            sizeof(Real) == sizeof(double) ? "double" : "floating-point",
                            " precision can reach for data of magnitude ", scale,
                            " (64 eps x magnitude = ", floor, ")"));
}

}  // namespace splinekit::detail
