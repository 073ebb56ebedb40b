// SPDX-License-Identifier: MIT
#pragma once
// The algorithms behind curve_edit.hpp: reversal, sub-curves, joins, transforms, extension,
// continuity queries and degree reduction. Only + - * / wherever the operation is exact, so
// splinekit::rational reproduces them exactly; sqrt only in the floating-point reports.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>
#include <string>
#include <type_traits>
#include <vector>

namespace splinekit::detail {

/// "(x, y, ...)" for messages.
template <scalar Real>
[[nodiscard]] std::string point_text(std::span<const Real> p) {
  std::string s = "(";
  for (std::size_t i = 0; i < p.size(); ++i) s += cat(i == 0 ? "" : ", ", p[i]);
  return s + ")";
}

/// lo + hi - t, with the domain's ends mapped onto each other exactly (in floating point the
/// sum rounds for other values; exact for exact Real and for dyadic knots of a moderate range).
template <scalar Real>
[[nodiscard]] Real mirror(const Real& t, const Real& lo, const Real& hi) {
  if (t == lo) return hi;
  if (t == hi) return lo;
  return (lo + hi) - t;
}

/// Point i of a flat array reversed: out[j] = in[n - 1 - j], dim values each.
template <scalar Real>
[[nodiscard]] std::vector<Real> reversed_points(std::span<const Real> cp, std::size_t dim) {
  const std::size_t n = cp.size() / dim;
  std::vector<Real> out(cp.size());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < dim; ++c) out[i * dim + c] = cp[(n - 1 - i) * dim + c];
  return out;
}

template <scalar Real>
[[nodiscard]] bspline<Real> reverse_bspline(const bspline<Real>& s) {
  const auto tv = s.knots().values();
  const auto d = s.domain();
  std::vector<Real> t(tv.size());
  for (std::size_t i = 0; i < tv.size(); ++i) t[i] = mirror(tv[tv.size() - 1 - i], d.lo, d.hi);
  return bspline<Real>(s.degree(), std::move(t), reversed_points(s.control_points(), s.dim()),
                       s.dim());
}

/// The curve run backwards on [-hi, -lo], s_neg(-u) = s(u): exact in floating point too.
template <scalar Real>
[[nodiscard]] bspline<Real> negated(const bspline<Real>& s) {
  const auto tv = s.knots().values();
  std::vector<Real> t(tv.size());
  for (std::size_t i = 0; i < tv.size(); ++i) t[i] = -tv[tv.size() - 1 - i];
  return bspline<Real>(s.degree(), std::move(t), reversed_points(s.control_points(), s.dim()),
                       s.dim());
}

/// p(h - s) for the ascending coefficients a_0..a_{n-1} of one dim-valued segment (an exact
/// Taylor shift with binomials: sum_j a_j sum_i C(j, i) h^(j-i) (-s)^i).
template <scalar Real>
void reflect_segment(std::span<const Real> a, std::size_t order, std::size_t dim, const Real& h,
                     std::span<Real> out) {
  std::fill(out.begin(), out.end(), Real(0));
  std::vector<Real> hp(order, Real(1));  // h^k
  for (std::size_t k = 1; k < order; ++k) hp[k] = hp[k - 1] * h;
  for (std::size_t j = 0; j < order; ++j) {
    Real binom(1);  // C(j, i), updated exactly
    for (std::size_t i = 0; i <= j; ++i) {
      if (i > 0) binom = binom * from_int<Real>(j + 1 - i) / from_int<Real>(i);
      const Real f = (i % 2 == 0 ? binom : -binom) * hp[j - i];
      for (std::size_t c = 0; c < dim; ++c) out[i * dim + c] += f * a[j * dim + c];
    }
  }
}

template <scalar Real>
[[nodiscard]] ppoly<Real> reverse_ppoly(const ppoly<Real>& s) {
  const auto x = s.breakpoints();
  const auto cf = s.coefficients();
  const std::size_t n = s.segments(), ord = s.order(), dim = s.dim(), block = ord * dim;
  const Real lo = x.front(), hi = x.back();
  std::vector<Real> nx(x.size()), nc(cf.size());
  for (std::size_t i = 0; i < x.size(); ++i) nx[i] = mirror(x[x.size() - 1 - i], lo, hi);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t src = n - 1 - k;
    reflect_segment<Real>(cf.subspan(src * block, block), ord, dim, x[src + 1] - x[src],
                          std::span<Real>(nc).subspan(k * block, block));
  }
  return ppoly<Real>(nx, nc, ord, dim);
}

/// The parameter interval [a, b] checked against the domain.
template <scalar Real>
void check_subrange(const Real& a, const Real& b, const interval<Real>& d) {
  if (!(d.lo <= a && a <= d.hi))
    throw invalid_input(
        cat("subcurve start a = ", a, " is outside the domain [", d.lo, ", ", d.hi, "]"));
  if (!(d.lo <= b && b <= d.hi))
    throw invalid_input(
        cat("subcurve end b = ", b, " is outside the domain [", d.lo, ", ", d.hi, "]"));
  if (!(a < b)) throw invalid_input(cat("subcurve needs a < b, got a = ", a, ", b = ", b));
}

