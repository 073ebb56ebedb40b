// SPDX-License-Identifier: MIT
#pragma once
// The algorithms of intersect.hpp: leaf pairs by Bézier-hull subdivision with Newton
// polishing, the merging of hits into reports, monotone pieces for self-intersections and
// the separation of neighbouring pieces at their join. Included by <splinekit/intersect.hpp>
// after intersection<Real>, which it uses; not on its own. Not API.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/geometry_bernstein.hpp>
#include <splinekit/detail/geometry_curve.hpp>
#include <splinekit/error.hpp>
#include <utility>
#include <vector>

namespace splinekit::detail {

template <std::floating_point Real>
struct hit {
  Real ua, ub, wa, wb, residual;  // w: parameter widths of the leaves
  Real ca, cb;                    // centres of the leaves
};

template <std::floating_point Real>
[[nodiscard]] bool boxes_overlap(const bezier_piece<Real>& a, const bezier_piece<Real>& b) {
  Real la[2], ha[2], lb[2], hb[2];
  piece_box<Real>(a, la, ha);
  piece_box<Real>(b, lb, hb);
  return !(ha[0] < lb[0] || hb[0] < la[0] || ha[1] < lb[1] || hb[1] < la[1]);
}

/// All leaf pairs of pa x pb with overlapping boxes below tol / 2 in diagonal; Newton-polished.
template <class VA, class VB>
void intersect_pieces(const VA& va, const bezier_piece<typename VA::real>& pa, const VB& vb,
                      const bezier_piece<typename VA::real>& pb, typename VA::real tol,
                      std::vector<hit<typename VA::real>>& out, std::size_t& budget) {
  using Real = typename VA::real;
  std::vector<std::pair<bezier_piece<Real>, bezier_piece<Real>>> stack{{pa, pb}};
  const Real eps = std::numeric_limits<Real>::epsilon();
  while (!stack.empty()) {
    auto [a, b] = std::move(stack.back());
    stack.pop_back();
    if (!boxes_overlap(a, b)) continue;
    if (budget-- == 0)
      throw numerical_error(cat("intersection: more than 200000 box pairs at tolerance = ", tol,
                                ": the curves overlap or touch along a stretch"));
    const Real da = piece_diameter(a), db = piece_diameter(b);
    const bool small_a = da <= tol / 2 || !(a.range.lo < a.range.hi);
    const bool small_b = db <= tol / 2 || !(b.range.lo < b.range.hi);
    if (small_a && small_b) {
      // Polish by Newton on A(u) - B(v) = 0 from the leaf centres; keep the polished
      // parameters if they stay near the leaf and reduce the residual — or wherever Newton
      // lands if it reaches a root to rounding there: at a crossing under a small angle the
      // leaves along the stretch where the curves are within tol all lead to the crossing,
      // which is then reported once instead of once per leaf.
      Real u = (a.range.lo + a.range.hi) / 2, w = (b.range.lo + b.range.hi) / 2;
      Real xa[4], xb[4];
      auto residual = [&](Real uu, Real ww, Real* f) {
        va.derivatives(uu, 1, std::span<Real>(xa, 4));
        vb.derivatives(ww, 1, std::span<Real>(xb, 4));
        f[0] = xa[0] - xb[0];
        f[1] = xa[1] - xb[1];
        return std::hypot(f[0], f[1]);
      };
      Real f[2];
      Real r = residual(u, w, f);
      const Real r0 = r;
      const Real wa = a.range.hi - a.range.lo, wb = b.range.hi - b.range.lo;
      const Real root_level = 64 * eps * (va.scale() + vb.scale());
      Real bu = u, bw = w, br = r;
      bool near_leaf = true;
      for (int it = 0; it < 16 && r > Real(0); ++it) {
        const Real det = xa[2] * (-xb[3]) - xa[3] * (-xb[2]);
        if (!(std::abs(det) > eps * (std::hypot(xa[2], xa[3]) * std::hypot(xb[2], xb[3])))) break;
        const Real du = (f[0] * (-xb[3]) - f[1] * (-xb[2])) / det;
        const Real dw = (xa[2] * f[1] - xa[3] * f[0]) / det;
        const Real nu = u - du, nw = w - dw;
        if (!va.domain().contains(nu) || !vb.domain().contains(nw)) break;
        near_leaf = near_leaf && nu >= a.range.lo - wa && nu <= a.range.hi + wa &&
                    nw >= b.range.lo - wb && nw <= b.range.hi + wb;
        u = nu;
        w = nw;
        r = residual(u, w, f);
        if (near_leaf && r < br) {
          bu = u;
          bw = w;
          br = r;
        }
      }
      if (r <= root_level && r < br) {
        bu = u;
        bw = w;
        br = r;
      }
      if (br <= std::max(tol, r0))
        out.push_back(
            {bu, bw, wa, wb, br, (a.range.lo + a.range.hi) / 2, (b.range.lo + b.range.hi) / 2});
      continue;
    }
    // Halve the larger piece.
    if (!small_a && (da >= db || small_b)) {
      auto [l, r] = split_piece<Real>(a, Real(0.5));
      stack.push_back({std::move(l), b});
      stack.push_back({std::move(r), std::move(b)});
    } else {
      auto [l, r] = split_piece<Real>(b, Real(0.5));
      stack.push_back({a, std::move(l)});
      stack.push_back({std::move(a), std::move(r)});
    }
  }
}

/// Merges hits of one intersection into one report: hits are joined when their points are
/// within the tolerance and their parameters within two leaf widths on both curves, or when
/// their leaves touch on both curves (neighbouring leaves of a stretch where the curves stay
/// within the tolerance: tangential contact, a crossing under a small angle); joined hits form
/// groups transitively, and each group is reported by its hit of smallest residual.
template <class VA, class VB>
[[nodiscard]] std::vector<intersection<typename VA::real>> merge_hits(
    const VA& va, const VB& vb, std::vector<hit<typename VA::real>> hits, typename VA::real tol) {
  using Real = typename VA::real;
  std::sort(hits.begin(), hits.end(), [](const auto& x, const auto& y) { return x.ua < y.ua; });
  std::vector<std::vector<Real>> pts;
  for (const auto& h : hits) {
    auto p = va.point(h.ua);
    const auto q = vb.point(h.ub);
    for (std::size_t k = 0; k < p.size(); ++k) p[k] = (p[k] + q[k]) / 2;
    pts.push_back(std::move(p));
  }
  std::vector<std::size_t> parent(hits.size());  // union-find over the hits
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  // Leaves touch when their centres are at most half their widths apart, with a little
  // slack for the rounding of the halvings.
  const auto touch = [](Real c1, Real w1, Real c2, Real w2) {
    return std::abs(c1 - c2) <= Real(0.5001) * (w1 + w2);
  };
  for (std::size_t i = 0; i < hits.size(); ++i)
    for (std::size_t j = i + 1; j < hits.size(); ++j) {
      const auto& a = hits[i];
      const auto& b = hits[j];
      const bool same = distance<Real>(pts[i], pts[j]) <= tol &&
                        std::abs(a.ua - b.ua) <= 2 * (a.wa + b.wa) + 4 * tol &&
                        std::abs(a.ub - b.ub) <= 2 * (a.wb + b.wb) + 4 * tol;
      if (same || (touch(a.ca, a.wa, b.ca, b.wa) && touch(a.cb, a.wb, b.cb, b.wb)))
        parent[root(j)] = root(i);
    }
  std::vector<std::size_t> best(hits.size(), hits.size());
  for (std::size_t i = 0; i < hits.size(); ++i) {
    auto& b = best[root(i)];
    if (b == hits.size() || hits[i].residual < hits[b].residual) b = i;
  }
  std::vector<intersection<Real>> out;
  for (std::size_t r = 0; r < hits.size(); ++r)
    if (best[r] < hits.size()) out.push_back({hits[best[r]].ua, hits[best[r]].ub, pts[best[r]]});
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.u_a < y.u_a; });
  return out;
}

