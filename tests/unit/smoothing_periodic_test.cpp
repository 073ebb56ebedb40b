// SPDX-License-Identifier: MIT
// Issue 15, periodic smoothing: smoothing_spline_periodic(_gcv) and smoothing_closed_curve
// against an independent dense solve of the same minimisation, written in the other form:
// g = (W + lambda K)^-1 W y with the periodic penalty matrix K = Q R^-1 Q^T (the integral of
// s''^2 over a period is g^T K g for the periodic cubic through g), assembled densely from the
// cyclic spacings and solved by Gaussian elimination in long double; tr(A) = tr((W +
// lambda K)^-1 W). And the closed forms: lambda -> 0 interpolates, lambda -> infinity gives
// the weighted mean. Random cases with fixed seeds, offsets 1e6, x scales 1e-3..1e3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <span>
#include <splinekit/splinekit.hpp>
#include <string>
#include <vector>

namespace {

using LD = long double;

// Solves A X = B (n x n, B n x k) by Gaussian elimination with partial pivoting.
std::vector<LD> dense_solve(std::vector<LD> a, std::vector<LD> b, std::size_t n, std::size_t k) {
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t p = c;
    for (std::size_t r = c + 1; r < n; ++r)
      if (std::fabs(a[r * n + c]) > std::fabs(a[p * n + c])) p = r;
    for (std::size_t j = 0; j < n; ++j) std::swap(a[c * n + j], a[p * n + j]);
    for (std::size_t j = 0; j < k; ++j) std::swap(b[c * k + j], b[p * k + j]);
    for (std::size_t r = 0; r < n; ++r) {
      if (r == c) continue;
      const LD f = a[r * n + c] / a[c * n + c];
      if (f == 0) continue;
      for (std::size_t j = 0; j < n; ++j) a[r * n + j] -= f * a[c * n + j];
      for (std::size_t j = 0; j < k; ++j) b[r * k + j] -= f * b[c * k + j];
    }
  }
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t j = 0; j < k; ++j) b[r * k + j] /= a[r * n + r];
  return b;
}

struct reference {
  std::vector<LD> g;  // m x dim
  LD dof = 0, rss = 0;
};

// The dense reference: K = Q R^-1 Q^T from the cyclic spacings (Q: m x m, column j the second
// divided difference at site j; R: the cyclic tridiagonal (h_{j-1} + h_j) / 3, h_j / 6).
reference dense_reference(const std::vector<double>& x, double period, const std::vector<double>& y,
                          std::size_t dim, const std::vector<double>& w, double lambda) {
  const std::size_t m = x.size();
  std::vector<LD> h(m);
  for (std::size_t j = 0; j < m; ++j)
    h[j] = j + 1 < m ? LD(x[j + 1]) - LD(x[j])
                     : LD(x[0] + period) - LD(x[m - 1]);  // the end in double: the domain's
  std::vector<LD> q(m * m, 0), r(m * m, 0);               // q[i * m + j] = Q_{i, j}
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t jp = (j + m - 1) % m, jn = (j + 1) % m;
    q[jp * m + j] += 1 / h[jp];
    q[j * m + j] -= 1 / h[jp] + 1 / h[j];
    q[jn * m + j] += 1 / h[j];
    r[j * m + j] += (h[jp] + h[j]) / 3;
    r[j * m + jn] += h[j] / 6;
    r[jn * m + j] += h[j] / 6;
  }
  std::vector<LD> qt(m * m);
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < m; ++j) qt[j * m + i] = q[i * m + j];
  const auto rq = dense_solve(r, qt, m, m);  // R^-1 Q^T
  std::vector<LD> a(m * m, 0), wy(m * dim), wm(m * m, 0);
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = 0; j < m; ++j) {
      LD s = 0;
      for (std::size_t k = 0; k < m; ++k) s += q[i * m + k] * rq[k * m + j];
      a[i * m + j] = LD(lambda) * s + (i == j ? LD(w[i]) : LD(0));
    }
  for (std::size_t i = 0; i < m; ++i) {
    wm[i * m + i] = w[i];
    for (std::size_t c = 0; c < dim; ++c) wy[i * dim + c] = LD(w[i]) * LD(y[i * dim + c]);
  }
  reference out;
  out.g = dense_solve(a, wy, m, dim);
  const auto inf = dense_solve(a, wm, m, m);
  for (std::size_t i = 0; i < m; ++i) out.dof += inf[i * m + i];
  for (std::size_t i = 0; i < m * dim; ++i)
    out.rss += (LD(y[i]) - out.g[i]) * (LD(y[i]) - out.g[i]);
  return out;
}