/// The B-spline on [a, b], clamped at both ends: a and b raised to multiplicity >= p by knot
/// insertion (exact), then the control points and knots of [a, b] kept.
template <scalar Real>
[[nodiscard]] bspline<Real> subcurve_bspline(const bspline<Real>& s, const Real& a, const Real& b) {
  check_subrange(a, b, s.domain());
  const auto p = static_cast<std::size_t>(s.degree());
  std::vector<Real> extra;
  for (const Real& u : {a, b})
    for (std::size_t i = s.knots().multiplicity(u); i < p; ++i) extra.push_back(u);
  const bspline<Real> r = extra.empty() ? s : s.refine(std::move(extra));
  const auto tv = r.knots().values();
  const auto first = [&](const Real& u) {
    return static_cast<std::size_t>(std::lower_bound(tv.begin(), tv.end(), u) - tv.begin());
  };
  const std::size_t fa = first(a), la = fa + r.knots().multiplicity(a) - 1, fb = first(b);
  const std::size_t c0 = la - p, c1 = fb;  // control points [c0, c1)
  std::vector<Real> t(tv.begin() + static_cast<std::ptrdiff_t>(c0),
                      tv.begin() + static_cast<std::ptrdiff_t>(fb + p + 1));
  for (std::size_t i = 0; i <= p; ++i) {
    t[i] = a;  // the entry before a run of exactly p copies does not act on [a, b]
    t[t.size() - 1 - i] = b;
  }
  const auto cp = r.control_points();
  const std::size_t dim = r.dim();
  std::vector<Real> q(cp.begin() + static_cast<std::ptrdiff_t>(c0 * dim),
                      cp.begin() + static_cast<std::ptrdiff_t>(c1 * dim));
  return bspline<Real>(s.degree(), std::move(t), std::move(q), dim);
}

template <scalar Real>
[[nodiscard]] bezier<Real> subcurve_bezier(const bezier<Real>& s, const Real& a, const Real& b) {
  check_subrange(a, b, s.domain());
  bezier<Real> r = s;
  if (a > Real(0)) r = r.split(a).second;
  const Real t = (b - a) / (Real(1) - a);
  if (t < Real(1)) r = r.split(t).first;
  return r;
}

template <scalar Real>
[[nodiscard]] ppoly<Real> subcurve_ppoly(const ppoly<Real>& s, const Real& a, const Real& b) {
  check_subrange(a, b, s.domain());
  ppoly<Real> r = s;
  if (a > r.domain().lo) r = r.split(a).second;
  if (b < r.domain().hi) r = r.split(b).first;
  return r;
}

// ---- affine and projective maps -------------------------------------------------------------

/// rows: r rows of d + 1 entries (affine, r = output dimension) or d + 1 rows of d + 1 with the
/// last row (0, ..., 0, 1) (an affine map written projectively).
template <scalar Real>
[[nodiscard]] std::size_t check_matrix(const std::vector<std::vector<Real>>& rows, std::size_t d,
                                       bool projective_ok) {
  if (rows.empty()) throw invalid_input("transform matrix has no rows");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() != d + 1)
      throw invalid_input(cat("transform matrix row ", i, " has ", rows[i].size(),
                              " entries; a curve in ", d, "-D needs ", d + 1));
    for (std::size_t j = 0; j < rows[i].size(); ++j)
      if (!is_finite(rows[i][j]))
        throw invalid_input(
            cat("transform matrix[", i, "][", j, "] = ", rows[i][j], " is not finite"));
  }
  if (rows.size() == d + 1) {
    bool affine = rows[d][d] == Real(1);
    for (std::size_t j = 0; j < d; ++j) affine = affine && rows[d][j] == Real(0);
    if (affine) return d;  // drop the (0, ..., 0, 1) row
    if (!projective_ok)
      throw invalid_input(cat("transform: the last row of a ", d + 1, "x", d + 1,
                              " matrix must be (0, ..., 0, 1) unless the curve is a nurbs "
                              "(a projective map makes a polynomial curve rational)"));
    return d + 1;
  }
  return rows.size();
}

/// out = A x + t for one point (the first r rows).
template <scalar Real>
void affine_point(const std::vector<std::vector<Real>>& m, std::size_t r, std::span<const Real> x,
                  std::span<Real> out, bool translate) {
  const std::size_t d = x.size();
  for (std::size_t i = 0; i < r; ++i) {
    Real v = translate ? m[i][d] : Real(0);
    for (std::size_t j = 0; j < d; ++j) v += m[i][j] * x[j];
    out[i] = v;
  }
}

