// SPDX-License-Identifier: MIT
#pragma once
// Batch evaluation of the surface forms: eval_grid on a tensor grid us x vs (the basis
// values along u and along v computed once each, then the contraction) and eval_batch at
// scattered (u, v) pairs. The grid and every derivative are bit for bit the point
// evaluation's (s.eval(u, v, out, ku, kv)); the points at scattered pairs (float and double,
// degrees <= 5) use a division-free basis and agree with s.eval to a few ulps of the control
// points' magnitude (docs/surfaces.md, "Batch evaluation"). One thread or several
// (batch_options, docs/batch.md).

#include <cstddef>
#include <span>
#include <splinekit/batch_options.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/surface_batch.hpp>
#include <splinekit/surface.hpp>
#include <type_traits>

namespace splinekit {

/// The partial derivative d^(ku+kv) S / du^ku dv^kv (ku = kv = 0: the point) at every grid
/// point (us[i], vs[j]) into out[(i * vs.size() + j) * dim + c], u major.
/// O(|us| (p+1) + |vs| (q+1) basis work + |vs| nu (q+1) dim + |us| |vs| (p+1) dim).
/// @throws invalid_input  out.size() < |us| |vs| dim, ku or kv < 0
/// @throws out_of_domain  us[i] or vs[j] outside the domain under boundary::error, or NaN
///         (named "us[i] = ...")
///
///     std::vector<double> us{0, 0.5, 1}, vs{0, 1}, out(3 * 2 * s.dim());
///     splinekit::eval_grid(s, us, vs, out);  // out[(i * 2 + j) * dim + c] = s(us[i], vs[j])[c]
template <scalar Real>
void eval_grid(const bspline_surface<Real>& s, std::span<const std::type_identity_t<Real>> us,
               std::span<const std::type_identity_t<Real>> vs,
               std::span<std::type_identity_t<Real>> out, int ku = 0, int kv = 0,
               batch_options o = {}) {
  const std::size_t mu = detail::derivative_order(ku), mv = detail::derivative_order(kv);
  detail::require_output(out, us.size() * vs.size(), s.dim());
  if (mu > static_cast<std::size_t>(s.degree_u()) || mv > static_cast<std::size_t>(s.degree_v())) {
    (void)detail::tabulate_basis(s.knots_u(), us, 0, o.policy, "us");  // still check them
    (void)detail::tabulate_basis(s.knots_v(), vs, 0, o.policy, "vs");
    std::fill_n(out.begin(), us.size() * vs.size() * s.dim(), Real(0));
    return;
  }
  detail::surface_grid(
      s.knots_u(), s.knots_v(),
      detail::surface_net<Real>{s.control_points(), s.size_u(), s.size_v(), s.dim()}, us, vs, ku,
      kv, out, o);
}

/// The points of a NURBS surface on the grid us x vs (as above: the homogeneous grid, then
/// each point divided by its weight, as s(u, v) does); derivatives point by point.
/// @throws numerical_error  a weight sum <= 0 (extrapolated too far)
template <scalar Real>
void eval_grid(const nurbs_surface<Real>& s, std::span<const std::type_identity_t<Real>> us,
               std::span<const std::type_identity_t<Real>> vs,
               std::span<std::type_identity_t<Real>> out, int ku = 0, int kv = 0,
               batch_options o = {}) {
  const std::size_t d = s.dim(), n = us.size() * vs.size();
  detail::require_output(out, n, d);
  if (ku == 0 && kv == 0) {
    std::vector<Real> hom(n * (d + 1));
    eval_grid(s.homogeneous(), us, vs, std::span<Real>(hom), 0, 0, o);
    detail::divide_by_weight(std::span<const Real>(hom), n, d, out, o.threads, [&](std::size_t k) {
      return detail::cat("the weight sum at grid point (", k / vs.size(), ", ", k % vs.size(),
                         ") is ", hom[k * (d + 1) + d], " (extrapolated too far from the domain)");
    });
    return;
  }
  (void)detail::tabulate_basis(s.knots_u(), us, 0, o.policy, "us");
  (void)detail::tabulate_basis(s.knots_v(), vs, 0, o.policy, "vs");
  detail::parallel_chunks(n, o.threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t k = lo; k < hi; ++k)
      s.eval(us[k / vs.size()], vs[k % vs.size()], out.subspan(k * d, d), ku, kv, o.policy);
  });
}

/// The partial derivative (ku, kv) (0, 0: the point) at scattered pairs (uv[2i], uv[2i + 1])
/// into out[i * dim + c] (uv holds 2n values). The points, for float and double, degrees
/// <= 5 and at least (nu + nv) / 4 pairs (the tables cost O(nu + nv) to build): per pair
/// the span from a bucket table, the basis rows from a per-span Bernstein form (no
/// division), the (p + 1)(q + 1) contraction: within 32 eps max |P| (over the active
/// control points) of the exact value, as s.eval(u, v) is, but not its bits (the tests'
/// bound; docs/surfaces.md).
/// Exact Real, higher degrees and derivatives: s.eval's arithmetic per pair (its bits).
/// @throws invalid_input  an odd uv.size(), out.size() < n dim
/// @throws out_of_domain  a parameter outside the domain under boundary::error, or NaN
///         (named "uv[i].u = ...")
template <scalar Real>
void eval_batch(const bspline_surface<Real>& s, std::span<const std::type_identity_t<Real>> uv,
                std::span<std::type_identity_t<Real>> out, int ku = 0, int kv = 0,
                batch_options o = {}) {
  if (ku != 0 || kv != 0) {
    detail::pointwise_batch(s, uv, out, ku, kv, o);
    return;
  }
  detail::require_pairs(uv, out, s.dim());
  detail::surface_scattered(
      s.knots_u(), s.knots_v(),
      detail::surface_net<Real>{s.control_points(), s.size_u(), s.size_v(), s.dim()}, uv, out, o);
}

/// The partial derivatives of a NURBS surface at scattered pairs. The points (ku = kv = 0)
/// as the B-spline's above on the homogeneous surface, each divided by its weight (to
/// rounding: 32 eps (max |P w| + |S| max w) / w(u, v)); derivatives s.eval per pair.
/// @throws numerical_error  a weight sum <= 0 (extrapolated too far)
template <scalar Real>
void eval_batch(const nurbs_surface<Real>& s, std::span<const std::type_identity_t<Real>> uv,
                std::span<std::type_identity_t<Real>> out, int ku = 0, int kv = 0,
                batch_options o = {}) {
  if (ku != 0 || kv != 0 || !detail::use_span_poly(s.knots_u(), s.knots_v(), uv.size() / 2)) {
    detail::pointwise_batch(s, uv, out, ku, kv, o);
    return;
  }
  detail::require_pairs(uv, out, s.dim());
  const std::size_t d = s.dim(), n = uv.size() / 2;
  std::vector<Real> hom(n * (d + 1));
  eval_batch(s.homogeneous(), uv, std::span<Real>(hom), 0, 0, o);
  detail::divide_by_weight(std::span<const Real>(hom), n, d, out, o.threads, [&](std::size_t k) {
    return detail::cat("the weight sum at uv[", k, "] is ", hom[k * (d + 1) + d],
                       " (extrapolated too far from the domain)");
  });
}

}  // namespace splinekit