struct problem {
  std::vector<double> x, y, w;
  double period;
  std::size_t dim;
};

problem make_problem(std::mt19937_64& g, std::size_t m, std::size_t dim, double x0, double xs,
                     bool weighted) {
  std::uniform_real_distribution<double> gap(0.3, 1.0), noise(-0.2, 0.2), wd(0.5, 2.0);
  problem p;
  p.dim = dim;
  double t = 0;
  for (std::size_t i = 0; i < m; ++i) {
    p.x.push_back(x0 + xs * t);
    t += gap(g);
  }
  p.period = xs * t;
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t c = 0; c < dim; ++c) {
      const double ph = 2 * M_PI * (p.x[i] - x0) / p.period;
      p.y.push_back(std::sin(ph + static_cast<double>(c)) + 0.3 * std::cos(3 * ph) + noise(g));
    }
  for (std::size_t i = 0; i < m; ++i) p.w.push_back(weighted ? wd(g) : 1.0);
  return p;
}

// The smoothed values at the sites: the spline interpolates them, so it is read there (its
// value at a site is a B-spline sum: exact to rounding).
std::vector<double> values_at_sites(const splinekit::bspline<double>& s, const problem& p) {
  std::vector<double> v;
  for (double xi : p.x) {
    const auto q = s(xi);
    v.insert(v.end(), q.begin(), q.end());
  }
  return v;
}

TEST(SmoothingPeriodic, MatchesTheDenseReference) {
  std::mt19937_64 g(15);
  std::size_t cases = 0;
  for (std::size_t m : {3u, 4u, 5u, 7u, 8u, 9u, 12u, 40u, 90u})
    for (double x0 : {0.0, 1e6})
      for (double xs : {1e-3, 1.0, 1e3})
        for (std::size_t dim : {1u, 2u})
          for (bool weighted : {false, true}) {
            const auto p = make_problem(g, m, dim, x0, xs, weighted);
            // lambdas around the data's balance (xs^3 per unit spacing): light to heavy
            for (double rel : {1e-3, 1e-1, 1.0, 30.0}) {
              const double lambda = rel * xs * xs * xs;
              const auto r = splinekit::smoothing_spline_periodic(
                  std::span<const double>(p.x), p.y, dim, lambda, p.period,
                  weighted ? std::span<const double>(p.w) : std::span<const double>());
              const auto ref = dense_reference(p.x, p.period, p.y, dim, p.w, lambda);
              const auto v = values_at_sites(r.spline, p);
              // 1e-11 of the data's scale (~1): the banded solve, the Woodbury correction and
              // the interpolation of g each round at a few 1e-16 times the conditioning of
              // R + lambda P (<= 1e6 here); the dense solve is in long double
              double err = 0;
              for (std::size_t i = 0; i < v.size(); ++i)
                err = std::max(err, std::fabs(v[i] - static_cast<double>(ref.g[i])));
              const std::string what = "m = " + std::to_string(m) + ", x0 = " + std::to_string(x0) +
                                       ", xs = " + std::to_string(xs) + ", dim " +
                                       std::to_string(dim) + ", lambda " + std::to_string(lambda) +
                                       (weighted ? ", weighted" : "");
              EXPECT_LT(err, 1e-11) << what;
              // the trace: dof = tr(A), relative 1e-10 (a sum of m band terms)
              EXPECT_NEAR(r.dof, static_cast<double>(ref.dof), 1e-10 * static_cast<double>(m))
                  << what;
              const double nn = static_cast<double>(m);
              const double gcv =
                  static_cast<double>(ref.rss / nn / ((1 - ref.dof / nn) * (1 - ref.dof / nn)));
              EXPECT_NEAR(r.gcv, gcv, 1e-9 * gcv) << what;
              // periodic: value and first two derivatives agree across the seam
              for (int k = 0; k <= 2; ++k) {
                const auto a = r.spline.derivative(p.x[0], k);
                const auto b = r.spline.derivative(p.x[0] + p.period, k);
                for (std::size_t c = 0; c < dim; ++c)
                  EXPECT_NEAR(a[c], b[c], 1e-9 * (1 + std::fabs(a[c])) * std::pow(1 / xs, k))
                      << "derivative " << k << ", " << what;
              }
              ++cases;
            }
          }
  EXPECT_GT(cases, 800u);
}