template <scalar Real>
[[nodiscard]] std::vector<Real> affine_points(const std::vector<std::vector<Real>>& m,
                                              std::size_t r, std::span<const Real> cp,
                                              std::size_t d) {
  const std::size_t n = cp.size() / d;
  std::vector<Real> out(n * r);
  for (std::size_t k = 0; k < n; ++k)
    affine_point<Real>(m, r, cp.subspan(k * d, d), std::span<Real>(out).subspan(k * r, r), true);
  return out;
}

template <scalar Real>
[[nodiscard]] ppoly<Real> transform_ppoly(const ppoly<Real>& s,
                                          const std::vector<std::vector<Real>>& m) {
  const std::size_t d = s.dim(), r = check_matrix(m, d, false), ord = s.order();
  const auto cf = s.coefficients();
  std::vector<Real> out(s.segments() * ord * r);
  for (std::size_t k = 0; k < s.segments(); ++k)
    for (std::size_t j = 0; j < ord; ++j)  // only the constant term is translated
      affine_point<Real>(m, r, cf.subspan((k * ord + j) * d, d),
                         std::span<Real>(out).subspan((k * ord + j) * r, r), j == 0);
  const auto x = s.breakpoints();
  return ppoly<Real>(std::vector<Real>(x.begin(), x.end()), out, ord, r);
}

template <scalar Real>
[[nodiscard]] nurbs<Real> transform_nurbs(const nurbs<Real>& s,
                                          const std::vector<std::vector<Real>>& m) {
  const std::size_t d = s.dim(), r = check_matrix(m, d, true);
  if (r != d + 1 || m.size() != d + 1)
    return nurbs<Real>(s.knots(), affine_points<Real>(m, r, s.control_points(), d),
                       std::vector<Real>(s.weights().begin(), s.weights().end()), r);
  // projective: the homogeneous points (w x, w) times the matrix; the new weights are the last
  // coordinates and must stay positive.
  const auto h = s.homogeneous().control_points();
  const std::size_t n = s.size();
  std::vector<Real> out(n * (d + 1));
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i <= d; ++i) {
      Real v(0);
      for (std::size_t j = 0; j <= d; ++j) v += m[i][j] * h[k * (d + 1) + j];
      out[k * (d + 1) + i] = v;
    }
    if (!(out[k * (d + 1) + d] > Real(0)))
      throw invalid_input(cat("transform: the projective map gives weights[", k,
                              "] = ", out[k * (d + 1) + d],
                              ", not positive (the map sends that control point to or beyond "
                              "infinity)"));
  }
  return nurbs<Real>(bspline<Real>(s.knots(), std::move(out), d + 1));
}

// ---- joins ------------------------------------------------------------------------------------

template <scalar Real>
[[nodiscard]] Real dot(std::span<const Real> a, std::span<const Real> b) {
  Real s(0);
  for (std::size_t c = 0; c < a.size(); ++c) s += a[c] * b[c];
  return s;
}

/// Largest coordinate change |a - b|_inf (exact for exact Real).
template <scalar Real>
[[nodiscard]] Real max_change(std::span<const Real> a, std::span<const Real> b) {
  Real m(0);
  for (std::size_t c = 0; c < a.size(); ++c) m = std::max(m, abs_value(a[c] - b[c]));
  return m;
}

/// A clamped copy whose knots run from `start` (shifted, and scaled by `scale` about its
/// start). Exact for exact Real.
template <scalar Real>
[[nodiscard]] bspline<Real> shifted(const bspline<Real>& s, const Real& start, const Real& scale) {
  const auto tv = s.knots().values();
  const Real lo = s.domain().lo;
  std::vector<Real> t(tv.size());
  for (std::size_t i = 0; i < tv.size(); ++i) {
    t[i] = tv[i] == lo ? start : start + (tv[i] - lo) * scale;
    if (i > 0 && tv[i] > tv[i - 1] && !(t[i] > t[i - 1]))
      throw invalid_input(cat("join: the knot span [", tv[i - 1], ", ", tv[i],
                              "] vanishes when moved to start at u = ", start, " (scale ", scale,
                              "): rescale the curves' parameters first"));
  }
  const auto cp = s.control_points();
  return bspline<Real>(s.degree(), std::move(t), std::vector<Real>(cp.begin(), cp.end()), s.dim());
}

/// a then b (both clamped, same degree, b's first control point equal to a's last, b's knots
/// starting where a's end): one B-spline with the joint at multiplicity p.
template <scalar Real>
[[nodiscard]] bspline<Real> concatenate(const bspline<Real>& a, const bspline<Real>& b) {
  const auto p = static_cast<std::size_t>(a.degree());
  const std::size_t dim = a.dim();
  const auto ta = a.knots().values(), tb = b.knots().values();
  std::vector<Real> t(ta.begin(), ta.end() - static_cast<std::ptrdiff_t>(p + 1));
  for (std::size_t i = 0; i < p; ++i) t.push_back(a.domain().hi);
  t.insert(t.end(), tb.begin() + static_cast<std::ptrdiff_t>(p + 1), tb.end());
  const auto ca = a.control_points(), cb = b.control_points();
  std::vector<Real> cp(ca.begin(), ca.end());
  cp.insert(cp.end(), cb.begin() + static_cast<std::ptrdiff_t>(dim), cb.end());
  return bspline<Real>(static_cast<int>(p), std::move(t), std::move(cp), dim);
}

