// SPDX-License-Identifier: MIT
#pragma once
// The operations of the surface forms (surface.hpp) that reduce to the curves': a net read
// along u is a curve whose control points are the rows (nv * dim values each), so knot
// insertion, refinement, elevation, splitting and iso curves along u are the bspline's, on
// the net as it is stored; along v the same on the transposed net. Exact wherever the curve
// operation is. And the differential geometry of a 3-D surface from its partial derivatives
// of order <= 2: the unit normal (with the limit at a degenerate point), the fundamental
// forms and the curvatures. Not API.

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/knots.hpp>
#include <vector>

namespace splinekit::detail {

/// The nu x nv net of dim-vectors (rows along u) as its nv x nu transpose.
template <class Real>
std::vector<Real> transpose_net(std::span<const Real> cp, std::size_t nu, std::size_t nv,
                                std::size_t dim) {
  std::vector<Real> t(cp.size());
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j)
      for (std::size_t c = 0; c < dim; ++c) t[(j * nu + i) * dim + c] = cp[(i * nv + j) * dim + c];
  return t;
}

/// The knot spans [t_k, t_k+1] of a Bézier-refined knot vector that are non-empty and inside
/// the domain: the indices k (the control points k - p .. k belong to the span).
template <class Real>
std::vector<std::size_t> bezier_spans(const knot_vector<Real>& t, interval<Real> d) {
  const auto p = static_cast<std::size_t>(t.degree());
  std::vector<std::size_t> out;
  for (std::size_t k = p; k + 1 < t.size() - p; ++k)
    if (t[k] < t[k + 1] && !(t[k] < d.lo) && !(t[k + 1] > d.hi)) out.push_back(k);
  return out;
}

/// Clamped knots of t's degree on the single span [t_k, t_k+1].
template <class Real>
knot_vector<Real> single_span_knots(const knot_vector<Real>& t, std::size_t k) {
  const auto p = static_cast<std::size_t>(t.degree());
  std::vector<Real> v(p + 1, t[k]);
  v.insert(v.end(), p + 1, t[k + 1]);
  return knot_vector<Real>(std::move(v), t.degree());
}

