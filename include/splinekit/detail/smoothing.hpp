// SPDX-License-Identifier: MIT
#pragma once
// The cubic smoothing spline by Reinsch's algorithm: the second derivatives gamma at the
// interior nodes solve the pentadiagonal (R + lambda Q^T W^-1 Q) gamma = Q^T y, the values are
// g = y - lambda W^-1 Q gamma. The trace of the influence matrix comes from the five central
// bands of the inverse (Hutchinson & de Hoog 1985), so that one GCV value costs O(n). The
// lambda search replays SciPy 1.10's bounded Brent (fminbound) step by step. Not API.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>
#include <utility>
#include <vector>

namespace splinekit::detail {

/// What one solve at a given lambda yields besides the spline: the residual sums and the
/// trace of the influence matrix.
template <class Real>
struct smoothing_eval {
  Real gcv;       // (sum |y - g|^2 / n) / (1 - tr(A) / n)^2, unweighted numerator (SciPy)
  Real dof;       // tr(A), the effective degrees of freedom, in [2, n]
  Real rss;       // sum_i |y_i - g_i|^2 (unweighted, summed over the coordinates)
  Real residual;  // sum_i w_i |y_i - g_i|^2
};

/// The LDL^T factorisation of the symmetric pentadiagonal M = R + lambda P of the smoothing
/// systems (natural: M itself; periodic: M's band part B without the cyclic corners), from
/// the bands r0 (diagonal), r1 (R_{i,i+1}), p0, p1 (P_{i,i+1}), p2 (P_{i,i+2}):
/// M_{i,i-1} = l1_i D_{i-1} + l2_i D_{i-2} l1_{i-1}. `what` names the system in the error.
/// @throws numerical_error  a pivot is not positive against its diagonal (SPD in exact
///         arithmetic: this is rounding breakdown)
template <class Real>
void pentadiagonal_ldlt(std::size_t m, Real lambda, const std::vector<Real>& r0,
                        const std::vector<Real>& r1, const std::vector<Real>& p0,
                        const std::vector<Real>& p1, const std::vector<Real>& p2,
                        std::vector<Real>& d, std::vector<Real>& l1, std::vector<Real>& l2,
                        const char* what) {
  constexpr Real tiny = std::numeric_limits<Real>::epsilon() * Real(8);
  d.resize(m);
  l1.assign(m, Real(0));
  l2.assign(m, Real(0));
  for (std::size_t i = 0; i < m; ++i) {
    const Real m0 = r0[i] + lambda * p0[i];
    Real di = m0;
    if (i >= 2) {
      l2[i] = lambda * p2[i - 2] / d[i - 2];
      di -= l2[i] * l2[i] * d[i - 2];
    }
    if (i >= 1) {
      Real off = r1[i - 1] + lambda * p1[i - 1];
      if (i >= 2) off -= l2[i] * d[i - 2] * l1[i - 1];
      l1[i] = off / d[i - 1];
      di -= l1[i] * l1[i] * d[i - 1];
    }
    if (!(di > tiny * m0))
      throw numerical_error(cat(what, ": pivot ", i, " of the ", m, " x ", m, " system is ", di,
                                " for a diagonal entry of ", m0, " at lambda = ", lambda,
                                ": the system is too ill-conditioned in double precision"));
    d[i] = di;
  }
}

/// v[i * stride] <- (L D L^T)^-1 v for the factors of pentadiagonal_ldlt, in place.
template <class Real>
void pentadiagonal_solve(const std::vector<Real>& d, const std::vector<Real>& l1,
                         const std::vector<Real>& l2, Real* v, std::size_t stride) {
  const std::size_t m = d.size();
  for (std::size_t i = 1; i < m; ++i) {
    v[i * stride] -= l1[i] * v[(i - 1) * stride];
    if (i >= 2) v[i * stride] -= l2[i] * v[(i - 2) * stride];
  }
  for (std::size_t i = m; i-- > 0;) {
    Real z = v[i * stride] / d[i];
    if (i + 1 < m) z -= l1[i + 1] * v[(i + 1) * stride];
    if (i + 2 < m) z -= l2[i + 2] * v[(i + 2) * stride];
    v[i * stride] = z;
  }
}

/// The bands of (L D L^T)^-1: t0_i = S_{i,i}, t1_i = S_{i,i+1}, t2_i = S_{i,i+2} (0 past the
/// end), from L^T S = D^-1 L^-1 backwards (Hutchinson & de Hoog), keeping rows i + 1, i + 2.
template <class Real>
void pentadiagonal_inverse_band(const std::vector<Real>& d, const std::vector<Real>& l1,
                                const std::vector<Real>& l2, std::vector<Real>& t0,
                                std::vector<Real>& t1, std::vector<Real>& t2) {
  const std::size_t m = d.size();
  Real s0a(0), s1a(0), s0b(0);  // S0_{i+1}, S1_{i+1}, S0_{i+2}
  for (std::size_t i = m; i-- > 0;) {
    const Real la = i + 1 < m ? l1[i + 1] : Real(0);
    const Real lb = i + 2 < m ? l2[i + 2] : Real(0);
    const Real v2 = -la * s1a - lb * s0b;
    const Real v1 = -la * s0a - lb * s1a;
    const Real v0 = Real(1) / d[i] - la * v1 - lb * v2;
    t0[i] = v0, t1[i] = v1, t2[i] = v2;
    s0b = s0a, s0a = v0, s1a = v1;
  }
}

/// The lambda-independent parts of the system for n >= 3 strictly increasing abscissas:
/// h, Q^T (three entries per interior node), R and P = Q^T W^-1 Q (their bands), Q^T y.
/// Interior node j = 1..n-2 is row r = j - 1 of the m = n - 2 unknowns.
template <class Real>
class smoothing_system {
 public:
  using real_type = Real;
  smoothing_system(std::span<const Real> x, std::span<const Real> y, std::size_t dim,
                   std::span<const Real> weights)
      : n_(x.size()), m_(x.size() - 2), dim_(dim), y_(y) {
    const std::size_t n = n_, m = m_;
    h_.resize(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) h_[i] = x[i + 1] - x[i];
    winv_.resize(n);
    w_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      w_[i] = weights.empty() ? Real(1) : weights[i];
      winv_[i] = Real(1) / w_[i];
    }
    qa_.resize(m);
    qb_.resize(m);
    qc_.resize(m);
    r0_.resize(m);
    r1_.assign(m, Real(0));
    for (std::size_t r = 0; r < m; ++r) {
      const Real hl = h_[r], hr = h_[r + 1];
      qa_[r] = Real(1) / hl;
      qc_[r] = Real(1) / hr;
      qb_[r] = -(qa_[r] + qc_[r]);
      r0_[r] = (hl + hr) / Real(3);
      if (r + 1 < m) r1_[r] = hr / Real(6);
    }
    p0_.resize(m);
    p1_.assign(m, Real(0));
    p2_.assign(m, Real(0));
    for (std::size_t r = 0; r < m; ++r) {
      const std::size_t j = r + 1;
      p0_[r] = qa_[r] * qa_[r] * winv_[j - 1] + qb_[r] * qb_[r] * winv_[j] +
               qc_[r] * qc_[r] * winv_[j + 1];
      if (r + 1 < m) p1_[r] = qb_[r] * qa_[r + 1] * winv_[j] + qc_[r] * qb_[r + 1] * winv_[j + 1];
      if (r + 2 < m) p2_[r] = qc_[r] * qa_[r + 2] * winv_[j + 1];
    }
    qty_.resize(m * dim);
    for (std::size_t r = 0; r < m; ++r)
      for (std::size_t c = 0; c < dim; ++c)
        qty_[r * dim + c] =
            qa_[r] * y[r * dim + c] + qb_[r] * y[(r + 1) * dim + c] + qc_[r] * y[(r + 2) * dim + c];
    rmax_ = Real(0);
    pmax_ = Real(0);
    rmin_ = std::numeric_limits<Real>::infinity();
    for (std::size_t r = 0; r < m; ++r) {
      Real rr = std::fabs(r0_[r]), pr = std::fabs(p0_[r]);
      if (r >= 1) {
        rr += std::fabs(r1_[r - 1]);
        pr += std::fabs(p1_[r - 1]);
      }
      if (r + 1 < m) {
        rr += std::fabs(r1_[r]);
        pr += std::fabs(p1_[r]);
      }
      if (r >= 2) pr += std::fabs(p2_[r - 2]);
      if (r + 2 < m) pr += std::fabs(p2_[r]);
      rmax_ = std::max(rmax_, rr);
      pmax_ = std::max(pmax_, pr);
      rmin_ = std::min(rmin_, (h_[r] + h_[r + 1]) / Real(6));
    }
    gamma_.resize(m * dim);
    g_.resize(n * dim);
  }

