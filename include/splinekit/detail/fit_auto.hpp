// SPDX-License-Identifier: MIT
#pragma once
// The algorithms behind fit_auto.hpp: Dierckx's knot placement and smoothing-parameter
// iteration (FITPACK curfit/parcur, written anew from the description in Dierckx, "Curve and
// Surface Fitting with Splines", 1993, ch. 5), the tolerance fit, global knot removal and the
// least-squares fit with pinned ends.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/banded.hpp>
#include <splinekit/detail/bspline_algorithms.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>
#include <splinekit/fit.hpp>
#include <splinekit/interpolate.hpp>
#include <splinekit/knots.hpp>
#include <utility>
#include <vector>

namespace splinekit::detail {

// --- Dierckx's smoothing fit ------------------------------------------------------------------

/// A Givens rotation that zeroes `piv` against `ww` (ww becomes the new diagonal):
/// cos = ww / dd, sin = piv / dd with dd = sqrt(piv^2 + ww^2), computed without overflow.
template <std::floating_point Real>
void givens(Real piv, Real& ww, Real& cs, Real& sn) {
  const Real store = std::abs(piv);
  Real dd;
  if (store >= ww)
    dd = store * std::sqrt(Real(1) + (ww / piv) * (ww / piv));
  else
    dd = ww * std::sqrt(Real(1) + (piv / ww) * (piv / ww));
  cs = ww / dd;
  sn = piv / dd;
  ww = dd;
}

/// Applies the rotation (cs, sn) to the pair (a, b): b' = cs b + sn a, a' = cs a - sn b.
template <std::floating_point Real>
void rotate(Real cs, Real sn, Real& a, Real& b) {
  const Real s1 = a, s2 = b;
  b = cs * s2 + sn * s1;
  a = cs * s1 - sn * s2;
}

/// The k + 1 non-zero B-splines of degree k at x on the interval t[l] <= x < t[l + 1]
/// (the triangular recursion of de Boor and Cox, in the form of Dierckx's fpbspl).
template <std::floating_point Real>
void nonzero_bsplines(const std::vector<Real>& t, std::size_t k, std::size_t l, Real x, Real* h) {
  Real hh[8];
  h[0] = Real(1);
  for (std::size_t j = 1; j <= k; ++j) {
    for (std::size_t i = 0; i < j; ++i) hh[i] = h[i];
    h[0] = Real(0);
    for (std::size_t i = 1; i <= j; ++i) {
      const Real tl = t[l + i], tr = t[l + i - j];
      if (tl == tr) {
        h[i] = Real(0);
        continue;
      }
      const Real f = hh[i - 1] / (tl - tr);
      h[i - 1] += f * (tl - x);
      h[i] = f * (x - tr);
    }
  }
}

/// Back substitution for the upper triangular band R (row i: R(i, i + j) = r[i * w + j],
/// j < w) of order n: z (n x dim, row-major) is overwritten by R^{-1} z.
template <std::floating_point Real>
void band_back_substitute(const std::vector<Real>& r, std::size_t w, std::size_t n,
                          std::vector<Real>& z, std::size_t dim) {
  for (std::size_t c = 0; c < dim; ++c) {
    for (std::size_t i = n; i-- > 0;) {
      Real s = z[i * dim + c];
      const std::size_t top = std::min(w - 1, n - 1 - i);
      for (std::size_t l = 1; l <= top; ++l) s -= z[(i + l) * dim + c] * r[i * w + l];
      z[i * dim + c] = s / r[i * w];
    }
  }
}

/// The outcome of the smoothing fit, as FITPACK's ier: 0 fp = s within tol s; -1 the
/// interpolating spline (fp <= s only there); -2 the least-squares polynomial (s >= fp0);
/// 1 the knot budget ran out before fp <= s; 2, 3 the iteration on p failed / hit maxit.
template <std::floating_point Real>
struct curfit_state {
  std::vector<Real> t;  // n knots
  std::vector<Real> c;  // (n - k - 1) x dim coefficients
  std::size_t n = 0;
  Real fp = 0, p = -1;  // p < 0: no smoothing parameter (a least-squares spline)
  int ier = 0;
};

/// Dierckx's curfit (dim = 1) and parcur (dim > 1) with iopt = 0: knots added where the
/// residual is largest until fp <= s, then p found with fp(p) = s by rational interpolation.
/// x strictly increasing, w > 0, m > k, 1 <= k <= 5, s >= 0, nest >= 2k + 2 (the knot budget).
template <std::floating_point Real, std::size_t K>
curfit_state<Real> curfit_of_degree(std::span<const Real> x, std::span<const Real> y,
                                    std::size_t dim, std::span<const Real> w, Real xb, Real xe,
                                    Real s, std::size_t nest, Real tol, int maxit) {
  // The degree as a constant: the loops over the k + 1 B-splines unroll (same operations in
  // the same order, so the same results).
  constexpr std::size_t k = K;
  const std::size_t m = x.size(), k1 = k + 1, k2 = k + 2;
  const std::size_t nmin = 2 * k1, nmax = m + k1;
  const Real acc = tol * s;
  curfit_state<Real> st;
  std::vector<Real>& t = st.t;
  t.assign(std::max(nest, nmax) + 2, Real(0));
  std::vector<Real> fpint(t.size(), Real(0));
  std::vector<std::size_t> nrdata;
  nrdata.assign(t.size(), 0);
  std::vector<Real> q(m * k1), a, z, cc, yi(dim);
  std::size_t n = 0, nplus = 0;
  Real fp = 0, fp0 = 0, fpold = 0, fpms = 0;
  int ier = 0;
  // Interior knots of the interpolating spline: at the data (odd k) or between them (even k).
  auto interpolation_knots = [&] {
    n = nmax;
    const std::size_t k3 = k / 2;
    for (std::size_t l = 0; l + k1 < m; ++l)
      t[k1 + l] = k % 2 == 1 ? x[k3 + 1 + l] : (x[k3 + 1 + l] + x[k3 + l]) * Real(0.5);
  };
  // The spline's value minus the datum, squared and weighted, at datum it on interval l.
  auto residual2 = [&](std::size_t it, std::size_t l, const std::vector<Real>& coef, bool part2) {
    Real term = 0;
    const std::size_t l0 = l - k;
    for (std::size_t c = 0; c < dim; ++c) {
      Real v = 0;
      for (std::size_t j = 0; j < k1; ++j) v += coef[(l0 + j) * dim + c] * q[it * k1 + j];
      const Real r = v - y[it * dim + c];
      if (dim == 1 || !part2)
        term += (w[it] * r) * (w[it] * r);
      else
        term += r * r;
    }
    return dim == 1 || !part2 ? term : term * w[it] * w[it];
  };
  if (s > Real(0)) {
    n = nmin;
    nrdata[0] = m - 2;
  } else {
    interpolation_knots();
  }
  bool to_part2 = false;
  for (std::size_t guard = 0; guard < 2 * m + 4; ++guard) {
    if (n == nmin) ier = -2;
    const std::size_t nrint = n - nmin + 1, nk1 = n - k1;
    for (std::size_t j = 0; j < k1; ++j) {
      t[j] = xb;
      t[n - 1 - j] = xe;
    }
    // The least-squares spline by Givens rotations of the observation rows into R.
    fp = 0;
    a.assign(nk1 * k1, Real(0));
    z.assign(nk1 * dim, Real(0));
    std::size_t l = k;
    Real h[8];
    for (std::size_t it = 0; it < m; ++it) {
      const Real xi = x[it], wi = w[it];
      for (std::size_t c = 0; c < dim; ++c) yi[c] = y[it * dim + c] * wi;
      while (!(xi < t[l + 1]) && l != nk1 - 1) ++l;
      nonzero_bsplines(t, k, l, xi, h);
      for (std::size_t i = 0; i < k1; ++i) {
        q[it * k1 + i] = h[i];
        h[i] *= wi;
      }
      std::size_t j = l - k;
      for (std::size_t i = 0; i < k1; ++i, ++j) {
        const Real piv = h[i];
        if (piv == Real(0)) continue;
        Real cs, sn;
        givens(piv, a[j * k1], cs, sn);
        for (std::size_t c = 0; c < dim; ++c) rotate(cs, sn, yi[c], z[j * dim + c]);
        if (i == k) break;
        for (std::size_t i1 = i + 1, i2 = 1; i1 < k1; ++i1, ++i2)
          rotate(cs, sn, h[i1], a[j * k1 + i2]);
      }
      for (std::size_t c = 0; c < dim; ++c) fp += yi[c] * yi[c];
    }
    if (ier == -2) fp0 = fp;
    cc = z;
    band_back_substitute(a, k1, nk1, cc, dim);
    st.n = n;
    st.fp = fp;
    fpms = fp - s;
    if (std::abs(fpms) < acc) break;
    if (fpms < Real(0)) {
      to_part2 = ier != -2;
      break;
    }
    if (n == nmax) {
      ier = -1;
      break;
    }
    if (n >= nest) {
      ier = 1;
      break;
    }
    // How many knots to add: one at first, then as many as the last step's gain suggests.
    if (ier != 0) {
      nplus = 1;
      ier = 0;
    } else {
      std::size_t npl1 = nplus * 2;
      // (capped at 2 nplus before the conversion: the minimum below never takes more)
      if (fpold - fp > acc)
        npl1 = static_cast<std::size_t>(
            std::min(static_cast<Real>(nplus) * fpms / (fpold - fp), static_cast<Real>(npl1)));
      nplus = std::min(nplus * 2, std::max({npl1, nplus / 2, std::size_t{1}}));
    }
    fpold = fp;
    // The residual of each knot interval; a datum on a knot counts half to each side.
    Real fpart = 0;
    std::size_t iv = 0;
    l = k1;
    for (std::size_t it = 0; it < m; ++it) {
      bool fresh = false;
      if (!(x[it] < t[l]) && l < nk1) {
        fresh = true;
        ++l;
      }
      const Real term = residual2(it, l - 1, cc, false);
      fpart += term;
      if (fresh) {
        const Real store = term * Real(0.5);
        fpint[iv++] = fpart - store;
        fpart = store;
      }
    }
    fpint[nrint - 1] = fpart;
    // New knots, each at the middle datum of the interval with the largest residual.
    std::size_t nr = nrint;
    for (std::size_t add = 0; add < nplus; ++add) {
      Real fpmax = 0;
      std::size_t number = nr, maxpt = 0, maxbeg = 0, jbegin = 0;
      for (std::size_t j = 0; j < nr; ++j) {
        if (fpmax < fpint[j] && nrdata[j] != 0) {
          fpmax = fpint[j];
          number = j;
          maxpt = nrdata[j];
          maxbeg = jbegin;
        }
        jbegin += nrdata[j] + 1;
      }
      if (number == nr) {  // no interval holds a datum: only interpolation is left
        interpolation_knots();
        break;
      }
      const std::size_t ihalf = maxpt / 2 + 1, nrx = maxbeg + ihalf, next = number + 1;
      for (std::size_t j = nr; j-- > next;) {
        fpint[j + 1] = fpint[j];
        nrdata[j + 1] = nrdata[j];
        t[j + k + 1] = t[j + k];
      }
      nrdata[number] = ihalf - 1;
      nrdata[next] = maxpt - ihalf;
      const auto am = static_cast<Real>(maxpt);
      fpint[number] = fpmax * static_cast<Real>(nrdata[number]) / am;
      fpint[next] = fpmax * static_cast<Real>(nrdata[next]) / am;
      t[next + k] = x[nrx];
      ++n;
      ++nr;
      if (n == nmax) {
        interpolation_knots();
        break;
      }
      if (n >= nest) break;
    }
  }
  st.ier = ier;
  st.c = cc;
  if (!to_part2) {
    t.resize(n);
    return st;
  }
  // Part 2: the smoothing spline on these knots. The jumps of the k-th derivative at the
  // interior knots, weighted 1/p, join the observation rows; p is found with fp(p) = s.
  const std::size_t nk1 = n - k1, n8 = n - nmin;
  std::vector<Real> b(n8 * k2);
  {
    const auto nrint = static_cast<Real>(nk1 - k);
    const Real fac = nrint / (t[nk1] - t[k]);
    Real hd[12];
    for (std::size_t L = k1; L < nk1; ++L) {
      const std::size_t row = L - k1;
      for (std::size_t j = 0; j < k1; ++j) {
        hd[j] = t[L] - t[L + j - k - 1];
        hd[j + k1] = t[L] - t[L + j + 1];
      }
      for (std::size_t j = 0; j < k2; ++j) {
        Real prod = hd[j];
        for (std::size_t i = 1; i <= k; ++i) prod = prod * hd[j + i] * fac;
        b[row * k2 + j] = (t[row + j + k1] - t[row + j]) / prod;
      }
    }
  }
  Real p1 = 0, f1 = fp0 - s, p3 = -1, f3 = fpms, p = 0;
  for (std::size_t i = 0; i < nk1; ++i) p += a[i * k1];
  p = static_cast<Real>(nk1) / p;
  bool ich1 = false, ich3 = false;
  std::vector<Real> g(nk1 * k2);
  for (int iter = 1; iter <= maxit; ++iter) {
    const Real pinv = Real(1) / p;
    cc = z;
    for (std::size_t i = 0; i < nk1; ++i) {
      for (std::size_t j = 0; j < k1; ++j) g[i * k2 + j] = a[i * k1 + j];
      g[i * k2 + k1] = Real(0);
    }
    Real h[8];
    for (std::size_t it = 0; it < n8; ++it) {
      for (std::size_t i = 0; i < k2; ++i) h[i] = b[it * k2 + i] * pinv;
      for (std::size_t c = 0; c < dim; ++c) yi[c] = Real(0);
      for (std::size_t j = it; j < nk1; ++j) {
        Real cs, sn;
        givens(h[0], g[j * k2], cs, sn);
        for (std::size_t c = 0; c < dim; ++c) rotate(cs, sn, yi[c], cc[j * dim + c]);
        if (j == nk1 - 1) break;
        const std::size_t i2 = j + 1 > n8 ? nk1 - j - 1 : k1;
        for (std::size_t i = 1; i <= i2; ++i) {
          rotate(cs, sn, h[i], g[j * k2 + i]);
          h[i - 1] = h[i];
        }
        h[i2] = Real(0);
      }
    }
    band_back_substitute(g, k2, nk1, cc, dim);
    fp = 0;
    std::size_t l = k1;
    for (std::size_t it = 0; it < m; ++it) {
      if (!(x[it] < t[l]) && l < nk1) ++l;
      fp += residual2(it, l - 1, cc, true);
    }
    st.fp = fp;
    st.p = p;
    st.c = cc;
    fpms = fp - s;
    if (std::abs(fpms) < acc) break;
    if (iter == maxit) {
      ier = 3;
      break;
    }
    const Real p2 = p, f2 = fpms;
    if (!ich3) {
      if (!((f2 - f3) > acc)) {  // p too large
        p3 = p2;
        f3 = f2;
        p = p * Real(0.04);
        if (p <= p1) p = p1 * Real(0.9) + p2 * Real(0.1);
        continue;
      }
      if (f2 < Real(0)) ich3 = true;
    }
    if (!ich1) {
      if (!((f1 - f2) > acc)) {  // p too small
        p1 = p2;
        f1 = f2;
        p = p / Real(0.04);
        if (p3 < Real(0)) continue;
        if (p >= p3) p = p2 * Real(0.1) + p3 * Real(0.9);
        continue;
      }
      if (f2 > Real(0)) ich1 = true;
    }
    if (f2 >= f1 || f2 <= f3) {
      ier = 2;
      break;
    }
    // The zero of the rational function r(p) = (u p + v) / (p + w) through the three points.
    if (p3 > Real(0)) {
      const Real h1 = f1 * (f2 - f3), h2 = f2 * (f3 - f1), h3 = f3 * (f1 - f2);
      p = -(p1 * p2 * h3 + p2 * p3 * h1 + p3 * p1 * h2) / (p1 * h1 + p2 * h2 + p3 * h3);
    } else {
      p = (p1 * (f1 - f3) * f2 - p2 * (f2 - f3) * f1) / ((f1 - f2) * f3);
    }
    if (f2 < Real(0)) {
      p3 = p2;
      f3 = f2;
    } else {
      p1 = p2;
      f1 = f2;
    }
  }
  st.ier = ier;
  t.resize(n);
  return st;
}

template <std::floating_point Real>
curfit_state<Real> curfit(std::span<const Real> x, std::span<const Real> y, std::size_t dim,
                          std::span<const Real> w, Real xb, Real xe, std::size_t k, Real s,
                          std::size_t nest, Real tol = Real(0.001), int maxit = 20) {
  switch (k) {
    case 1:
      return curfit_of_degree<Real, 1>(x, y, dim, w, xb, xe, s, nest, tol, maxit);
    case 2:
      return curfit_of_degree<Real, 2>(x, y, dim, w, xb, xe, s, nest, tol, maxit);
    case 3:
      return curfit_of_degree<Real, 3>(x, y, dim, w, xb, xe, s, nest, tol, maxit);
    case 4:
      return curfit_of_degree<Real, 4>(x, y, dim, w, xb, xe, s, nest, tol, maxit);
    default:
      return curfit_of_degree<Real, 5>(x, y, dim, w, xb, xe, s, nest, tol, maxit);
  }
}

// --- the tolerance fit ---------------------------------------------------------------------

/// |P_i - C(u_i)| for every datum (Euclidean over dim).
template <std::floating_point Real>
std::vector<Real> pointwise_errors(const bspline<Real>& s, std::span<const Real> u,
                                   std::span<const Real> y, std::size_t dim) {
  std::vector<Real> e(u.size()), v(dim);
  for (std::size_t i = 0; i < u.size(); ++i) {
    s.eval(u[i], std::span<Real>(v));
    Real sum = 0;
    for (std::size_t c = 0; c < dim; ++c) sum += (v[c] - y[i * dim + c]) * (v[c] - y[i * dim + c]);
    e[i] = std::sqrt(sum);
  }
  return e;
}

/// A clamped knot vector of degree p on [lo, hi] with the given interior knots.
template <std::floating_point Real>
knot_vector<Real> clamped_with(Real lo, Real hi, const std::vector<Real>& interior, int p) {
  std::vector<Real> t(static_cast<std::size_t>(p) + 1, lo);
  t.insert(t.end(), interior.begin(), interior.end());
  t.insert(t.end(), static_cast<std::size_t>(p) + 1, hi);
  return knot_vector<Real>(std::move(t), p);
}

/// The least-squares spline on `knots` and its largest pointwise error (index, value).
template <std::floating_point Real>
struct scored_fit {
  bspline<Real> spline;
  Real max_error;
  std::size_t worst;
};

template <std::floating_point Real>
scored_fit<Real> score(std::span<const Real> u, std::span<const Real> y, std::size_t dim,
                       knot_vector<Real> knots) {
  auto s = fit<Real>(u, y, dim, std::move(knots));
  const auto e = pointwise_errors(s, u, y, dim);
  const auto it = std::max_element(e.begin(), e.end());
  return {std::move(s), *it, static_cast<std::size_t>(it - e.begin())};
}

/// Knots added where the error exceeds T (each such span split between its two middle data)
/// until max error <= T; then each added knot is dropped again where the fit stays within T.
/// Returns the fewest-control-point fit within T it found, or the best fit within the budget.
template <std::floating_point Real>
std::pair<scored_fit<Real>, bool> tolerance_search(std::span<const Real> u, std::span<const Real> y,
                                                   std::size_t dim, Real tol, int degree,
                                                   std::size_t budget) {
  const std::size_t m = u.size(), p = static_cast<std::size_t>(degree);
  const Real lo = u.front(), hi = u.back();
  std::vector<Real> interior;
  std::optional<scored_fit<Real>> best;  // the fit with the largest error seen last
  for (;;) {
    if (p + 1 + interior.size() > budget) break;
    auto f = score(u, y, dim, clamped_with(lo, hi, interior, degree));
    const bool ok = f.max_error <= tol;
    best = std::move(f);
    if (ok) break;
    // Split every span whose data miss the tolerance (and that holds two data inside).
    const auto e = pointwise_errors(best->spline, u, y, dim);
    std::vector<Real> edges{lo};
    edges.insert(edges.end(), interior.begin(), interior.end());
    edges.push_back(hi);
    std::vector<Real> added;
    std::size_t i = 0;
    for (std::size_t sp = 0; sp + 1 < edges.size(); ++sp) {
      std::size_t first = m, last = 0;
      Real worst = 0;
      for (; i < m && (u[i] < edges[sp + 1] || sp + 2 == edges.size()); ++i) {
        worst = std::max(worst, e[i]);
        if (u[i] > edges[sp] && u[i] < edges[sp + 1]) {
          first = std::min(first, i);
          last = i;
        }
      }
      if (!(worst > tol) || first == m || last == first) continue;
      const std::size_t mid = first + (last - first + 1) / 2;
      const Real k = (u[mid - 1] + u[mid]) / Real(2);
      if (k > u[mid - 1] && k < u[mid]) added.push_back(k);
    }
    if (added.empty()) break;
    while (p + 1 + interior.size() + added.size() > budget && added.size() > 1) added.pop_back();
    interior.insert(interior.end(), added.begin(), added.end());
    std::sort(interior.begin(), interior.end());
  }
  if (!best || !(best->max_error <= tol)) {
    // No span could be split further: the interpolating spline is the last resort.
    if (m <= budget) {
      interpolation_options<Real> io;
      io.degree = degree;
      auto s = interpolate<Real>(u, y, dim, io);  // averaging knots: well conditioned
      const auto e = pointwise_errors(s, u, y, dim);
      const auto it = std::max_element(e.begin(), e.end());
      scored_fit<Real> f{std::move(s), *it, static_cast<std::size_t>(it - e.begin())};
      if (!best || f.max_error < best->max_error) best = std::move(f);
    }
    if (!best) best = score(u, y, dim, clamped_with(lo, hi, {}, degree));
    if (!(best->max_error <= tol)) return {std::move(*best), false};
    return {std::move(*best), true};
  }
  // Fewer control points. Two starts: the adaptive knots, and the data-spread knots of
  // fitting_knots() (The NURBS Book 9.69) for the smallest count bisection finds within T.
  // From each, knots are dropped one at a time where the fit stays within T, in passes until
  // none can go (a removal can make an earlier knot removable); the fewer wins.
  auto attempt = [&](const knot_vector<Real>& kv) -> std::optional<scored_fit<Real>> {
    try {
      auto f = score(u, y, dim, kv);
      if (f.max_error <= tol) return f;
    } catch (const invalid_input&) {    // a span without data
    } catch (const numerical_error&) {  // or too ill-conditioned: not a candidate
    }
    return std::nullopt;
  };
  auto prune = [&](std::vector<Real> knots, scored_fit<Real> f) {
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t j = 0; j < knots.size();) {
        std::vector<Real> fewer = knots;
        fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(j));
        if (auto g = attempt(clamped_with(lo, hi, fewer, degree))) {
          knots = std::move(fewer);
          f = std::move(*g);
          changed = true;
        } else {
          ++j;
        }
      }
    }
    return f;
  };
  scored_fit<Real> result = prune(interior, std::move(*best));
  std::optional<scored_fit<Real>> spread;
  for (std::size_t lo2 = p + 1, hi2 = p + interior.size(); lo2 <= hi2;) {
    const std::size_t mid = lo2 + (hi2 - lo2) / 2;
    if (auto f = attempt(fitting_knots(u, mid, degree))) {
      spread = std::move(f);
      hi2 = mid - 1;
    } else {
      lo2 = mid + 1;
    }
  }
  if (spread) {
    const auto tv = spread->spline.knots().values();
    std::vector<Real> k2(tv.begin() + degree + 1, tv.end() - degree - 1);
    auto other = prune(std::move(k2), std::move(*spread));
    if (other.spline.knots().size() < result.spline.knots().size()) result = std::move(other);
  }
  return {std::move(result), true};
}

