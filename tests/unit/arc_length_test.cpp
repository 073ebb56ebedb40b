// SPDX-License-Identifier: MIT
// Arc length: closed forms (exact NURBS circle, straight line with non-uniform and reversing
// speed, parabola), a helix approximation against an independent fine reference, zero-speed
// points, every form, and the error messages.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <splinekit/arc_length.hpp>
#include <vector>

namespace sk = splinekit;
using ::testing::HasSubstr;

namespace {

// Independent reference: composite Simpson on n panels of [a, b] using the curve's own
// derivative(); error O(h^4) for a smooth speed.
template <class C, class R>
double simpson_length(const C& c, R a, R b, int n) {
  auto speed = [&](double u) {
    const auto d = c.derivative(static_cast<R>(u));
    double s = 0;
    for (auto x : d) s += static_cast<double>(x) * static_cast<double>(x);
    return std::sqrt(s);
  };
  const double h = (static_cast<double>(b) - static_cast<double>(a)) / n;
  double s = speed(static_cast<double>(a)) + speed(static_cast<double>(b));
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * speed(static_cast<double>(a) + i * h);
  return s * h / 3;
}

// Closed form of the integral of sqrt(a t^2 + b t + c) over [0, 1] (a > 0, 4ac > b^2).
double sqrt_quadratic_integral(double a, double b, double c) {
  auto f = [&](double t) {
    const double q = std::sqrt(a * t * t + b * t + c);
    return (2 * a * t + b) / (4 * a) * q + (4 * a * c - b * b) / (8 * a * std::sqrt(a)) *
                                               std::log(2 * a * t + b + 2 * std::sqrt(a) * q);
  };
  return f(1) - f(0);
}

}  // namespace

template <class T>
class arc_length_typed : public ::testing::Test {};
using reals = ::testing::Types<float, double>;
TYPED_TEST_SUITE(arc_length_typed, reals);

TEST(arc_length, exact_nurbs_circle_is_two_pi_r) {
  const double r = 2.5;
  const auto c = sk::nurbs<double>::circle({1.0, -3.0}, r);
  const double exact = 2 * std::numbers::pi * r;
  const auto res = sk::arc_length(c, 1e-13 * exact);
  // 1e-12 relative: the requirement; K15 on a rational quadratic is far below it.
  EXPECT_NEAR(res.length, exact, 1e-12 * exact);
  EXPECT_LE(std::abs(res.length - exact), res.error);  // the bound holds
  // A quarter (u in [0, 1/4]) is a quarter of the circle.
  const auto q = sk::arc_length(c, 0.0, 0.25, 1e-13);
  EXPECT_NEAR(q.length, exact / 4, 1e-12 * exact);
}

TYPED_TEST(arc_length_typed, straight_line_with_non_uniform_speed) {
  using T = TypeParam;
  // Cubic B-spline with collinear, unevenly spaced control points along (3, 4) / 5, going
  // forward only: the length is the distance between the ends, whatever the speed does.
  const std::vector<T> s{0, T(0.1), T(0.3), T(2.5), T(2.7), T(5)};
  std::vector<T> cp;
  for (T x : s) {
    cp.push_back(T(3) / 5 * x);
    cp.push_back(T(4) / 5 * x);
  }
  const sk::bspline<T> c(3, {0, 0, 0, 0, T(0.2), T(0.7), 1, 1, 1, 1}, cp, 2);
  const T tol = std::is_same_v<T, float> ? T(1e-4) : T(1e-12);
  const auto res = sk::arc_length(c, tol);
  // Tolerance requested plus the rounding term the result itself reports.
  EXPECT_NEAR(res.length, T(5), res.error + 8 * std::numeric_limits<T>::epsilon() * 5);
  EXPECT_LE(res.error, tol);
}

