// SPDX-License-Identifier: MIT
#pragma once
// The algorithms behind surface_geometry.hpp: seeded Newton iterations for the closest point
// and the line intersections, and contouring of a tessellation grid for the plane
// intersections; the B-spline fit of a traced intersection polyline. Not API.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>
#include <splinekit/fit_auto.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/surface_mesh.hpp>
#include <utility>
#include <vector>

namespace splinekit::detail {

template <std::floating_point Real>
[[nodiscard]] Real dist2(std::span<const Real> a, std::span<const Real> b) {
  Real s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

/// The size of a surface: the diagonal of the box of a 9 x 9 sample grid, and the largest
/// coordinate magnitude (for tolerances relative to the coordinates' rounding).
template <class Surface, class Real>
[[nodiscard]] std::pair<Real, Real> surface_size(const Surface& s) {
  const auto du = s.domain_u(), dv = s.domain_v();
  const std::size_t d = s.dim();
  std::vector<Real> lo(d, std::numeric_limits<Real>::max()),
      hi(d, -std::numeric_limits<Real>::max()), p(d);
  Real mag = 0;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j) {
      s.eval(du.lo + (du.hi - du.lo) * Real(i) / 8, dv.lo + (dv.hi - dv.lo) * Real(j) / 8,
             std::span<Real>(p), 0, 0, boundary::clamp);
      for (std::size_t k = 0; k < d; ++k) {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
        mag = std::max(mag, std::abs(p[k]));
      }
    }
  Real diag = 0;
  for (std::size_t k = 0; k < d; ++k) diag += (hi[k] - lo[k]) * (hi[k] - lo[k]);
  return {std::sqrt(diag), mag};
}

template <class Surface, std::floating_point Real>
void newton_closest(const Surface& s, std::span<const Real> p, Real& u, Real& v, Real& best) {
  const std::size_t d = s.dim();
  const auto du = s.domain_u(), dv = s.domain_v();
  std::vector<Real> D(9 * d), q(d);
  auto at = [&](std::size_t ku, std::size_t kv, std::size_t c) { return D[(ku * 3 + kv) * d + c]; };
  for (int it = 0; it < 100; ++it) {
    s.derivatives(u, v, 2, std::span<Real>(D), boundary::clamp);
    Real f = 0, g = 0, a = 0, b = 0, c = 0, uu = 0, vv = 0;
    for (std::size_t k = 0; k < d; ++k) {
      const Real r = at(0, 0, k) - p[k];
      f += at(1, 0, k) * r;
      g += at(0, 1, k) * r;
      uu += at(1, 0, k) * at(1, 0, k);
      vv += at(0, 1, k) * at(0, 1, k);
      a += at(1, 0, k) * at(1, 0, k) + r * at(2, 0, k);
      b += at(1, 0, k) * at(0, 1, k) + r * at(1, 1, k);
      c += at(0, 1, k) * at(0, 1, k) + r * at(0, 2, k);
    }
    // An active set on the domain's edges: where the descent direction -gradient leaves the
    // domain in u (or v), that parameter stays and a 1-D Newton step moves the other.
    const bool fix_u = (u <= du.lo && f > 0) || (u >= du.hi && f < 0);
    const bool fix_v = (v <= dv.lo && g > 0) || (v >= dv.hi && g < 0);
    if (fix_u && fix_v) return;  // a corner minimum
    const Real det = a * c - b * b;
    Real su = 0, sv = 0;
    if (fix_u) {
      sv = c > 0 ? -g / c : (vv > 0 ? -g / vv : 0);
    } else if (fix_v) {
      su = a > 0 ? -f / a : (uu > 0 ? -f / uu : 0);
    } else if (a > 0 && det > Real(1e-14) * a * c) {
      su = -(c * f - b * g) / det;
      sv = -(a * g - b * f) / det;
    } else {  // not convex here: a gradient step scaled by the metric
      su = uu > 0 ? -f / uu : 0;
      sv = vv > 0 ? -g / vv : 0;
    }
    // Backtracking: the distance may not grow (it then converges to a critical point); if
    // the Newton direction gives no decrease, the scaled gradient gets a try, then 1-D
    // steps in u alone and in v alone (at a knot of low continuity the one-sided derivatives
    // can mislead the joint step).
    bool moved = false;
    Real nu = u, nv = v;
    for (int attempt = 0; attempt < 4 && !moved; ++attempt) {
      if (attempt == 1) {
        su = fix_u ? 0 : (uu > 0 ? -f / uu : 0);
        sv = fix_v ? 0 : (vv > 0 ? -g / vv : 0);
      } else if (attempt == 2) {
        su = fix_u ? 0 : (a > 0 ? -f / a : (uu > 0 ? -f / uu : 0));
        sv = 0;
      } else if (attempt == 3) {
        su = 0;
        sv = fix_v ? 0 : (c > 0 ? -g / c : (vv > 0 ? -g / vv : 0));
      }
      for (int h = 0; h < 40; ++h) {
        nu = std::clamp(u + su, du.lo, du.hi);
        nv = std::clamp(v + sv, dv.lo, dv.hi);
        s.eval(nu, nv, std::span<Real>(q), 0, 0, boundary::clamp);
        const Real e = dist2<Real>(q, p);
        // Near the minimum the squared distance is flat to rounding (an error d in (u, v)
        // changes it by d^2): a full Newton step that keeps it within rounding of the best is
        // taken, so the iterate converges in (u, v), not only in distance.
        const Real slack = attempt == 0 && h == 0
                               ? Real(8) * std::numeric_limits<Real>::epsilon() * best
                               : Real(0);
        if (e < best || e <= best + slack) {
          best = std::min(best, e);
          moved = true;
          break;
        }
        su /= 2;
        sv /= 2;
      }
    }
    if (!moved) return;
    const Real step = std::abs(nu - u) / (du.hi - du.lo) + std::abs(nv - v) / (dv.hi - dv.lo);
    u = nu;
    v = nv;
    if (step < Real(4) * std::numeric_limits<Real>::epsilon()) return;
  }
}

template <class Surface, std::floating_point Real>
[[nodiscard]] surface_hit<Real> closest_point_impl(const Surface& s, std::span<const Real> p,
                                                   int samples) {
  const std::size_t d = s.dim();
  if (p.size() != d)
    throw invalid_input(cat("the point has ", p.size(), " values; the surface has dim = ", d));
  for (std::size_t k = 0; k < d; ++k)
    if (!std::isfinite(p[k])) throw invalid_input(cat("point[", k, "] = ", p[k], " is not finite"));
  if (samples < 1) throw invalid_input(cat("samples = ", samples, " must be >= 1"));
  const auto bu = s.knots_u().breakpoints(), bv = s.knots_v().breakpoints();
  struct seed {
    Real e, u, v;
  };
  std::vector<seed> seeds;
  std::vector<Real> q(d);
  for (std::size_t i = 0; i + 1 < bu.size(); ++i)
    for (std::size_t j = 0; j + 1 < bv.size(); ++j)
      for (int a = 0; a <= samples; ++a)
        for (int b = 0; b <= samples; ++b) {
          const Real u = bu[i] + (bu[i + 1] - bu[i]) * Real(a) / Real(samples);
          const Real v = bv[j] + (bv[j + 1] - bv[j]) * Real(b) / Real(samples);
          s.eval(u, v, std::span<Real>(q), 0, 0, boundary::clamp);
          seeds.push_back({dist2<Real>(q, p), u, v});
        }
  std::sort(seeds.begin(), seeds.end(), [](const seed& x, const seed& y) { return x.e < y.e; });
  // The eight nearest seeds at distinct points: a pole or a collapsed edge repeats one point
  // for many (u, v), and Newton cannot leave it (the parameterization is singular there).
  std::vector<seed> chosen;
  std::vector<std::vector<Real>> chosen_points;
  for (const auto& sd : seeds) {
    if (chosen.size() == 8) break;
    s.eval(sd.u, sd.v, std::span<Real>(q), 0, 0, boundary::clamp);
    bool same = false;
    Real mag = 0;
    for (const Real x : q) mag = std::max(mag, std::abs(x));
    const Real eps = Real(1e-9) * (mag + std::sqrt(sd.e));  // rounding at a pole is ~1e-16
    for (const auto& c : chosen_points) same = same || dist2<Real>(c, q) <= eps * eps;
    if (same) continue;
    chosen.push_back(sd);
    chosen_points.push_back(q);
  }
  surface_hit<Real> out;
  Real best = std::numeric_limits<Real>::infinity();
  for (const auto& sd : chosen) {
    Real u = sd.u, v = sd.v, e = sd.e;
    newton_closest(s, p, u, v, e);
    if (e < best) {
      best = e;
      out.u = u;
      out.v = v;
    }
  }
  out.point.resize(d);
  s.eval(out.u, out.v, std::span<Real>(out.point), 0, 0, boundary::clamp);
  out.distance = std::sqrt(dist2<Real>(out.point, p));
  return out;
}

template <std::floating_point Real>
[[nodiscard]] std::array<Real, 3> unit_or_throw(const std::array<Real, 3>& a, const char* name) {
  for (const Real x : a)
    if (!std::isfinite(x))
      throw invalid_input(cat(name, " = (", a[0], ", ", a[1], ", ", a[2], ") is not finite"));
  const Real n = std::hypot(a[0], a[1], a[2]);
  if (!(n > 0)) throw invalid_input(cat(name, " = (", a[0], ", ", a[1], ", ", a[2], ") is zero"));
  return {a[0] / n, a[1] / n, a[2] / n};
}

template <class Surface>
void require_3d(const Surface& s, const char* what) {
  if (s.dim() != 3)
    throw invalid_input(cat(what, " needs a 3-D surface, this one has dim = ", s.dim()));
}

template <class Surface, std::floating_point Real>
[[nodiscard]] std::vector<surface_hit<Real>> intersect_line_impl(const Surface& s,
                                                                 const std::array<Real, 3>& o,
                                                                 const std::array<Real, 3>& dir) {
  require_3d(s, "intersect_line");
  for (const Real x : o)
    if (!std::isfinite(x))
      throw invalid_input(cat("origin = (", o[0], ", ", o[1], ", ", o[2], ") is not finite"));
  const auto dn = unit_or_throw(dir, "direction");
  const auto [size, mag] = surface_size<Surface, Real>(s);
  const Real scale = size + mag + std::hypot(o[0], o[1], o[2]);
  const auto m =
      splinekit::tessellate(s, std::max(size, Real(1e-300)) * Real(1e-3),
                            {.normals = false, .weld = false, .max_vertices = 2'000'000});
  const auto du = s.domain_u(), dv = s.domain_v();
  std::vector<surface_hit<Real>> hits;
  std::array<Real, 3> S;
  std::array<Real, 12> D;
  for (const auto& tri : m.triangles) {
    // Möller-Trumbore against the whole line, with a little slack on the edges.
    const auto &A = m.vertices[tri[0]], &B = m.vertices[tri[1]], &C = m.vertices[tri[2]];
    const std::array<Real, 3> e1{B[0] - A[0], B[1] - A[1], B[2] - A[2]},
        e2{C[0] - A[0], C[1] - A[1], C[2] - A[2]};
    const std::array<Real, 3> pv{dn[1] * e2[2] - dn[2] * e2[1], dn[2] * e2[0] - dn[0] * e2[2],
                                 dn[0] * e2[1] - dn[1] * e2[0]};
    const Real det = e1[0] * pv[0] + e1[1] * pv[1] + e1[2] * pv[2];
    if (det == 0) continue;
    const std::array<Real, 3> tv{o[0] - A[0], o[1] - A[1], o[2] - A[2]};
    const Real bu_ = (tv[0] * pv[0] + tv[1] * pv[1] + tv[2] * pv[2]) / det;
    const std::array<Real, 3> qv{tv[1] * e1[2] - tv[2] * e1[1], tv[2] * e1[0] - tv[0] * e1[2],
                                 tv[0] * e1[1] - tv[1] * e1[0]};
    const Real bv_ = (dn[0] * qv[0] + dn[1] * qv[1] + dn[2] * qv[2]) / det;
    const Real slack = Real(1e-6);
    if (bu_ < -slack || bv_ < -slack || bu_ + bv_ > 1 + slack) continue;
    Real t = (e2[0] * qv[0] + e2[1] * qv[1] + e2[2] * qv[2]) / det;
    const auto &qa = m.parameters[tri[0]], &qb = m.parameters[tri[1]], &qc = m.parameters[tri[2]];
    Real u = (1 - bu_ - bv_) * qa[0] + bu_ * qb[0] + bv_ * qc[0];
    Real v = (1 - bu_ - bv_) * qa[1] + bu_ * qb[1] + bv_ * qc[1];
    // Newton on F(u, v, t) = S(u, v) - o - t d (Cramer's rule on [Su Sv -d]).
    Real res = std::numeric_limits<Real>::infinity();
    for (int it = 0; it < 40; ++it) {
      s.derivatives(u, v, 1, std::span<Real>(D), boundary::clamp);
      for (std::size_t k = 0; k < 3; ++k) S[k] = D[k] - o[k] - t * dn[k];
      res = std::hypot(S[0], S[1], S[2]);
      if (res <= Real(1e-14) * scale) break;
      const std::array<Real, 3> su{D[6], D[7], D[8]}, sv{D[3], D[4], D[5]},
          md{-dn[0], -dn[1], -dn[2]};
      auto det3 = [](const std::array<Real, 3>& a, const std::array<Real, 3>& b,
                     const std::array<Real, 3>& c) {
        return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
               a[2] * (b[0] * c[1] - b[1] * c[0]);
      };
      const Real J = det3(su, sv, md);
      const Real nsu = std::hypot(su[0], su[1], su[2]), nsv = std::hypot(sv[0], sv[1], sv[2]);
      if (!(std::abs(J) > Real(1e-10) * nsu * nsv) || !(nsu > 0) || !(nsv > 0)) {
        // Singular parameterization (a pole, a collapsed edge): step inside and retry.
        u += (du.lo + du.hi > 2 * u ? 1 : -1) * Real(1e-4) * (du.hi - du.lo);
        v += (dv.lo + dv.hi > 2 * v ? 1 : -1) * Real(1e-4) * (dv.hi - dv.lo);
        continue;
      }
      u = std::clamp(u - det3(S, sv, md) / J, du.lo, du.hi);
      v = std::clamp(v - det3(su, S, md) / J, dv.lo, dv.hi);
      t -= det3(su, sv, S) / J;
    }
    if (!(res <= Real(1e-11) * scale)) continue;
    surface_hit<Real> h;
    h.u = u;
    h.v = v;
    h.t = t;
    h.point = {D[0], D[1], D[2]};
    s.eval(u, v, std::span<Real>(h.point), 0, 0, boundary::clamp);
    bool dup = false;
    for (const auto& g : hits)
      dup = dup || std::sqrt(dist2<Real>(g.point, h.point)) <= Real(1e-9) * scale;
    if (!dup) hits.push_back(std::move(h));
  }
  std::sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
  return hits;
}

template <class Surface, std::floating_point Real>
[[nodiscard]] std::vector<surface_polyline<Real>> intersect_plane_impl(
    const Surface& s, const std::array<Real, 3>& q, const std::array<Real, 3>& normal,
    Real tolerance) {
  require_3d(s, "intersect_plane");
  for (const Real x : q)
    if (!std::isfinite(x))
      throw invalid_input(cat("point = (", q[0], ", ", q[1], ", ", q[2], ") is not finite"));
  const auto n = unit_or_throw(normal, "normal");
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw invalid_input(cat("tolerance = ", tolerance, " must be positive and finite"));
  const auto m = splinekit::tessellate(s, tolerance, {.normals = false, .weld = false});
  const auto [size, mag] = surface_size<Surface, Real>(s);
  const Real scale = size + mag + std::hypot(q[0], q[1], q[2]);
  std::size_t nv = 0;
  while (nv < m.parameters.size() && m.parameters[nv][0] == m.parameters[0][0]) ++nv;
  const std::size_t nu = m.parameters.size() / nv;
  auto plane = [&](const std::array<Real, 3>& p) {
    return n[0] * (p[0] - q[0]) + n[1] * (p[1] - q[1]) + n[2] * (p[2] - q[2]);
  };
  std::vector<Real> f(m.vertices.size());
  for (std::size_t k = 0; k < f.size(); ++k) f[k] = plane(m.vertices[k]);
  auto positive = [&](std::uint32_t k) { return f[k] >= 0; };
  using edge = std::pair<std::uint32_t, std::uint32_t>;
  std::map<edge, std::vector<edge>> links;  // crossing edge -> the crossing edges it joins
  auto key = [](std::uint32_t a, std::uint32_t b) { return a < b ? edge{a, b} : edge{b, a}; };
  for (std::size_t i = 0; i + 1 < nu; ++i)
    for (std::size_t j = 0; j + 1 < nv; ++j) {
      const auto a = static_cast<std::uint32_t>(i * nv + j),
                 b = static_cast<std::uint32_t>((i + 1) * nv + j);
      for (const std::array<std::uint32_t, 3> t : {std::array<std::uint32_t, 3>{a, b, b + 1},
                                                   std::array<std::uint32_t, 3>{a, b + 1, a + 1}}) {
        std::vector<edge> cross;
        for (int k = 0; k < 3; ++k)
          if (positive(t[k]) != positive(t[(k + 1) % 3]))
            cross.push_back(key(t[k], t[(k + 1) % 3]));
        if (cross.size() == 2) {
          links[cross[0]].push_back(cross[1]);
          links[cross[1]].push_back(cross[0]);
        }
      }
    }
  // The crossing on a grid edge: regula falsi (Illinois) on f along the edge's parameters.
  auto crossing = [&](const edge& e) {
    std::array<Real, 2> pa = m.parameters[e.first], pb = m.parameters[e.second];
    Real fa = f[e.first], fb = f[e.second], ta = 0, tb = 1;
    std::array<Real, 2> uv = pa;
    std::array<Real, 3> p = m.vertices[e.first];
    int side = 0;
    for (int it = 0; it < 100; ++it) {
      const Real t = fa == fb ? (ta + tb) / 2 : (ta * fb - tb * fa) / (fb - fa);
      uv = {pa[0] + (pb[0] - pa[0]) * t, pa[1] + (pb[1] - pa[1]) * t};
      s.eval(uv[0], uv[1], std::span<Real>(p), 0, 0, boundary::clamp);
      const Real ft = plane(p);
      if (std::abs(ft) <= Real(2) * std::numeric_limits<Real>::epsilon() * scale ||
          tb - ta < Real(1e-16))
        break;
      if ((ft >= 0) == (fa >= 0)) {
        ta = t;
        fa = ft;
        if (side == -1) fb /= 2;
        side = -1;
      } else {
        tb = t;
        fb = ft;
        if (side == 1) fa /= 2;
        side = 1;
      }
    }
    return std::pair{uv, p};
  };
  std::vector<surface_polyline<Real>> out;
  std::map<edge, bool> used;
  auto walk = [&](edge start) {
    surface_polyline<Real> pl;
    edge prev{~0u, ~0u}, cur = start;
    while (true) {
      used[cur] = true;
      const auto [uv, p] = crossing(cur);
      pl.parameters.push_back(uv);
      pl.points.push_back(p);
      edge next{~0u, ~0u};
      for (const auto& e : links[cur])
        if (e != prev && !used[e]) {
          next = e;
          break;
        }
      if (next.first == ~0u) {
        for (const auto& e : links[cur])  // back at the start: a closed loop
          if (e == start && pl.points.size() > 2) {
            pl.parameters.push_back(pl.parameters.front());
            pl.points.push_back(pl.points.front());
            pl.closed = true;
          }
        break;
      }
      prev = cur;
      cur = next;
    }
    out.push_back(std::move(pl));
  };
  for (const auto& [e, l] : links)
    if (l.size() == 1 && !used[e]) walk(e);
  for (const auto& [e, l] : links)
    if (!used[e]) walk(e);
  // Join open pieces whose ends meet (the seam of a closed surface, a pole).
  const Real eps = Real(1e-9) * scale;
  auto close_to = [&](const std::array<Real, 3>& a, const std::array<Real, 3>& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) <= eps;
  };
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t a = 0; a < out.size() && !merged; ++a)
      for (std::size_t b = 0; b < out.size() && !merged; ++b) {
        if (a == b || out[a].closed || out[b].closed) continue;
        auto& A = out[a];
        auto& B = out[b];
        if (close_to(A.points.front(), B.points.front())) {
          std::reverse(A.points.begin(), A.points.end());
          std::reverse(A.parameters.begin(), A.parameters.end());
        }
        if (close_to(A.points.back(), B.points.front())) {
        } else if (close_to(A.points.back(), B.points.back())) {
          std::reverse(B.points.begin(), B.points.end());
          std::reverse(B.parameters.begin(), B.parameters.end());
        } else {
          continue;
        }
        A.points.insert(A.points.end(), B.points.begin() + 1, B.points.end());
        A.parameters.insert(A.parameters.end(), B.parameters.begin() + 1, B.parameters.end());
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(b));
        merged = true;
      }
  }
  for (auto& pl : out)
    if (!pl.closed && pl.points.size() > 2 && close_to(pl.points.front(), pl.points.back())) {
      pl.points.back() = pl.points.front();
      pl.parameters.back() = pl.parameters.front();
      pl.closed = true;
    }
  return out;
}

