// SPDX-License-Identifier: MIT
#pragma once
// The algorithms behind calculus.hpp: every form enters as its Bézier pieces (bezier_segments),
// cut to [a, b] and extended beyond the domain by de Casteljau subdivision; integrals are the
// pieces' control-point means, antiderivatives the knot/coefficient recurrences, roots and
// extrema a Bernstein root finder (critical points by recursion on the derivative, then a
// bracketed, safeguarded Newton iteration on each monotone stretch). Not API.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <optional>
#include <queue>
#include <span>
#include <splinekit/bezier.hpp>
#include <splinekit/bezier_piece.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/geometry_bernstein.hpp>
#include <splinekit/detail/geometry_quadrature.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interval.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/scalar.hpp>
#include <string_view>
#include <utility>
#include <vector>

namespace splinekit::detail {

// ---------------------------------------------------------------------------------------------
// Pieces on [lo, hi]

/// De Casteljau subdivision of `n` points of `w` values each (flat) at t, for any t (t outside
/// [0, 1] extrapolates: the right part then covers [t, 1] of the same polynomial). Exact for
/// exact Real.
template <scalar Real>
void bernstein_split(std::span<const Real> cp, std::size_t w, const Real& t,
                     std::vector<Real>& left, std::vector<Real>& right) {
  const std::size_t n = cp.size() / w;
  std::vector<Real> q(cp.begin(), cp.end());
  left.assign(cp.size(), Real(0));
  right.assign(cp.size(), Real(0));
  for (std::size_t c = 0; c < w; ++c) {
    left[c] = q[c];
    right[(n - 1) * w + c] = q[(n - 1) * w + c];
  }
  for (std::size_t r = 1; r < n; ++r) {
    for (std::size_t i = 0; i + r < n; ++i)
      for (std::size_t c = 0; c < w; ++c)
        q[i * w + c] = (Real(1) - t) * q[i * w + c] + t * q[(i + 1) * w + c];
    for (std::size_t c = 0; c < w; ++c) {
      left[r * w + c] = q[c];
      right[(n - 1 - r) * w + c] = q[(n - 1 - r) * w + c];
    }
  }
}

/// The piece restricted (or extended) to its own parameters [t0, t1] (keep: 0 = left part of a
/// split at t, 1 = right part); rational pieces are split in homogeneous coordinates.
template <scalar Real>
void cut_piece(splinekit::bezier_piece<Real>& p, const Real& t, bool keep_right) {
  const std::size_t n = p.size(), d = p.dim;
  std::vector<Real> left, right;
  if (!p.is_rational()) {
    bernstein_split(std::span<const Real>(p.control_points), d, t, left, right);
    p.control_points = keep_right ? std::move(right) : std::move(left);
    return;
  }
  std::vector<Real> hom(n * (d + 1));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < d; ++c)
      hom[i * (d + 1) + c] = p.control_points[i * d + c] * p.weights[i];
    hom[i * (d + 1) + d] = p.weights[i];
  }
  bernstein_split(std::span<const Real>(hom), d + 1, t, left, right);
  const std::vector<Real>& h = keep_right ? right : left;
  for (std::size_t i = 0; i < n; ++i) {
    const Real w = h[i * (d + 1) + d];
    if (!(w > Real(0)))
      throw numerical_error(cat("extrapolating the rational piece on [", p.range.lo, ", ",
                                p.range.hi, "] gives the weight ", w,
                                " <= 0: the curve has a pole there"));
    p.weights[i] = w;
    for (std::size_t c = 0; c < d; ++c) p.control_points[i * d + c] = h[i * (d + 1) + c] / w;
  }
}

/// A constant piece on [lo, hi] holding point i of p (and its weight).
template <scalar Real>
[[nodiscard]] splinekit::bezier_piece<Real> constant_piece(const splinekit::bezier_piece<Real>& p,
                                                           std::size_t i, const Real& lo,
                                                           const Real& hi) {
  splinekit::bezier_piece<Real> q{{lo, hi}, p.dim, {}, {}};
  const auto pt = p.control_point(i);
  q.control_points.assign(pt.begin(), pt.end());
  if (p.is_rational()) q.weights = {p.weights[i]};
  return q;
}

/// The Bézier pieces of a piecewise polynomial, as ppoly::bezier_segments computes them
/// (P_i = sum_{j <= i} C(i, j) / C(p, j) a_j h^j) but with the table of C(i, j) / C(p, j) made
/// once instead of once per segment: the root finder's 10^5-piece inputs spend most of their
/// time here otherwise.
template <scalar Real>
[[nodiscard]] std::vector<Real> power_to_bernstein_table(std::size_t ord) {
  const std::size_t p = ord - 1;
  const auto cp = binomial_row<Real>(p);
  std::vector<Real> table(ord * ord, Real(0));  // table[i * ord + j] = C(i, j) / C(p, j)
  for (std::size_t j = 0; j <= p; ++j) {
    Real cij(1);
    for (std::size_t i = j; i <= p; ++i) {
      table[i * ord + j] = cij / cp[j];
      cij = cij * from_int<Real>(i + 1) / from_int<Real>(i + 1 - j);
    }
  }
  return table;
}