TEST(arc_length, line_that_reverses_has_zero_speed_points) {
  // Bezier along the x axis with control x = 0, 3, -2, 1: x'(t) has two roots where the speed
  // is 0 and the direction reverses. Length = sum |x(t_{k+1}) - x(t_k)| over those roots.
  const std::vector<double> xs{0, 3, -2, 1};
  std::vector<double> cp;
  for (double x : xs) cp.insert(cp.end(), {x, 0.0});
  const sk::bezier<double> c(cp, 2);
  auto x = [&](double t) {
    const double m = 1 - t;
    return m * m * m * xs[0] + 3 * m * m * t * xs[1] + 3 * m * t * t * xs[2] + t * t * t * xs[3];
  };
  // x'(t)/3 = A t^2 + B t + C with the Bernstein differences d0, d1, d2.
  const double d0 = xs[1] - xs[0], d1 = xs[2] - xs[1], d2 = xs[3] - xs[2];
  const double A = d0 - 2 * d1 + d2, B = 2 * (d1 - d0), C = d0;
  const double disc = std::sqrt(B * B - 4 * A * C);
  const double r1 = (-B - disc) / (2 * A), r2 = (-B + disc) / (2 * A);
  const double t1 = std::min(r1, r2), t2 = std::max(r1, r2);
  ASSERT_TRUE(0 < t1 && t2 < 1);
  const double exact = std::abs(x(t1) - x(0)) + std::abs(x(t2) - x(t1)) + std::abs(x(1) - x(t2));
  const auto res = sk::arc_length(c, 1e-11);
  // The kinks of |x'| at t1, t2 only cost bisections; the bound must still hold.
  EXPECT_NEAR(res.length, exact, 1e-10);
  EXPECT_LE(std::abs(res.length - exact), res.error + 1e-14);
}

TEST(arc_length, parabola_against_closed_form) {
  // Quadratic Bezier (0,0), (1,2), (3,0): C'(t) = 2(P1 - P0) + 2t(P2 - 2P1 + P0).
  const sk::bezier<double> c({0, 0, 1, 2, 3, 0}, 2);
  const double ux = 2 * 1, uy = 2 * 2, vx = 2 * (3 - 2 + 0), vy = 2 * (0 - 4 + 0);
  const double exact =
      sqrt_quadratic_integral(vx * vx + vy * vy, 2 * (ux * vx + uy * vy), ux * ux + uy * uy);
  const auto res = sk::arc_length(c, 1e-13);
  EXPECT_NEAR(res.length, exact, 1e-12 * exact);  // tolerance 1e-13 requested + rounding
}

TEST(arc_length, helix_approximation_against_fine_reference_and_closed_form) {
  // Cubic Hermite ppoly through the helix (cos t, sin t, t / 2), t in [0, 4 pi], 32 segments,
  // with exact derivatives: its own length is checked against an independent fine Simpson
  // reference, and the true helix length sqrt(1 + 1/4) 4 pi to the interpolation error.
  const int n = 32;
  const double T = 4 * std::numbers::pi, h = T / n, k = 0.5;
  std::vector<double> x, coef;
  for (int i = 0; i <= n; ++i) x.push_back(i * h);
  for (int i = 0; i < n; ++i) {
    const double t0 = x[i], t1 = x[i + 1];
    const double p0[3] = {std::cos(t0), std::sin(t0), k * t0};
    const double p1[3] = {std::cos(t1), std::sin(t1), k * t1};
    const double m0[3] = {-std::sin(t0), std::cos(t0), k};
    const double m1[3] = {-std::sin(t1), std::cos(t1), k};
    double a[4][3];
    for (int c = 0; c < 3; ++c) {
      a[0][c] = p0[c];
      a[1][c] = m0[c];
      a[2][c] = (3 * (p1[c] - p0[c]) / h - 2 * m0[c] - m1[c]) / h;
      a[3][c] = (2 * (p0[c] - p1[c]) / h + m0[c] + m1[c]) / (h * h);
    }
    for (int j = 0; j < 4; ++j)
      for (int c = 0; c < 3; ++c) coef.push_back(a[j][c]);
  }
  const sk::ppoly<double> c(x, coef, 4, 3);
  const auto res = sk::arc_length(c, 1e-11);
  const double ref = simpson_length(c, 0.0, T, 64000);  // h ~ 2e-4: Simpson error ~ 1e-14
  EXPECT_NEAR(res.length, ref, 1e-10);  // requested 1e-11 plus the reference's own error
  const double helix = std::sqrt(1 + k * k) * T;
  // Cubic Hermite derivative error <= h^3 |C''''| / (72 sqrt 3) with |C''''| = 1 and speed
  // sqrt(5)/2: a relative length error below h^3 / 125 = 4.8e-4 for h = pi / 8.
  EXPECT_NEAR(res.length, helix, 4.8e-4 * helix);
}