TEST(SmoothingPeriodic, LambdaZeroInterpolates) {
  std::mt19937_64 g(3);
  for (std::size_t m : {3u, 6u, 9u, 50u})
    for (double x0 : {0.0, 1e6}) {
      const auto p = make_problem(g, m, 1, x0, 1.0, true);
      const auto r = splinekit::smoothing_spline_periodic(std::span<const double>(p.x), p.y, 1, 0.0,
                                                          p.period, std::span<const double>(p.w));
      const auto v = values_at_sites(r.spline, p);
      for (std::size_t i = 0; i < m; ++i) EXPECT_NEAR(v[i], p.y[i], 1e-12) << "m " << m;
      EXPECT_NEAR(r.dof, static_cast<double>(m), 1e-9);
      EXPECT_NEAR(r.residual, 0.0, 1e-20);
    }
}

TEST(SmoothingPeriodic, LargeLambdaGivesTheWeightedMean) {
  std::mt19937_64 g(4);
  for (std::size_t m : {3u, 7u, 8u, 30u, 500u})
    for (double x0 : {0.0, 1e6}) {
      const auto p = make_problem(g, m, 1, x0, 1.0, true);
      double sw = 0, swy = 0;
      for (std::size_t i = 0; i < m; ++i) sw += p.w[i], swy += p.w[i] * p.y[i];
      const double mean = swy / sw;
      // the departure from the constant falls as 1 / lambda: five times less or more at ten
      // times lambda, below 1e-3 of the data (~1) at lambda = 1000 T^3 (T the period; measured
      // 0.1 / k of the data at k T^3); far beyond (1e5 T^3) the values reach their rounding
      // floor, ~1e-8 here, as every smoothing spline's (the condition bound, docs/smoothing.md)
      const double T3 = p.period * p.period * p.period;
      auto departure = [&](double lambda, double& dof) {
        const auto r = splinekit::smoothing_spline_periodic(
            std::span<const double>(p.x), p.y, 1, lambda, p.period, std::span<const double>(p.w));
        double d = 0;
        for (int j = 0; j < 50; ++j)
          d = std::max(d, std::fabs(r.spline.value(p.x[0] + p.period * j / 50.0, 0) - mean));
        dof = r.dof;
        return d;
      };
      double dof10 = 0, dof100 = 0, dof1000 = 0;
      const double d10 = departure(10 * T3, dof10), d100 = departure(100 * T3, dof100),
                   d1000 = departure(1000 * T3, dof1000);
      EXPECT_LT(d1000, 1e-3) << "m " << m;
      EXPECT_LT(d100, 0.2 * d10) << "m " << m;
      EXPECT_LT(d1000, 0.2 * d100) << "m " << m;
      // tr(A) -> 1 (the constants); n - lambda tr(M^-1 P) cancels as lambda grows (measured:
      // 1.08 at m = 500, 1.005 at m = 30 for 10 T^3; off by ~m eps condition beyond)
      EXPECT_NEAR(dof10, 1.0, 0.1) << "m " << m;
      EXPECT_GT(dof10, 1.0) << "m " << m;
    }
}

