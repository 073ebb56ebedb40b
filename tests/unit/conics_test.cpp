// SPDX-License-Identifier: MIT
// conics.hpp: circular and elliptic arcs as NURBS against the closed form: every sampled point
// at radius R, end points and end tangents, pieces of at most 90 degrees, the full circle
// against nurbs::circle (The NURBS Book's 9-point circle).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <span>
#include <splinekit/splinekit.hpp>
#include <vector>

namespace {

namespace sk = splinekit;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double pi = std::numbers::pi;

TEST(Conics, EverySampleIsAtTheRadius) {
  std::mt19937_64 g(90);
  std::uniform_real_distribution<double> f(0, 1);
  double worst = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double r = std::pow(10.0, -8 + 16 * f(g));
    const double a0 = -720 + 1440 * f(g), sweep = (f(g) < 0.5 ? -1 : 1) * (1e-3 + 360 * f(g));
    const auto c = sk::circular_arc<double>({0, 0}, r, a0, a0 + sweep, sk::angle_unit::degrees);
    for (int i = 0; i <= 200; ++i) {
      const auto p = c(i / 200.0);
      worst = std::max(worst, std::fabs(std::hypot(p[0], p[1]) - r) / r);
    }
  }
  // relative to R: the quotient of the weighted sums and hypot round a few times (measured
  // 9.2e-16, 4.1 eps, with these seeds)
  EXPECT_LE(worst, 1e-15);
}

TEST(Conics, FarFromTheOriginRelativeToTheCenter) {
  // with the center at 1e6 the coordinates carry 1e6 eps absolute rounding: relative to
  // |center| + R the points are still within 1e-15
  double worst = 0;
  for (double r : {1e-3, 1.0, 1e3})
    for (double sweep : {10.0, 100.0, 250.0, 360.0}) {
      const auto c =
          sk::circular_arc<double>({1e6, -2e6}, r, 33, 33 + sweep, sk::angle_unit::degrees);
      for (int i = 0; i <= 500; ++i) {
        const auto p = c(i / 500.0);
        worst = std::max(
            worst, std::fabs(std::hypot(p[0] - 1e6, p[1] + 2e6) - r) / (std::hypot(1e6, 2e6) + r));
      }
    }
  EXPECT_LE(worst, 1e-15);
}

TEST(Conics, EndsAndTangentsAreTheClosedForm) {
  for (double a0 : {0.0, 17.0, 90.0, -135.0})
    for (double sweep : {45.0, 90.0, 91.0, 180.0, 270.0, 359.0, 360.0, -200.0}) {
      const double r = 3;
      const auto c = sk::circular_arc<double>({1, 2}, r, a0, a0 + sweep, sk::angle_unit::degrees);
      // pieces of at most 90 degrees (A7.1): 1 + 2n control points
      const auto pieces = static_cast<std::size_t>(std::ceil(std::fabs(sweep) / 90.0 - 1e-12));
      EXPECT_EQ(c.size(), 2 * pieces + 1) << sweep;
      for (const double a : {a0, a0 + sweep}) {
        const double u = a == a0 ? 0.0 : 1.0, x = a * pi / 180;
        const auto p = c(u);
        EXPECT_NEAR(p[0], 1 + r * std::cos(x), 4 * eps * 4) << a0 << " " << sweep;
        EXPECT_NEAR(p[1], 2 + r * std::sin(x), 4 * eps * 5);
        const auto d = c.derivative(u);  // along (-sin, cos) times the sweep's sign
        const double s = sweep > 0 ? 1 : -1, n = std::hypot(d[0], d[1]);
        EXPECT_NEAR(d[0] / n, -s * std::sin(x), 8 * eps);
        EXPECT_NEAR(d[1] / n, s * std::cos(x), 8 * eps);
      }
    }
  // in degrees the quarter points are exact
  const auto q = sk::circular_arc<double>({0, 0}, 2.0, 90, 180, sk::angle_unit::degrees);
  EXPECT_EQ(q(0), (std::vector<double>{0, 2}));
  EXPECT_EQ(q(1), (std::vector<double>{-2, 0}));
}

