// SPDX-License-Identifier: MIT
#pragma once
// The algorithm behind conics.hpp: an elliptic arc C(θ) = O + cos θ U + sin θ V as a quadratic
// NURBS of pieces of at most 90 degrees (The NURBS Book, A7.1).

#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/nurbs.hpp>
#include <utility>
#include <vector>

namespace splinekit {

/// The unit of the angles given to the conic constructors.
enum class angle_unit { radians, degrees };

}  // namespace splinekit

namespace splinekit::detail {

/// (cos a, sin a); in degrees exact at multiples of 90 (cos 90° is 0, not 6e-17), else the
/// angle reduced to [0, 360) before conversion.
template <std::floating_point Real>
[[nodiscard]] std::pair<Real, Real> cos_sin(Real a, angle_unit unit) {
  if (unit == angle_unit::radians) return {std::cos(a), std::sin(a)};
  Real r = std::fmod(a, Real(360));
  if (r < 0) r += Real(360);
  if (r == Real(0)) return {Real(1), Real(0)};
  if (r == Real(90)) return {Real(0), Real(1)};
  if (r == Real(180)) return {Real(-1), Real(0)};
  if (r == Real(270)) return {Real(0), Real(-1)};
  const Real x = r * std::numbers::pi_v<Real> / Real(180);
  return {std::cos(x), std::sin(x)};
}

template <std::floating_point Real>
[[nodiscard]] nurbs<Real> elliptic_arc(std::span<const Real> o, std::span<const Real> u,
                                       std::span<const Real> v, Real start, Real end,
                                       angle_unit unit) {
  const std::size_t dim = o.size();
  if (dim < 2) throw invalid_input(cat("arc: the center has ", dim, " coordinates, needs >= 2"));
  if (u.size() != dim || v.size() != dim)
    throw invalid_input(
        cat("arc: the axes have ", u.size(), " and ", v.size(), " coordinates, the center ", dim));
  require_finite(o, "center");
  require_finite(u, "axis_u");
  require_finite(v, "axis_v");
  if (!std::isfinite(start))
    throw invalid_input(cat("arc: start angle = ", start, " is not finite"));
  if (!std::isfinite(end)) throw invalid_input(cat("arc: end angle = ", end, " is not finite"));
  const Real full = unit == angle_unit::degrees ? Real(360) : 2 * std::numbers::pi_v<Real>;
  const Real sweep = end - start;
  if (!(sweep != Real(0)) || !(std::fabs(sweep) <= full))
    throw invalid_input(cat("arc: sweep = end - start = ", sweep, " must be nonzero and at most ",
                            full, unit == angle_unit::degrees ? " degrees" : " radians",
                            " in magnitude"));
  // Pieces of at most a quarter turn, as A7.1: the middle weight cos(dθ / 2) >= sqrt(2) / 2
  // keeps the parameter speed within a factor 2 and the control polygon close to the arc
  // (120-degree pieces save two points of a full circle but their weight 1/2 doubles the
  // speed variation).
  const Real quarter = full / 4, as = std::fabs(sweep);
  const std::size_t n = as <= quarter ? 1 : as <= 2 * quarter ? 2 : as <= 3 * quarter ? 3 : 4;
  const Real step = sweep / static_cast<Real>(n);
  const Real w1 = cos_sin(step / 2, unit).first;
  const bool exact_quarters = unit == angle_unit::degrees && std::fabs(step) == Real(90) &&
                              std::fmod(start, Real(90)) == Real(0);
  std::vector<Real> cp((2 * n + 1) * dim), w(2 * n + 1, Real(1));
  std::vector<std::pair<Real, Real>> ends(n + 1);
  for (std::size_t k = 0; k <= n; ++k)  // each piece's end from its own angle (the last: `end`)
    ends[k] = cos_sin(k == n ? end : start + step * static_cast<Real>(k), unit);
  for (std::size_t k = 0; k <= n; ++k) {
    const auto [c, s] = ends[k];
    for (std::size_t i = 0; i < dim; ++i) cp[2 * k * dim + i] = o[i] + (c * u[i] + s * v[i]);
    if (k == n) break;
    // the middle point, where the end tangents meet: the mid direction / cos(dθ / 2); for
    // quarter pieces at multiples of 90 degrees (ends exact) the same point as
    // (E_k + E_{k+1}) / (1 + cos dθ), which is then exact too (a full circle's (1, 1))
    Real cm, sm;
    if (exact_quarters) {
      cm = c + ends[k + 1].first;
      sm = s + ends[k + 1].second;
    } else {
      const auto mid = cos_sin(start + step * (static_cast<Real>(k) + Real(0.5)), unit);
      cm = mid.first / w1;
      sm = mid.second / w1;
    }
    for (std::size_t i = 0; i < dim; ++i)
      cp[(2 * k + 1) * dim + i] = o[i] + (cm * u[i] + sm * v[i]);
    w[2 * k + 1] = w1;
  }
  std::vector<Real> t{0, 0, 0};
  for (std::size_t k = 1; k < n; ++k) {
    const Real x = static_cast<Real>(k) / static_cast<Real>(n);
    t.push_back(x);
    t.push_back(x);
  }
  t.insert(t.end(), {1, 1, 1});
  return nurbs<Real>(2, std::move(t), std::move(cp), std::move(w), dim);
}

/// U = r x / |x|, V = r (y - (y.x) x / |x|^2) / |...|: an orthonormal frame from two directions.
template <std::floating_point Real>
[[nodiscard]] std::pair<std::vector<Real>, std::vector<Real>> circle_frame(std::span<const Real> x,
                                                                           std::span<const Real> y,
                                                                           Real r) {
  if (!(r > 0) || !std::isfinite(r))
    throw invalid_input(cat("arc: radius = ", r, " must be positive and finite"));
  if (x.size() != y.size())
    throw invalid_input(
        cat("arc: the directions have ", x.size(), " and ", y.size(), " coordinates"));
  Real xx = 0, xy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    xx += x[i] * x[i];
    xy += x[i] * y[i];
  }
  if (!(xx > 0)) throw invalid_input("arc: the x direction is zero");
  std::vector<Real> u(x.size()), v(x.size());
  Real vv = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    v[i] = y[i] - xy / xx * x[i];
    vv += v[i] * v[i];
  }
  if (!(vv > xx * Real(1e-24)))
    throw invalid_input("arc: the y direction is parallel to the x direction (no plane)");
  const Real nx = std::sqrt(xx), nv = std::sqrt(vv);
  for (std::size_t i = 0; i < x.size(); ++i) {
    u[i] = r * (x[i] / nx);
    v[i] = r * (v[i] / nv);
  }
  return {std::move(u), std::move(v)};
}

}  // namespace splinekit::detail
