// SPDX-License-Identifier: MIT
#pragma once
// Exact NURBS primitives (plane, cylinder, cone, sphere, torus) and surface constructions
// from curves: revolution about an axis, extrusion along a vector, ruled surfaces and
// skinning (lofting) through sections. Every result is a nurbs_surface<Real> in 3-D with u
// around the axis (revolutions) or along the curves, v across them. Algorithms in
// detail/surface_primitives.hpp.

#include <array>
#include <numbers>
#include <splinekit/detail/surface_primitives.hpp>
#include <splinekit/surface.hpp>
#include <vector>

namespace splinekit {

/// Where an axisymmetric primitive sits: the centre of its base (sphere, torus: its centre),
/// the axis direction (any length but 0) and the reference direction of angle 0 (made
/// perpendicular to the axis; zero: the coordinate axis least aligned with the axis, e.g. x
/// for the default axis z). Angles run counter-clockwise about the axis.
template <std::floating_point Real>
struct surface_frame {
  std::array<Real, 3> center{0, 0, 0};
  std::array<Real, 3> axis{0, 0, 1};
  std::array<Real, 3> reference{0, 0, 0};
};

/// The flat bilinear patch S(u, v) = origin + u * u_edge + v * v_edge on [0, 1]^2 (degree
/// (1, 1), unit weights).
/// @throws invalid_input  a zero or non-finite edge, or parallel edges.
template <std::floating_point Real>
[[nodiscard]] nurbs_surface<Real> plane_surface(const std::array<Real, 3>& origin,
                                                const std::array<Real, 3>& u_edge,
                                                const std::array<Real, 3>& v_edge) {
  detail::require_finite3(origin, "origin");
  const auto eu = detail::unit3(u_edge, "u_edge");
  const auto ev = detail::unit3(v_edge, "v_edge");
  if (!(detail::norm3(detail::cross3(eu, ev)) > Real(1e-12)))
    throw invalid_input(detail::cat("u_edge = ", detail::str3(u_edge),
                                    " and v_edge = ", detail::str3(v_edge), " are parallel"));
  std::vector<Real> cp;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (std::size_t c = 0; c < 3; ++c)
        cp.push_back(origin[c] + Real(i) * u_edge[c] + Real(j) * v_edge[c]);
  return nurbs_surface<Real>(knot_vector<Real>({0, 0, 1, 1}, 1), knot_vector<Real>({0, 0, 1, 1}, 1),
                             std::move(cp), std::vector<Real>(4, Real(1)), 3);
}

/// The surface swept by rotating `profile` (any curve form: nurbs, bspline, bezier, ppoly;
/// 2-D curves lie in z = 0) by `angle` in (0, 2 pi] about the line through `axis_point`
/// along `axis` (The NURBS Book A8.1). u runs around the axis (degree 2, rational: 1 to 4
/// arcs of at most 90 degrees, u in [0, 1]), v along the profile (its degree and knots). A
/// profile point on the axis becomes a pole (a collapsed row). Exact: every v-iso curve is a
/// circle arc, up to the rounding of cos(angle / 2n) in the weights.
/// @throws invalid_input  a zero axis, an angle outside (0, 2 pi], a profile on the axis, or
///         a profile crossing it (a control point on the far side of the axis from the
///         farthest one: named by index), a profile not in 2-D or 3-D.
template <std::floating_point Real, class Curve>
[[nodiscard]] nurbs_surface<Real> revolve(const Curve& profile,
                                          const std::array<Real, 3>& axis_point,
                                          const std::array<Real, 3>& axis,
                                          Real angle = 2 * std::numbers::pi_v<Real>) {
  return detail::revolve(detail::as_nurbs(profile), axis_point, axis, angle);
}

/// The cylinder of `radius` and `height` (> 0) about the frame's axis, from the base centre
/// up, swept by `angle`: u around (degree 2), v along the axis (degree 1) in [0, 1].
/// @throws invalid_input  radius or height <= 0 or not finite, zero axis, bad angle.
template <std::floating_point Real>
[[nodiscard]] nurbs_surface<Real> cylinder_surface(Real radius, Real height,
                                                   const surface_frame<Real>& f = {},
                                                   Real angle = 2 * std::numbers::pi_v<Real>) {
  detail::require_positive_length(radius, "radius");
  detail::require_positive_length(height, "height");
  const auto a = detail::unit3(f.axis, "axis");
  const auto x = detail::reference_direction(a, f.reference);
  using detail::add3, detail::scale3;
  const auto p0 = add3(f.center, scale3(x, radius));
  const auto p1 = add3(p0, scale3(a, height));
  const bspline<Real> line(1, {0, 0, 1, 1}, {p0[0], p0[1], p0[2], p1[0], p1[1], p1[2]}, 3);
  return detail::revolve(detail::as_nurbs(line), f.center, a, angle);
}

/// The cone (frustum when top_radius > 0) of base `radius`, `height` and top radius
/// top_radius >= 0 about the frame's axis; v = 0 at the base, v = 1 at the apex (a pole) or
/// the top circle.
/// @throws invalid_input  radius or height <= 0, top_radius < 0, non-finite values, zero
///         axis, bad angle.
template <std::floating_point Real>
[[nodiscard]] nurbs_surface<Real> cone_surface(Real radius, Real height,
                                               const surface_frame<Real>& f = {},
                                               Real angle = 2 * std::numbers::pi_v<Real>,
                                               Real top_radius = 0) {
  detail::require_positive_length(radius, "radius");
  detail::require_positive_length(height, "height");
  if (!(top_radius >= Real(0)) || !std::isfinite(top_radius))
    throw invalid_input(detail::cat("top_radius = ", top_radius, " must be finite and >= 0"));
  const auto a = detail::unit3(f.axis, "axis");
  const auto x = detail::reference_direction(a, f.reference);
  using detail::add3, detail::scale3;
  const auto p0 = add3(f.center, scale3(x, radius));
  const auto p1 = add3(add3(f.center, scale3(a, height)), scale3(x, top_radius));
  const bspline<Real> line(1, {0, 0, 1, 1}, {p0[0], p0[1], p0[2], p1[0], p1[1], p1[2]}, 3);
  return detail::revolve(detail::as_nurbs(line), f.center, a, angle);
}

/// The sphere of `radius` about the frame's centre: u around the axis (longitude, from the
/// reference direction), v from the south pole (v = 0, centre - radius * axis) to the north
/// pole (v = 1) along a half circle (degree 2, two 90-degree arcs). Both poles are
/// collapsed rows of the net.
/// @throws invalid_input  radius <= 0 or not finite, zero axis, bad angle.
template <std::floating_point Real>
[[nodiscard]] nurbs_surface<Real> sphere_surface(Real radius, const surface_frame<Real>& f = {},
                                                 Real angle = 2 * std::numbers::pi_v<Real>) {
  detail::require_positive_length(radius, "radius");
  const auto a = detail::unit3(f.axis, "axis");
  const auto x = detail::reference_direction(a, f.reference);
  using detail::add3, detail::scale3;
  const Real xs[5] = {0, 1, 1, 1, 0}, zs[5] = {-1, -1, 0, 1, 1};
  std::vector<Real> cp;
  for (int k = 0; k < 5; ++k) {
    const auto p = add3(f.center, add3(scale3(x, radius * xs[k]), scale3(a, radius * zs[k])));
    cp.insert(cp.end(), p.begin(), p.end());
  }
  const Real h = std::numbers::sqrt2_v<Real> / 2;
  const nurbs<Real> half(2, {0, 0, 0, Real(0.5), Real(0.5), 1, 1, 1}, std::move(cp),
                         {1, h, 1, h, 1}, 3);
  return detail::revolve(half, f.center, a, angle);
}

/// The torus with tube centre circle of major_radius about the frame's axis and tube radius
/// minor_radius < major_radius: u around the axis, v around the tube (a full circle, from
/// the outer equator, v = 1/4 on top), both degree 2.
/// @throws invalid_input  a radius <= 0 or not finite, minor_radius >= major_radius (the
///         tube would cross the axis), zero axis, bad angle.
template <std::floating_point Real>
[[nodiscard]] nurbs_surface<Real> torus_surface(Real major_radius, Real minor_radius,
                                                const surface_frame<Real>& f = {},
                                                Real angle = 2 * std::numbers::pi_v<Real>) {
  detail::require_positive_length(major_radius, "major_radius");
  detail::require_positive_length(minor_radius, "minor_radius");
  if (!(minor_radius < major_radius))
    throw invalid_input(detail::cat("minor_radius = ", minor_radius,
                                    " must be below major_radius = ", major_radius,
                                    " (the tube would cross the axis)"));
  const auto a = detail::unit3(f.axis, "axis");
  const auto x = detail::reference_direction(a, f.reference);
  using detail::add3, detail::scale3;
  const detail::arc_net<Real> arc = detail::unit_arc(2 * std::numbers::pi_v<Real>);
  std::vector<Real> cp;
  for (std::size_t k = 0; k < arc.w.size(); ++k) {
    const auto p = add3(f.center, add3(scale3(x, major_radius + minor_radius * arc.cos_[k]),
                                       scale3(a, minor_radius * arc.sin_[k])));
    cp.insert(cp.end(), p.begin(), p.end());
  }
  const nurbs<Real> tube(2, arc.knots, std::move(cp), arc.w, 3);
  return detail::revolve(tube, f.center, a, angle);
}

/// The extrusion S(u, v) = C(u) + v * direction, v in [0, 1] (degree 1 in v): u-iso lines are
/// the curve translated. Any curve form; 2-D curves lie in z = 0.
/// @throws invalid_input  a zero or non-finite direction, a curve not in 2-D or 3-D.
template <std::floating_point Real, class Curve>
[[nodiscard]] nurbs_surface<Real> extrude(const Curve& curve,
                                          const std::array<Real, 3>& direction) {
  return detail::extrude(detail::as_nurbs(curve), direction);
}

/// The ruled surface S(u, v) = (1 - v) A(u) + v B(u) between two curves (rational: in
/// homogeneous space) after making them compatible: the same degree (elevation), both
/// reparameterized to [0, 1] (affine), the same knots (refinement). v = 0 is A, v = 1 is B.
/// @throws invalid_input  a curve not in 2-D or 3-D.
template <std::floating_point Real, class CurveA, class CurveB>
[[nodiscard]] nurbs_surface<Real> ruled_surface(const CurveA& a, const CurveB& b) {
  return detail::ruled(detail::as_nurbs(a), detail::as_nurbs(b));
}

/// Sections made compatible (as ruled_surface does) and returned as NURBS curves on [0, 1]
/// with one degree and one knot vector.
template <std::floating_point Real>
[[nodiscard]] std::vector<nurbs<Real>> make_compatible(const std::vector<nurbs<Real>>& curves) {
  std::vector<nurbs<Real>> out;
  for (auto& h : detail::compatible_homogeneous(curves, "curves")) out.emplace_back(std::move(h));
  return out;
}

/// The skinned (lofted) surface through `sections` (at least degree_v + 1 curves, made
/// compatible as make_compatible does): u along the sections, v across them; each net
/// column interpolates the sections' homogeneous control points at parameters v_k (the
/// average over the columns of their `kind` parameters, The NURBS Book eq. 10.8) with degree
/// degree_v and averaged knots (eq. 9.8). S(u, v_k) is section k exactly (up to rounding).
/// The v_k go to *params when given.
/// @throws invalid_input  fewer than 2 sections, degree_v outside [1, K - 1], two equal
///         consecutive sections, an interpolated weight <= 0 (rational sections whose
///         weights differ too much).
///
/// Reference: Piegl & Tiller, "The NURBS Book", 2nd ed., sec. 10.3.
template <std::floating_point Real>
[[nodiscard]] nurbs_surface<Real> loft(const std::vector<nurbs<Real>>& sections, int degree_v = 3,
                                       parameterization kind = parameterization::chord_length,
                                       std::vector<Real>* params = nullptr) {
  return detail::skin(sections, degree_v, kind, params);
}
/// loft of any curve form (converted to NURBS first).
template <std::floating_point Real, class Curve>
[[nodiscard]] nurbs_surface<Real> loft(const std::vector<Curve>& sections, int degree_v = 3,
                                       parameterization kind = parameterization::chord_length,
                                       std::vector<Real>* params = nullptr) {
  std::vector<nurbs<Real>> s;
  for (const auto& c : sections) s.push_back(detail::as_nurbs(c));
  return detail::skin(s, degree_v, kind, params);
}

}  // namespace splinekit
