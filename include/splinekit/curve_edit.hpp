// SPDX-License-Identifier: MIT
#pragma once
// The CAD curve edits: reverse, sub-curve, join (C0, G1, C1, C2), affine and projective
// transforms, extension to a point, continuity at each knot, degree reduction with an error
// bound. Exact for splinekit::rational wherever the edit uses only + - * / (docs/cad_tools.md).

#include <concepts>
#include <cstddef>
#include <span>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>
#include <string>
#include <type_traits>
#include <vector>

namespace splinekit {

/// The continuity a join or an extension reaches at its joint.
/// c0: the ends meet; g1: and the unit tangents agree; c1: and the first derivatives;
/// c2: and the second derivatives.
enum class continuity { c0, g1, c1, c2 };

/// "c0", "g1", "c1", "c2".
[[nodiscard]] inline const char* continuity_name(continuity c) noexcept {
  return c == continuity::c0   ? "c0"
         : c == continuity::g1 ? "g1"
         : c == continuity::c1 ? "c1"
                               : "c2";
}

/// A joined curve and what the join changed to reach the continuity asked for.
template <class Curve, class Real>
struct join_result {
  Curve curve;
  Real gap;    ///< largest coordinate difference of the ends (b's first point moved onto a's end)
  Real moved;  ///< largest coordinate change of b's control points 1..k (G1: P_1; C1: P_1; C2:
               ///< P_1 and P_2); 0 when only reparameterized
  Real scale;  ///< C1: b's knot spans were multiplied by this (1: not reparameterized)
};

/// The continuity reached at one interior breakpoint u: c = the largest k with the left and
/// right derivatives of orders 0..k equal within the tolerance (-1: the curve jumps), g = the
/// geometric order (G1: unit tangents, G2: curvature vectors; g >= c, at most max(c, 2)).
template <class Real>
struct knot_continuity {
  Real u;
  int c;
  int g;
};

/// A reduced curve and the bound on its distance to the original (max over u of |C(u) - R(u)|
/// <= error_bound, from the Bézier control points of the difference).
template <class Curve, class Real>
struct degree_reduction {
  Curve curve;
  Real error_bound;
};

}  // namespace splinekit

#include <splinekit/detail/curve_edit.hpp>

