// SPDX-License-Identifier: MIT
#pragma once
// Intersections of two planar curves of any form, and self-intersections of one, by
// Bézier-hull subdivision: pairs of pieces whose control boxes overlap are halved until both
// boxes are smaller than the tolerance, then each hit is polished by Newton's method.

#include <concepts>
#include <cstddef>
#include <splinekit/detail/geometry_curve.hpp>
#include <splinekit/error.hpp>
#include <vector>

namespace splinekit {

/// One intersection: parameters on each curve (u_a < u_b for self-intersections) and the
/// point (the midpoint of the two curve points).
template <std::floating_point Real>
struct intersection {
  Real u_a, u_b;
  std::vector<Real> point;
};

}  // namespace splinekit

// The subdivision, merging and self-intersection machinery (it uses intersection above).
#include <splinekit/detail/intersect.hpp>  // IWYU pragma: export

namespace splinekit {

/// Every point where planar curves a and b meet, to within `tolerance` in position.
///
/// Guarantees: every intersection is found (hull subdivision never discards a pair of pieces
/// whose boxes overlap); each reported pair satisfies |A(u_a) - B(u_b)| <= tolerance
/// (transversal crossings are polished by Newton to rounding); intersections closer than
/// the tolerance to each other may be reported once. Tangential contact within the tolerance
/// counts as an intersection. Cost: O(log(1/tolerance)) box pairs per transversal crossing.
/// @throws invalid_input    tolerance <= 0 or NaN, or a curve not planar (dim != 2)
/// @throws numerical_error  more than 200000 box pairs: the curves overlap along a stretch
///
///     auto hits = splinekit::intersections(curve_a, curve_b, 1e-9);  // hits[i].u_a, ...
///
/// Reference: Lane & Riesenfeld (1980); Sederberg & Nishita, "Curve intersection using
/// Bézier clipping", CAD 22(9), 1990 (we use plain halving).
template <curve_form A, curve_form B>
requires std::same_as<curve_real_t<A>, curve_real_t<B>>
[[nodiscard]] std::vector<intersection<curve_real_t<A>>> intersections(const A& a, const B& b,
                                                                       curve_real_t<A> tolerance) {
  using Real = curve_real_t<A>;
  detail::require_tolerance(tolerance);
  detail::require_planar<Real>(a.dim(), "the first curve");
  detail::require_planar<Real>(b.dim(), "the second curve");
  const detail::curve_view<A> va(a);
  const detail::curve_view<B> vb(b);
  std::vector<detail::hit<Real>> hits;
  std::size_t budget = 200000;
  for (const auto& pa : va.pieces())
    for (const auto& pb : vb.pieces())
      detail::intersect_pieces(va, pa, vb, pb, tolerance, hits, budget);
  return detail::merge_hits(va, vb, std::move(hits), tolerance);
}

/// Every point where the planar curve c crosses or touches itself (u_a < u_b).
///
/// The curve is first cut into pieces monotone along their chords (which cannot intersect
/// themselves); a piece that may hold a zero-speed point (a cusp, repeated control points) is
/// cut at its slowest point, so that a cusp is a piece end, and pieces that are one point (the
/// curve standing still) are dropped. Then all pairs of pieces are intersected as above,
/// except that two pieces meeting at a point P (a join, a cusp, a closed curve's start) are
/// halved together near P until a line through P separates them. So the meeting at P is not
/// reported — neither a join nor a cusp is a self-intersection — but a crossing anywhere else,
/// also close to a cusp, is; as with `intersections`, branches that come within `tolerance`
/// of each other away from P count as touching.
/// @throws invalid_input    tolerance <= 0 or NaN, or dim != 2
/// @throws numerical_error  the curve overlaps itself along a stretch
template <curve_form Curve>
[[nodiscard]] std::vector<intersection<curve_real_t<Curve>>> self_intersections(
    const Curve& c, curve_real_t<Curve> tolerance) {
  using Real = curve_real_t<Curve>;
  detail::require_tolerance(tolerance);
  detail::require_planar<Real>(c.dim(), "the curve");
  const detail::curve_view<Curve> v(c);
  const auto pieces = detail::monotone_pieces(v);
  std::vector<detail::hit<Real>> hits;
  std::size_t budget = 200000;
  const auto dom = v.domain();
  const Real same_point = 64 * std::numeric_limits<Real>::epsilon() * v.scale();
  // Whether piece j starts where piece i ends (a join, a cusp, a stretch where the curve
  // stands still in between, or a closed curve's end and start).
  auto continues = [&](std::size_t i, std::size_t j) {
    return detail::distance<Real>(detail::piece_point(pieces[i], pieces[i].degree),
                                  detail::piece_point(pieces[j], 0)) <= same_point;
  };
  std::vector<detail::hit<Real>> h;
  auto keep = [&] {
    for (auto& x : h) {
      if (x.ua > x.ub) std::swap(x.ua, x.ub), std::swap(x.wa, x.wb), std::swap(x.ca, x.cb);
      // The same curve point reached from both sides of a join: not an intersection.
      const Real near = 4 * (x.wa + x.wb);
      if (x.ub - x.ua <= near) continue;
      if (x.ua - dom.lo <= near && dom.hi - x.ub <= near) continue;  // closed curve's join
      hits.push_back(x);
    }
    h.clear();
  };
  const std::size_t n = pieces.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 && continues(i, j)) {
        detail::intersect_neighbours(v, pieces[i], pieces[j], tolerance, h, budget);
      } else if (i == 0 && j == n - 1 && n > 2 && continues(j, i)) {
        detail::intersect_neighbours(v, pieces[j], pieces[i], tolerance, h, budget);
      } else {
        detail::intersect_pieces(v, pieces[i], v, pieces[j], tolerance, h, budget);
      }
      keep();
    }
  return detail::merge_hits(v, v, std::move(hits), tolerance);
}

}  // namespace splinekit