/// Segment k's polynomial as a Bézier piece on [x_k + (reversed ? -len : 0), x_k + (reversed ?
/// 0 : len)]: the power-basis coefficients (about x_k) scaled by len^j (by (-len)^j reversed)
/// and mapped with the positive weights of `table` (t^j, or (1 - t)^j reversed, in Bernstein
/// form), so each point is a well-conditioned sum of the scaled terms.
template <scalar Real>
void power_piece(const ppoly<Real>& pp, std::size_t k, const Real& len, bool reversed,
                 const std::vector<Real>& table, std::vector<Real>& ah,
                 splinekit::bezier_piece<Real>& piece) {
  const std::size_t ord = pp.order(), dim = pp.dim(), p = ord - 1;
  const Real x0 = pp.breakpoints()[k];
  piece.range = reversed ? interval<Real>{x0 - len, x0} : interval<Real>{x0, x0 + len};
  piece.dim = dim;
  piece.control_points.assign(ord * dim, Real(0));
  ah.resize(ord);
  const Real step = reversed ? -len : len;
  for (std::size_t c = 0; c < dim; ++c) {
    Real hj(1);
    for (std::size_t j = 0; j <= p; ++j, hj *= step) ah[j] = pp.coefficient(k, j, c) * hj;
    for (std::size_t i = 0; i <= p; ++i) {
      const std::size_t r = reversed ? p - i : i;
      Real v(0);
      for (std::size_t j = 0; j <= r; ++j) v += table[r * ord + j] * ah[j];
      piece.control_points[i * dim + c] = v;
    }
  }
}

template <scalar Real>
[[nodiscard]] std::vector<splinekit::bezier_piece<Real>> ppoly_pieces(const ppoly<Real>& pp) {
  const auto x = pp.breakpoints();
  const auto table = power_to_bernstein_table<Real>(pp.order());
  std::vector<splinekit::bezier_piece<Real>> out(pp.segments());
  std::vector<Real> ah;
  for (std::size_t k = 0; k < pp.segments(); ++k)
    power_piece(pp, k, x[k + 1] - x[k], false, table, ah, out[k]);
  return out;
}

/// ppoly_pieces continued to cover [lo, hi] (boundary::extrapolate): the last segment's
/// polynomial as one piece on [x_{n-1}, hi], the first's as a piece of its own on [lo, x_0],
/// both from the power-basis coefficients. Continuing the Bézier pieces by de Casteljau beyond
/// [0, 1] instead would amplify their rounding by about (length / h)^p (measured: 1.7e-12
/// relative for a cubic spline's integral continued by two units past spans of ~0.3; 4e-16
/// this way, as SciPy's PPoly.integrate).
template <scalar Real>
[[nodiscard]] std::vector<splinekit::bezier_piece<Real>> ppoly_pieces_continued(
    const ppoly<Real>& pp, const Real& lo, const Real& hi) {
  auto out = ppoly_pieces(pp);
  const auto x = pp.breakpoints();
  const std::size_t n = pp.segments();
  const auto table = power_to_bernstein_table<Real>(pp.order());
  std::vector<Real> ah;
  if (hi > x[n]) power_piece(pp, n - 1, hi - x[n - 1], false, table, ah, out.back());
  if (lo < x[0]) {
    splinekit::bezier_piece<Real> left;
    power_piece(pp, 0, x[0] - lo, true, table, ah, left);
    out.insert(out.begin(), std::move(left));
  }
  return out;
}

/// A form's Bézier pieces: ppoly_pieces for the power-basis forms, bezier_segments otherwise.
template <class S>
[[nodiscard]] auto calculus_pieces(const S& s) {
  if constexpr (requires { s.coefficient(0, 0, 0); })
    return ppoly_pieces(s);
  else
    return s.bezier_segments();
}

/// The pieces that meet [lo, hi], cut at its ends, in place (no copy of the others).
template <scalar Real>
[[nodiscard]] std::vector<splinekit::bezier_piece<Real>> cut_to(
    std::vector<splinekit::bezier_piece<Real>> segs, const Real& lo, const Real& hi) {
  std::size_t kept = 0;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    auto& p = segs[k];
    if (!(p.range.hi > lo) || !(p.range.lo < hi)) continue;
    if (p.range.lo < lo) {
      cut_piece(p, (lo - p.range.lo) / (p.range.hi - p.range.lo), true);
      p.range.lo = lo;
    }
    if (p.range.hi > hi) {
      cut_piece(p, (hi - p.range.lo) / (p.range.hi - p.range.lo), false);
      p.range.hi = hi;
    }
    if (kept != k) segs[kept] = std::move(p);
    ++kept;
  }
  segs.erase(segs.begin() + static_cast<std::ptrdiff_t>(kept), segs.end());
  return segs;
}

