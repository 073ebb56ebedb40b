// SPDX-License-Identifier: MIT
// nurbs: the exact 9-point circle (radius at many u, the exact points at u = k/8), rational
// derivatives on the circle, construction from the homogeneous curve, and error messages.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <splinekit/nurbs.hpp>
#include <splinekit/rational.hpp>
#include <string>
#include <vector>

namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(nurbs_circle, radius_is_exact_to_1e_15_relative_at_many_u) {
  const double r = 2.5, cx = -1, cy = 3;
  const auto c = splinekit::nurbs<double>::circle({cx, cy}, r);
  EXPECT_EQ(c.degree(), 2);
  EXPECT_EQ(c.size(), 9U);
  double worst = 0;
  for (int i = 0; i <= 4096; ++i) {
    const double u = i / 4096.0;
    const auto p = c(u);
    const double rel = std::abs(std::hypot(p[0] - cx, p[1] - cy) - r) / r;
    worst = std::max(worst, rel);
    // The representation is exact; only sqrt(2)/2 and the evaluation round: a few eps.
    EXPECT_LE(rel, 1e-15) << "u = " << u;
  }
  std::cout << "[ measure  ] circle: max relative radius error = " << worst << "\n";
}

TEST(nurbs_circle, hits_the_axes_at_quarters_and_the_diagonals_at_odd_eighths) {
  const auto c = splinekit::nurbs<double>::circle({0, 0}, 1);
  const double h = std::numbers::sqrt2 / 2;
  const double want[9][2] = {{1, 0},   {h, h},  {0, 1},  {-h, h}, {-1, 0},
                             {-h, -h}, {0, -1}, {h, -h}, {1, 0}};
  for (int k = 0; k <= 8; ++k) {
    const auto p = c(k / 8.0);
    // At u = k/4 the curve is a control point with weight 1: exact. At odd eighths the
    // quadratic arc's midpoint (1/2 + w)/(1 + w) with w = sqrt(2)/2 is cos 45 degrees; a
    // few roundings: 4 eps.
    const double tol = (k % 2 == 0) ? 0.0 : 4 * std::numeric_limits<double>::epsilon();
    EXPECT_NEAR(p[0], want[k][0], tol) << "k = " << k;
    EXPECT_NEAR(p[1], want[k][1], tol) << "k = " << k;
  }
}

TEST(nurbs_circle, derivative_is_tangent_and_the_second_points_inward) {
  const auto c = splinekit::nurbs<double>::circle({0, 0}, 1);
  for (int i = 0; i <= 64; ++i) {
    const double u = i / 64.0;
    std::vector<double> d(6);
    c.derivatives(u, 2, d);
    // C . C' = 0 on a circle (|C|^2 constant) and C . C'' = -|C'|^2. Derivatives are of size
    // up to ~8 (4 quarter arcs on [0, 1]): 64 eps of that scale.
    const double speed2 = d[2] * d[2] + d[3] * d[3];
    EXPECT_NEAR(d[0] * d[2] + d[1] * d[3], 0, 64 * 8 * std::numeric_limits<double>::epsilon());
    EXPECT_NEAR(d[0] * d[4] + d[1] * d[5], -speed2,
                64 * 64 * std::numeric_limits<double>::epsilon());
    EXPECT_GT(speed2, 1.0);
  }
  // At u = 0 the homogeneous form gives C'(0) = (w1/w0) 2 (P1 - P0) / (1/4) = (0, 4 sqrt 2).
  const auto d1 = c.derivative(0.0);
  EXPECT_NEAR(d1[0], 0, 1e-15);
  EXPECT_NEAR(d1[1], 4 * std::numbers::sqrt2, 8 * 4 * std::numeric_limits<double>::epsilon());
}

TEST(nurbs_circle, float_and_long_double) {
  const auto cf = splinekit::nurbs<float>::circle({0, 0}, 1);
  for (int i = 0; i <= 256; ++i) {
    const auto p = cf(static_cast<float>(i) / 256);
    EXPECT_NEAR(std::hypot(p[0], p[1]), 1.0f, 8 * std::numeric_limits<float>::epsilon());
  }
  const auto cl = splinekit::nurbs<long double>::circle({0, 0}, 1);
  for (int i = 0; i <= 256; ++i) {
    const auto p = cl(static_cast<long double>(i) / 256);
    EXPECT_LE(std::abs(std::hypot(p[0], p[1]) - 1.0L),
              8 * std::numeric_limits<long double>::epsilon());
  }
}