/// How many derivatives a continuity asks to match: C0 0, G1 and C1 1, C2 2.
[[nodiscard]] inline std::size_t order_of(continuity c) {
  return c == continuity::c0 ? 0 : c == continuity::c2 ? 2 : 1;
}

/// A clamped B-spline with at least `count` control points (knots inserted in the middle of its
/// first span: the curve does not change).
template <scalar Real>
[[nodiscard]] bspline<Real> with_points(bspline<Real> s, std::size_t count) {
  while (s.size() < count) {
    const auto bp = s.breakpoints();
    s = s.insert_knot((bp[0] + bp[1]) / Real(2));
  }
  return s;
}

/// The control point P_1 of a clamped curve whose start derivative is D (the joint: P_0).
template <scalar Real>
void set_first_derivative(std::vector<Real>& cp, std::span<const Real> knots, std::size_t p,
                          std::size_t dim, std::span<const Real> d1) {
  const Real f = (knots[p + 1] - knots[1]) / from_int<Real>(p);
  for (std::size_t c = 0; c < dim; ++c) cp[dim + c] = cp[c] + f * d1[c];
}

/// P_2 of a clamped curve (P_0, P_1 fixed) whose start second derivative is D2:
/// C''(t_p) = p (p - 1) / (t_{p+1} - t_2) [(P_2 - P_1) / (t_{p+2} - t_2) - (P_1 - P_0) /
/// (t_{p+1} - t_1)] (The NURBS Book, eq. 3.9 applied twice).
template <scalar Real>
void set_second_derivative(std::vector<Real>& cp, std::span<const Real> t, std::size_t p,
                           std::size_t dim, std::span<const Real> d2) {
  const Real pp = from_int<Real>(p * (p - 1));
  for (std::size_t c = 0; c < dim; ++c)
    cp[2 * dim + c] = cp[dim + c] + (t[p + 2] - t[2]) * (d2[c] * (t[p + 1] - t[2]) / pp +
                                                         (cp[dim + c] - cp[c]) / (t[p + 1] - t[1]));
}

/// Lowers the multiplicity of the joint u by up to `times` where the curve allows it within
/// rounding (the representation then shows the continuity reached; the curve stays).
template <scalar Real>
[[nodiscard]] bspline<Real> simplify_joint(const bspline<Real>& s, const Real& u,
                                           std::size_t times) {
  if (times == 0) return s;
  Real tol(0);
  if constexpr (std::floating_point<Real>) {
    Real size(0);
    for (const Real& v : s.control_points()) size = std::max(size, std::fabs(v));
    tol = Real(64) * std::numeric_limits<Real>::epsilon() * size;
  }
  return s.remove_knot(u, std::min(times, s.knots().multiplicity(u)), tol).curve;
}