template <class Real>
std::array<Real, 3> cross3(const Real* a, const Real* b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class Real>
Real dot3(const Real* a, const Real* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// The first and second derivatives of a 3-D surface at (u, v), read from a derivatives()
/// table of order 2 (entry (k, l) at (k * 3 + l) * 3).
template <class Real>
struct second_order_table {
  const Real* d;
  [[nodiscard]] const Real* at(std::size_t k, std::size_t l) const { return d + (k * 3 + l) * 3; }
  [[nodiscard]] const Real* su() const { return at(1, 0); }
  [[nodiscard]] const Real* sv() const { return at(0, 1); }
  [[nodiscard]] const Real* suu() const { return at(2, 0); }
  [[nodiscard]] const Real* suv() const { return at(1, 1); }
  [[nodiscard]] const Real* svv() const { return at(0, 2); }
};

/// A tangent counts as vanished when it is shorter than this times the other one (at the
/// pole of a NURBS sphere the collapsed tangent is rounding noise, ~1e-16 of the other).
template <class Real>
constexpr Real degenerate_ratio() {
  return Real(1024) * std::numeric_limits<Real>::epsilon();
}

/// The unit normal Su x Sv / |Su x Sv|. Where one tangent vanishes (a pole, a collapsed
/// edge) the limit from inside the domain: Su(u, v + h) ~ h Suv gives Suv x Sv (times the
/// sign of h: -1 at the top of the v domain), likewise Su x Suv where Sv vanishes.
/// @throws numerical_error  both tangents vanish, the tangents are parallel, or the limit
///         vanishes too — naming (u, v).
/// `size_u`, `size_v`: the size of the terms whose sum is Su (Sv), |P|max p / (span width):
/// a tangent also counts as vanished below 1024 eps times that (its rounding noise, which
/// dominates far from the origin).
template <class Real>
std::array<Real, 3> surface_normal(second_order_table<Real> t, const Real& u, const Real& v,
                                   bool u_at_hi, bool v_at_hi, const Real& size_u,
                                   const Real& size_v) {
  using std::sqrt;
  const Real lu = sqrt(dot3(t.su(), t.su()));
  const Real lv = sqrt(dot3(t.sv(), t.sv()));
  const Real r = degenerate_ratio<Real>();
  std::array<Real, 3> n{};
  Real scale;
  if (lu <= r * (lv + size_u) && lv > r * size_v) {
    n = cross3(t.suv(), t.sv());
    if (v_at_hi) n = {-n[0], -n[1], -n[2]};
    scale = sqrt(dot3(t.suv(), t.suv())) * lv;
  } else if (lv <= r * (lu + size_v) && lu > r * size_u) {
    n = cross3(t.su(), t.suv());
    if (u_at_hi) n = {-n[0], -n[1], -n[2]};
    scale = lu * sqrt(dot3(t.suv(), t.suv()));
  } else {
    n = cross3(t.su(), t.sv());
    scale = lu * lv;
  }
  const Real len = sqrt(dot3(n.data(), n.data()));
  if (!(len > r * scale) || !(len > Real(0)))
    throw numerical_error(cat("the normal at (u, v) = (", u, ", ", v,
                              ") is undefined: the tangents Su and Sv are parallel or vanish "
                              "and the limit from the second derivatives vanishes too"));
  for (auto& c : n) c /= len;
  return n;
}

/// E, F, G, L, M, N and the unit normal at a regular point.
/// @throws numerical_error  at a degenerate point (EG - F^2 ~ 0), naming (u, v)
template <class Real>
struct forms_at {
  Real E, F, G, L, M, N;
  std::array<Real, 3> normal;
};
/// (size_u, size_v as for surface_normal: a tangent below its noise counts as vanished.)
template <class Real>
forms_at<Real> fundamental_forms_at(second_order_table<Real> t, const Real& u, const Real& v,
                                    const Real& size_u, const Real& size_v) {
  using std::sqrt;
  forms_at<Real> f{};
  f.E = dot3(t.su(), t.su());
  f.F = dot3(t.su(), t.sv());
  f.G = dot3(t.sv(), t.sv());
  const auto m = cross3(t.su(), t.sv());
  const Real len = sqrt(dot3(m.data(), m.data()));
  const Real lu = sqrt(f.E), lv = sqrt(f.G), r = degenerate_ratio<Real>();
  if (!(len > r * lu * lv) || !(len > Real(0)) || lu <= r * (lv + size_u) ||
      lv <= r * (lu + size_v))
    throw numerical_error(cat("the surface is degenerate at (u, v) = (", u, ", ", v,
                              "): Su x Sv = 0, so its fundamental forms and curvatures are "
                              "undefined there"));
  for (std::size_t c = 0; c < 3; ++c) f.normal[c] = m[c] / len;
  f.L = dot3(t.suu(), f.normal.data());
  f.M = dot3(t.suv(), f.normal.data());
  f.N = dot3(t.svv(), f.normal.data());
  return f;
}

/// Gaussian, mean and principal curvatures and the principal directions from the forms.
/// Signs: with the normal Su x Sv, a curvature is positive where the surface bends towards
/// the normal. k1 >= k2; d1, d2 unit tangents with d2 = normal x d1; at an umbilic (k1 = k2
/// up to rounding) every tangent is principal and d1 is Su's direction.
/// The shape operator is taken in the orthonormal tangent frame e1 = Su / |Su|, e2 = n x e1,
/// where it is the symmetric [[l, m], [m, n]]: its eigenvalues H +- hypot((l - n) / 2, m) are
/// well conditioned even at an umbilic (the textbook H +- sqrt(H^2 - K) loses half the digits
/// there).
template <class Real>
void curvatures_from(const forms_at<Real>& f, second_order_table<Real> t, Real& K, Real& H,
                     Real& k1, Real& k2, std::array<Real, 3>& d1, std::array<Real, 3>& d2) {
  using std::abs;
  using std::hypot;
  using std::sqrt;
  const Real det = f.E * f.G - f.F * f.F;
  const Real sd = sqrt(det);
  // e1 = (1 / sqrt(E), 0) and e2 = (-F / E, 1) sqrt(E / det) in (du, dv) coordinates
  const Real l = f.L / f.E;
  const Real m = (f.M - f.F * f.L / f.E) / sd;
  const Real n = (f.N - Real(2) * f.F / f.E * f.M + f.F * f.F / (f.E * f.E) * f.L) * f.E / det;
  K = (f.L * f.N - f.M * f.M) / det;
  H = (l + n) / Real(2);
  const Real root = hypot((l - n) / Real(2), m);
  k1 = H + root;
  k2 = H - root;
  // the eigenvector of k1: (m, k1 - l) or (k1 - n, m), whichever is longer
  const Real x1 = m, y1 = k1 - l, x2 = k1 - n, y2 = m;
  const bool first = hypot(x1, y1) >= hypot(x2, y2);
  Real x = first ? x1 : x2, y = first ? y1 : y2;
  const Real len = hypot(x, y);
  if (!(root > Real(64) * std::numeric_limits<Real>::epsilon() * (abs(k1) + abs(k2))) ||
      !(len > Real(0))) {
    x = Real(1);  // umbilic: any direction is principal
    y = Real(0);
  } else {
    x /= len;
    y /= len;
  }
  const Real lu = sqrt(f.E);
  std::array<Real, 3> e1{}, e2{};
  for (std::size_t c = 0; c < 3; ++c) e1[c] = t.su()[c] / lu;
  e2 = cross3(f.normal.data(), e1.data());
  for (std::size_t c = 0; c < 3; ++c) d1[c] = x * e1[c] + y * e2[c];
  d2 = cross3(f.normal.data(), d1.data());
}

}  // namespace splinekit::detail