/// The pieces of one period repeated over [lo, hi] (boundary::periodic; issue 15): copy t
/// is shifted by s_t = s_0 + t T, s_0 = lo - wrap_periodic(lo) (exact for exact Real), its
/// first piece starting at d.lo + s_t and its last ending at d.lo + s_{t+1}, so that copies
/// meet at one value (a root at a seam is one root). At most 10^7 pieces in all.
/// @throws invalid_input  [lo, hi] spans more periods than that
template <scalar Real>
[[nodiscard]] std::vector<splinekit::bezier_piece<Real>> periodic_tiles(
    std::vector<splinekit::bezier_piece<Real>> one, const interval<Real>& d, const Real& lo,
    const Real& hi, std::string_view what) {
  const Real period = d.hi - d.lo;
  const Real s0 = lo - wrap_periodic(lo, d);
  std::vector<splinekit::bezier_piece<Real>> out;
  for (Real shift = s0; d.lo + shift < hi; shift = shift + period) {
    if (out.size() + one.size() > std::size_t{10000000})
      throw invalid_input(cat(what, ": [", lo, ", ", hi, "] spans too many periods of ", period,
                              " (more than 10^7 pieces)"));
    const Real start = d.lo + shift, end = d.lo + (shift + period);
    for (std::size_t k = 0; k < one.size(); ++k) {
      auto p = one[k];
      p.range.lo = k == 0 ? start : one[k].range.lo + shift;
      p.range.hi = k + 1 == one.size() ? end : one[k].range.hi + shift;
      out.push_back(std::move(p));
    }
  }
  return out;
}

/// The Bézier pieces of a form covering [lo, hi] (lo <= hi): cut at lo and hi; beyond the
/// domain `b` decides: error throws out_of_domain, clamp adds a constant piece (the end value,
/// as eval clamps), extrapolate continues the end piece (as eval extrapolates), periodic
/// repeats the pieces of one period (periodic_tiles). `a_name` and
/// `b_name` name the two bounds in messages (after sorting, lo is min(a, b)).
template <scalar Real>
[[nodiscard]] std::vector<splinekit::bezier_piece<Real>> pieces_on(
    std::vector<splinekit::bezier_piece<Real>> segs, const interval<Real>& d, const Real& a,
    const Real& b, boundary bd, std::string_view what) {
  for (const Real* v : {&a, &b})
    if (!is_finite(*v))
      throw out_of_domain(cat(what, ": ", v == &a ? "a" : "b", " = ", *v, " is not finite"));
  for (const Real* v : {&a, &b})
    if (!d.contains(*v) && bd != boundary::clamp && bd != boundary::extrapolate &&
        bd != boundary::periodic)
      throw out_of_domain(cat(what, ": ", v == &a ? "a" : "b", " = ", *v,
                              " is outside the domain [", d.lo, ", ", d.hi,
                              "] (boundary::clamp, extrapolate or periodic extend it)"));
  const Real lo = a < b ? a : b, hi = a < b ? b : a;
  if (!(lo < hi)) return {};
  if (bd == boundary::periodic && (lo < d.lo || hi > d.hi)) {
    segs = periodic_tiles(std::move(segs), d, lo, hi, what);
    return cut_to(std::move(segs), lo, hi);
  }
  if (lo < d.lo) {
    auto& f = segs.front();
    if (bd == boundary::clamp) {
      segs.insert(segs.begin(), constant_piece(f, 0, lo, d.lo));
    } else {
      cut_piece(f, (lo - f.range.lo) / (f.range.hi - f.range.lo), true);
      f.range.lo = lo;
    }
  }
  if (hi > d.hi) {
    auto& l = segs.back();
    if (bd == boundary::clamp) {
      segs.push_back(constant_piece(l, l.size() - 1, d.hi, hi));
    } else {
      cut_piece(l, (hi - l.range.lo) / (l.range.hi - l.range.lo), false);
      l.range.hi = hi;
    }
  }
  return cut_to(std::move(segs), lo, hi);
}

/// pieces_on over a form's own pieces: for a ppoly continued beyond its domain
/// (boundary::extrapolate) the continuation comes from its power-basis coefficients
/// (ppoly_pieces_continued), otherwise as pieces_on continues the Bézier pieces.
template <class S, scalar Real>
[[nodiscard]] auto form_pieces_on(const S& s, const Real& a, const Real& b, boundary bd,
                                  std::string_view what) {
  const auto d = s.domain();
  if constexpr (requires { ppoly_pieces(s); }) {
    if (bd == boundary::extrapolate && is_finite(a) && is_finite(b)) {
      const Real lo = a < b ? a : b, hi = a < b ? b : a;
      if (lo < d.lo || hi > d.hi) {
        const interval<Real> e{lo < d.lo ? lo : d.lo, hi > d.hi ? hi : d.hi};
        return pieces_on(ppoly_pieces_continued(s, lo, hi), e, a, b, bd, what);
      }
    }
  }
  return pieces_on(calculus_pieces(s), d, a, b, bd, what);
}

// ---------------------------------------------------------------------------------------------
// Integrals

/// Sum over polynomial pieces of (hi - lo) * the mean of the control points (the integral of a
/// Bernstein polynomial over [0, 1] is the mean of its coefficients). Exact for exact Real.
template <scalar Real>
[[nodiscard]] std::vector<Real> polynomial_integral(
    const std::vector<splinekit::bezier_piece<Real>>& ps, std::size_t dim) {
  std::vector<Real> sum(dim, Real(0));
  for (const auto& p : ps) {
    const std::size_t n = p.size();
    const Real f = (p.range.hi - p.range.lo) / from_int<Real>(n);
    for (std::size_t c = 0; c < dim; ++c) {
      Real s(0);
      for (std::size_t i = 0; i < n; ++i) s += p.control_points[i * dim + c];
      if (is_finite(s)) {
        sum[c] += f * s;
      } else {  // coordinates near the largest double: the mean term by term, no overflow
        Real m(0);
        for (std::size_t i = 0; i < n; ++i) m += p.control_points[i * dim + c] / from_int<Real>(n);
        sum[c] += (p.range.hi - p.range.lo) * m;
      }
    }
  }
  return sum;
}