template <scalar Real>
[[nodiscard]] join_result<bspline<Real>, Real> join_bspline(bspline<Real> a, bspline<Real> b,
                                                            continuity c, const Real& tolerance) {
  if (a.dim() != b.dim())
    throw invalid_input(cat("join: a is ", a.dim(), "-D, b is ", b.dim(), "-D"));
  if (!(tolerance >= Real(0)) || !is_finite(tolerance))
    throw invalid_input(cat("join: tolerance = ", tolerance, " must be finite and >= 0"));
  const std::size_t k = order_of(c), dim = a.dim();
  a = subcurve_bspline(a, a.domain().lo, a.domain().hi);  // clamped ends
  b = subcurve_bspline(b, b.domain().lo, b.domain().hi);
  if (a.degree() < b.degree()) a = a.elevate(static_cast<std::size_t>(b.degree() - a.degree()));
  if (b.degree() < a.degree()) b = b.elevate(static_cast<std::size_t>(a.degree() - b.degree()));
  const auto p = static_cast<std::size_t>(a.degree());
  if (p < k)
    throw invalid_input(cat("join: continuity ", continuity_name(c), " needs degree >= ", k,
                            ", the curves have degree ", p));
  const auto ca = a.control_points();
  const auto end_a = ca.subspan(ca.size() - dim, dim);
  const Real gap = max_change(end_a, b.control_points().first(dim));
  if (gap > tolerance)
    throw invalid_input(cat("join: the ends do not meet: a ends at ", point_text(end_a),
                            ", b starts at ", point_text(b.control_points().first(dim)),
                            " (largest coordinate gap ", gap, " > tolerance = ", tolerance, ")"));
  join_result<bspline<Real>, Real> out{a, gap, Real(0), Real(1)};
  if (k > 0) b = with_points(b, 2 * (k + 1));  // keep b's far end and its derivatives
  const Real joint = a.domain().hi;
  const std::vector<Real> d1 = a.derivative(joint, 1);
  if (k > 0 && std::all_of(d1.begin(), d1.end(), [](const Real& v) { return v == Real(0); }))
    throw invalid_input(cat("join: a's end tangent is zero at u = ", joint,
                            ": no direction to continue (", continuity_name(c), ")"));
  const Real dd = dot<Real>(d1, d1);
  if (c == continuity::c1) {  // parallel tangents: reparameterize b instead of moving it
    const std::vector<Real> db = b.derivative(b.domain().lo, 1);
    const Real mu = dot<Real>(db, d1) / dd;
    Real off(0), size(0);
    for (std::size_t i = 0; i < dim; ++i) {
      off = std::max(off, abs_value(db[i] - mu * d1[i]));
      size = std::max(size, abs_value(db[i]));
    }
    Real slack(0);
    if constexpr (std::floating_point<Real>)
      slack = Real(1e-9) * size;  // rounding in both curves' derivatives
    if (mu > Real(0) && off <= slack) out.scale = mu;
  }
  try {
    b = shifted(b, joint, out.scale);
  } catch (const invalid_input&) {
    if (out.scale == Real(1)) throw;
    out.scale = Real(1);  // the scaled spans do not fit next to the joint: move P_1 instead
    b = shifted(b, joint, out.scale);
  }
  std::vector<Real> cp(b.control_points().begin(), b.control_points().end());
  const std::vector<Real> before = cp;
  std::copy(end_a.begin(), end_a.end(), cp.begin());  // C0: b starts where a ends
  const auto t = b.knots().values();
  if (c == continuity::g1) {  // P_1 onto a's tangent line (orthogonal projection)
    std::vector<Real> v(dim);
    for (std::size_t i = 0; i < dim; ++i) v[i] = cp[dim + i] - cp[i];
    const Real lambda = dot<Real>(v, d1) / dd;
    if (!(lambda > Real(0)))
      throw invalid_input(
          cat("join: b's start tangent points against a's end tangent (angle >= "
              "90 degrees at u = ",
              joint, "): reverse b or join with c0"));
    for (std::size_t i = 0; i < dim; ++i) cp[dim + i] = cp[i] + lambda * d1[i];
  } else if (k >= 1) {
    set_first_derivative<Real>(cp, t, p, dim, d1);
  }
  if (k >= 2) set_second_derivative<Real>(cp, t, p, dim, a.derivative(joint, 2));
  for (std::size_t i = 1; i <= k; ++i)
    out.moved =
        std::max(out.moved, max_change<Real>(std::span<const Real>(cp).subspan(i * dim, dim),
                                             std::span<const Real>(before).subspan(i * dim, dim)));
  const bspline<Real> bb(b.knots(), std::move(cp), dim);
  out.curve =
      c == continuity::g1 ? concatenate(a, bb) : simplify_joint(concatenate(a, bb), joint, k);
  return out;
}

template <scalar Real>
[[nodiscard]] join_result<nurbs<Real>, Real> join_nurbs(const nurbs<Real>& a, const nurbs<Real>& b,
                                                        continuity c, const Real& tolerance) {
  if (c != continuity::c0)
    throw invalid_input(cat("join: continuity ", continuity_name(c),
                            " of nurbs curves is not supported (only c0); join their B-spline "
                            "forms or the homogeneous curves"));
  if (a.dim() != b.dim())
    throw invalid_input(cat("join: a is ", a.dim(), "-D, b is ", b.dim(), "-D"));
  const auto ha = subcurve_bspline(a.homogeneous(), a.domain().lo, a.domain().hi);
  auto hb = subcurve_bspline(b.homogeneous(), b.domain().lo, b.domain().hi);
  const nurbs<Real> na(ha), nb0(hb);
  const std::size_t dim = a.dim();
  const auto ea = na.control_points().subspan(na.control_points().size() - dim, dim);
  const Real gap = max_change(ea, nb0.control_points().first(dim));
  if (gap > tolerance)
    throw invalid_input(cat("join: the ends do not meet: a ends at ", point_text(ea),
                            ", b starts at ", point_text(nb0.control_points().first(dim)),
                            " (largest coordinate gap ", gap, " > tolerance = ", tolerance, ")"));
  // scale b's weights so that its first weight is a's last (the same curve), then join the
  // homogeneous curves.
  const Real f = na.weights().back() / nb0.weights().front();
  std::vector<Real> h(hb.control_points().begin(), hb.control_points().end());
  for (auto& v : h) v *= f;
  const auto hae = ha.control_points().subspan(ha.control_points().size() - dim - 1, dim + 1);
  std::copy(hae.begin(), hae.end(), h.begin());
  const bspline<Real> hb2 =
      shifted(bspline<Real>(hb.knots(), std::move(h), dim + 1), ha.domain().hi, Real(1));
  auto ha2 = ha, hb3 = hb2;
  if (ha2.degree() < hb3.degree())
    ha2 = ha2.elevate(static_cast<std::size_t>(hb3.degree() - ha2.degree()));
  if (hb3.degree() < ha2.degree())
    hb3 = hb3.elevate(static_cast<std::size_t>(ha2.degree() - hb3.degree()));
  return {nurbs<Real>(concatenate(ha2, hb3)), gap, Real(0), Real(1)};
}

