// SPDX-License-Identifier: MIT
#pragma once
// The algorithms behind surface_primitives.hpp: circle arcs (The NURBS Book A7.1), surfaces
// of revolution (A8.1), extrusion, ruled surfaces and skinning on compatible curves (sec.
// 8.4-8.5, 10.3). Not API.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/convert.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interpolate.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/parameterization.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/surface.hpp>
#include <utility>
#include <vector>

namespace splinekit::detail {

template <class Real>
using vec3 = std::array<Real, 3>;

template <class Real>
[[nodiscard]] vec3<Real> sub3(const vec3<Real>& a, const vec3<Real>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class Real>
[[nodiscard]] vec3<Real> add3(const vec3<Real>& a, const vec3<Real>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <class Real>
[[nodiscard]] vec3<Real> scale3(const vec3<Real>& a, const Real& s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
template <class Real>
[[nodiscard]] Real dot3(const vec3<Real>& a, const vec3<Real>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class Real>
[[nodiscard]] vec3<Real> cross3(const vec3<Real>& a, const vec3<Real>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <std::floating_point Real>
[[nodiscard]] Real norm3(const vec3<Real>& a) {
  return std::hypot(a[0], a[1], a[2]);
}
template <class Real>
[[nodiscard]] std::string str3(const vec3<Real>& a) {
  return cat("(", a[0], ", ", a[1], ", ", a[2], ")");
}

template <std::floating_point Real>
void require_finite3(const vec3<Real>& a, std::string_view name) {
  for (const Real x : a)
    if (!std::isfinite(x)) throw invalid_input(cat(name, " = ", str3(a), " is not finite"));
}

/// The unit vector of a, or invalid_input naming it when it is zero or not finite.
template <std::floating_point Real>
[[nodiscard]] vec3<Real> unit3(const vec3<Real>& a, std::string_view name) {
  require_finite3(a, name);
  const Real n = norm3(a);
  if (!(n > Real(0))) throw invalid_input(cat(name, " = ", str3(a), " is zero"));
  return scale3(a, Real(1) / n);
}

template <std::floating_point Real>
void require_positive_length(Real r, std::string_view name) {
  if (!(r > Real(0)) || !std::isfinite(r))
    throw invalid_input(cat(name, " = ", r, " must be positive and finite"));
}

template <std::floating_point Real>
void require_sweep(Real angle) {
  if (!(angle > Real(0)) ||
      !(angle <= Real(2) * std::numbers::pi_v<Real> *
                     (Real(1) + Real(4) * std::numeric_limits<Real>::epsilon())))
    throw invalid_input(cat("angle = ", angle, " must lie in (0, 2 pi]"));
}

/// A unit vector perpendicular to the unit axis a: `ref` made perpendicular (Gram-Schmidt),
/// or, when ref is zero, the coordinate axis least aligned with a made perpendicular.
template <std::floating_point Real>
[[nodiscard]] vec3<Real> reference_direction(const vec3<Real>& a, const vec3<Real>& ref) {
  require_finite3(ref, "reference");
  vec3<Real> r = ref;
  if (norm3(r) == Real(0)) {
    const std::size_t k = std::abs(a[0]) <= std::abs(a[1]) && std::abs(a[0]) <= std::abs(a[2])
                              ? 0
                              : (std::abs(a[1]) <= std::abs(a[2]) ? 1 : 2);
    r = {0, 0, 0};
    r[k] = 1;
  }
  const vec3<Real> p = sub3(r, scale3(a, dot3(r, a)));
  const Real n = norm3(p);
  if (!(n > Real(1e-12) * norm3(r)))
    throw invalid_input(cat("reference = ", str3(ref), " is parallel to the axis"));
  return scale3(p, Real(1) / n);
}

/// The unit circle arc of sweep `angle` (A7.1): knots, (cos, sin) of each control point on
/// the radius-1 polygon (the middle points at distance 1 / cos(dtheta / 2)), and weights.
template <std::floating_point Real>
struct arc_net {
  std::vector<Real> knots;
  std::vector<Real> cos_, sin_, w;
};
template <std::floating_point Real>
[[nodiscard]] arc_net<Real> unit_arc(Real angle) {
  const Real q = std::numbers::pi_v<Real> / 2;
  const int arcs = angle <= q * Real(1.0000001)       ? 1
                   : angle <= 2 * q * Real(1.0000001) ? 2
                   : angle <= 3 * q * Real(1.0000001) ? 3
                                                      : 4;
  const Real dt = angle / Real(arcs);
  const Real wm = std::cos(dt / 2);
  arc_net<Real> a;
  a.knots = {0, 0, 0};
  for (int k = 1; k < arcs; ++k) {
    a.knots.push_back(Real(k) / Real(arcs));
    a.knots.push_back(Real(k) / Real(arcs));
  }
  a.knots.insert(a.knots.end(), {Real(1), Real(1), Real(1)});
  // cos/sin at multiples of pi/2 exactly (cos(pi/2) would be 6e-17), so a full revolution
  // puts its seam and quarter points exactly on the frame's axes.
  auto cs = [&](Real t) -> std::pair<Real, Real> {
    const Real r = t / q;
    if (r == std::round(r)) {
      const int m = static_cast<int>(std::round(r)) % 4;
      constexpr Real c[4] = {1, 0, -1, 0}, s[4] = {0, 1, 0, -1};
      return {c[m], s[m]};
    }
    return {std::cos(t), std::sin(t)};
  };
  for (int k = 0; k <= 2 * arcs; ++k) {
    const auto [c, s] = cs(dt * Real(k) / 2);
    const bool middle = k % 2 == 1;
    a.cos_.push_back(middle ? c / wm : c);
    a.sin_.push_back(middle ? s / wm : s);
    a.w.push_back(middle ? wm : Real(1));
  }
  // Exact ends for the full circle: the last point is the first.
  if (angle == 4 * q) {
    a.cos_.back() = 1;
    a.sin_.back() = 0;
  }
  return a;
}

/// Any curve form as a NURBS curve (weights 1 for the polynomial forms; ppoly via its exact
/// B-spline; bezier on [0, 1]).
template <scalar Real>
[[nodiscard]] nurbs<Real> as_nurbs(const nurbs<Real>& c) {
  return c;
}
template <scalar Real>
[[nodiscard]] nurbs<Real> as_nurbs(const bspline<Real>& c) {
  const auto cp = c.control_points();
  return nurbs<Real>(c.knots(), std::vector<Real>(cp.begin(), cp.end()),
                     std::vector<Real>(c.size(), Real(1)), c.dim());
}
template <scalar Real>
[[nodiscard]] nurbs<Real> as_nurbs(const bezier<Real>& c) {
  return as_nurbs(to_bspline(c));
}
template <scalar Real>
[[nodiscard]] nurbs<Real> as_nurbs(const ppoly<Real>& c) {
  return as_nurbs(to_bspline(c));
}

/// The curve's control points as 3-D points (a 2-D curve lies in z = 0).
template <scalar Real>
[[nodiscard]] std::vector<vec3<Real>> points3(const nurbs<Real>& c, std::string_view name) {
  const std::size_t d = c.dim();
  if (d != 2 && d != 3)
    throw invalid_input(cat(name, " has dim = ", d, "; a surface needs a 2-D or 3-D curve"));
  std::vector<vec3<Real>> out(c.size(), vec3<Real>{0, 0, 0});
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::size_t k = 0; k < d; ++k) out[i][k] = c.control_points()[i * d + k];
  return out;
}

/// A clamped copy of a homogeneous B-spline (the same curve on its domain; unclamped ends
/// get their domain ends inserted to multiplicity p and the outer knots and points dropped).
template <scalar Real>
[[nodiscard]] bspline<Real> clamped_curve(const bspline<Real>& c) {
  if (c.knots().is_clamped()) return c;
  const auto p = static_cast<std::size_t>(c.degree());
  const auto [a, b] = std::pair{c.domain().lo, c.domain().hi};
  std::vector<Real> extra;
  for (std::size_t i = c.knots().multiplicity(a); i < p; ++i) extra.push_back(a);
  for (std::size_t i = c.knots().multiplicity(b); i < p; ++i) extra.push_back(b);
  const bspline<Real> r = c.refine(extra);
  const auto& t = r.knots().vector();
  std::size_t s = 0;
  while (t[s] != a) ++s;  // t[s .. s+p-1] = a: control point s - 1 is C(a)
  std::size_t e = t.size() - 1;
  while (t[e] != b) --e;  // t[e-p+1 .. e] = b: control point e - p + 1 is C(b)
  const std::size_t first = s - 1, last = e - p + 1, d = r.dim();
  std::vector<Real> knots{a};
  knots.insert(knots.end(), t.begin() + static_cast<std::ptrdiff_t>(s),
               t.begin() + static_cast<std::ptrdiff_t>(e + 1));
  knots.push_back(b);
  const auto cp = r.control_points();
  std::vector<Real> pts(cp.begin() + static_cast<std::ptrdiff_t>(first * d),
                        cp.begin() + static_cast<std::ptrdiff_t>((last + 1) * d));
  return bspline<Real>(c.degree(), std::move(knots), std::move(pts), d);
}

/// Curves made compatible (the same degree by elevation, domain [0, 1] by an affine map of
/// the knots, the same knot vector by refinement), as homogeneous 4-D B-splines
/// (w x, w y, w z, w); 2-D curves are lifted to z = 0.
template <std::floating_point Real>
[[nodiscard]] std::vector<bspline<Real>> compatible_homogeneous(
    const std::vector<nurbs<Real>>& curves, std::string_view name) {
  std::vector<bspline<Real>> h;
  int p = 0;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const auto pts = points3(curves[k], cat(name, "[", k, "]"));
    std::vector<Real> cp;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Real w = curves[k].weights()[i];
      cp.insert(cp.end(), {w * pts[i][0], w * pts[i][1], w * pts[i][2], w});
    }
    h.push_back(clamped_curve(bspline<Real>(curves[k].knots(), std::move(cp), 4)));
    p = std::max(p, h.back().degree());
  }
  // Domain [0, 1]; knots that agree to a few ulps become one value, so that refinement does
  // not insert a knot a rounding error away from an existing one.
  std::vector<Real> all;
  for (auto& c : h) {
    if (c.degree() < p) c = c.elevate(static_cast<std::size_t>(p - c.degree()));
    const auto d = c.domain();
    std::vector<Real> t = c.knots().vector();
    for (auto& x : t) x = (x - d.lo) / (d.hi - d.lo);
    for (std::size_t i = 0; i <= static_cast<std::size_t>(p); ++i) {
      t[i] = 0;
      t[t.size() - 1 - i] = 1;
    }
    all.insert(all.end(), t.begin(), t.end());
    const auto cp = c.control_points();
    c = bspline<Real>(p, std::move(t), std::vector<Real>(cp.begin(), cp.end()), 4);
  }
  std::sort(all.begin(), all.end());
  std::vector<Real> distinct;
  for (const Real x : all)
    if (distinct.empty() || x - distinct.back() > Real(64) * std::numeric_limits<Real>::epsilon())
      distinct.push_back(x);
  auto snap = [&](Real x) {
    auto it = std::lower_bound(distinct.begin(), distinct.end(),
                               x - Real(64) * std::numeric_limits<Real>::epsilon());
    return *it;
  };
  std::vector<std::size_t> mult(distinct.size(), 0);
  for (auto& c : h) {
    std::vector<Real> t = c.knots().vector();
    for (auto& x : t) x = snap(x);
    const auto cp = c.control_points();
    c = bspline<Real>(p, t, std::vector<Real>(cp.begin(), cp.end()), 4);
    for (std::size_t i = 0; i < distinct.size(); ++i)
      mult[i] = std::max(mult[i], c.knots().multiplicity(distinct[i]));
  }
  for (auto& c : h) {
    std::vector<Real> extra;
    for (std::size_t i = 0; i < distinct.size(); ++i)
      for (std::size_t m = c.knots().multiplicity(distinct[i]); m < mult[i]; ++m)
        extra.push_back(distinct[i]);
    if (!extra.empty()) c = c.refine(std::move(extra));
  }
  return h;
}

/// A NURBS surface from a homogeneous 4-D net (rows along u).
template <std::floating_point Real>
[[nodiscard]] nurbs_surface<Real> from_homogeneous(knot_vector<Real> U, knot_vector<Real> V,
                                                   const std::vector<Real>& hom) {
  std::vector<Real> cp, w;
  for (std::size_t k = 0; k * 4 < hom.size(); ++k) {
    const Real ww = hom[k * 4 + 3];
    if (!(ww > Real(0)))
      throw invalid_input(cat("the construction gives weight ", ww, " at net point ", k / V.count(),
                              ", ", k % V.count(), " (interpolated weights must stay positive)"));
    for (int c = 0; c < 3; ++c) cp.push_back(hom[k * 4 + static_cast<std::size_t>(c)] / ww);
    w.push_back(ww);
  }
  return nurbs_surface<Real>(std::move(U), std::move(V), std::move(cp), std::move(w), 3);
}

template <std::floating_point Real>
[[nodiscard]] nurbs_surface<Real> revolve(const nurbs<Real>& profile, const vec3<Real>& origin,
                                          const vec3<Real>& axis, Real angle) {
  require_finite3(origin, "axis point");
  const vec3<Real> a = unit3(axis, "axis");
  require_sweep(angle);
  const auto pts = points3(profile, "profile");
  // The radial vector of each control point; all must lie on one side of the axis (within
  // the half-space of the farthest one), which keeps the curve (inside their convex hull)
  // from crossing it.
  std::vector<vec3<Real>> radial(pts.size());
  std::vector<vec3<Real>> foot(pts.size());
  Real far = 0, scale = 0;
  std::size_t jfar = 0;
  for (std::size_t j = 0; j < pts.size(); ++j) {
    const vec3<Real> d = sub3(pts[j], origin);
    foot[j] = add3(origin, scale3(a, dot3(d, a)));
    radial[j] = sub3(pts[j], foot[j]);
    const Real r = norm3(radial[j]);
    scale = std::max(scale, norm3(d));
    if (r > far) {
      far = r;
      jfar = j;
    }
  }
  if (!(far > Real(1e-14) * scale))
    throw invalid_input("the profile lies on the axis of revolution (radius 0 everywhere)");
  const vec3<Real> xfar = scale3(radial[jfar], Real(1) / far);
  for (std::size_t j = 0; j < pts.size(); ++j)
    if (dot3(radial[j], xfar) < -Real(1e-12) * far)
      throw invalid_input(cat("profile control_points[", j, "] = ", str3(pts[j]),
                              " lies across the axis of revolution from control_points[", jfar,
                              "]: the profile crosses the axis"));
  const arc_net<Real> arc = unit_arc(angle);
  const std::size_t nu = arc.w.size(), nv = pts.size();
  std::vector<Real> cp, w;
  cp.reserve(nu * nv * 3);
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j) {
      const Real r = norm3(radial[j]);
      vec3<Real> p = foot[j];
      if (r > Real(0)) {
        const vec3<Real> x = scale3(radial[j], Real(1) / r);
        const vec3<Real> y = cross3(a, x);
        p = add3(foot[j], add3(scale3(x, r * arc.cos_[i]), scale3(y, r * arc.sin_[i])));
      }
      if (i == 0 || (i + 1 == nu && angle == 2 * std::numbers::pi_v<Real>)) p = pts[j];
      cp.insert(cp.end(), p.begin(), p.end());
      w.push_back(arc.w[i] * profile.weights()[j]);
    }
  return nurbs_surface<Real>(knot_vector<Real>(arc.knots, 2), profile.knots(), std::move(cp),
                             std::move(w), 3);
}

template <std::floating_point Real>
[[nodiscard]] nurbs_surface<Real> extrude(const nurbs<Real>& c, const vec3<Real>& d) {
  (void)unit3(d, "direction");
  const auto pts = points3(c, "curve");
  std::vector<Real> cp, w;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const vec3<Real> q = add3(pts[i], d);
    cp.insert(cp.end(), pts[i].begin(), pts[i].end());
    cp.insert(cp.end(), q.begin(), q.end());
    w.insert(w.end(), 2, c.weights()[i]);
  }
  return nurbs_surface<Real>(c.knots(), knot_vector<Real>({0, 0, 1, 1}, 1), std::move(cp),
                             std::move(w), 3);
}

template <std::floating_point Real>
[[nodiscard]] nurbs_surface<Real> ruled(const nurbs<Real>& a, const nurbs<Real>& b) {
  const auto h = compatible_homogeneous(std::vector<nurbs<Real>>{a, b}, "curves");
  const std::size_t n = h[0].size();
  std::vector<Real> hom;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 2; ++k)
      for (std::size_t c = 0; c < 4; ++c) hom.push_back(h[k].control_points()[i * 4 + c]);
  return from_homogeneous(h[0].knots(), knot_vector<Real>({0, 0, 1, 1}, 1), hom);
}

