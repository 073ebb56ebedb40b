// SPDX-License-Identifier: MIT
// bezier: de Casteljau against the B-spline with clamped knots and against the Bernstein
// sum, subdivision, degree elevation, derivative curves, exact rational results, errors.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <splinekit/bezier.hpp>
#include <splinekit/rational.hpp>
#include <string>
#include <vector>

namespace {

using splinekit::rational;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::vector<double> random_points(std::mt19937& rng, std::size_t n, std::size_t dim) {
  std::vector<double> v(n * dim);
  for (auto& x : v) x = std::uniform_int_distribution<int>(-640, 640)(rng) / 64.0;
  return v;
}

double bernstein(int n, int i, double u) {
  double b = 1;
  for (int k = 1; k <= i; ++k) b = b * (n - i + k) / k;
  return b * std::pow(u, i) * std::pow(1 - u, n - i);
}

TEST(bezier, de_casteljau_matches_bernstein_and_clamped_bspline_on_random_curves) {
  for (std::uint32_t seed = 1; seed <= 100; ++seed) {
    std::mt19937 rng(seed);
    const std::size_t n = 1 + seed % 9, dim = 1 + seed % 4;  // degrees 0..8, 1-4 D
    SCOPED_TRACE("seed = " + std::to_string(seed));
    const auto cp = random_points(rng, n, dim);
    const splinekit::bezier<double> b(cp, dim);
    const auto bs = to_bspline(b, -1.0, 3.0);
    EXPECT_EQ(bs.degree(), b.degree());
    for (int k = 0; k <= 32; ++k) {
      const double u = k / 32.0;
      const auto v = b(u), w = bs(-1 + 4 * u);
      for (std::size_t c = 0; c < dim; ++c) {
        double s = 0;
        for (std::size_t i = 0; i < n; ++i)
          s += bernstein(static_cast<int>(n) - 1, static_cast<int>(i), u) * cp[i * dim + c];
        // Convex combinations of points <= 10: n levels of rounding, 4 n eps * 10; the
        // Bernstein sum adds pow() and binomial roundings of the same order.
        const double tol =
            4 * static_cast<double>(n * n) * std::numeric_limits<double>::epsilon() * 10;
        EXPECT_NEAR(v[c], s, tol) << "u = " << u;
        EXPECT_NEAR(v[c], w[c], tol) << "u = " << u;
      }
    }
    // Ends are the end points exactly.
    EXPECT_EQ(b(0.0),
              std::vector<double>(cp.begin(), cp.begin() + static_cast<std::ptrdiff_t>(dim)));
    EXPECT_EQ(b(1.0), std::vector<double>(cp.end() - static_cast<std::ptrdiff_t>(dim), cp.end()));
  }
}

TEST(bezier, split_and_elevate_leave_the_curve_unchanged) {
  for (std::uint32_t seed = 1; seed <= 100; ++seed) {
    std::mt19937 rng(seed);
    const std::size_t n = 1 + seed % 9, dim = 1 + seed % 3;
    SCOPED_TRACE("seed = " + std::to_string(seed));
    const splinekit::bezier<double> b(random_points(rng, n, dim), dim);
    const double s = std::uniform_int_distribution<int>(1, 63)(rng) / 64.0;
    const auto [l, r] = b.split(s);
    const auto e = b.elevate(1 + seed % 3);
    EXPECT_EQ(e.degree(), b.degree() + 1 + static_cast<int>(seed % 3));
    for (int k = 0; k <= 32; ++k) {
      const double u = k / 32.0;
      const auto v = b(u);
      const auto sv = u <= s ? l(u / s) : r((u - s) / (1 - s));
      const auto ev = e(u);
      for (std::size_t c = 0; c < dim; ++c) {
        // Two de Casteljau passes (or the elevation's binomial weights) over points <= 10:
        // 8 n eps * 10 plus the reparameterisation's rounding of u / s.
        const double tol =
            8 * static_cast<double>(n * n) * std::numeric_limits<double>::epsilon() * 10;
        EXPECT_NEAR(sv[c], v[c], tol) << "split at " << s << ", u = " << u;
        EXPECT_NEAR(ev[c], v[c], tol) << "u = " << u;
      }
    }
  }
}

TEST(bezier, derivative_curve_matches_the_bspline_derivative) {
  std::mt19937 rng(7);
  const splinekit::bezier<double> b(random_points(rng, 6, 2), 2);
  const auto bs = to_bspline(b);
  for (int order = 0; order <= 6; ++order)
    for (int k = 0; k <= 16; ++k) {
      const double u = k / 16.0;
      const auto v = b.derivative(u, order), w = bs.derivative(u, order);
      // The k-th derivative has size up to 5!/(5-k)! 2^k 10; 64 eps of that.
      double scale = 10;
      for (int j = 0; j < order; ++j) scale *= 2.0 * (5 - j > 0 ? 5 - j : 1);
      for (std::size_t c = 0; c < 2; ++c)
        EXPECT_NEAR(v[c], w[c], 64 * std::numeric_limits<double>::epsilon() * scale)
            << "order " << order << ", u = " << u;
    }
  EXPECT_EQ(b.derivative_curve(6).degree(), 0);
  EXPECT_EQ(b.derivative(0.5, 6), (std::vector<double>{0, 0}));
}

TEST(bezier, exact_in_rational) {
  const std::vector<rational> cp{0, 0, 1, 2, 3, -1, 4, 4};
  const splinekit::bezier<rational> b(cp, 2);
  const rational s = rational(1) / rational(3);
  const auto [l, r] = b.split(s);
  const auto e = b.elevate(2);
  const auto bs = to_bspline(b);
  for (int k = 0; k <= 12; ++k) {
    const rational u = rational(k) / rational(12);
    const auto v = b(u);
    EXPECT_EQ(u <= s ? l(u / s) : r((u - s) / (rational(1) - s)), v);
    EXPECT_EQ(e(u), v);
    EXPECT_EQ(bs(u), v);
    EXPECT_EQ(b.derivative(u, 2), bs.derivative(u, 2));
  }
  // Cubic midpoint (P0 + 3P1 + 3P2 + P3)/8 = ((0 + 3 + 9 + 4)/8, (0 + 6 - 3 + 4)/8) = (2, 7/8).
  EXPECT_EQ(b(rational(1) / rational(2)),
            (std::vector<rational>{rational(2), rational(7) / rational(8)}));
}

TEST(bezier, errors_and_boundary_policies) {
  EXPECT_THAT([] { splinekit::bezier<double>({}, 2); },
              ThrowsMessage<std::exception>(HasSubstr("control_points has 0 points")));
  EXPECT_THAT(
      [] {
        splinekit::bezier<double>({1, 2, 3}, 2);
      },
      ThrowsMessage<std::exception>(HasSubstr("not a multiple of dim = 2")));
  EXPECT_THAT(
      [] {
        splinekit::bezier<double>({1, 2}, 0);
      },
      ThrowsMessage<std::exception>(HasSubstr("dim = 0")));
  EXPECT_THAT(
      [] {
        splinekit::bezier<double>({1, 2, std::numeric_limits<double>::infinity(), 0}, 2);
      },
      ThrowsMessage<std::exception>(HasSubstr("control_points[1][0] = inf is not finite")));
  const splinekit::bezier<double> b({0, 2, 4}, 1);
  EXPECT_THAT([&] { (void)b(1.5); },
              ThrowsMessage<std::exception>(HasSubstr("u = 1.5 is outside the domain [0, 1]")));
  EXPECT_THROW((void)b(1.5), splinekit::out_of_domain);
  EXPECT_THAT([&] { (void)b.split(1.0); },
              ThrowsMessage<std::exception>(HasSubstr("split parameter u = 1")));
  EXPECT_THAT([&] { (void)b.derivative_curve(-1); },
              ThrowsMessage<std::exception>(HasSubstr("derivative order = -1")));
  EXPECT_EQ(b(2.0, splinekit::boundary::clamp)[0], 4.0);
  EXPECT_EQ(b(2.0, splinekit::boundary::extrapolate)[0], 8.0);  // the line 4u, continued
  EXPECT_THROW((void)b(std::numeric_limits<double>::quiet_NaN(), splinekit::boundary::clamp),
               splinekit::out_of_domain);
}

}  // namespace