/// The trace of intersect_plane_curves: the contour of intersect_plane_impl at a coarse
/// tessellation (`coarse`), densified where a chord's sagitta exceeds `sagitta`: the chord's
/// 3-D midpoint is brought onto the surface by Gauss-Newton on |S(u, v) - m|^2 (seeded at
/// either end of the chord, so a chord across a seam still finds its side) and onto the plane
/// by Newton steps along grad f, f = n.(S - q); the new vertex splits the chord, recursively.
/// Every vertex is S(u, v) at a point where |f| is at rounding.
template <class Surface, class Real>
[[nodiscard]] std::vector<surface_polyline<Real>> densified_plane_trace(
    const Surface& s, const std::array<Real, 3>& q, const std::array<Real, 3>& normal, Real coarse,
    Real sagitta) {
  auto traces = intersect_plane_impl(s, q, normal, coarse);
  const auto n = unit_or_throw(normal, "normal");
  const auto [size, mag] = surface_size<Surface, Real>(s);
  const Real scale = size + mag + std::hypot(q[0], q[1], q[2]);
  const auto du = s.domain_u(), dv = s.domain_v();
  using v3 = std::array<Real, 3>;
  using v2 = std::array<Real, 2>;
  auto eval = [&](const v2& uv, int ku, int kv) {
    v3 p{};
    s.eval(uv[0], uv[1], std::span<Real>(p), ku, kv, boundary::clamp);
    return p;
  };
  auto dot = [](const v3& a, const v3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  auto clamp_uv = [&](v2 uv) {
    return v2{std::clamp(uv[0], du.lo, du.hi), std::clamp(uv[1], dv.lo, dv.hi)};
  };
  // The curve point near m from `seed`; false when it does not settle on the plane.
  auto curve_point = [&](const v3& m, v2 uv, v2& out_uv, v3& out_p) {
    for (int it = 0; it < 12; ++it) {
      const v3 p = eval(uv, 0, 0), su = eval(uv, 1, 0), sv = eval(uv, 0, 1);
      const v3 r{m[0] - p[0], m[1] - p[1], m[2] - p[2]};
      const Real a11 = dot(su, su), a12 = dot(su, sv), a22 = dot(sv, sv);
      const Real det = a11 * a22 - a12 * a12;
      if (!(det > 0)) break;
      const Real b1 = dot(su, r), b2 = dot(sv, r);
      const v2 next =
          clamp_uv({uv[0] + (a22 * b1 - a12 * b2) / det, uv[1] + (a11 * b2 - a12 * b1) / det});
      const bool done = std::abs(next[0] - uv[0]) + std::abs(next[1] - uv[1]) <=
                        Real(1e-15) * (du.hi - du.lo + dv.hi - dv.lo);
      uv = next;
      if (done) break;
    }
    v3 p = eval(uv, 0, 0);
    for (int it = 0; it < 20; ++it) {
      const Real f = dot(n, v3{p[0] - q[0], p[1] - q[1], p[2] - q[2]});
      if (std::abs(f) <= Real(2) * std::numeric_limits<Real>::epsilon() * scale) break;
      const Real gu = dot(n, eval(uv, 1, 0)), gv = dot(n, eval(uv, 0, 1));
      const Real gg = gu * gu + gv * gv;
      if (!(gg > 0)) break;
      uv = clamp_uv({uv[0] - f * gu / gg, uv[1] - f * gv / gg});
      p = eval(uv, 0, 0);
    }
    const Real f = dot(n, v3{p[0] - q[0], p[1] - q[1], p[2] - q[2]});
    out_uv = uv;
    out_p = p;
    return std::abs(f) <= Real(8) * std::numeric_limits<Real>::epsilon() * scale;
  };
  for (auto& pl : traces) {
    surface_polyline<Real> d;
    d.closed = pl.closed;
    // split(a, b): the vertices strictly between a and b, in order
    auto split = [&](auto&& self, const v2& ua, const v3& pa, const v2& ub, const v3& pb,
                     int depth) -> void {
      const v3 m{(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2, (pa[2] + pb[2]) / 2};
      const Real chord = std::hypot(pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]);
      if (depth > 24 || !(chord > 0)) return;
      v2 uv{};
      v3 p{};
      bool ok = false;
      for (const v2& seed : {ua, ub}) {
        ok = curve_point(m, seed, uv, p) &&
             std::hypot(p[0] - m[0], p[1] - m[1], p[2] - m[2]) <= chord;
        if (ok) break;
      }
      if (!ok) return;  // no curve point near the chord: leave it as it is
      const Real sag = std::hypot(p[0] - m[0], p[1] - m[1], p[2] - m[2]);
      if (sag > sagitta) self(self, ua, pa, uv, p, depth + 1);
      d.parameters.push_back(uv);
      d.points.push_back(p);
      if (sag > sagitta) self(self, uv, p, ub, pb, depth + 1);
    };
    for (std::size_t i = 0; i < pl.points.size(); ++i) {
      if (i > 0)
        split(split, pl.parameters[i - 1], pl.points[i - 1], pl.parameters[i], pl.points[i], 0);
      d.parameters.push_back(pl.parameters[i]);
      d.points.push_back(pl.points[i]);
    }
    pl = std::move(d);
  }
  return traces;
}

/// The cubic B-spline through a traced intersection polyline (intersect_plane_curves): the
/// tolerance fit at a target that halves until the end-pinned refit on its knots is within
/// `tolerance` at every vertex.
template <std::floating_point Real>
[[nodiscard]] surface_intersection_curve<Real> fit_intersection_curve(surface_polyline<Real> pl,
                                                                      Real tolerance) {
  // The data: consecutive vertices closer than 1e-6 of the tolerance merged (chord-length
  // parameters must increase; two crossings next to a grid vertex can nearly coincide), the
  // last vertex kept exactly so a closed trace still ends on its start.
  std::vector<std::array<Real, 3>> kept;
  const Real tiny = tolerance * Real(1e-6);
  auto far = [&](const std::array<Real, 3>& a, const std::array<Real, 3>& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) > tiny;
  };
  for (std::size_t i = 0; i < pl.points.size(); ++i) {
    if (kept.empty() || far(pl.points[i], kept.back()))
      kept.push_back(pl.points[i]);
    else if (i + 1 == pl.points.size() && kept.size() > 1)
      kept.back() = pl.points[i];
  }
  std::vector<Real> y;
  Real scale = 0;
  for (const auto& p : kept)
    for (const Real c : p) {
      y.push_back(c);
      scale = std::max(scale, std::abs(c));
    }
  const std::size_t m = kept.size();
  surface_intersection_curve<Real> out{
      bspline<Real>(knot_vector<Real>({0, 0, 1, 1}, 1),
                    {y[0], y[1], y[2], y[m * 3 - 3], y[m * 3 - 2], y[m * 3 - 1]}, 3),
      0,
      false,
      {}};
  if (m >= 2) {
    const int degree = static_cast<int>(std::min<std::size_t>(3, m - 1));
    const auto u = curve_parameters(std::span<const Real>(y), 3, parameterization::chord_length);
    const end_constraints<Real> ends{{{y[0], y[1], y[2]}},
                                     {{y[m * 3 - 3], y[m * 3 - 2], y[m * 3 - 1]}}};
    auto error_of = [&](const bspline<Real>& c) {
      Real e = 0;
      std::array<Real, 3> q{};
      for (std::size_t i = 0; i < m; ++i) {
        c.eval(u[i], std::span<Real>(q));
        e = std::max(e, std::hypot(q[0] - y[3 * i], q[1] - y[3 * i + 1], q[2] - y[3 * i + 2]));
      }
      return e;
    };
    // Halving stops where the tolerance fit could no longer tell the target from rounding.
    const Real floor = Real(128) * std::numeric_limits<Real>::epsilon() * std::max(scale, Real(1));
    for (Real target = tolerance / 2;; target /= 2) {
      auto r = tolerance_fit<Real>(std::span<const Real>(u), std::span<const Real>(y), 3,
                                   std::max(target, floor), degree, {.throw_on_miss = false});
      bool pinned = true;
      bspline<Real> c = r.spline;
      try {
        c = fit_pinned<Real>(std::span<const Real>(u), std::span<const Real>(y), 3,
                             r.spline.knots(), ends);
      } catch (const numerical_error&) {
        pinned = false;  // the data do not determine the free control points: keep the free fit
      } catch (const invalid_input&) {
        pinned = false;  // more end constraints than control points (a 2-point trace)
      }
      if (pinned) {
        // The pinned ends to the bit (the pinned solve reproduces them up to rounding), so a
        // closed trace gives curve(0) == curve(1) exactly.
        std::vector<Real> cp(c.control_points().begin(), c.control_points().end());
        std::copy(y.begin(), y.begin() + 3, cp.begin());
        std::copy(y.end() - 3, y.end(), cp.end() - 3);
        c = bspline<Real>(c.knots(), std::move(cp), 3);
      }
      const Real e = error_of(c);
      out.curve = std::move(c);
      out.max_error = e;
      out.closed = pl.closed && pinned;
      if (e <= tolerance || target <= floor) break;
    }
  }
  out.trace = std::move(pl);
  return out;
}

}  // namespace splinekit::detail