// ---- extension ---------------------------------------------------------------------------------

template <scalar Real>
[[nodiscard]] bspline<Real> extend_end(bspline<Real> s, std::span<const Real> q, continuity c) {
  const std::size_t dim = s.dim(), k = order_of(c);
  if (q.size() != dim)
    throw invalid_input(cat("extend: the point has ", q.size(), " coordinates, the curve ", dim));
  require_finite(q, "point");
  if (c == continuity::g1) c = continuity::c1;
  s = subcurve_bspline(s, s.domain().lo, s.domain().hi);
  if (static_cast<std::size_t>(s.degree()) < k + 1)
    s = s.elevate(k + 1 - static_cast<std::size_t>(s.degree()));
  const auto p = static_cast<std::size_t>(s.degree());
  const auto d = s.domain();
  const Real hi = d.hi;
  const std::vector<Real> e = s(hi), d1 = s.derivative(hi, 1), d2 = s.derivative(hi, 2);
  std::vector<Real> gap(dim);
  for (std::size_t i = 0; i < dim; ++i) gap[i] = q[i] - e[i];
  const Real dd = dot<Real>(d1, d1);
  // The new span's length: |q - end| / |C'(end)|, the parameter speed at the end continued
  // (exact types: the projection (q - end).C' / |C'|^2); the mean span length without a speed.
  Real h(0);
  if (dd > Real(0)) {
    if constexpr (std::floating_point<Real>)
      h = std::sqrt(dot<Real>(gap, gap) / dd);
    else
      h = abs_value(dot<Real>(gap, d1)) / dd;
  }
  if (!(h > Real(0)) || !is_finite(hi + h))
    h = (d.hi - d.lo) / from_int<Real>(s.breakpoints().size() - 1);
  if constexpr (std::floating_point<Real>) {
    h = (hi + h) - hi;  // the span as the knots will hold it
    if (!(h > Real(0)))
      throw invalid_input(cat("extend: the new span vanishes next to u = ", hi,
                              " (its length is below the knot's rounding)"));
  }
  std::vector<Real> b((p + 1) * dim);
  for (std::size_t i = 0; i < dim; ++i) {
    b[i] = e[i];
    b[p * dim + i] = q[i];
    if (k >= 1) b[dim + i] = e[i] + h * d1[i] / from_int<Real>(p);
    if (k >= 2)
      b[2 * dim + i] = Real(2) * b[dim + i] - e[i] + h * h * d2[i] / from_int<Real>(p * (p - 1));
    for (std::size_t j = k + 1; j < p; ++j)  // the free points on the segment to q
      b[j * dim + i] =
          b[k * dim + i] + (q[i] - b[k * dim + i]) * from_int<Real>(j - k) / from_int<Real>(p - k);
  }
  std::vector<Real> t(p + 1, hi);
  t.insert(t.end(), p + 1, hi + h);
  const bspline<Real> seg(static_cast<int>(p), std::move(t), std::move(b), dim);
  return simplify_joint(concatenate(s, seg), hi, k);
}

// ---- continuity -------------------------------------------------------------------------------

/// A polynomial or rational Bézier piece as a curve on its range (clamped nurbs), so that its
/// derivatives at range.hi are the left limits of the form's.
template <scalar Real>
[[nodiscard]] nurbs<Real> piece_curve(const splinekit::bezier_piece<Real>& piece) {
  const std::size_t n = piece.size();
  std::vector<Real> t(n, piece.range.lo);
  t.insert(t.end(), n, piece.range.hi);
  std::vector<Real> w = piece.weights.empty() ? std::vector<Real>(n, Real(1)) : piece.weights;
  return nurbs<Real>(piece.degree(), std::move(t), piece.control_points, std::move(w), piece.dim);
}

template <std::floating_point Real>
[[nodiscard]] Real inf_norm(std::span<const Real> v) {
  Real m(0);
  for (const Real& x : v) m = std::max(m, std::fabs(x));
  return m;
}

