// SPDX-License-Identifier: MIT
#pragma once
// Cardinal splines: Hermite splines whose tangents are estimated from the neighbouring points,
// P'_k = (1/2)(1 - t)(P_{k+1} - P_{k-1}) with tension t (the scope text); t = 0 is the uniform
// Catmull–Rom spline. Returns the hermite_spline form.

#include <cstddef>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/tangent_neighbours.hpp>
#include <splinekit/error.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/point.hpp>
#include <splinekit/scalar.hpp>
#include <type_traits>
#include <vector>

namespace splinekit {

/// The cardinal spline with tension t through `points`.
///
/// Tangent at key k (d/du): (1 - t)(P_{k+1} - P_{k-1}) / (u_{k+1} - u_{k-1}), which for the
/// default keys 0, 1, 2, ... is the scope text's (1/2)(1 - t)(P_{k+1} - P_{k-1}). Missing
/// neighbours at open ends follow options.ends (default end_rule::reflect).
/// Guarantees: passes through every point; C1; t = 1 gives zero tangents; affine invariant;
/// exact for exact Real (the scope text's t = 3 exercise comes out digit for digit).
/// Useful tensions are mostly -1 <= t < 1 (t > 1 flips the tangents: loops and overshoot).
/// Build O(n dim).
/// @param points   n >= 2 points (dim values each, flat)
/// @param tension  t, any finite value
/// @throws invalid_input  non-finite tension or points, too few points, bad keys or end
///         tangents (see point_spline_options).
///
///     const std::vector<double> p{0, 0, 0, 2, 1, 3, 3, 4};
///     auto s = splinekit::cardinal<double>(p, 2, 3.0);
///     auto q = s.segment(1);  // a = {-6, -7}, b = {8, 11}, c = {-1, -3}, d = {0, 2}
///
/// Reference: the scope text, "Cardinal splines"; Foley et al., "Computer Graphics", 11.2.
template <scalar Real>
[[nodiscard]] hermite_spline<Real> cardinal(
    std::span<const Real> points, std::size_t dim, const std::type_identity_t<Real>& tension,
    const point_spline_options<std::type_identity_t<Real>>& options = {}) {
  detail::check_point_input(points, dim, 2, "cardinal", options.closed, options.ends,
                            options.start_tangent, options.end_tangent);
  if (!detail::is_finite(tension))
    throw invalid_input(detail::cat("tension = ", tension, " is not finite"));
  const std::size_t n = points.size() / dim;
  auto nb = detail::make_neighbours(points, dim, detail::make_keys(options.keys, n, options.closed),
                                    options.closed, options.ends);
  std::vector<Real> m(n * dim);
  const Real one_minus_t = Real(1) - tension;
  for (std::size_t k = 0; k < n; ++k) {
    const Real span = nb.h_prev[k] + nb.h_next[k];
    for (std::size_t c = 0; c < dim; ++c)
      m[k * dim + c] = one_minus_t * (nb.next[k * dim + c] - nb.prev[k * dim + c]) / span;
  }
  std::vector<Real> in = m;
  detail::apply_end_tangents(in, m, n, dim, options);
  return hermite_spline<Real>(points, in, m, dim, {std::move(nb.keys), options.closed});
}

/// Points of any point_like type.
template <point_range R,
          scalar Real = typename point_traits<std::ranges::range_value_t<R>>::scalar_type>
[[nodiscard]] hermite_spline<Real> cardinal(const R& points, const Real& tension,
                                            const point_spline_options<Real>& options = {}) {
  const auto flat = detail::flatten<Real>(points);
  return cardinal<Real>(std::span<const Real>(flat),
                        point_traits<std::ranges::range_value_t<R>>::dim, tension, options);
}

/// cardinal deduces Real from a std::vector of flat points as well (docs/vocabulary.md).
template <scalar Real>
[[nodiscard]] hermite_spline<Real> cardinal(
    const std::vector<Real>& points, std::size_t dim, const std::type_identity_t<Real>& tension,
    const point_spline_options<std::type_identity_t<Real>>& options = {}) {
  return cardinal(std::span<const Real>(points), dim, tension, options);
}

}  // namespace splinekit