  [[nodiscard]] std::size_t size() const noexcept { return n_; }
  /// The scale where R and lambda P balance (tr R / tr P): the GCV log search centres on it.
  [[nodiscard]] Real balance() const {
    Real tr(0), tp(0);
    for (std::size_t r = 0; r < m_; ++r) {
      tr += r0_[r];
      tp += p0_[r];
    }
    return tr / tp;
  }

  /// An upper bound on the 2-norm condition number of R + lambda P by Gershgorin: the
  /// largest absolute row sums of R and of lambda P over min (h_{i-1} + h_i) / 6, a lower
  /// bound of R's smallest eigenvalue (diagonal dominance; P is positive semidefinite). O(1).
  [[nodiscard]] Real condition(Real lambda) const { return (rmax_ + lambda * pmax_) / rmin_; }

  /// Solves at `lambda` >= 0: gamma and g are updated; with `trace`, the GCV terms as well.
  /// @throws numerical_error  a pivot of the LDL^T factorisation is not positive against
  ///         its diagonal (the matrix is SPD in exact arithmetic; this is rounding breakdown)
  smoothing_eval<Real> solve(Real lambda, bool trace) {
    const std::size_t m = m_, n = n_, dim = dim_;
    pentadiagonal_ldlt(m, lambda, r0_, r1_, p0_, p1_, p2_, d_, l1_, l2_, "smoothing spline");
    for (std::size_t c = 0; c < dim; ++c) {
      for (std::size_t i = 0; i < m; ++i) gamma_[i * dim + c] = qty_[i * dim + c];
      pentadiagonal_solve(d_, l1_, l2_, gamma_.data() + c, dim);
    }
    // y - g = lambda W^-1 Q gamma, computed directly (no cancellation against y).
    smoothing_eval<Real> e{Real(0), Real(0), Real(0), Real(0)};
    for (std::size_t k = 0; k < n; ++k)
      for (std::size_t c = 0; c < dim; ++c) {
        Real qg(0);
        if (k >= 2) qg += qc_[k - 2] * gamma_[(k - 2) * dim + c];
        if (k >= 1 && k - 1 < m) qg += qb_[k - 1] * gamma_[(k - 1) * dim + c];
        if (k < m) qg += qa_[k] * gamma_[k * dim + c];
        const Real res = lambda * winv_[k] * qg;
        g_[k * dim + c] = y_[k * dim + c] - res;
        e.rss += res * res;
        e.residual += w_[k] * res * res;
      }
    if (trace) {
      // tr(A) = n - lambda tr(M^-1 P), summed backwards over M^-1's bands
      std::vector<Real> t0(m), t1(m), t2(m);
      pentadiagonal_inverse_band(d_, l1_, l2_, t0, t1, t2);
      Real t(0);
      for (std::size_t i = m; i-- > 0;)
        t += t0[i] * p0_[i] + Real(2) * (t1[i] * p1_[i] + t2[i] * p2_[i]);
      const Real nn = static_cast<Real>(n);
      const Real lt = lambda * t;  // n - tr(A)
      e.dof = nn - lt;
      const Real denom = lt / nn;
      e.gcv = (e.rss / nn) / (denom * denom);
    }
    return e;
  }