/// A rational piece's point at its own parameter t (homogeneous de Casteljau), into out.
template <std::floating_point Real>
void rational_point(const splinekit::bezier_piece<Real>& p, Real t, std::vector<Real>& work,
                    std::span<Real> out) {
  const std::size_t n = p.size(), d = p.dim, w = d + 1;
  work.resize(n * w);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < d; ++c)
      work[i * w + c] = p.control_points[i * d + c] * p.weights[i];
    work[i * w + d] = p.weights[i];
  }
  for (std::size_t r = 1; r < n; ++r)
    for (std::size_t i = 0; i + r < n; ++i)
      for (std::size_t c = 0; c < w; ++c)
        work[i * w + c] = (Real(1) - t) * work[i * w + c] + t * work[(i + 1) * w + c];
  for (std::size_t c = 0; c < d; ++c) out[c] = work[c] / work[d];
}

template <std::floating_point Real>
struct vector_quad {
  std::size_t piece;
  Real t0, t1;
  std::vector<Real> value;
  Real error;
};

/// Result of the adaptive quadrature of rational pieces.
template <std::floating_point Real>
struct rational_quadrature {
  std::vector<Real> value;
  Real error;
  std::size_t intervals;
};

/// Adaptive G7/K15 over rational pieces (each integrated in its own parameter, times its
/// length), bisecting the interval with the largest estimate sum_c |K15 - G7| until the
/// estimates sum to <= tol; an interval at its rounding floor is not bisected further.
/// tol < 0: the default, 1e3 eps times sum of (hi - lo) max |P| (an upper bound of the
/// integral's scale).
template <std::floating_point Real>
[[nodiscard]] rational_quadrature<Real> rational_integral(
    const std::vector<splinekit::bezier_piece<Real>>& ps, std::size_t dim, Real tol) {
  const Real eps = std::numeric_limits<Real>::epsilon();
  if (tol < Real(0)) {
    Real scale(0);
    for (const auto& p : ps) {
      Real m(0);
      for (const Real& v : p.control_points) m = std::max(m, std::abs(v));
      scale += (p.range.hi - p.range.lo) * m;
    }
    tol = Real(1000) * eps * scale;
  }
  std::vector<Real> work, pt(dim);
  auto rule = [&](std::size_t k, Real t0, Real t1) {
    const auto& p = ps[k];
    const Real len = p.range.hi - p.range.lo;
    const Real c = (t0 + t1) / 2, h = (t1 - t0) / 2;
    std::vector<Real> kr(dim, Real(0)), g(dim, Real(0));
    rational_point(p, c, work, std::span<Real>(pt));
    for (std::size_t q = 0; q < dim; ++q) {
      kr[q] = static_cast<Real>(gk15_kronrod[7]) * pt[q];
      g[q] = static_cast<Real>(g7_gauss[3]) * pt[q];
    }
    for (std::size_t i = 0; i < 7; ++i) {
      const Real x = h * static_cast<Real>(gk15_nodes[i]);
      std::vector<Real> f(dim);
      rational_point(p, c - x, work, std::span<Real>(pt));
      for (std::size_t q = 0; q < dim; ++q) f[q] = pt[q];
      rational_point(p, c + x, work, std::span<Real>(pt));
      for (std::size_t q = 0; q < dim; ++q) {
        f[q] += pt[q];
        kr[q] += static_cast<Real>(gk15_kronrod[i]) * f[q];
        if (i % 2 == 1) g[q] += static_cast<Real>(g7_gauss[i / 2]) * f[q];
      }
    }
    vector_quad<Real> r{k, t0, t1, std::vector<Real>(dim), Real(0)};
    for (std::size_t q = 0; q < dim; ++q) {
      r.value[q] = kr[q] * h * len;
      r.error += std::abs((kr[q] - g[q]) * h * len);
    }
    return r;
  };
  auto cmp = [](const vector_quad<Real>& x, const vector_quad<Real>& y) {
    return x.error < y.error;
  };
  std::priority_queue<vector_quad<Real>, std::vector<vector_quad<Real>>, decltype(cmp)> open(cmp);
  std::vector<vector_quad<Real>> done;
  Real total(0);
  auto add = [&](vector_quad<Real> q) {
    total += q.error;
    Real mag(0);
    for (const Real& v : q.value) mag += std::abs(v);
    const Real m = (q.t0 + q.t1) / 2;
    if (q.error <= Real(64) * eps * mag || !(q.t0 < m) || !(m < q.t1))
      done.push_back(std::move(q));
    else
      open.push(std::move(q));
  };
  for (std::size_t k = 0; k < ps.size(); ++k) add(rule(k, Real(0), Real(1)));
  constexpr std::size_t budget = 20000;  // as arc_length: far beyond what a smooth piece needs
  while (total > tol && !open.empty()) {
    if (open.size() + done.size() >= budget)
      throw numerical_error(cat("integral: ", budget, " intervals did not reach tolerance = ", tol,
                                " (estimate ", total, ")"));
    const vector_quad<Real> q = open.top();
    open.pop();
    total -= q.error;
    const Real m = (q.t0 + q.t1) / 2;
    add(rule(q.piece, q.t0, m));
    add(rule(q.piece, m, q.t1));
  }
  while (!open.empty()) {
    done.push_back(open.top());
    open.pop();
  }
  rational_quadrature<Real> r{std::vector<Real>(dim, Real(0)), Real(0), done.size()};
  // summed in parameter order, so that the result does not depend on the queue's history
  std::sort(done.begin(), done.end(), [](const vector_quad<Real>& x, const vector_quad<Real>& y) {
    return x.piece != y.piece ? x.piece < y.piece : x.t0 < y.t0;
  });
  for (const auto& q : done) {
    for (std::size_t c = 0; c < dim; ++c) r.value[c] += q.value[c];
    r.error += q.error;
  }
  Real mag(0);
  for (const Real& v : r.value) mag += std::abs(v);
  r.error += Real(16) * eps * mag * static_cast<Real>(done.size());  // rounding of the sums
  return r;
}

