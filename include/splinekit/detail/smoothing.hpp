// SPDX-License-Identifier: MIT
#pragma once
// The cubic smoothing spline by Reinsch's algorithm: the second derivatives gamma at the
// interior nodes solve the pentadiagonal (R + lambda Q^T W^-1 Q) gamma = Q^T y, the values are
// g = y - lambda W^-1 Q gamma. The trace of the influence matrix comes from the five central
// bands of the inverse (Hutchinson & de Hoog 1985), so that one GCV value costs O(n). The
// lambda search replays SciPy 1.10's bounded Brent (fminbound) step by step. Not API.

#include <algorithm>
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

/// The lambda-independent parts of the system for n >= 3 strictly increasing abscissas:
/// h, Q^T (three entries per interior node), R and P = Q^T W^-1 Q (their bands), Q^T y.
/// Interior node j = 1..n-2 is row r = j - 1 of the m = n - 2 unknowns.
template <class Real>
class smoothing_system {
 public:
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
    d_.resize(m);
    l1_.assign(m, Real(0));
    l2_.assign(m, Real(0));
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
    // LDL^T of M = R + lambda P: M_{i,i-1} = l1_i D_{i-1} + l2_i D_{i-2} l1_{i-1}.
    constexpr Real tiny = std::numeric_limits<Real>::epsilon() * Real(8);
    for (std::size_t i = 0; i < m; ++i) {
      const Real m0 = r0_[i] + lambda * p0_[i];
      Real di = m0;
      if (i >= 2) {
        l2_[i] = lambda * p2_[i - 2] / d_[i - 2];
        di -= l2_[i] * l2_[i] * d_[i - 2];
      }
      if (i >= 1) {
        Real off = r1_[i - 1] + lambda * p1_[i - 1];
        if (i >= 2) off -= l2_[i] * d_[i - 2] * l1_[i - 1];
        l1_[i] = off / d_[i - 1];
        di -= l1_[i] * l1_[i] * d_[i - 1];
      }
      if (!(di > tiny * m0))
        throw numerical_error(cat("smoothing spline: pivot ", i, " of the ", m, " x ", m,
                                  " system is ", di, " for a diagonal entry of ", m0,
                                  " at lambda = ", lambda,
                                  ": the system is too ill-conditioned in double precision"));
      d_[i] = di;
    }
    for (std::size_t c = 0; c < dim; ++c) {
      for (std::size_t i = 0; i < m; ++i) {
        Real z = qty_[i * dim + c];
        if (i >= 1) z -= l1_[i] * gamma_[(i - 1) * dim + c];
        if (i >= 2) z -= l2_[i] * gamma_[(i - 2) * dim + c];
        gamma_[i * dim + c] = z;
      }
      for (std::size_t i = m; i-- > 0;) {
        Real z = gamma_[i * dim + c] / d_[i];
        if (i + 1 < m) z -= l1_[i + 1] * gamma_[(i + 1) * dim + c];
        if (i + 2 < m) z -= l2_[i + 2] * gamma_[(i + 2) * dim + c];
        gamma_[i * dim + c] = z;
      }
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
      // tr(A) = n - lambda tr(M^-1 P); the bands S0, S1, S2 of M^-1 from L^T S = D^-1 L^-1,
      // backwards (Hutchinson & de Hoog), keeping only rows i + 1 and i + 2.
      Real t(0);
      Real s0a(0), s1a(0), s0b(0);  // S0_{i+1}, S1_{i+1}, S0_{i+2}
      for (std::size_t i = m; i-- > 0;) {
        const Real la = i + 1 < m ? l1_[i + 1] : Real(0);
        const Real lb = i + 2 < m ? l2_[i + 2] : Real(0);
        const Real s2 = -la * s1a - lb * s0b;
        const Real s1 = -la * s0a - lb * s1a;
        const Real s0 = Real(1) / d_[i] - la * s1 - lb * s2;
        t += s0 * p0_[i] + Real(2) * (s1 * p1_[i] + s2 * p2_[i]);
        s0b = s0a;
        s0a = s0;
        s1a = s1;
      }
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