/// The surface through compatible homogeneous curves (u along them), with the given v knots
/// and, per u-index, the interpolated column.
template <std::floating_point Real>
[[nodiscard]] nurbs_surface<Real> skin(const std::vector<nurbs<Real>>& sections, int degree_v,
                                       parameterization kind, std::vector<Real>* params) {
  const std::size_t K = sections.size();
  if (K < 2) throw invalid_input(cat("sections has ", K, " curves; skinning needs at least 2"));
  if (degree_v < 1 || static_cast<std::size_t>(degree_v) >= K)
    throw invalid_input(
        cat("degree_v = ", degree_v, " must lie in [1, ", K - 1, "] for ", K, " sections"));
  const auto h = compatible_homogeneous(sections, "sections");
  const std::size_t n = h[0].size();
  // v_k: the average over the net columns of each column's parameters (The NURBS Book eq.
  // 10.8, chord or centripetal distances between the Cartesian control points).
  std::vector<Real> v(K, Real(0)), apart(K, Real(0));
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Real> col;
    std::vector<Real> d(K, Real(0));
    Real total = 0;
    for (std::size_t k = 1; k < K; ++k) {
      vec3<Real> a, b;
      for (int c = 0; c < 3; ++c) {
        a[static_cast<std::size_t>(c)] =
            h[k - 1].control_points()[i * 4 + static_cast<std::size_t>(c)] /
            h[k - 1].control_points()[i * 4 + 3];
        b[static_cast<std::size_t>(c)] =
            h[k].control_points()[i * 4 + static_cast<std::size_t>(c)] /
            h[k].control_points()[i * 4 + 3];
      }
      const Real dist = norm3(sub3(b, a));
      apart[k] = std::max(apart[k], dist);
      d[k] = kind == parameterization::uniform       ? Real(1)
             : kind == parameterization::centripetal ? std::sqrt(dist)
                                                     : dist;
      total += d[k];
    }
    if (!(total > Real(0))) {  // a column where all sections share a point: uniform
      for (std::size_t k = 1; k < K; ++k) d[k] = 1;
      total = Real(K - 1);
    }
    Real s = 0;
    for (std::size_t k = 1; k < K; ++k) {
      s += d[k];
      v[k] += s / total / Real(n);
    }
  }
  v[K - 1] = 1;
  for (std::size_t k = 1; k < K; ++k)
    if (!(v[k] > v[k - 1]) || !(apart[k] > Real(0)))
      throw invalid_input(cat("sections[", k, "] coincides with sections[", k - 1,
                              "] (their parameters v are equal)"));
  if (params != nullptr) *params = v;
  std::vector<Real> hom(n * K * 4);
  std::vector<Real> vknots;
  std::size_t nv = 0;
  interpolation_options<Real> opt;
  opt.degree = degree_v;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Real> col;
    for (std::size_t k = 0; k < K; ++k)
      for (std::size_t c = 0; c < 4; ++c) col.push_back(h[k].control_points()[i * 4 + c]);
    const bspline<Real> s = interpolate<Real>(v, std::span<const Real>(col), 4, opt);
    if (i == 0) {
      vknots = s.knots().vector();
      nv = s.size();
      hom.resize(n * nv * 4);
    }
    for (std::size_t j = 0; j < nv; ++j)
      for (std::size_t c = 0; c < 4; ++c) hom[(i * nv + j) * 4 + c] = s.control_points()[j * 4 + c];
  }
  return from_homogeneous(h[0].knots(), knot_vector<Real>(vknots, degree_v), hom);
}

}  // namespace splinekit::detail