/// Whether the derivative numerator N = X'W - XW' of a planar piece may vanish on it: 0 lies
/// in the box of N's Bernstein coefficients (to rounding) in both coordinates. A zero of N
/// is a zero-speed point of the curve (a cusp, or a stop where control points repeat).
template <std::floating_point Real>
[[nodiscard]] bool may_stop(const bezier_piece<Real>& p) {
  for (std::size_t k = 0; k < 2; ++k) {
    Real d[2] = {Real(0), Real(0)};
    d[k] = Real(1);
    const auto n = derivative_numerator<Real>(p, std::span<const Real>(d, 2));
    Real lo = n[0], hi = n[0], m(0);
    for (const Real& y : n) {
      lo = std::min(lo, y);
      hi = std::max(hi, y);
      m = std::max(m, std::abs(y));
    }
    const Real zero = 256 * std::numeric_limits<Real>::epsilon() * m;
    if (lo > zero || hi < -zero) return false;
  }
  return true;
}

/// The local parameter in [1/64, 63/64] of a minimum of the speed on piece p (Newton's method
/// on C'.C'' = 0 from the middle, kept inside the piece), or -1 if there is none there.
template <class View>
[[nodiscard]] typename View::real slowest_point(const View& v,
                                                const bezier_piece<typename View::real>& p) {
  using Real = typename View::real;
  Real u = p.param(Real(0.5));
  Real d[6];
  for (int it = 0; it < 100; ++it) {
    v.derivatives(u, 2, std::span<Real>(d, 6));
    const Real g = d[2] * d[4] + d[3] * d[5], h = d[4] * d[4] + d[5] * d[5];
    if (!(h > Real(0))) break;
    const Real next = std::clamp(u - g / h, p.range.lo, p.range.hi);
    if (next == u) break;
    u = next;
  }
  const Real t = (u - p.range.lo) / (p.range.hi - p.range.lo);
  return t >= Real(1) / 64 && t <= Real(63) / 64 ? t : Real(-1);
}

