// SPDX-License-Identifier: MIT
#pragma once
// The B-spline algorithms on raw arrays (flat control points, `dim` values each), shared by
// bspline and nurbs (which runs them on homogeneous points): de Boor evaluation, knot
// refinement, knot removal, Bézier extraction, degree elevation of Bézier segments.
// References: Piegl & Tiller, "The NURBS Book", 2nd ed., A2.1–A5.9.

#include <algorithm>
#include <cstddef>
#include <span>
#include <splinekit/error.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/scalar.hpp>
#include <vector>

namespace splinekit::detail {

/// de Boor's algorithm: the point at u on span k into out[0..dim). Works for u outside the
/// span too (extrapolation continues the span's polynomial). O(p^2 dim).
template <scalar Real>
void de_boor(const knot_vector<Real>& t, std::span<const Real> cp, std::size_t dim, std::size_t k,
             const Real& u, std::span<Real> out, std::vector<Real>& work) {
  const auto p = static_cast<std::size_t>(t.degree());
  work.assign(cp.begin() + static_cast<std::ptrdiff_t>((k - p) * dim),
              cp.begin() + static_cast<std::ptrdiff_t>((k + 1) * dim));
  for (std::size_t r = 1; r <= p; ++r) {
    for (std::size_t j = p; j >= r; --j) {
      const std::size_t i = k - p + j;  // control point index of work[j]
      const Real den = t[i + p + 1 - r] - t[i];
      const Real alpha = (u - t[i]) / den;
      for (std::size_t c = 0; c < dim; ++c) {
        Real& hi = work[j * dim + c];
        hi = (Real(1) - alpha) * work[(j - 1) * dim + c] + alpha * hi;
      }
    }
  }
  for (std::size_t c = 0; c < dim; ++c) out[c] = work[p * dim + c];
}

/// Knot refinement: inserts the sorted knots x (each within the domain) at once.
/// Returns the new control points; `t` becomes the refined knot vector. (A5.4.)
template <scalar Real>
[[nodiscard]] std::vector<Real> refine(knot_vector<Real>& t, std::span<const Real> cp,
                                       std::size_t dim, std::span<const Real> x) {
  if (x.empty()) return std::vector<Real>(cp.begin(), cp.end());
  const auto p = static_cast<std::size_t>(t.degree());
  const std::size_t n = t.count() - 1;  // last control point index
  const std::size_t m = n + p + 1;      // last knot index
  const std::size_t r = x.size() - 1;
  const std::size_t a = t.find_span(x.front());
  const std::size_t b = t.find_span(x.back()) + 1;
  std::vector<Real> q((n + r + 2) * dim), ubar(m + r + 2);
  auto copy_point = [&](std::vector<Real>& dst, std::size_t di, std::span<const Real> src,
                        std::size_t si) {
    for (std::size_t c = 0; c < dim; ++c) dst[di * dim + c] = src[si * dim + c];
  };
  for (std::size_t j = 0; j + p <= a; ++j) copy_point(q, j, cp, j);
  for (std::size_t j = b - 1; j <= n; ++j) copy_point(q, j + r + 1, cp, j);
  for (std::size_t j = 0; j <= a; ++j) ubar[j] = t[j];
  for (std::size_t j = b + p; j <= m; ++j) ubar[j + r + 1] = t[j];
  std::size_t i = b + p - 1, k = b + p + r;
  for (std::size_t jj = r + 1; jj-- > 0;) {
    while (x[jj] <= t[i] && i > a) {
      copy_point(q, k - p - 1, cp, i - p - 1);
      ubar[k] = t[i];
      --k;
      --i;
    }
    for (std::size_t c = 0; c < dim; ++c) q[(k - p - 1) * dim + c] = q[(k - p) * dim + c];
    for (std::size_t l = 1; l <= p; ++l) {
      const std::size_t ind = k - p + l;
      Real alpha = ubar[k + l] - x[jj];
      if (alpha == Real(0)) {
        for (std::size_t c = 0; c < dim; ++c) q[(ind - 1) * dim + c] = q[ind * dim + c];
      } else {
        alpha = alpha / (ubar[k + l] - t[i - p + l]);
        for (std::size_t c = 0; c < dim; ++c)
          q[(ind - 1) * dim + c] =
              alpha * q[(ind - 1) * dim + c] + (Real(1) - alpha) * q[ind * dim + c];
      }
    }
    ubar[k] = x[jj];
    if (k > 0) --k;
  }
  t = knot_vector<Real>(std::move(ubar), t.degree());
  return q;
}

/// Euclidean distance between two flat points of `dim` values (exact types: the squared
/// distance compared with the squared tolerance would need no root; we use max-norm there).
template <scalar Real>
[[nodiscard]] Real point_distance(const Real* a, const Real* b, std::size_t dim) {
  if constexpr (std::floating_point<Real>) {
    Real s(0);
    for (std::size_t c = 0; c < dim; ++c) s += (a[c] - b[c]) * (a[c] - b[c]);
    return std::sqrt(s);
  } else {
    Real s(0);
    for (std::size_t c = 0; c < dim; ++c) s = std::max(s, abs_value(a[c] - b[c]));
    return s;
  }
}

/// Removes the knot u (which must be a knot inside the domain) up to `times` times while the
/// control-point discrepancy of Tiller's algorithm stays within `tol` (so the curve moves by
/// at most tol; tol = 0 in exact arithmetic removes only what is truly removable). Returns
/// how many were removed; `t` and `cp` are updated. At most multiplicity(u) removals are
/// attempted, whatever `times` says (the scratch array holds that many rounds). (A5.8.)
template <scalar Real>
std::size_t remove_knot(knot_vector<Real>& t, std::vector<Real>& cp, std::size_t dim, const Real& u,
                        std::size_t times, const Real& tol, bool force) {
  const auto p = static_cast<long long>(t.degree());
  const std::size_t s_mult = t.multiplicity(u);
  if (s_mult == 0 || times == 0) return 0;
  const auto tv = t.values();
  // r: index of the last occurrence of u.
  const auto r = static_cast<long long>(std::upper_bound(tv.begin(), tv.end(), u) - tv.begin()) - 1;
  const auto s = static_cast<long long>(s_mult);
  const long long n = static_cast<long long>(t.count()) - 1;
  const long long m = n + p + 1;
  const long long ord = p + 1;
  const long long fout = (2 * r - s - p) / 2;
  long long last = r - s, first = r - p;
  // Never more rounds than u has copies: temp (below) is sized for s rounds (K1).
  const auto num = static_cast<long long>(std::min(times, s_mult));
  // temp holds points 0 .. last + 1 - off = p - s + 2 + 2 t for t < s removals, i.e. up to
  // index p + s. A5.8 declares 2p + 1 entries, which overflows when a knot of multiplicity
  // p + 1 (a jump) is removed twice or more; p + s + 1 entries always suffice.
  std::vector<Real> temp(static_cast<std::size_t>(p + static_cast<long long>(s_mult) + 1) * dim);
  auto P = [&](long long i) { return cp.data() + i * static_cast<long long>(dim); };
  auto T = [&](long long i) { return temp.data() + i * static_cast<long long>(dim); };
  auto U = [&](long long i) { return tv[static_cast<std::size_t>(i)]; };
  long long removed = 0;
  for (; removed < num; ++removed) {
    const long long tt = removed;
    const long long off = first - 1;
    if (first < 1 || last + 1 > n) break;  // u is too close to an end to be removable
    std::copy(P(off), P(off) + dim, T(0));
    std::copy(P(last + 1), P(last + 1) + dim, T(last + 1 - off));
    long long i = first, j = last, ii = 1, jj = last - off;
    while (j - i > tt) {
      const Real alfi = (u - U(i)) / (U(i + ord + tt) - U(i));
      const Real alfj = (u - U(j - tt)) / (U(j + ord) - U(j - tt));
      for (std::size_t c = 0; c < dim; ++c) {
        T(ii)[c] = (P(i)[c] - (Real(1) - alfi) * T(ii - 1)[c]) / alfi;
        T(jj)[c] = (P(j)[c] - alfj * T(jj + 1)[c]) / (Real(1) - alfj);
      }
      ++i, ++ii, --j, --jj;
    }
    bool ok = force;
    if (!ok) {
      if (j - i < tt) {
        ok = point_distance(T(ii - 1), T(jj + 1), dim) <= tol;
      } else {
        const Real alfi = (u - U(i)) / (U(i + ord + tt) - U(i));
        std::vector<Real> mix(dim);
        for (std::size_t c = 0; c < dim; ++c)
          mix[c] = alfi * T(ii + tt + 1)[c] + (Real(1) - alfi) * T(ii - 1)[c];
        ok = point_distance(P(i), mix.data(), dim) <= tol;
      }
    }
    if (!ok) break;
    i = first;
    j = last;
    while (j - i > tt) {
      std::copy(T(i - off), T(i - off) + dim, P(i));
      std::copy(T(j - off), T(j - off) + dim, P(j));
      ++i, --j;
    }
    --first;
    ++last;
  }
  if (removed == 0) return 0;
  std::vector<Real> knots(tv.begin(), tv.end());
  for (long long k = r + 1; k <= m; ++k)
    knots[static_cast<std::size_t>(k - removed)] = knots[static_cast<std::size_t>(k)];
  knots.resize(knots.size() - static_cast<std::size_t>(removed));
  long long j = fout, i = j;
  for (long long k = 1; k < removed; ++k) {
    if (k % 2 == 1)
      ++i;
    else
      --j;
  }
  for (long long k = i + 1; k <= n; ++k, ++j) std::copy(P(k), P(k) + dim, P(j));
  cp.resize(cp.size() - static_cast<std::size_t>(removed) * dim);
  t = knot_vector<Real>(std::move(knots), t.degree());
  return static_cast<std::size_t>(removed);
}

/// Brings each interior knot us[k] (ascending, knots of `knots`) down to multiplicity
/// want[k] by forced removal (A5.8), each on a window of the curve around it: A5.8 reads
/// and writes only the points and knots within p + multiplicity + 2 places of the knot, so
/// the window (p + 3 knots on each side of u's block) gives the same result bit for bit as
/// the whole curve, and the pass costs O(n p^2) instead of copying every knot and point
/// once per knot (O(n^2); bspline::elevate of a long curve).
template <scalar Real>
void remove_knots_in_windows(std::vector<Real>& knots, std::vector<Real>& cp, std::size_t dim,
                             int degree, std::span<const Real> us,
                             std::span<const std::size_t> want) {
  const auto q = static_cast<std::size_t>(degree);
  const std::size_t npts = cp.size() / dim;
  std::vector<Real> rk, rc;  // the result so far: its tail is the next knot's window
  rk.reserve(knots.size());
  rc.reserve(cp.size());
  std::size_t ik = 0, ic = 0;  // the next knot and point of the input to take
  auto pull_points = [&] {     // the points of the knots taken (point i: knots i..i+q+1)
    for (; rc.size() / dim + q + 1 < rk.size() && ic < npts; ++ic)
      rc.insert(rc.end(), cp.begin() + static_cast<std::ptrdiff_t>(ic * dim),
                cp.begin() + static_cast<std::ptrdiff_t>((ic + 1) * dim));
  };
  for (std::size_t k = 0; k < us.size(); ++k) {
    const Real u = us[k];
    while (ik < knots.size() && !(u < knots[ik])) rk.push_back(knots[ik++]);
    const auto lo = std::lower_bound(rk.begin(), rk.end(), u);
    const auto f = static_cast<std::size_t>(lo - rk.begin());
    const auto have = static_cast<std::size_t>(std::upper_bound(lo, rk.end(), u) - lo);
    while (rk.size() < f + have + q + 3 && ik < knots.size()) rk.push_back(knots[ik++]);
    pull_points();
    if (have <= want[k]) continue;
    const std::size_t a = f >= q + 3 ? f - q - 3 : 0;
    knot_vector<Real> lt(std::vector<Real>(rk.begin() + static_cast<std::ptrdiff_t>(a), rk.end()),
                         degree);
    std::vector<Real> lc(rc.begin() + static_cast<std::ptrdiff_t>(a * dim), rc.end());
    (void)remove_knot(lt, lc, dim, u, have - want[k], Real(0), true);
    rk.resize(a);
    rk.insert(rk.end(), lt.values().begin(), lt.values().end());
    rc.resize(a * dim);
    rc.insert(rc.end(), lc.begin(), lc.end());
  }
  rk.insert(rk.end(), knots.begin() + static_cast<std::ptrdiff_t>(ik), knots.end());
  pull_points();
  knots = std::move(rk);
  cp = std::move(rc);
}

/// Degree elevation of one Bézier segment (p + 1 points) by `times`:
/// Q_i = sum_j C(p,j) C(times,i-j) / C(p+times,i) P_j.
template <scalar Real>
[[nodiscard]] std::vector<Real> elevate_bezier(std::span<const Real> cp, std::size_t dim,
                                               std::size_t p, std::size_t times) {
  auto binom = [](std::size_t nn, std::size_t kk) {
    Real b(1);
    for (std::size_t i = 1; i <= kk; ++i) b = b * from_int<Real>(nn + 1 - i) / from_int<Real>(i);
    return b;
  };
  const std::size_t q = p + times;
  std::vector<Real> out((q + 1) * dim, Real(0));
  for (std::size_t i = 0; i <= q; ++i) {
    const Real den = binom(q, i);
    const std::size_t jlo = i > times ? i - times : 0;
    const std::size_t jhi = std::min(p, i);
    for (std::size_t j = jlo; j <= jhi; ++j) {
      const Real w = binom(p, j) * binom(times, i - j) / den;
      for (std::size_t c = 0; c < dim; ++c) out[i * dim + c] += w * cp[j * dim + c];
    }
  }
  return out;
}

}  // namespace splinekit::detail