template <std::floating_point Real>
[[nodiscard]] std::vector<knot_continuity<Real>> continuity_pieces(
    const std::vector<splinekit::bezier_piece<Real>>& pieces, int degree, const Real& tolerance) {
  if (!(tolerance >= Real(0)) || !std::isfinite(tolerance))
    throw invalid_input(cat("continuity: tolerance = ", tolerance, " must be finite and >= 0"));
  std::vector<knot_continuity<Real>> out;
  if (pieces.size() < 2) return out;
  const std::size_t dim = pieces.front().dim;
  Real size(0);
  for (const auto& pc : pieces)
    for (const auto& v : pc.control_points) size = std::max(size, std::fabs(v));
  const Real len = pieces.back().range.hi - pieces.front().range.lo;
  const auto p = static_cast<std::size_t>(degree);
  std::vector<Real> l((p + 1) * dim), r((p + 1) * dim), diff(dim);
  for (std::size_t i = 0; i + 1 < pieces.size(); ++i) {
    const Real u = pieces[i].range.hi;
    piece_curve(pieces[i]).derivatives(u, static_cast<int>(p), l);
    piece_curve(pieces[i + 1]).derivatives(pieces[i + 1].range.lo, static_cast<int>(p), r);
    const auto same = [&](std::span<const Real> a, std::span<const Real> b, const Real& floor) {
      for (std::size_t c = 0; c < a.size(); ++c) diff[c] = a[c] - b[c];
      const Real scale = std::max({inf_norm(a), inf_norm(b), floor});
      return inf_norm<Real>(diff) <= tolerance * scale;
    };
    int ck = -1;
    Real floor = size;
    for (std::size_t j = 0; j <= p; ++j, floor /= len) {
      if (!same(std::span<const Real>(l).subspan(j * dim, dim),
                std::span<const Real>(r).subspan(j * dim, dim), floor))
        break;
      ck = static_cast<int>(j);
    }
    int gk = ck;
    if (ck == 0 && p >= 1) {  // G1, G2 from unit tangents and curvature vectors
      const auto geometric = [&](std::span<const Real> d, std::vector<Real>& tan,
                                 std::vector<Real>& kv) {
        const Real sp = std::sqrt(dot<Real>(d.subspan(dim, dim), d.subspan(dim, dim)));
        if (!(sp > Real(0))) return false;
        tan.resize(dim);
        kv.assign(dim, Real(0));
        for (std::size_t c = 0; c < dim; ++c) tan[c] = d[dim + c] / sp;
        if (p >= 2) {
          const Real a2 = dot<Real>(d.subspan(2 * dim, dim), tan);
          for (std::size_t c = 0; c < dim; ++c) kv[c] = (d[2 * dim + c] - a2 * tan[c]) / (sp * sp);
        }
        return true;
      };
      std::vector<Real> tl, tr, kl, kr;
      if (geometric(l, tl, kl) && geometric(r, tr, kr) && same(tl, tr, Real(1))) {
        gk = 1;
        if (p >= 2 && same(kl, kr, Real(1) / size)) gk = 2;
      }
    } else if (ck == 1 && p >= 2) {
      std::vector<Real> d1(l.begin() + static_cast<std::ptrdiff_t>(dim),
                           l.begin() + static_cast<std::ptrdiff_t>(2 * dim));
      const Real sp2 = dot<Real>(d1, d1);
      if (sp2 > Real(0)) {  // same tangent: G2 when the curvature vectors agree
        std::vector<Real> kl(dim), kr(dim);
        const Real al = dot<Real>(std::span<const Real>(l).subspan(2 * dim, dim), d1) / sp2;
        const Real ar = dot<Real>(std::span<const Real>(r).subspan(2 * dim, dim), d1) / sp2;
        for (std::size_t c = 0; c < dim; ++c) {
          kl[c] = (l[2 * dim + c] - al * d1[c]) / sp2;
          kr[c] = (r[2 * dim + c] - ar * d1[c]) / sp2;
        }
        if (same(kl, kr, Real(1) / size)) gk = 2;
      }
    }
    out.push_back({u, ck, gk});
  }
  return out;
}

// ---- degree reduction -------------------------------------------------------------------------

/// One degree down (Piegl & Tiller, eqs. 5.41-5.46: the points from both ends, the middle one
/// averaged for odd n), flat control points n + 1 -> n.
template <std::floating_point Real>
[[nodiscard]] std::vector<Real> reduce_bezier_points(std::span<const Real> p, std::size_t dim) {
  const std::size_t n = p.size() / dim - 1, r = (n - 1) / 2;
  std::vector<Real> q(n * dim);
  const auto alpha = [&](std::size_t i) { return static_cast<Real>(i) / static_cast<Real>(n); };
  for (std::size_t c = 0; c < dim; ++c) {
    q[c] = p[c];
    q[(n - 1) * dim + c] = p[n * dim + c];
  }
  for (std::size_t i = 1; i <= r; ++i)
    for (std::size_t c = 0; c < dim; ++c)
      q[i * dim + c] = (p[i * dim + c] - alpha(i) * q[(i - 1) * dim + c]) / (1 - alpha(i));
  for (std::size_t i = n - 2; i > r && i < n; --i)
    for (std::size_t c = 0; c < dim; ++c)
      q[i * dim + c] =
          (p[(i + 1) * dim + c] - (1 - alpha(i + 1)) * q[(i + 1) * dim + c]) / alpha(i + 1);
  if (n % 2 == 1 && r >= 1) {
    for (std::size_t c = 0; c < dim; ++c) {
      const Real right =
          (p[(r + 1) * dim + c] - (1 - alpha(r + 1)) * q[(r + 1) * dim + c]) / alpha(r + 1);
      q[r * dim + c] = (q[r * dim + c] + right) / 2;
    }
  }
  return q;
}