/// Splits the pieces of a planar curve until each is monotone in the direction of its chord
/// (d.C' > 0 inside: the Bernstein coefficients of the derivative numerator are >= 0, to
/// rounding, and one is > 0), so that no piece can intersect itself. A piece that may hold
/// a zero-speed point is split at the slowest point, so that a cusp becomes a piece end and
/// the pieces on both sides are monotone up to it. Pieces that are one point (the curve
/// stands still there) are dropped.
template <class View>
[[nodiscard]] std::vector<bezier_piece<typename View::real>> monotone_pieces(const View& v) {
  using Real = typename View::real;
  const Real point_size = 64 * std::numeric_limits<Real>::epsilon() * v.scale();
  std::vector<bezier_piece<Real>> out;
  std::vector<std::pair<bezier_piece<Real>, int>> stack;
  for (auto it = v.pieces().rbegin(); it != v.pieces().rend(); ++it) stack.push_back({*it, 0});
  while (!stack.empty()) {
    auto [p, depth] = std::move(stack.back());
    stack.pop_back();
    if (p.degree == 0 || piece_diameter(p) <= point_size) continue;  // a point: no crossing
    const Real d[2] = {p.coord(p.degree, 0) - p.coord(0, 0), p.coord(p.degree, 1) - p.coord(0, 1)};
    bool mono = d[0] != Real(0) || d[1] != Real(0);
    if (mono) {
      const auto y = derivative_numerator<Real>(p, std::span<const Real>(d, 2));
      Real m(0);
      for (const Real& x : y) m = std::max(m, std::abs(x));
      const Real zero = 256 * std::numeric_limits<Real>::epsilon() * m;
      bool positive = false;
      for (const Real& x : y) {
        if (!(x >= -zero)) mono = false;
        if (x > zero) positive = true;
      }
      mono = mono && positive;
    }
    if (mono || depth >= 40) {
      out.push_back(std::move(p));
      continue;
    }
    Real t(0.5);
    if (may_stop(p)) {
      const Real s = slowest_point(v, p);
      if (s > Real(0)) t = s;
    }
    auto [l, r] = split_piece<Real>(p, t);
    stack.push_back({std::move(r), depth + 1});
    stack.push_back({std::move(l), depth + 1});
  }
  return out;
}