// ---------------------------------------------------------------------------------------------
// Antiderivatives

template <scalar Real>
[[nodiscard]] bspline<Real> bspline_antiderivative(const bspline<Real>& s) {
  const auto p = static_cast<std::size_t>(s.degree());
  const auto t = s.knots().values();
  const std::size_t n = s.size(), dim = s.dim();
  // int B_{i,p} = (t_{i+p+1} - t_i) / (p + 1) * sum_{j > i} B_{j,p+1} on the knots with both
  // end knots repeated once more (de Boor, "A Practical Guide to Splines", ch. X, eq. (31)).
  std::vector<Real> knots;
  knots.reserve(t.size() + 2);
  knots.push_back(t.front());
  knots.insert(knots.end(), t.begin(), t.end());
  knots.push_back(t.back());
  std::vector<Real> d((n + 1) * dim, Real(0));
  const Real order = from_int<Real>(p + 1);
  for (std::size_t i = 0; i < n; ++i) {
    const Real f = (t[i + p + 1] - t[i]) / order;
    for (std::size_t c = 0; c < dim; ++c)
      d[(i + 1) * dim + c] = d[i * dim + c] + s.control_points()[i * dim + c] * f;
  }
  bspline<Real> r(static_cast<int>(p + 1), std::move(knots), d, dim);
  // F(lo) = 0: zero already when the start is clamped; otherwise subtract F(lo) (partition of
  // unity on the domain).
  const auto f0 = r(s.domain().lo);
  if (std::any_of(f0.begin(), f0.end(), [](const Real& v) { return !(v == Real(0)); })) {
    for (std::size_t i = 0; i <= n; ++i)
      for (std::size_t c = 0; c < dim; ++c) d[i * dim + c] -= f0[c];
    r = bspline<Real>(r.knots(), std::move(d), dim);
  }
  return r;
}

template <scalar Real>
[[nodiscard]] bezier<Real> bezier_antiderivative(const bezier<Real>& s) {
  const std::size_t n = s.size(), dim = s.dim();
  // Q_0 = 0, Q_{i+1} = Q_i + P_i / (n + 1) on [0, 1] (Farin, ch. 5: the Bernstein recurrence).
  std::vector<Real> q((n + 1) * dim, Real(0));
  const Real m = from_int<Real>(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < dim; ++c)
      q[(i + 1) * dim + c] = q[i * dim + c] + s.control_points()[i * dim + c] / m;
  return bezier<Real>(std::move(q), dim);
}

template <scalar Real>
[[nodiscard]] ppoly<Real> ppoly_antiderivative(const ppoly<Real>& s) {
  const std::size_t ord = s.order(), dim = s.dim(), segs = s.segments();
  const auto x = s.breakpoints();
  std::vector<Real> coef(segs * (ord + 1) * dim);
  std::vector<Real> acc(dim, Real(0));  // the integral from x_0 to x_k: the continuity constants
  for (std::size_t k = 0; k < segs; ++k) {
    const Real h = x[k + 1] - x[k];
    for (std::size_t c = 0; c < dim; ++c) {
      coef[(k * (ord + 1)) * dim + c] = acc[c];
      Real hj = h, add(0);  // h^{j+1}
      for (std::size_t j = 0; j < ord; ++j) {
        const Real a = s.coefficient(k, j, c) / from_int<Real>(j + 1);
        coef[(k * (ord + 1) + j + 1) * dim + c] = a;
        add += a * hj;
        hj *= h;
      }
      acc[c] += add;
    }
  }
  return ppoly<Real>(std::vector<Real>(x.begin(), x.end()), std::move(coef), ord + 1, dim);
}

// ---------------------------------------------------------------------------------------------
// Roots of a Bernstein polynomial on [0, 1]

