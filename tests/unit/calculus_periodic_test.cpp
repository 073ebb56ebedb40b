// SPDX-License-Identifier: MIT
// Issue 15: integral() and solve() honour boundary::periodic beyond the domain (the pieces of
// one period repeated). References independent of the pieces: Gauss-Legendre quadrature of
// the periodic evaluation s(u, boundary::periodic), sign changes of it on a fine grid, and
// the closed form of frac(u)^2 in exact rationals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>
#include <splinekit/splinekit.hpp>
#include <vector>

namespace {

using splinekit::boundary;

splinekit::bspline<double> periodic_wave(double x0, double period) {
  std::vector<double> x, y;
  for (int i = 0; i <= 16; ++i) {
    x.push_back(x0 + period * i / 16.0);
    const double t = 2 * std::numbers::pi * i / 16.0;
    y.push_back(std::sin(t) + 0.4 * std::cos(2 * t) + 0.1);
  }
  y.back() = y.front();
  return splinekit::interpolate_periodic<double>(x, y, 1, 3);
}

// 8-point Gauss-Legendre on each of `parts` equal parts of [a, b]: exact for the cubic pieces
// when no part straddles a knot, else within 1e-13 here (2000 parts, smooth pieces)
double quadrature(const splinekit::bspline<double>& s, double a, double b, int parts) {
  static const double xg[] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                              -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                              0.7966664774136267,  0.9602898564975363};
  static const double wg[] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                              0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                              0.2223810344533745, 0.1012285362903763};
  double sum = 0;
  const double h = (b - a) / parts;
  for (int p = 0; p < parts; ++p)
    for (int q = 0; q < 8; ++q)
      sum += wg[q] * h / 2 * s.value(a + h * (p + 0.5) + h / 2 * xg[q], 0, boundary::periodic);
  return sum;
}

TEST(CalculusPeriodic, IntegralOverSeveralPeriods) {
  for (double x0 : {0.0, -3.0, 1e3})
    for (double T : {1.0, 2 * std::numbers::pi}) {
      const auto s = periodic_wave(x0, T);
      for (auto [a, b] :
           {std::pair{x0 - 2.3 * T, x0 + 3.7 * T}, std::pair{x0 + 0.2 * T, x0 + 5 * T},
            std::pair{x0 - 7.5 * T, x0 - 6.1 * T}, std::pair{x0 + 4 * T, x0 - T}}) {
        const double got = splinekit::integral(s, a, b, boundary::periodic)[0];
        const double want = quadrature(s, a, b, 2000);
        // 1e-12 of the integrand's scale times the length: the quadrature's accuracy
        EXPECT_NEAR(got, want, 1e-12 * std::fabs(b - a) * 2) << a << " " << b;
      }
      // whole periods: k times the domain's integral
      const double one = splinekit::integral(s)[0];
      EXPECT_NEAR(splinekit::integral(s, x0 - 3 * T, x0 + 2 * T, boundary::periodic)[0], 5 * one,
                  1e-12 * T);
    }
}

TEST(CalculusPeriodic, ExactRationalIntegral) {
  using R = splinekit::rational;
  // u^2 on [0, 1], repeated: the integral of frac(u)^2 from a to b is F(b) - F(a) with
  // F(u) = floor(u) / 3 + frac(u)^3 / 3
  const splinekit::ppoly<R> q({R(0), R(1)}, {R(0), R(0), R(1)}, 3, 1);
  auto F = [](R u, long fl) {
    const R f = u - R(fl);
    return R(fl) / R(3) + f * f * f / R(3);
  };
  const R a(-7, 3), b(11, 2);  // floor(a) = -3, floor(b) = 5
  const auto v = splinekit::integral(q, a, b, boundary::periodic);
  EXPECT_EQ(v[0], F(b, 5) - F(a, -3));
}

TEST(CalculusPeriodic, RootsBeyondTheDomain) {
  for (double x0 : {0.0, 1e3}) {
    const double T = 2.0;
    const auto s = periodic_wave(x0, T);
    const double a = x0 - 5.3, b = x0 + 13.9;
    for (double level : {0.0, 0.45, -0.9}) {  // (0.7 touches the local minimum at t = pi/2)
      const auto r = splinekit::solve(s, level, a, b, {.bounds = boundary::periodic});
      // the reference: sign changes of s - level on a grid of 40,000 steps
      std::size_t changes = 0;
      const int steps = 40000;
      double prev = s.value(a, 0, boundary::periodic) - level;
      for (int i = 1; i <= steps; ++i) {
        const double v = s.value(a + (b - a) * i / steps, 0, boundary::periodic) - level;
        if ((prev < 0) != (v < 0)) ++changes;
        prev = v;
      }
      EXPECT_EQ(r.roots.size(), changes) << "level " << level;
      for (std::size_t i = 0; i < r.roots.size(); ++i) {
        EXPECT_GE(r.roots[i], a);
        EXPECT_LE(r.roots[i], b);
        EXPECT_NEAR(s.value(r.roots[i], 0, boundary::periodic), level, 1e-12);
        if (i > 0) {
          EXPECT_GT(r.roots[i] - r.roots[i - 1], 1e-6);  // each once, seams included
        }
      }
    }
  }
}

TEST(CalculusPeriodic, RootAtTheSeamIsReportedOnce) {
  // s(x0) = s(x0 + T) = 0.5: a root at every seam, each once
  std::vector<double> x{0, 1, 2, 3, 4}, y{0.5, 1.5, 0.5, -0.5, 0.5};
  const auto s = splinekit::interpolate_periodic<double>(x, y, 1, 3);
  const auto r = splinekit::solve(s, 0.5, -4.5, 8.5, {.bounds = boundary::periodic});
  std::size_t at_seams = 0;
  for (double u : r.roots)
    if (std::fabs(u / 4 - std::round(u / 4)) < 1e-12) ++at_seams;
  EXPECT_EQ(at_seams, 4u);  // -4, 0, 4, 8
  for (std::size_t i = 1; i < r.roots.size(); ++i) EXPECT_GT(r.roots[i] - r.roots[i - 1], 1e-6);
}

TEST(CalculusPeriodic, OtherPoliciesStillRefuseOutsideTheDomain) {
  const auto s = periodic_wave(0.0, 1.0);
  EXPECT_THROW((void)splinekit::integral(s, -1.0, 0.5), splinekit::out_of_domain);
  EXPECT_THROW((void)splinekit::solve(s, 0.0, -1.0, 0.5), splinekit::out_of_domain);
}

}  // namespace
