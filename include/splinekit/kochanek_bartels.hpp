// SPDX-License-Identifier: MIT
#pragma once
// Kochanek–Bartels (TCB) splines: Hermite splines whose incoming and outgoing tangents at each
// key are shaped by tension, continuity and bias, with the time-step adjustment of Kochanek &
// Bartels (1984) §4 for non-uniform key times. Returns the hermite_spline form.

#include <cstddef>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/tangent_neighbours.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/point.hpp>
#include <splinekit/scalar.hpp>
#include <string_view>
#include <type_traits>
#include <vector>

namespace splinekit {

namespace detail {
/// A TCB parameter list: empty (all zero), one value (broadcast) or one per key.
template <scalar Real>
[[nodiscard]] std::vector<Real> broadcast(std::span<const Real> v, std::size_t n,
                                          std::string_view name) {
  require_finite(v, name);
  if (v.empty()) return std::vector<Real>(n, Real(0));
  if (v.size() == 1) return std::vector<Real>(n, v[0]);
  if (v.size() != n)
    throw invalid_input(cat(name, " has ", v.size(), " values; expected 1 (for every key) or ", n,
                            " (one per key)"));
  return std::vector<Real>(v.begin(), v.end());
}
}  // namespace detail

/// The Kochanek–Bartels spline through `points` with per-key tension, continuity and bias.
///
/// With chords d_- = P_k - P_{k-1}, d_+ = P_{k+1} - P_k and T, C, B of key k, the tangents in
/// units of a unit parameter step are (Kochanek & Bartels 1984, eqs. 8-9)
///   incoming  TD_k = (1-T)(1+B)(1-C)/2 d_- + (1-T)(1-B)(1+C)/2 d_+,
///   outgoing  TS_k = (1-T)(1+B)(1+C)/2 d_- + (1-T)(1-B)(1-C)/2 d_+,
/// and the §4 "adjustment for parameter step size" (TD_k times 2 h_- / (h_- + h_+), TS_k times
/// 2 h_+ / (h_- + h_+), in each segment's own [0, 1] parameter) makes the derivatives d/du
///   m_in = 2 TD_k / (h_- + h_+),  m_out = 2 TS_k / (h_- + h_+),
/// with h_- = u_k - u_{k-1}, h_+ = u_{k+1} - u_k. Open ends follow options.ends.
/// Guarantees: passes through every point; C1 at key k exactly when C_k = 0 (otherwise
/// m_in != m_out in general); T = C = B = 0 is the Catmull–Rom spline and C = B = 0 the
/// cardinal spline of the same tension (also for non-uniform keys); exact for exact Real.
/// Build O(n dim).
/// @param tension, continuity, bias  each empty (zero), 1 value (every key) or n values
/// @throws invalid_input  a TCB list of another length (the message gives both sizes), a
///         non-finite TCB value or point, too few points, bad keys or end tangents.
///
///     std::vector<double> p{0, 0, 1, 2, 3, 2, 4, 0}, t{0}, c{-1}, b{0};
///     auto s = splinekit::kochanek_bartels<double>(p, 2, t, c, b);  // sharp corners
///
/// Reference: D. Kochanek, R. Bartels, "Interpolating splines with local tension, continuity,
/// and bias control", SIGGRAPH 1984, 33-41.
template <scalar Real>
[[nodiscard]] hermite_spline<Real> kochanek_bartels(
    std::span<const Real> points, std::size_t dim,
    std::span<const std::type_identity_t<Real>> tension,
    std::span<const std::type_identity_t<Real>> continuity,
    std::span<const std::type_identity_t<Real>> bias,
    const point_spline_options<std::type_identity_t<Real>>& options = {}) {
  detail::check_point_input(points, dim, 2, "Kochanek-Bartels", options.closed, options.ends,
                            options.start_tangent, options.end_tangent);
  const std::size_t n = points.size() / dim;
  const auto T = detail::broadcast(tension, n, "tension");
  const auto C = detail::broadcast(continuity, n, "continuity");
  const auto B = detail::broadcast(bias, n, "bias");
  auto nb = detail::make_neighbours(points, dim, detail::make_keys(options.keys, n, options.closed),
                                    options.closed, options.ends);
  std::vector<Real> in(n * dim), out(n * dim);
  const Real one(1), two(2);
  for (std::size_t k = 0; k < n; ++k) {
    const Real w = one - T[k];
    const Real scale = two / (nb.h_prev[k] + nb.h_next[k]);  // 2 / (h_- + h_+)
    // Halves of the four products; `scale` supplies the factor 2.
    const Real in_m = w * (one + B[k]) * (one - C[k]) / two,
               in_p = w * (one - B[k]) * (one + C[k]) / two;
    const Real out_m = w * (one + B[k]) * (one + C[k]) / two,
               out_p = w * (one - B[k]) * (one - C[k]) / two;
    for (std::size_t c = 0; c < dim; ++c) {
      const Real pk = points[k * dim + c];
      const Real dm = pk - nb.prev[k * dim + c], dp = nb.next[k * dim + c] - pk;
      in[k * dim + c] = (in_m * dm + in_p * dp) * scale;
      out[k * dim + c] = (out_m * dm + out_p * dp) * scale;
    }
  }
  detail::apply_end_tangents(in, out, n, dim, options);
  return hermite_spline<Real>(points, in, out, dim, {std::move(nb.keys), options.closed});
}

/// One tension, continuity and bias for every key.
template <scalar Real>
[[nodiscard]] hermite_spline<Real> kochanek_bartels(
    std::span<const Real> points, std::size_t dim, const std::type_identity_t<Real>& tension,
    const std::type_identity_t<Real>& continuity, const std::type_identity_t<Real>& bias,
    const point_spline_options<std::type_identity_t<Real>>& options = {}) {
  const Real t[1] = {tension}, c[1] = {continuity}, b[1] = {bias};
  return kochanek_bartels<Real>(points, dim, std::span<const Real>(t), std::span<const Real>(c),
                                std::span<const Real>(b), options);
}

/// kochanek_bartels deduces Real from a std::vector of flat points as well
/// (docs/vocabulary.md).
template <scalar Real>
[[nodiscard]] hermite_spline<Real> kochanek_bartels(
    const std::vector<Real>& points, std::size_t dim,
    std::span<const std::type_identity_t<Real>> tension,
    std::span<const std::type_identity_t<Real>> continuity,
    std::span<const std::type_identity_t<Real>> bias,
    const point_spline_options<std::type_identity_t<Real>>& options = {}) {
  return kochanek_bartels(std::span<const Real>(points), dim, tension, continuity, bias, options);
}
template <scalar Real>
[[nodiscard]] hermite_spline<Real> kochanek_bartels(
    const std::vector<Real>& points, std::size_t dim, const std::type_identity_t<Real>& tension,
    const std::type_identity_t<Real>& continuity, const std::type_identity_t<Real>& bias,
    const point_spline_options<std::type_identity_t<Real>>& options = {}) {
  return kochanek_bartels(std::span<const Real>(points), dim, tension, continuity, bias, options);
}

}  // namespace splinekit