  /// The B-spline coefficients (n + 2 per coordinate) of the natural cubic with values g and
  /// interior second derivatives gamma, on SciPy's knots [x0 x4, x1..x_{n-2}, x_{n-1} x4]:
  /// coefficient j is the blossom of the piece on [x_{j-1}, x_j] at (x_{j-2}, x_{j-1}, x_j).
  [[nodiscard]] std::vector<Real> bspline_coefficients() const {
    const std::size_t n = n_, dim = dim_;
    std::vector<Real> c((n + 2) * dim);
    auto gam = [&](std::size_t k, std::size_t col) {
      return k == 0 || k + 1 == n ? Real(0) : gamma_[(k - 1) * dim + col];
    };
    for (std::size_t col = 0; col < dim; ++col) {
      // slope at the left end of piece i: (g_{i+1} - g_i) / h - h (2 gamma_i + gamma_{i+1}) / 6
      auto slope = [&](std::size_t i) {
        const Real h = h_[i];
        return (g_[(i + 1) * dim + col] - g_[i * dim + col]) / h -
               h * (Real(2) * gam(i, col) + gam(i + 1, col)) / Real(6);
      };
      c[col] = g_[col];
      c[dim + col] = g_[col] + slope(0) * h_[0] / Real(3);
      for (std::size_t j = 2; j + 1 < n + 1; ++j) {
        const std::size_t i = j - 1;  // the piece [x_{j-1}, x_j]
        const Real hl = h_[i - 1], hr = h_[i];
        c[j * dim + col] =
            g_[i * dim + col] + slope(i) * (hr - hl) / Real(3) - gam(i, col) * hl * hr / Real(6);
      }
      // the last piece from its right end: value g_{n-1}, slope there
      const Real h = h_[n - 2];
      const Real end_slope = (g_[(n - 1) * dim + col] - g_[(n - 2) * dim + col]) / h +
                             h * (gam(n - 2, col) + Real(2) * gam(n - 1, col)) / Real(6);
      c[n * dim + col] = g_[(n - 1) * dim + col] - end_slope * h / Real(3);
      c[(n + 1) * dim + col] = g_[(n - 1) * dim + col];
    }
    return c;
  }