TEST(Conics, FullCircleIsTheNurbsBookCircle) {
  const auto c = sk::circular_arc<double>({0.5, -1}, 2.0, 0, 360, sk::angle_unit::degrees);
  const auto ref = sk::nurbs<double>::circle({0.5, -1}, 2.0);
  ASSERT_EQ(c.size(), ref.size());
  for (std::size_t i = 0; i < c.control_points().size(); ++i)
    EXPECT_NEAR(c.control_points()[i], ref.control_points()[i], 4 * eps * 2) << i;
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_NEAR(c.weights()[i], ref.weights()[i], eps);
  EXPECT_TRUE(std::ranges::equal(c.knots().values(), ref.knots().values()));
}

TEST(Conics, RadiansAndThreeD) {
  // a circle on the plane x + y + z = 0 about (1, 2, 3): points at R, on the plane
  const std::vector<double> o{1, 2, 3}, x{1, -1, 0}, y{1, 1, -2};
  const auto c = sk::circular_arc<double>(o, x, y, 1.5, 0.3, 0.3 + 1.5 * pi);
  for (int i = 0; i <= 300; ++i) {
    const auto p = c(i / 300.0);
    const double dx = p[0] - 1, dy = p[1] - 2, dz = p[2] - 3;
    EXPECT_NEAR(std::sqrt(dx * dx + dy * dy + dz * dz), 1.5, 1.5 * 1e-15 * 4);
    EXPECT_NEAR(dx + dy + dz, 0, 16 * eps);
  }
}

TEST(Conics, EllipsesSatisfyTheirEquation) {
  double worst = 0;
  for (double rot : {0.0, 30.0, 100.0})
    for (double sweep : {60.0, 200.0, 360.0}) {
      const double rx = 5, ry = 0.25;
      const auto e =
          sk::ellipse_arc<double>({2, 1}, rx, ry, rot, 10, 10 + sweep, sk::angle_unit::degrees);
      const double c = std::cos(rot * pi / 180), s = std::sin(rot * pi / 180);
      for (int i = 0; i <= 300; ++i) {
        const auto p = e(i / 300.0);
        const double dx = p[0] - 2, dy = p[1] - 1, a = (c * dx + s * dy) / rx,
                     b = (-s * dx + c * dy) / ry;
        worst = std::max(worst, std::fabs(a * a + b * b - 1));
      }
    }
  // the implicit form divides by ry = 0.25 and rx = 5: the 1e-16 rounding of a coordinate of
  // size 5 becomes ~4e-15 there
  EXPECT_LE(worst, 2e-14);
  const auto full = sk::ellipse<double>({0, 0}, 3, 1);
  EXPECT_EQ(full.size(), 9U);
  EXPECT_NEAR(full(0.25)[1], 1.0, 4 * eps);  // the end of the minor axis at a piece end
}

TEST(Conics, RefusesBadInput) {
  EXPECT_THAT(
      [] {
        (void)sk::circular_arc<double>({0, 0}, 1.0, 0, 0);
      },
      ThrowsMessage<sk::invalid_input>(HasSubstr("sweep = end - start = 0")));
  EXPECT_THAT(
      [] {
        (void)sk::circular_arc<double>({0, 0}, 1.0, 0, 361, sk::angle_unit::degrees);
      },
      ThrowsMessage<sk::invalid_input>(HasSubstr("at most 360 degrees")));
  EXPECT_THAT(
      [] {
        (void)sk::circular_arc<double>({0, 0}, -1.0, 0, 1);
      },
      ThrowsMessage<sk::invalid_input>(HasSubstr("radius = -1")));
  const std::vector<double> o{0, 0, 0}, x{1, 0, 0}, y{2, 0, 0};
  EXPECT_THAT([&] { (void)sk::circular_arc<double>(o, x, y, 1.0, 0, 1); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("parallel")));
  EXPECT_THAT(
      [] {
        (void)sk::ellipse<double>({0, 0}, 1.0, 0.0);
      },
      ThrowsMessage<sk::invalid_input>(HasSubstr("semi-axis = 0")));
}

}  // namespace