/// Whether pieces a and b, where a ends at the point P at which b starts, meet only at P: a
/// line through P has a on one side and b on the other (tested on the control points, whose
/// hull holds the piece). Values within `zero` of the line count as on it. Two lines are
/// tried: the one between the chords from P (right for a smooth join and for a symmetric
/// cusp), and the one through the end tangents at P — the normal line where the curve goes
/// on, the tangent line where it turns back (a cusp: near P its branches lie on the two
/// sides of their common tangent).
template <std::floating_point Real>
[[nodiscard]] bool meet_only_at_join(const bezier_piece<Real>& a, const bezier_piece<Real>& b,
                                     Real zero) {
  const auto pa = piece_point(a, a.degree), pb = piece_point(b, 0);
  auto rel = [](const bezier_piece<Real>& q, const std::vector<Real>& at, std::size_t i, Real* r) {
    r[0] = q.coord(i, 0) - at[0];
    r[1] = q.coord(i, 1) - at[1];
    return std::hypot(r[0], r[1]);
  };
  auto side = [&](const Real* m, const bezier_piece<Real>& q, const std::vector<Real>& at,
                  std::size_t i) {
    Real r[2];
    (void)rel(q, at, i, r);
    return m[0] * r[0] + m[1] * r[1];
  };
  auto separates = [&](const Real* m) {
    const Real mz = zero * std::hypot(m[0], m[1]);
    if (!(mz > Real(0))) return false;
    if (!(side(m, a, pa, 0) < -mz) || !(side(m, b, pb, b.degree) > mz)) return false;
    for (std::size_t i = 0; i <= a.degree; ++i)
      if (!(side(m, a, pa, i) <= mz)) return false;
    for (std::size_t i = 0; i <= b.degree; ++i)
      if (!(side(m, b, pb, i) >= -mz)) return false;
    return true;
  };
  Real ra[2], rb[2];
  const Real la = rel(a, pa, 0, ra), lb = rel(b, pb, b.degree, rb);
  if (!(la > Real(0) && lb > Real(0))) return false;
  const Real m1[2] = {rb[0] / lb - ra[0] / la, rb[1] / lb - ra[1] / la};
  if (separates(m1)) return true;
  // Unit directions away from P along a and b: to the control point nearest P that is apart
  // from it (at a zero-speed end the next one coincides with P to rounding).
  auto away = [&](const bezier_piece<Real>& q, const std::vector<Real>& at, bool from_end, Real far,
                  Real* t) {
    for (std::size_t k = 1; k <= q.degree; ++k) {
      const Real l = rel(q, at, from_end ? q.degree - k : k, t);
      if (l > far * Real(1e-6)) {
        t[0] /= l;
        t[1] /= l;
        return true;
      }
    }
    return false;
  };
  Real ta[2], tb[2];
  if (!away(a, pa, true, la, ta) || !away(b, pb, false, lb, tb)) return false;
  Real m2[2];
  if (ta[0] * tb[0] + ta[1] * tb[1] <= Real(0)) {
    m2[0] = tb[0] - ta[0];  // the curve goes on: across the normal line at P
    m2[1] = tb[1] - ta[1];
  } else {
    const Real axis[2] = {ta[0] + tb[0], ta[1] + tb[1]};  // it turns back: across the tangent
    m2[0] = -axis[1];
    m2[1] = axis[0];
    if (m2[0] * (rb[0] - ra[0]) + m2[1] * (rb[1] - ra[1]) < Real(0)) {
      m2[0] = -m2[0];
      m2[1] = -m2[1];
    }
  }
  return separates(m2);
}

/// Intersections of neighbouring pieces a and b of one curve that share the point P (a's end,
/// b's start: a join, a cusp, or a closed curve's start). Near P the two are halved together
/// until a line through P separates them; the rest is intersected as usual. The meeting at P
/// itself is not reported.
template <class View>
void intersect_neighbours(const View& v, const bezier_piece<typename View::real>& a,
                          const bezier_piece<typename View::real>& b, typename View::real tol,
                          std::vector<hit<typename View::real>>& out, std::size_t& budget) {
  using Real = typename View::real;
  const Real zero = 64 * std::numeric_limits<Real>::epsilon() * v.scale();
  std::vector<std::pair<bezier_piece<Real>, bezier_piece<Real>>> stack{{a, b}};
  for (int depth = 0; depth < 64 && !stack.empty(); ++depth) {
    auto [na, nb] = std::move(stack.back());
    stack.pop_back();
    if (meet_only_at_join(na, nb, zero)) break;
    if (piece_diameter(na) <= tol / 2 && piece_diameter(nb) <= tol / 2) break;  // all near P
    auto [a_far, a_near] = split_piece<Real>(na, Real(0.5));
    auto [b_near, b_far] = split_piece<Real>(nb, Real(0.5));
    intersect_pieces(v, a_far, v, b_near, tol, out, budget);
    intersect_pieces(v, a_far, v, b_far, tol, out, budget);
    intersect_pieces(v, a_near, v, b_far, tol, out, budget);
    stack.push_back({std::move(a_near), std::move(b_near)});
  }
}

template <std::floating_point Real>
void require_planar(std::size_t dim, const char* name) {
  if (dim != 2)
    throw invalid_input(cat("intersections need planar curves, but ", name, " has dim = ", dim));
}

}  // namespace splinekit::detail