 private:
  std::size_t n_, m_, dim_;
  std::span<const Real> y_;  // the caller's data: the system lives inside one call
  std::vector<Real> h_, w_, winv_, qa_, qb_, qc_, r0_, r1_, p0_, p1_, p2_, qty_;
  std::vector<Real> d_, l1_, l2_, gamma_, g_;
  Real rmax_, pmax_, rmin_;  // condition(): R's and P's largest row sums, R's eigenvalue bound
};

/// Minimises f on [lo, hi] by SciPy 1.10's bounded Brent method (scipy.optimize.
/// _minimize_scalar_bounded, the engine of fminbound and minimize_scalar(method='bounded')),
/// replayed step by step with its constants, so that the same f visits the same points.
/// Returns {x, f(x)}; `evaluations` counts the calls.
template <class Real, class F>
std::pair<Real, Real> scipy_bounded_minimum(F&& f, Real lo, Real hi, Real xatol, int maxfun,
                                            int& evaluations) {
  const Real sqrt_eps = std::sqrt(Real(2.2e-16));
  const Real golden_mean = Real(0.5) * (Real(3) - std::sqrt(Real(5)));
  Real a = lo, b = hi;
  Real fulc = a + golden_mean * (b - a);
  Real nfc = fulc, xf = fulc;
  Real rat(0), e(0);
  Real x = xf;
  Real fx = f(x);
  int num = 1;
  Real ffulc = fx, fnfc = fx;
  Real xm = Real(0.5) * (a + b);
  Real tol1 = sqrt_eps * std::fabs(xf) + xatol / Real(3);
  Real tol2 = Real(2) * tol1;
  auto sign = [](Real v) { return v > Real(0) ? Real(1) : v < Real(0) ? Real(-1) : Real(0); };
  while (std::fabs(xf - xm) > (tol2 - Real(0.5) * (b - a))) {
    bool golden = true;
    if (std::fabs(e) > tol1) {
      golden = false;
      Real r = (xf - nfc) * (fx - ffulc);
      Real q = (xf - fulc) * (fx - fnfc);
      Real p = (xf - fulc) * q - (xf - nfc) * r;
      q = Real(2) * (q - r);
      if (q > Real(0)) p = -p;
      q = std::fabs(q);
      r = e;
      e = rat;
      if ((std::fabs(p) < std::fabs(Real(0.5) * q * r)) && (p > q * (a - xf)) &&
          (p < q * (b - xf))) {
        rat = (p + Real(0)) / q;
        x = xf + rat;
        if (((x - a) < tol2) || ((b - x) < tol2)) {
          const Real si = sign(xm - xf) + ((xm - xf) == Real(0) ? Real(1) : Real(0));
          rat = tol1 * si;
        }
      } else {
        golden = true;
      }
    }
    if (golden) {
      e = xf >= xm ? a - xf : b - xf;
      rat = golden_mean * e;
    }
    const Real si = sign(rat) + (rat == Real(0) ? Real(1) : Real(0));
    x = xf + si * std::max(std::fabs(rat), tol1);
    const Real fu = f(x);
    ++num;
    if (fu <= fx) {
      if (x >= xf) {
        a = xf;
      } else {
        b = xf;
      }
      fulc = nfc;
      ffulc = fnfc;
      nfc = xf;
      fnfc = fx;
      xf = x;
      fx = fu;
    } else {
      if (x < xf) {
        a = x;
      } else {
        b = x;
      }
      if ((fu <= fnfc) || (nfc == xf)) {
        fulc = nfc;
        ffulc = fnfc;
        nfc = x;
        fnfc = fu;
      } else if ((fu <= ffulc) || (fulc == xf) || (fulc == nfc)) {
        fulc = x;
        ffulc = fu;
      }
    }
    xm = Real(0.5) * (a + b);
    tol1 = sqrt_eps * std::fabs(xf) + xatol / Real(3);
    tol2 = Real(2) * tol1;
    if (num >= maxfun) break;
  }
  evaluations = num;
  return {xf, fx};
}

}  // namespace splinekit::detail