TEST(nurbs_exact, rational_quarter_circle_with_rational_weight_is_exact) {
  // A rational weight that is exact: the conic with w1 = 1/2 (an ellipse arc). Insertion and
  // splitting in homogeneous form must reproduce every point exactly.
  using splinekit::rational;
  const rational h = rational(1) / rational(2);
  const splinekit::nurbs<rational> c(2, {0, 0, 0, 1, 1, 1}, {1, 0, 1, 1, 0, 1}, {1, h, 1}, 2);
  const auto ins = c.insert_knot(rational(1) / rational(3), 2);
  const auto [l, r] = c.split(rational(1) / rational(2));
  const auto el = c.elevate(1);
  for (int k = 0; k <= 12; ++k) {
    const rational u = rational(k) / rational(12);
    const auto v = c(u);
    EXPECT_EQ(ins(u), v);
    EXPECT_EQ(el(u), v);
    EXPECT_EQ(u <= rational(1) / rational(2) ? l(u) : r(u), v);
  }
  // At u = 1/2: (P0/4 + w P1/2 + P2/4) / (1/2 + w/2) with w = 1/2 = (1/2, 1/2) / (3/4).
  EXPECT_EQ(c(h), (std::vector<rational>{rational(2) / rational(3), rational(2) / rational(3)}));
}

// --- errors ---------------------------------------------------------------------------------

TEST(nurbs_errors, weights_must_be_positive_and_finite) {
  const std::vector<double> t{0, 0, 0, 1, 1, 1}, cp{0, 0, 1, 1, 2, 0};
  EXPECT_THAT(
      [&] {
        splinekit::nurbs<double>(2, t, cp, {1, 0, 1}, 2);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("weights[1] = 0 must be positive")));
  EXPECT_THAT(
      [&] {
        splinekit::nurbs<double>(2, t, cp, {1, 1, -0.5}, 2);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("weights[2] = -0.5 must be positive")));
  EXPECT_THAT(
      [&] {
        splinekit::nurbs<double>(2, t, cp, {std::numeric_limits<double>::quiet_NaN(), 1, 1}, 2);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("weights[0] = nan is not finite")));
  EXPECT_THAT(
      [&] {
        splinekit::nurbs<double>(2, t, cp, {1, 1}, 2);
      },
      ThrowsMessage<splinekit::invalid_input>(
          HasSubstr("weights has 2 values for 3 control points")));
  EXPECT_THAT(
      [&] {
        splinekit::nurbs<double>(2, t, {0, 0, 1, 1, 2}, {1, 1, 1}, 2);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("not a multiple of dim = 2")));
  EXPECT_THAT(
      [&] {
        splinekit::nurbs<double>(2, {0, 0, 0, 1, 0.5, 1}, cp, {1, 1, 1}, 2);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("knots[3] = 1 and knots[4] = 0.5")));
  EXPECT_THAT(
      [&] {
        (void)splinekit::nurbs<double>::circle({0, 0}, -1);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("radius = -1 must be positive")));
  // From a homogeneous curve: the last coordinate is the weight.
  const splinekit::bspline<double> hom(1, {0, 0, 1, 1}, {1, 1, 2, -2}, 2);
  EXPECT_THAT(
      [&] { splinekit::nurbs<double> n(hom); },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("weights[1] = -2 must be positive")));
}

TEST(nurbs_errors, outside_the_domain_and_a_vanishing_extrapolated_weight) {
  // w(u) = 1 + 2u on [0, 1]: positive inside, zero at u = -1/2.
  const splinekit::nurbs<double> c(1, {0, 0, 1, 1}, {0, 2}, {1, 3}, 1);
  EXPECT_THAT([&] { (void)c(1.5); }, ThrowsMessage<splinekit::out_of_domain>(
                                         HasSubstr("u = 1.5 is outside the domain [0, 1]")));
  EXPECT_THAT([&] { (void)c(std::numeric_limits<double>::quiet_NaN()); },
              ThrowsMessage<splinekit::out_of_domain>(HasSubstr("is not finite")));
  EXPECT_EQ(c(-1, splinekit::boundary::clamp), c(0));
  EXPECT_THAT(
      [&] { (void)c(-1, splinekit::boundary::extrapolate); },
      ThrowsMessage<splinekit::numerical_error>(HasSubstr("the weight sum at u = -1 is -1")));
  // Extrapolation where the weight stays positive is fine: C(-1/4) = (3 * 2 * -1/4... ) exact:
  // A(u) = 6u, w(u) = 1 + 2u, so C(-1/4) = -1.5 / 0.5 = -3.
  EXPECT_EQ(c(-0.25, splinekit::boundary::extrapolate)[0], -3.0);
}

}  // namespace