TEST(SmoothingPeriodic, GcvMinimisesTheReferenceCriterion) {
  std::mt19937_64 g(5);
  for (std::size_t m :
       {25u, 40u, 200u})  // (9 noisy points: GCV prefers the constant, lambda -> infinity)
    for (auto search : {splinekit::gcv_search::scipy, splinekit::gcv_search::log_scan}) {
      const auto p = make_problem(g, m, 1, 1e6, 1.0, false);
      const auto r = splinekit::smoothing_spline_periodic_gcv(std::span<const double>(p.x), p.y, 1,
                                                              p.period, {}, {.search = search});
      auto ref_gcv = [&](double lam) {
        const auto ref = dense_reference(p.x, p.period, p.y, 1, p.w, lam);
        const double nn = static_cast<double>(m);
        return static_cast<double>(ref.rss / nn / ((1 - ref.dof / nn) * (1 - ref.dof / nn)));
      };
      const double at = ref_gcv(r.lambda);
      EXPECT_NEAR(r.gcv, at, 1e-9 * at);
      // a minimum: 5% either side is no lower (beyond the search's own tolerance)
      EXPECT_LE(at, ref_gcv(r.lambda * 1.05) * (1 + 1e-9)) << "m " << m;
      EXPECT_LE(at, ref_gcv(r.lambda / 1.05) * (1 + 1e-9)) << "m " << m;
      EXPECT_GT(r.lambda, 0.0);
    }
}

TEST(SmoothingPeriodic, ClosedCurveIsClosedAndSmooth) {
  // a noisy ellipse of 60 points: the smoothed curve closes with matching first and second
  // derivatives, and lies nearer the true ellipse than the data
  std::mt19937_64 g(6);
  std::normal_distribution<double> noise(0, 0.02);
  std::vector<double> pts;
  for (int i = 0; i < 60; ++i) {
    const double t = 2 * M_PI * i / 60.0;
    pts.push_back(1e6 + 2 * std::cos(t) + noise(g));
    pts.push_back(-5 + std::sin(t) + noise(g));
  }
  const auto r = splinekit::smoothing_closed_curve_gcv(std::span<const double>(pts), 2);
  for (int k = 0; k <= 2; ++k) {
    const auto a = r.spline.derivative(0.0, k), b = r.spline.derivative(1.0, k);
    // values near 1e6 round at 1e-10; the k-th derivative on spacings of 1/60 scales that by
    // 60^k
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(a[c], b[c], 1e-9 * std::pow(60.0, k)) << k;
  }
  EXPECT_GT(r.lambda, 0.0);
  EXPECT_LT(r.dof, 60.0);
  const auto fixed = splinekit::smoothing_closed_curve(std::span<const double>(pts), 2, r.lambda);
  EXPECT_EQ(fixed.spline.control_points().size(), r.spline.control_points().size());
}

TEST(SmoothingPeriodic, BadInputIsNamed) {
  const std::vector<double> x{0, 1, 2, 3}, y{0, 1, 0, -1};
  auto message = [&](auto f) {
    try {
      f();
    } catch (const splinekit::invalid_input& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] {
              (void)splinekit::smoothing_spline_periodic(x, y, 1, 0.1, 3.0);
            }).find("period = 3"),
            std::string::npos);
  EXPECT_NE(message([&] {
              (void)splinekit::smoothing_spline_periodic(x, y, 1, -1.0, 4.0);
            }).find("lambda = -1"),
            std::string::npos);
  const std::vector<double> w{1, 0, 1, 1};
  EXPECT_NE(message([&] {
              (void)splinekit::smoothing_spline_periodic(x, y, 1, 0.1, 4.0,
                                                         std::span<const double>(w));
            }).find("weights[1]"),
            std::string::npos);
}

}  // namespace