/// max_i |P_i - E_i| over the Bézier control points of two curves of the same degree on the
/// same pieces: a bound on max_u |C(u) - D(u)| (the difference lies in the hull of P_i - E_i).
template <std::floating_point Real>
[[nodiscard]] Real hull_distance(const std::vector<splinekit::bezier_piece<Real>>& a,
                                 const std::vector<splinekit::bezier_piece<Real>>& b) {
  Real m(0);
  for (std::size_t s = 0; s < a.size(); ++s) {
    const std::size_t dim = a[s].dim;
    for (std::size_t i = 0; i < a[s].size(); ++i) {
      Real d2(0);
      for (std::size_t c = 0; c < dim; ++c) {
        const Real d = a[s].control_points[i * dim + c] - b[s].control_points[i * dim + c];
        d2 += d * d;
      }
      m = std::max(m, std::sqrt(d2));
    }
  }
  return m;
}

template <std::floating_point Real>
void check_reduction(int degree, const Real& tolerance) {
  if (!(tolerance >= Real(0)) || !std::isfinite(tolerance))
    throw invalid_input(cat("reduce_degree: tolerance = ", tolerance, " must be finite and >= 0"));
  if (degree < 2)
    throw invalid_input(cat("reduce_degree: degree ", degree, " cannot be reduced (needs >= 2)"));
}

template <std::floating_point Real>
[[noreturn]] void reduction_exceeds(int degree, const Real& bound, const Real& tolerance) {
  throw invalid_input(cat("reduce_degree: lowering degree ", degree, " to ", degree - 1,
                          " moves the curve by up to ", bound,
                          " (the bound), more than tolerance = ", tolerance));
}

template <std::floating_point Real>
[[nodiscard]] degree_reduction<bezier<Real>, Real> reduce_bezier(const bezier<Real>& s,
                                                                 const Real& tolerance) {
  check_reduction(s.degree(), tolerance);
  bezier<Real> q(reduce_bezier_points<Real>(s.control_points(), s.dim()), s.dim());
  const Real bound = hull_distance(s.bezier_segments(), q.elevate().bezier_segments());
  if (bound > tolerance) reduction_exceeds(s.degree(), bound, tolerance);
  return {std::move(q), bound};
}

template <std::floating_point Real>
[[nodiscard]] degree_reduction<bspline<Real>, Real> reduce_bspline(const bspline<Real>& s0,
                                                                   const Real& tolerance) {
  check_reduction(s0.degree(), tolerance);
  const bspline<Real> s = subcurve_bspline(s0, s0.domain().lo, s0.domain().hi);
  const auto p = static_cast<std::size_t>(s.degree()), q = p - 1, dim = s.dim();
  const auto segs = s.bezier_segments();
  std::vector<Real> t(q + 1, segs.front().range.lo), cp;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const auto r = reduce_bezier_points<Real>(segs[k].control_points, dim);
    cp.insert(cp.end(), r.begin() + static_cast<std::ptrdiff_t>(k == 0 ? 0 : dim), r.end());
    t.insert(t.end(), k + 1 < segs.size() ? q : q + 1, segs[k].range.hi);
  }
  bspline<Real> out(static_cast<int>(q), std::move(t), std::move(cp), dim);
  const auto bound_of = [&](const bspline<Real>& c) {
    return hull_distance(segs, c.elevate().bezier_segments());
  };
  Real bound = bound_of(out);
  if (bound > tolerance) reduction_exceeds(s.degree(), bound, tolerance);
  // Back to the original continuity (one order less) by knot removal where the bound allows.
  for (std::size_t k = 0; k + 1 < segs.size(); ++k) {
    const Real u = segs[k].range.hi;
    // the same continuity C^{p-m} needs multiplicity m - 1 at degree p - 1
    const std::size_t want = std::max<std::size_t>(s.knots().multiplicity(u), 2) - 1;
    const std::size_t have = out.knots().multiplicity(u);
    if (have <= want) continue;
    auto r = out.remove_knot(u, have - want, tolerance - bound);
    if (r.removed == 0) continue;
    const Real b = bound_of(r.curve);
    if (b <= tolerance) {
      out = std::move(r.curve);
      bound = b;
    }
  }
  return {std::move(out), bound};
}

}  // namespace splinekit::detail