/// Roots in [0, 1] of a polynomial given by Bernstein coefficients, to full precision.
///
/// Critical points come from the same search on the derivative's coefficients (recursively:
/// degree n needs the derivative's roots, and so on down to a line), so between two consecutive
/// candidates (0, the critical points, 1) the polynomial is monotone. A candidate c is a root
/// when |p(c)| <= tol (a touching root: double roots, roots at the ends); a stretch whose ends
/// have opposite signs beyond tol holds exactly one root, found by Newton's iteration kept
/// inside the bracket (bisection when a step leaves it) until the bracket or the step is at
/// the rounding floor `t_floor`. All coefficients beyond tol of one sign: no root (the convex
/// hull). Scratch is kept between calls: no allocation per piece after the first.
template <std::floating_point Real>
class bernstein_root_finder {
 public:
  /// Appends the roots, increasing, to `out`.
  void find(std::span<const Real> b, Real tol, Real t_floor, std::vector<Real>& out) {
    if (levels_.size() < b.size() + 1) levels_.resize(b.size() + 1);
    floor_ = t_floor;
    level(0, b, tol, out);
  }

  /// p(t) and p'(t) by de Casteljau (the last level gives the derivative).
  [[nodiscard]] std::pair<Real, Real> value_slope(std::span<const Real> b, Real t) {
    const std::size_t n = b.size() - 1;
    if (n == 0) return {b[0], Real(0)};
    work_.assign(b.begin(), b.end());
    for (std::size_t r = 1; r < n; ++r)
      for (std::size_t i = 0; i + r <= n; ++i)
        work_[i] = (Real(1) - t) * work_[i] + t * work_[i + 1];
    return {(Real(1) - t) * work_[0] + t * work_[1], static_cast<Real>(n) * (work_[1] - work_[0])};
  }
  [[nodiscard]] Real value(std::span<const Real> b, Real t) {
    if (t == Real(0)) return b.front();
    if (t == Real(1)) return b.back();
    return value_slope(b, t).first;
  }

 private:
  struct level_scratch {
    std::vector<Real> derivative, critical, candidates, values;
  };

  void level(std::size_t depth, std::span<const Real> b, Real tol, std::vector<Real>& out) {
    const std::size_t n = b.size() - 1;
    const auto [mn, mx] = std::minmax_element(b.begin(), b.end());
    if (*mn > tol || *mx < -tol) return;  // the convex hull misses zero
    if (n == 0) return;                   // a constant within tol: the caller's flat piece
    auto& L = levels_[depth];
    L.candidates.clear();
    L.candidates.push_back(Real(0));
    if (n >= 2) {
      L.derivative.resize(n);
      Real big(0);
      for (std::size_t i = 0; i < n; ++i) {
        L.derivative[i] = b[i + 1] - b[i];  // n times these: the factor does not move roots
        big = std::max(big, std::abs(b[i]));
      }
      big = std::max(big, std::abs(b[n]));
      L.critical.clear();
      const Real dtol = Real(4) * static_cast<Real>(n) * std::numeric_limits<Real>::epsilon() * big;
      level(depth + 1, std::span<const Real>(levels_[depth].derivative), dtol,
            levels_[depth].critical);
      for (const Real& c : levels_[depth].critical)
        if (c > levels_[depth].candidates.back() && c < Real(1))
          levels_[depth].candidates.push_back(c);
    }
    auto& M = levels_[depth];  // levels_ does not grow below depth 0's size: M stays valid
    M.candidates.push_back(Real(1));
    M.values.resize(M.candidates.size());
    for (std::size_t j = 0; j < M.candidates.size(); ++j) M.values[j] = value(b, M.candidates[j]);
    for (std::size_t j = 0; j < M.candidates.size(); ++j) {
      const Real v = M.values[j];
      if (std::abs(v) <= tol) {
        out.push_back(M.candidates[j]);
        continue;
      }
      if (j + 1 < M.candidates.size()) {
        const Real w = M.values[j + 1];
        if (std::abs(w) > tol && ((v < Real(0)) != (w < Real(0))))
          out.push_back(refine(b, M.candidates[j], M.candidates[j + 1], v));
      }
    }
  }

  // The one root in (l, r) where p(l) has the sign of vl and p(r) the other.
  Real refine(std::span<const Real> b, Real l, Real r, Real vl) {
    const bool neg = vl < Real(0);
    const Real eps = std::numeric_limits<Real>::epsilon();
    Real x = (l + r) / 2;
    for (int iter = 0; iter < 200; ++iter) {
      const auto [f, df] = value_slope(b, x);
      if (f == Real(0)) return x;
      if ((f < Real(0)) == neg)
        l = x;
      else
        r = x;
      const Real fl = std::max(eps * std::abs(x), floor_);
      if (!(r - l > fl)) return (l + r) / 2;
      const Real nx = df != Real(0) ? x - f / df : l - Real(1);
      if (nx > l && nx < r) {
        const bool small = std::abs(nx - x) <= fl;
        x = nx;
        if (small) return x;
      } else {
        const Real m = (l + r) / 2;
        if (!(m > l && m < r)) return m;
        x = m;
      }
    }
    return x;
  }

  std::vector<level_scratch> levels_;
  std::vector<Real> work_;
  Real floor_ = Real(0);
};

// ---------------------------------------------------------------------------------------------
// solve and extrema over pieces