namespace splinekit::detail {

/// The periodic cubic smoothing spline's system (issue 15): m sites x_0 < ... < x_{m-1} <
/// x_0 + T, one period T, h_j = x_{j+1} - x_j cyclic (x_m = x_0 + T). Unknowns: the second
/// derivatives gamma_j at every site, cyclic; Q^T (row j: 1/h_{j-1}, -(1/h_{j-1} + 1/h_j),
/// 1/h_j on g_{j-1}, g_j, g_{j+1}, indices mod m), R (cyclic tridiagonal: (h_{j-1} + h_j) / 3,
/// h_j / 6) and P = Q^T W^-1 Q (cyclic pentadiagonal) as in Reinsch's natural case, so that
/// (R + lambda P) gamma = Q^T y and g = y - lambda W^-1 Q gamma. M = R + lambda P is SPD
/// (R is, P is semidefinite). It is solved in O(m) as its band part B (the non-cyclic
/// pentadiagonal, LDL^T) plus the corners U K U^T, U = [e_0 e_1 e_{m-2} e_{m-1}]:
/// M^-1 = B^-1 - Z K (I + U^T Z K)^-1 Z^T with Z = B^-1 U (four band solves). The trace
/// tr(M^-1 P) needs M^-1 on P's cyclic band: B^-1's band by Hutchinson & de Hoog's recursion,
/// B^-1's corner entries from Z, minus the rank-4 correction. m < 8: dense (the cyclic band
/// overlaps itself). Not API.
template <class Real>
class periodic_smoothing_system {
 public:
  using real_type = Real;
  periodic_smoothing_system(std::span<const Real> x, Real period, std::span<const Real> y,
                            std::size_t dim, std::span<const Real> weights)
      : m_(x.size()), dim_(dim), y_(y) {
    const std::size_t m = m_;
    h_.resize(m);
    for (std::size_t j = 0; j + 1 < m; ++j) h_[j] = x[j + 1] - x[j];
    h_[m - 1] = (x[0] + period) - x[m - 1];
    w_.resize(m);
    winv_.resize(m);
    for (std::size_t j = 0; j < m; ++j) {
      w_[j] = weights.empty() ? Real(1) : weights[j];
      winv_[j] = Real(1) / w_[j];
    }
    qa_.resize(m), qb_.resize(m), qc_.resize(m), r0_.resize(m), r1_.resize(m);
    for (std::size_t j = 0; j < m; ++j) {
      const Real hl = h_[prev(j)], hr = h_[j];
      qa_[j] = Real(1) / hl;
      qc_[j] = Real(1) / hr;
      qb_[j] = -(qa_[j] + qc_[j]);
      r0_[j] = (hl + hr) / Real(3);
      r1_[j] = hr / Real(6);  // R_{j, j+1}
    }
    p0_.resize(m), p1_.resize(m), p2_.resize(m);
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t j1 = next(j), j2 = next(j1);
      p0_[j] = qa_[j] * qa_[j] * winv_[prev(j)] + qb_[j] * qb_[j] * winv_[j] +
               qc_[j] * qc_[j] * winv_[j1];
      p1_[j] = qb_[j] * qa_[j1] * winv_[j] + qc_[j] * qb_[j1] * winv_[j1];  // P_{j, j+1}
      p2_[j] = qc_[j] * qa_[j2] * winv_[j1];                                // P_{j, j+2}
    }
    qty_.resize(m * dim);
    for (std::size_t j = 0; j < m; ++j)
      for (std::size_t c = 0; c < dim; ++c)
        qty_[j * dim + c] =
            qa_[j] * y[prev(j) * dim + c] + qb_[j] * y[j * dim + c] + qc_[j] * y[next(j) * dim + c];
    rmax_ = pmax_ = Real(0);
    rmin_ = std::numeric_limits<Real>::infinity();
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t jp = prev(j), jpp = prev(jp);
      rmax_ = std::max(rmax_, std::fabs(r0_[j]) + std::fabs(r1_[j]) + std::fabs(r1_[jp]));
      pmax_ = std::max(pmax_, std::fabs(p0_[j]) + std::fabs(p1_[j]) + std::fabs(p1_[jp]) +
                                  std::fabs(p2_[j]) + std::fabs(p2_[jpp]));
      rmin_ = std::min(rmin_, (h_[jp] + h_[j]) / Real(6));
    }
    gamma_.resize(m * dim);
    g_.resize(m * dim);
  }

  [[nodiscard]] std::size_t size() const noexcept { return m_; }
  [[nodiscard]] Real balance() const {
    Real tr(0), tp(0);
    for (std::size_t j = 0; j < m_; ++j) tr += r0_[j], tp += p0_[j];
    return tr / tp;
  }
  /// Gershgorin, as smoothing_system::condition.
  [[nodiscard]] Real condition(Real lambda) const { return (rmax_ + lambda * pmax_) / rmin_; }
  /// The smoothed values g (dim per site) of the last solve.
  [[nodiscard]] std::span<const Real> values() const noexcept { return g_; }

  /// Solves at lambda >= 0 (gamma, g; with `trace` the GCV terms).
  /// @throws numerical_error  a pivot lost to rounding, or the 4 x 4 corner system singular
  smoothing_eval<Real> solve(Real lambda, bool trace) {
    const std::size_t m = m_, dim = dim_;
    std::vector<Real> t0(m), t1(m), t2(m);  // B^-1's bands (trace), or M^-1's (dense)
    std::vector<Real> c1(m), c2(m);         // the corrections to M^-1_{j,j+1}, M^-1_{j,j+2}
    if (m < 8) {
      dense(lambda, trace, t0, t1, t2);
    } else {
      banded(lambda, trace, t0, t1, t2);
    }
    smoothing_eval<Real> e{Real(0), Real(0), Real(0), Real(0)};
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t c = 0; c < dim; ++c) {
        // (Q gamma)_i = c_{i-1} gamma_{i-1} + b_i gamma_i + a_{i+1} gamma_{i+1}
        const std::size_t ip = prev(i), in = next(i);
        const Real qg = qc_[ip] * gamma_[ip * dim + c] + qb_[i] * gamma_[i * dim + c] +
                        qa_[in] * gamma_[in * dim + c];
        const Real res = lambda * winv_[i] * qg;
        g_[i * dim + c] = y_[i * dim + c] - res;
        e.rss += res * res;
        e.residual += w_[i] * res * res;
      }
    if (trace) {
      Real t(0);
      for (std::size_t j = 0; j < m; ++j)
        t += t0[j] * p0_[j] + Real(2) * (t1[j] * p1_[j] + t2[j] * p2_[j]);
      const Real nn = static_cast<Real>(m), lt = lambda * t;
      e.dof = nn - lt;
      e.gcv = (e.rss / nn) / ((lt / nn) * (lt / nn));
    }
    return e;
  }

 private:
  [[nodiscard]] std::size_t prev(std::size_t j) const noexcept { return j == 0 ? m_ - 1 : j - 1; }
  [[nodiscard]] std::size_t next(std::size_t j) const noexcept { return j + 1 == m_ ? 0 : j + 1; }

  // Small m: M assembled densely (the cyclic offsets may coincide), Gauss-Jordan for M^-1.
  void dense(Real lambda, bool, std::vector<Real>& t0, std::vector<Real>& t1,
             std::vector<Real>& t2) {
    const std::size_t m = m_, dim = dim_;
    std::vector<Real> a(m * m, Real(0)), inv(m * m, Real(0));
    auto at = [&](std::size_t i, std::size_t j, Real v) {
      a[i * m + j] += v;
      if (i != j) a[j * m + i] += v;
    };
    for (std::size_t j = 0; j < m; ++j) {
      at(j, j, r0_[j] + lambda * p0_[j]);
      at(j, next(j), r1_[j] + lambda * p1_[j]);
      at(j, next(next(j)), lambda * p2_[j]);
      inv[j * m + j] = Real(1);
    }
    for (std::size_t k = 0; k < m; ++k) {
      const Real piv = a[k * m + k];
      if (!(piv > Real(0)))
        throw numerical_error(
            cat("periodic smoothing spline: pivot ", k, " is ", piv, " at lambda = ", lambda));
      for (std::size_t j = 0; j < m; ++j) a[k * m + j] /= piv, inv[k * m + j] /= piv;
      for (std::size_t i = 0; i < m; ++i) {
        if (i == k) continue;
        const Real f = a[i * m + k];
        for (std::size_t j = 0; j < m; ++j) {
          a[i * m + j] -= f * a[k * m + j];
          inv[i * m + j] -= f * inv[k * m + j];
        }
      }
    }
    for (std::size_t c = 0; c < dim; ++c)
      for (std::size_t i = 0; i < m; ++i) {
        Real s(0);
        for (std::size_t j = 0; j < m; ++j) s += inv[i * m + j] * qty_[j * dim + c];
        gamma_[i * dim + c] = s;
      }
    // tr(M^-1 P) over P's cyclic band as solve() sums it: P's entries were accumulated per
    // offset, so the trace takes M^-1 at each offset with P's per-offset value
    for (std::size_t j = 0; j < m; ++j) {
      t0[j] = inv[j * m + j];
      t1[j] = inv[j * m + next(j)];
      t2[j] = inv[j * m + next(next(j))];
    }
  }

  // m >= 8: B's LDL^T, Z = B^-1 U, the 4 x 4 corner system, gamma, and M^-1 on P's band.
  void banded(Real lambda, bool trace, std::vector<Real>& t0, std::vector<Real>& t1,
              std::vector<Real>& t2) {
    const std::size_t m = m_, dim = dim_;
    std::vector<Real> d, l1, l2;
    pentadiagonal_ldlt(m, lambda, r0_, r1_, p0_, p1_, p2_, d, l1, l2, "periodic smoothing spline");
    auto bsolve = [&](Real* v, std::size_t stride) {  // v[i * stride] <- B^-1 v
      pentadiagonal_solve(d, l1, l2, v, stride);
    };
    const std::array<std::size_t, 4> idx{0, 1, m - 2, m - 1};
    std::vector<Real> z(m * 4, Real(0));  // z[i * 4 + a] = (B^-1 e_{idx[a]})_i
    for (std::size_t a = 0; a < 4; ++a) {
      z[idx[a] * 4 + a] = Real(1);
      bsolve(z.data() + a, 4);
    }
    // K: M - B on the corners (symmetric): (m-2, 0), (m-1, 0), (m-1, 1)
    std::array<Real, 16> k{};
    k[2 * 4 + 0] = k[0 * 4 + 2] = lambda * p2_[m - 2];
    k[3 * 4 + 0] = k[0 * 4 + 3] = r1_[m - 1] + lambda * p1_[m - 1];
    k[3 * 4 + 1] = k[1 * 4 + 3] = lambda * p2_[m - 1];
    // S = I + U^T Z K, G = K S^-1 (4 x 4, by Gauss-Jordan with partial pivoting on S^T:
    // G^T = S^-T K^T, K symmetric)
    std::array<Real, 16> s{}, g{};
    for (std::size_t a = 0; a < 4; ++a)
      for (std::size_t b = 0; b < 4; ++b) {
        Real v = a == b ? Real(1) : Real(0);
        for (std::size_t c = 0; c < 4; ++c) v += z[idx[a] * 4 + c] * k[c * 4 + b];
        s[a * 4 + b] = v;
      }
    // G S = K, i.e. S^T G^T = K^T = K: solve for X = G^T
    std::array<Real, 16> st{}, x = k;
    for (std::size_t a = 0; a < 4; ++a)
      for (std::size_t b = 0; b < 4; ++b) st[a * 4 + b] = s[b * 4 + a];
    for (std::size_t col = 0; col < 4; ++col) {
      std::size_t p = col;
      for (std::size_t r = col + 1; r < 4; ++r)
        if (std::fabs(st[r * 4 + col]) > std::fabs(st[p * 4 + col])) p = r;
      if (!(std::fabs(st[p * 4 + col]) > Real(0)))
        throw numerical_error(
            cat("periodic smoothing spline: the corner system is singular at "
                "lambda = ",
                lambda));
      for (std::size_t j = 0; j < 4; ++j) {
        std::swap(st[col * 4 + j], st[p * 4 + j]);
        std::swap(x[col * 4 + j], x[p * 4 + j]);
      }
      for (std::size_t r = 0; r < 4; ++r) {
        if (r == col) continue;
        const Real f = st[r * 4 + col] / st[col * 4 + col];
        for (std::size_t j = 0; j < 4; ++j) {
          st[r * 4 + j] -= f * st[col * 4 + j];
          x[r * 4 + j] -= f * x[col * 4 + j];
        }
      }
    }
    for (std::size_t a = 0; a < 4; ++a)
      for (std::size_t b = 0; b < 4; ++b) g[a * 4 + b] = x[b * 4 + a] / st[b * 4 + b];
    // gamma = B^-1 q - Z G (U^T B^-1 q), per column
    for (std::size_t c = 0; c < dim; ++c) {
      for (std::size_t i = 0; i < m; ++i) gamma_[i * dim + c] = qty_[i * dim + c];
      bsolve(gamma_.data() + c, dim);
      std::array<Real, 4> u{}, gu{};
      for (std::size_t a = 0; a < 4; ++a) u[a] = gamma_[idx[a] * dim + c];
      for (std::size_t a = 0; a < 4; ++a)
        for (std::size_t b = 0; b < 4; ++b) gu[a] += g[a * 4 + b] * u[b];
      for (std::size_t i = 0; i < m; ++i) {
        Real corr(0);
        for (std::size_t a = 0; a < 4; ++a) corr += z[i * 4 + a] * gu[a];
        gamma_[i * dim + c] -= corr;
      }
    }
    if (!trace) return;
    // B^-1's band (Hutchinson & de Hoog, as smoothing_system::solve): t0_i, t1_i = (i, i+1),
    // t2_i = (i, i+2) for the pairs inside; the wrapped pairs' B^-1 entries from Z
    pentadiagonal_inverse_band(d, l1, l2, t0, t1, t2);
    t1[m - 1] = z[(m - 1) * 4 + 0];  // B^-1_{m-1, 0}
    t2[m - 2] = z[(m - 2) * 4 + 0];  // B^-1_{m-2, 0}
    t2[m - 1] = z[(m - 1) * 4 + 1];  // B^-1_{m-1, 1}
    // minus (Z G Z^T)_{i, j} on the band
    auto corr = [&](std::size_t i, std::size_t j) {
      Real v(0);
      for (std::size_t a = 0; a < 4; ++a) {
        Real r(0);
        for (std::size_t b = 0; b < 4; ++b) r += g[a * 4 + b] * z[j * 4 + b];
        v += z[i * 4 + a] * r;
      }
      return v;
    };
    for (std::size_t i = 0; i < m; ++i) {
      t0[i] -= corr(i, i);
      t1[i] -= corr(i, next(i));
      t2[i] -= corr(i, next(next(i)));
    }
  }

  std::size_t m_, dim_;
  std::span<const Real> y_;
  std::vector<Real> h_, w_, winv_, qa_, qb_, qc_, r0_, r1_, p0_, p1_, p2_, qty_, gamma_, g_;
  Real rmax_, pmax_, rmin_;
};

}  // namespace splinekit::detail