// --- global knot removal -------------------------------------------------------------------

/// max_i |P_i - Q_i| where Q is `c` refined to the knots of `original` (whose knots contain
/// c's): a bound on max_u |original(u) - c(u)|, since both are then combinations of the same
/// non-negative basis functions that sum to one.
template <std::floating_point Real>
Real removal_bound(const bspline<Real>& original, const bspline<Real>& c) {
  const auto to = original.knots().values(), tc = c.knots().values();
  std::vector<Real> missing;
  std::size_t j = 0;
  for (const Real u : to) {
    if (j < tc.size() && tc[j] == u)
      ++j;
    else
      missing.push_back(u);
  }
  const bspline<Real> r = missing.empty() ? c : c.refine(std::move(missing));
  const auto pa = original.control_points(), pb = r.control_points();
  const std::size_t dim = original.dim();
  Real worst = 0;
  for (std::size_t i = 0; i * dim < pa.size(); ++i)
    worst = std::max(worst, point_distance(pa.data() + i * dim, pb.data() + i * dim, dim));
  return worst;
}

/// Greedy global knot removal: passes over the interior knots, removing one copy wherever the
/// bound against the original curve stays within tol, until a pass removes nothing.
template <std::floating_point Real>
std::pair<bspline<Real>, std::size_t> greedy_knot_removal(const bspline<Real>& original, Real tol) {
  bspline<Real> cur = original;
  std::size_t removed = 0;
  for (bool changed = true; changed;) {
    changed = false;
    const auto d = cur.domain();
    std::vector<Real> knots;
    for (const Real u : cur.breakpoints())
      if (u > d.lo && u < d.hi) knots.push_back(u);
    for (const Real u : knots) {
      knot_vector<Real> t = cur.knots();
      std::vector<Real> cp(cur.control_points().begin(), cur.control_points().end());
      if (remove_knot(t, cp, cur.dim(), u, 1, Real(0), true) != 1) continue;
      bspline<Real> cand(std::move(t), std::move(cp), cur.dim());
      if (removal_bound(original, cand) <= tol) {
        cur = std::move(cand);
        ++removed;
        changed = true;
      }
    }
  }
  return {std::move(cur), removed};
}