/// One component of a piece as a scalar Bernstein polynomial: the numerator q_i = w_i (P_i - y)
/// (w_i = 1 for polynomial pieces; weights are positive, so q has the sign of x_c - y) and the
/// rounding tolerance of its values, 8 (n + 1) eps times the scale max(|w_i P_i|, |w_i y|).
/// For pieces converted from the power basis (`monomial`: ppoly, Hermite) the conversion's
/// own rounding counts too: the scale is at least sum_j |a_j h^j| + |y|, the power
/// coefficients' size, computed from the forward differences (a_j h^j = C(n, j) D^j P_0).
template <std::floating_point Real>
[[nodiscard]] Real component_coefficients(const splinekit::bezier_piece<Real>& p, std::size_t c,
                                          Real y, std::vector<Real>& q, bool monomial = false) {
  const std::size_t n = p.size();
  q.resize(n);
  Real scale(0);
  for (std::size_t i = 0; i < n; ++i) {
    const Real w = p.is_rational() ? p.weights[i] : Real(1);
    const Real wp = w * p.control_points[i * p.dim + c], wy = w * y;
    q[i] = wp - wy;
    scale = std::max({scale, std::abs(wp), std::abs(wy)});
  }
  if (monomial && !p.is_rational() && n > 1) {
    thread_local std::vector<Real> d;
    d.resize(n);
    for (std::size_t i = 0; i < n; ++i) d[i] = p.control_points[i * p.dim + c];
    Real sum = std::abs(d[0]) + std::abs(y), binom(1);
    for (std::size_t j = 1; j < n; ++j) {
      for (std::size_t i = 0; i + j < n; ++i) d[i] = d[i + 1] - d[i];   // D^j P_0 in d[0]
      binom = binom * static_cast<Real>(n - j) / static_cast<Real>(j);  // C(n - 1, j)
      sum += binom * std::abs(d[0]);
    }
    scale = std::max(scale, sum);
  }
  return Real(8) * static_cast<Real>(n + 1) * std::numeric_limits<Real>::epsilon() * scale;
}

template <std::floating_point Real>
[[nodiscard]] Real piece_parameter(const splinekit::bezier_piece<Real>& p, Real t) {
  if (!(t > Real(0))) return p.range.lo;
  if (!(t < Real(1))) return p.range.hi;
  const Real u = p.range.lo + t * (p.range.hi - p.range.lo);
  return std::clamp(u, p.range.lo, p.range.hi);
}

/// The root-finding floor in t: the spacing of doubles near the piece's parameters, in t.
template <std::floating_point Real>
[[nodiscard]] Real t_floor(const splinekit::bezier_piece<Real>& p) {
  const Real eps = std::numeric_limits<Real>::epsilon();
  return eps * std::max(std::abs(p.range.lo), std::abs(p.range.hi)) / (p.range.hi - p.range.lo);
}

template <std::floating_point Real>
struct solve_pieces_result {
  std::vector<Real> roots;
  std::vector<interval<Real>> intervals;
};

template <std::floating_point Real>
[[nodiscard]] solve_pieces_result<Real> solve_pieces(
    const std::vector<splinekit::bezier_piece<Real>>& ps, std::size_t comp, Real y,
    bool discontinuity, bool monomial = false) {
  solve_pieces_result<Real> r;
  bernstein_root_finder<Real> eng;
  std::vector<Real> q, ts;
  Real prev_last(0), prev_tol(0);
  bool prev_flat = true;
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const auto& p = ps[k];
    const Real tol = component_coefficients(p, comp, y, q, monomial);
    const bool flat =
        std::all_of(q.begin(), q.end(), [&](const Real& v) { return std::abs(v) <= tol; });
    if (discontinuity && k > 0 && !flat && !prev_flat) {
      // a jump across y at the breakpoint: a root there (SciPy's discontinuity=True)
      const Real f = q.front();
      if ((prev_last > prev_tol && f < -tol) || (prev_last < -prev_tol && f > tol))
        r.roots.push_back(p.range.lo);
    }
    if (flat) {
      if (!r.intervals.empty() && r.intervals.back().hi == p.range.lo)
        r.intervals.back().hi = p.range.hi;
      else
        r.intervals.push_back(p.range);
    } else {
      ts.clear();
      eng.find(std::span<const Real>(q), tol, t_floor(p), ts);
      for (const Real& t : ts) r.roots.push_back(piece_parameter(p, t));
    }
    prev_last = q.back();
    prev_tol = tol;
    prev_flat = flat;
  }
  std::sort(r.roots.begin(), r.roots.end());
  std::vector<Real> kept;
  const Real eps = std::numeric_limits<Real>::epsilon();
  // |s - y| at u relative to its piece's tolerance (<= 1: at the rounding level)
  auto level = [&](const Real& u) {
    auto it = std::lower_bound(
        ps.begin(), ps.end(), u,
        [](const splinekit::bezier_piece<Real>& p, const Real& x) { return p.range.hi < x; });
    if (it == ps.end()) --it;
    const Real tol = component_coefficients(*it, comp, y, q, monomial);
    const Real t = (u - it->range.lo) / (it->range.hi - it->range.lo);
    return std::abs(eng.value(std::span<const Real>(q), std::clamp(t, Real(0), Real(1)))) /
           std::max(tol, std::numeric_limits<Real>::min());
  };
  for (const Real& u : r.roots) {
    const bool in_flat = std::any_of(r.intervals.begin(), r.intervals.end(),
                                     [&](const interval<Real>& iv) { return iv.contains(u); });
    if (in_flat) continue;
    if (!kept.empty()) {
      // One root per place: the same breakpoint from both of its pieces, a root a few ulps
      // from it found on each side, or two reports a hair apart (one at a breakpoint within
      // tol, one bracketed beside it) with s - y at the rounding level between them.
      const Real prev = kept.back(), gap = u - prev;
      if (gap <= Real(4) * eps * std::max(std::abs(u), std::abs(prev))) continue;
      if (gap <= std::sqrt(eps) * (ps.back().range.hi - ps.front().range.lo) &&
          level(prev + gap / 2) <= Real(1))
        continue;
    }
    kept.push_back(u);
  }
  r.roots = std::move(kept);
  return r;
}