TEST(arc_length, every_form_gives_the_same_length) {
  // One cubic, four forms: bezier, its bspline, a nurbs with unit weights, and ppoly.
  const std::vector<double> cp{0, 0, 1, 2, 3, -1, 4, 1};
  const sk::bezier<double> bz(cp, 2);
  const auto bs = to_bspline(bz);
  const sk::nurbs<double> nb(3, {0, 0, 0, 0, 1, 1, 1, 1}, cp, {1, 1, 1, 1}, 2);
  // Power coefficients of the Bezier: a0 = P0, a1 = 3(P1-P0), a2 = 3(P2-2P1+P0),
  // a3 = P3 - 3P2 + 3P1 - P0.
  std::vector<double> pc;
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 2; ++k) {
      const double p0 = cp[k], p1 = cp[2 + k], p2 = cp[4 + k], p3 = cp[6 + k];
      const double a[4] = {p0, 3 * (p1 - p0), 3 * (p2 - 2 * p1 + p0), p3 - 3 * p2 + 3 * p1 - p0};
      pc.push_back(a[j]);
    }
  const sk::ppoly<double> pp({0, 1}, pc, 4, 2);
  const double L = sk::arc_length(bz, 1e-12).length;
  // 1e-11: each estimate is within 1e-12 + rounding of the same true value.
  EXPECT_NEAR(sk::arc_length(bs, 1e-12).length, L, 1e-11);
  EXPECT_NEAR(sk::arc_length(nb, 1e-12).length, L, 1e-11);
  EXPECT_NEAR(sk::arc_length(pp, 1e-12).length, L, 1e-11);
  EXPECT_NEAR(simpson_length(bz, 0.0, 1.0, 20000), L, 1e-11);
}

TEST(arc_length, cusp_and_repeated_control_points) {
  // Cubic with a cusp at t = 1/2 (C'(1/2) = 0), and a B-spline whose control points repeat
  // (speed 0 at a knot). Reference: Simpson with a panel boundary at the kink.
  const sk::bezier<double> cusp({0, 0, 1, 1, 0, 1, 1, 0}, 2);
  const auto r = sk::arc_length(cusp, 1e-10);
  EXPECT_NEAR(r.length,
              simpson_length(cusp, 0.0, 0.5, 20000) + simpson_length(cusp, 0.5, 1.0, 20000), 1e-9);
  const sk::bspline<double> rep(2, {0, 0, 0, 1, 2, 2, 2}, {0, 0, 1, 1, 1, 1, 2, 0}, 2);
  const auto r2 = sk::arc_length(rep, 1e-10);
  EXPECT_NEAR(r2.length,
              simpson_length(rep, 0.0, 1.0, 20000) + simpson_length(rep, 1.0, 2.0, 20000), 1e-9);
  // A curve that is one point has length 0 (to the rounding of its control differences).
  const sk::bezier<double> dot({1, 2, 1, 2, 1, 2}, 2);
  EXPECT_NEAR(sk::arc_length(dot, 1e-9).length, 0.0, 1e-15);
}

TEST(arc_length, bad_tolerance_is_named) {
  const sk::bezier<double> c({0, 0, 1, 1}, 2);
  for (double t : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    try {
      (void)sk::arc_length(c, t);
      FAIL() << "expected invalid_input for tolerance " << t;
    } catch (const sk::invalid_input& e) {
      EXPECT_THAT(e.what(), HasSubstr("tolerance = "));
      EXPECT_THAT(e.what(), HasSubstr("must be positive and finite"));
    }
  }
}

TEST(arc_length, parameters_outside_the_domain_and_empty_range) {
  const sk::bspline<double> c(1, {0, 0, 2, 2}, {0, 0, 1, 1}, 2);
  try {
    (void)sk::arc_length(c, -0.5, 1.0, 1e-9);
    FAIL();
  } catch (const sk::out_of_domain& e) {
    EXPECT_THAT(e.what(), HasSubstr("a = -0.5 is outside the domain [0, 2]"));
  }
  EXPECT_THROW((void)sk::arc_length(c, 0.0, std::nan(""), 1e-9), sk::out_of_domain);
  try {
    (void)sk::arc_length(c, 1.5, 0.25, 1e-9);
    FAIL();
  } catch (const sk::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("[a, b] = [1.5, 0.25] is empty"));
  }
  EXPECT_THROW((void)sk::arc_length(c, 1.0, 1.0, 1e-9), sk::invalid_input);
}