/// The least-squares fit with the first `start.size()` derivatives (orders 0, 1, ...) at the
/// domain's start and `end.size()` at its end pinned: on clamped knots the j-th derivative at
/// an end involves only the j + 1 control points there, with a non-zero coefficient on the
/// innermost, so those points follow by forward substitution and the rest by least squares.
template <std::floating_point Real>
bspline<Real> pinned_least_squares(std::span<const Real> x, std::span<const Real> y,
                                   std::size_t dim, knot_vector<Real> knots,
                                   const std::vector<std::vector<Real>>& start,
                                   const std::vector<std::vector<Real>>& end,
                                   std::span<const Real> w) {
  const auto p = static_cast<std::size_t>(knots.degree());
  const std::size_t n = knots.count(), a = start.size(), b = end.size();
  const auto dom = knots.domain();
  std::vector<Real> cp(n * dim, Real(0));
  std::vector<Real> ders((p + 1) * (p + 1));
  if (a > 0) {
    const std::size_t span = knots.find_span(dom.lo);
    basis_derivatives(knots, span, dom.lo, static_cast<int>(a - 1), std::span<Real>(ders));
    for (std::size_t j = 0; j < a; ++j)
      for (std::size_t c = 0; c < dim; ++c) {
        Real v = start[j][c];
        for (std::size_t i = 0; i < j; ++i) v -= ders[j * (p + 1) + i] * cp[i * dim + c];
        cp[j * dim + c] = v / ders[j * (p + 1) + j];
      }
  }
  if (b > 0) {
    const std::size_t span = knots.find_span(dom.hi);
    basis_derivatives(knots, span, dom.hi, static_cast<int>(b - 1), std::span<Real>(ders));
    const std::size_t f = span - p;  // = n - 1 - p on clamped knots
    for (std::size_t j = 0; j < b; ++j)
      for (std::size_t c = 0; c < dim; ++c) {
        Real v = end[j][c];
        for (std::size_t i = p - j + 1; i <= p; ++i)
          v -= ders[j * (p + 1) + i] * cp[(f + i) * dim + c];
        cp[(f + p - j) * dim + c] = v / ders[j * (p + 1) + p - j];
      }
  }
  const std::size_t lo = a, nf = n - a - b;  // free control points lo .. lo + nf - 1
  if (nf > 0) {
    symmetric_band<Real> ata(nf, p);
    std::vector<Real> rhs(nf * dim, Real(0)), nb(p + 1), r(dim);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const Real wi = w.empty() ? Real(1) : w[i];
      const std::size_t span = knots.find_span(x[i]);
      basis_functions(knots, span, x[i], std::span<Real>(nb));
      const std::size_t f = span - p;
      for (std::size_t c = 0; c < dim; ++c) r[c] = y[i * dim + c];
      for (std::size_t jj = 0; jj <= p; ++jj) {
        const std::size_t g = f + jj;
        if (g < lo || g >= lo + nf)
          for (std::size_t c = 0; c < dim; ++c) r[c] -= nb[jj] * cp[g * dim + c];
      }
      const Real w2 = wi * wi;
      for (std::size_t rr = 0; rr <= p; ++rr) {
        const std::size_t gr = f + rr;
        if (gr < lo || gr >= lo + nf) continue;
        const Real wr = w2 * nb[rr];
        for (std::size_t ss = 0; ss <= rr; ++ss) {
          const std::size_t gs = f + ss;
          if (gs < lo) continue;
          ata.at(gr - lo, gs - lo) += wr * nb[ss];
        }
        for (std::size_t c = 0; c < dim; ++c) rhs[(gr - lo) * dim + c] += wr * r[c];
      }
    }
    banded_cholesky_solve(ata, std::span<Real>(rhs), dim, "pinned least-squares fit");
    std::copy(rhs.begin(), rhs.end(), cp.begin() + static_cast<std::ptrdiff_t>(lo * dim));
  }
  return bspline<Real>(std::move(knots), std::move(cp), dim);
}

}  // namespace splinekit::detail