template <std::floating_point Real>
struct extrema_pieces_result {
  std::vector<Real> minima, maxima;
};

/// Local extrema of component comp over the pieces: monotone runs (between the derivative's
/// roots, and the jumps at breakpoints), merged when they go the same way, flat runs skipped; a
/// change from rising to falling is a maximum at the end of the rising run (for a flat top: its
/// left end), falling to rising a minimum. With `ends`, the two ends count too (a minimum where
/// the function rises away from an end, a maximum where it falls away).
template <std::floating_point Real>
[[nodiscard]] extrema_pieces_result<Real> extrema_pieces(
    const std::vector<splinekit::bezier_piece<Real>>& ps, std::size_t comp, bool ends,
    bool monomial = false) {
  struct run {
    Real lo, hi;
    int dir;
  };
  std::vector<run> runs;
  bernstein_root_finder<Real> eng;
  std::vector<Real> q, den, dq, dd, prod1, prod2, numer, crit, values;
  const Real eps = std::numeric_limits<Real>::epsilon();
  Real prev_value(0), prev_tol(0);
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const auto& p = ps[k];
    const std::size_t n = p.size();
    const Real tol = component_coefficients(p, comp, Real(0), q, monomial);  // q: numerator N
    den.assign(n, Real(1));
    if (p.is_rational()) den.assign(p.weights.begin(), p.weights.end());
    auto f = [&](Real t) {
      return eng.value(std::span<const Real>(q), t) / eng.value(std::span<const Real>(den), t);
    };
    crit.clear();
    if (n >= 2) {
      dq.resize(n - 1);
      for (std::size_t i = 0; i + 1 < n; ++i) dq[i] = q[i + 1] - q[i];
      if (p.is_rational()) {  // (N / D)' has the numerator N' D - N D'
        dd.resize(n - 1);
        for (std::size_t i = 0; i + 1 < n; ++i) dd[i] = den[i + 1] - den[i];
        prod1 = bernstein_product<Real>(std::span<const Real>(dq), std::span<const Real>(den));
        prod2 = bernstein_product<Real>(std::span<const Real>(q), std::span<const Real>(dd));
        numer.resize(prod1.size());
        for (std::size_t i = 0; i < numer.size(); ++i) numer[i] = prod1[i] - prod2[i];
      } else {
        numer = dq;
      }
      Real big(0);
      for (const Real& v : numer) big = std::max(big, std::abs(v));
      eng.find(std::span<const Real>(numer), Real(8) * static_cast<Real>(numer.size()) * eps * big,
               t_floor(p), crit);
    }
    values.clear();
    std::vector<Real> ts{Real(0)};
    for (const Real& c : crit)
      if (c > ts.back() && c < Real(1)) ts.push_back(c);
    ts.push_back(Real(1));
    for (const Real& t : ts) values.push_back(f(t));
    // the value scale of this piece: tol is for the numerator; divided by the smallest weight
    Real wmin = *std::min_element(den.begin(), den.end());
    const Real ftol = tol / wmin;
    if (k > 0) {
      const Real jump = values.front() - prev_value;
      if (std::abs(jump) > std::max(ftol, prev_tol))
        runs.push_back({p.range.lo, p.range.lo, jump > Real(0) ? 1 : -1});
    }
    for (std::size_t j = 0; j + 1 < ts.size(); ++j) {
      const Real diff = values[j + 1] - values[j];
      const int dir = std::abs(diff) <= ftol ? 0 : (diff > Real(0) ? 1 : -1);
      runs.push_back({piece_parameter(p, ts[j]), piece_parameter(p, ts[j + 1]), dir});
    }
    prev_value = values.back();
    prev_tol = ftol;
  }
  extrema_pieces_result<Real> r;
  std::vector<run> moving;
  for (const auto& x : runs) {
    if (x.dir == 0) continue;
    if (!moving.empty() && moving.back().dir == x.dir)
      moving.back().hi = x.hi;
    else
      moving.push_back(x);
  }
  for (std::size_t i = 0; i + 1 < moving.size(); ++i)
    (moving[i].dir > 0 ? r.maxima : r.minima).push_back(moving[i].hi);
  if (ends && !moving.empty() && !ps.empty()) {
    const Real lo = ps.front().range.lo, hi = ps.back().range.hi;
    auto& first = moving.front().dir > 0 ? r.minima : r.maxima;
    first.insert(first.begin(), lo);
    (moving.back().dir > 0 ? r.maxima : r.minima).push_back(hi);
  }
  for (auto* v : {&r.minima, &r.maxima}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  return r;
}

}  // namespace splinekit::detail