namespace splinekit {

/// The same curve traversed backwards, on the same domain [a, b]: s_rev(a + b - u) = s(u).
/// Control points (and weights) in reverse order, knots t'_i = a + b - t_{m-i}; a ppoly's
/// pieces re-expanded about their other ends. Exact for exact Real; in floating point the
/// control points are exact and the knots a + b - t round (exact for dyadic knots of a moderate
/// range, so reversing twice gives the curve back bit for bit there).
template <scalar Real>
[[nodiscard]] bspline<Real> reverse(const bspline<Real>& s) {
  return detail::reverse_bspline(s);
}
template <scalar Real>
[[nodiscard]] nurbs<Real> reverse(const nurbs<Real>& s) {
  return nurbs<Real>(detail::reverse_bspline(s.homogeneous()));
}
/// A Bézier curve reversed: its control points in reverse order (bit for bit).
template <scalar Real>
[[nodiscard]] bezier<Real> reverse(const bezier<Real>& s) {
  return bezier<Real>(detail::reversed_points(s.control_points(), s.dim()), s.dim());
}
/// Each piece q(s) = p(h - s) by an exact Taylor shift (rounds in floating point).
template <scalar Real>
[[nodiscard]] ppoly<Real> reverse(const ppoly<Real>& s) {
  return detail::reverse_ppoly(s);
}

/// The part of s on [a, b] (d.lo <= a < b <= d.hi), the same form: a B-spline or NURBS by knot
/// insertion (exact; the result is clamped at a and b and s_sub(u) = s(u) on [a, b]); a ppoly
/// by splitting; a Bézier curve by de Casteljau, reparameterized to [0, 1]
/// (s_sub(t) = s(a + t (b - a)); exact for exact Real).
/// @throws invalid_input  a or b outside the domain, or a >= b.
template <scalar Real>
[[nodiscard]] bspline<Real> subcurve(const bspline<Real>& s, Real a, Real b) {
  return detail::subcurve_bspline(s, a, b);
}
template <scalar Real>
[[nodiscard]] nurbs<Real> subcurve(const nurbs<Real>& s, Real a, Real b) {
  return nurbs<Real>(detail::subcurve_bspline(s.homogeneous(), a, b));
}
template <scalar Real>
[[nodiscard]] bezier<Real> subcurve(const bezier<Real>& s, Real a, Real b) {
  return detail::subcurve_bezier(s, a, b);
}
template <scalar Real>
[[nodiscard]] ppoly<Real> subcurve(const ppoly<Real>& s, Real a, Real b) {
  return detail::subcurve_ppoly(s, a, b);
}

/// b appended to a, with the continuity c at the joint, as one B-spline (degree: the larger of
/// the two; the lower one is elevated, exactly). What moves, in order:
/// - c0: b's knots are shifted to start at a's end; b's first control point is set to a's last
///   (they must agree within `tolerance` in every coordinate, else invalid_input).
/// - g1: also b's second control point is projected onto a's end tangent line (b's start
///   direction becomes a's; invalid_input when b's tangent points against a's).
/// - c1: when b's start tangent is already parallel to a's (within 1e-9 relative), b is only
///   reparameterized: its knot spans scaled by |b'| / |a'| (`scale`), so the shape of b is kept;
///   otherwise b's second control point is moved so that b' = a' at the joint.
/// - c2: as c1, then b's third control point is moved so that b'' = a'' at the joint.
/// b gets knots inserted first (without changing it) so that it has >= 2 (k + 1) control points
/// and the move does not reach its far end. The joint keeps multiplicity p - k where the
/// derivatives agree (knot removal within rounding). Exact for exact Real.
/// @throws invalid_input  dimensions differ, the ends do not meet, the degree is below k
///         (C2 needs degree >= 2), a's end tangent is zero (g1, c1, c2).
template <scalar Real>
[[nodiscard]] join_result<bspline<Real>, Real> join(const bspline<Real>& a, const bspline<Real>& b,
                                                    continuity c, Real tolerance) {
  return detail::join_bspline(a, b, c, tolerance);
}
/// NURBS: c0 only (b's weights are scaled so that its first weight is a's last: the same curve).
template <scalar Real>
[[nodiscard]] join_result<nurbs<Real>, Real> join(const nurbs<Real>& a, const nurbs<Real>& b,
                                                  continuity c, Real tolerance) {
  return detail::join_nurbs(a, b, c, tolerance);
}

/// The curve mapped by x -> A x + t (every form; the matrix has r rows of d + 1 entries
/// (A | t), r the new dimension, or d + 1 rows with last row (0, ..., 0, 1)), or, for a nurbs,
/// by a projective (d + 1) x (d + 1) matrix applied to the homogeneous control points (the
/// weights change; they must stay positive). Affine maps commute with evaluation because the
/// control points (a ppoly's coefficients: the translation only on the constant terms) are
/// mapped; exact for exact Real.
/// @throws invalid_input  a row of the wrong length, a non-finite entry, a projective matrix
///         for a polynomial form, a weight that the projective map makes <= 0.
template <scalar Real>
[[nodiscard]] bspline<Real> transform(const bspline<Real>& s,
                                      const std::vector<std::vector<Real>>& matrix) {
  const std::size_t r = detail::check_matrix(matrix, s.dim(), false);
  return bspline<Real>(s.knots(), detail::affine_points(matrix, r, s.control_points(), s.dim()), r);
}
template <scalar Real>
[[nodiscard]] bezier<Real> transform(const bezier<Real>& s,
                                     const std::vector<std::vector<Real>>& matrix) {
  const std::size_t r = detail::check_matrix(matrix, s.dim(), false);
  return bezier<Real>(detail::affine_points(matrix, r, s.control_points(), s.dim()), r);
}
template <scalar Real>
[[nodiscard]] ppoly<Real> transform(const ppoly<Real>& s,
                                    const std::vector<std::vector<Real>>& matrix) {
  return detail::transform_ppoly(s, matrix);
}
template <scalar Real>
[[nodiscard]] nurbs<Real> transform(const nurbs<Real>& s,
                                    const std::vector<std::vector<Real>>& matrix) {
  return detail::transform_nurbs(s, matrix);
}

/// Which end of a curve an edit acts on.
enum class curve_end { start, end };

/// s with one new span from its end (or start) to `point`, reaching continuity c there (c0: the
/// new span is the straight segment; g1 is treated as c1; c1, c2: the new Bézier span's first
/// k + 1 points continue s's derivatives, the others lie on the segment to `point`). The new
/// span's parameter length is |point - end| / |s'(end)| (floating point; exact types use the
/// projection (point - end).s' / |s'|^2), the mean span when s' = 0. The degree is raised to
/// k + 1 when lower. The original part keeps its parameters (a start extension runs on
/// [lo - h, lo]) and is unchanged (clamped at its ends). Exact for exact Real.
/// @throws invalid_input  point has the wrong size or a non-finite coordinate.
template <scalar Real>
[[nodiscard]] bspline<Real> extend(const bspline<Real>& s, std::span<const Real> point,
                                   continuity c, curve_end at = curve_end::end) {
  if (at == curve_end::end) return detail::extend_end(s, point, c);
  // at the start: extend the curve run backwards as u -> -u (exact), and turn it back; the
  // new span is on [lo - h, lo]
  return detail::negated(detail::extend_end(detail::negated(s), point, c));
}

/// For each interior breakpoint of s, the C^k and G^k order reached (knot_continuity), from
/// the left and right derivatives of the Bézier pieces meeting there. Two derivatives of order
/// j are equal when |L - R|_inf <= tolerance max(|L|_inf, |R|_inf, S / len^j), S the largest
/// control-point coordinate and len the domain length (so that a derivative that is zero on
/// both sides up to rounding counts as equal); unit tangents and curvature vectors likewise
/// (floors 1 and 1 / S). Numerical: state the tolerance you use (1e-9 is a good start).
/// @throws invalid_input  tolerance negative or not finite.
template <class S>
[[nodiscard]] auto continuity_at_knots(const S& s, double tolerance) {
  using Real = std::remove_cvref_t<decltype(s.domain().lo)>;
  return detail::continuity_pieces<Real>(s.bezier_segments(), s.degree(), Real(tolerance));
}

/// The curve with its degree lowered by one, within `tolerance`: a Bézier curve by Piegl and
/// Tiller's reduction from both ends (eqs. 5.41-5.46; the end points are kept); a B-spline
/// piece by piece (the NURBS Book sec. 5.6; C0 joints), then each interior knot of
/// multiplicity m brought down towards m - 1 (the original continuity C^{p-m}) by knot removal
/// as far as the tolerance allows (the multiplicities of the result show what was reached). The
/// reported error_bound is max |P_i - E_i| over the Bézier points of the original and of the
/// result raised back to degree p: a bound on the distance (convex hull), verified in the tests
/// by dense sampling.
/// @throws invalid_input  degree < 2, tolerance negative, or the bound exceeds the tolerance
///         (the message gives the bound).
template <std::floating_point Real>
[[nodiscard]] degree_reduction<bezier<Real>, Real> reduce_degree(const bezier<Real>& s,
                                                                 Real tolerance) {
  return detail::reduce_bezier(s, tolerance);
}
template <std::floating_point Real>
[[nodiscard]] degree_reduction<bspline<Real>, Real> reduce_degree(const bspline<Real>& s,
                                                                  Real tolerance) {
  return detail::reduce_bspline(s, tolerance);
}

}  // namespace splinekit
