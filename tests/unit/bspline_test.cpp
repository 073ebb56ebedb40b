// SPDX-License-Identifier: MIT
// bspline: evaluation at the ends and at knots, boundary policies, derivatives of a known
// curve, the operations' argument checks, closed curves, and every error message.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <splinekit/bspline.hpp>
#include <splinekit/rational.hpp>
#include <string>
#include <vector>

namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

template <class T>
class bspline_test : public ::testing::Test {};
using reals = ::testing::Types<float, double>;  // long double: see compile_archetype_test
TYPED_TEST_SUITE(bspline_test, reals);

TYPED_TEST(bspline_test, clamped_curve_ends_exactly_at_its_last_control_point) {
  using T = TypeParam;
  for (int p = 0; p <= 6; ++p) {
    const std::size_t n = 9;
    std::vector<T> cp;
    for (std::size_t i = 0; i < n; ++i) {
      cp.push_back(T(0.1) * static_cast<T>(i * i) - 3);
      cp.push_back(std::sin(static_cast<T>(i)));
    }
    const splinekit::bspline<T> c(splinekit::knot_vector<T>::clamped(n, p, T(-2), T(5)), cp, 2);
    const auto end = c(T(5));
    EXPECT_EQ(end[0], cp[2 * n - 2]) << "p = " << p;  // exact: the last basis function is 1
    EXPECT_EQ(end[1], cp[2 * n - 1]) << "p = " << p;
    if (p > 0) {
      const auto start = c(T(-2));
      EXPECT_EQ(start[0], cp[0]) << "p = " << p;
      EXPECT_EQ(start[1], cp[1]) << "p = " << p;
    }
  }
}

TYPED_TEST(bspline_test, scope_text_degree_one_curve_is_the_control_polygon) {
  using T = TypeParam;
  const splinekit::bspline<T> c(1, {0, 1, 2, 3, 4}, {2, 6, -2}, 1);
  EXPECT_EQ(c.domain().lo, T(1));
  EXPECT_EQ(c.domain().hi, T(3));
  EXPECT_EQ(c(T(1))[0], T(2));
  EXPECT_EQ(c(T(1.5))[0], T(4));
  EXPECT_EQ(c(T(2))[0], T(6));
  EXPECT_EQ(c(T(2.5))[0], T(2));
  EXPECT_EQ(c(T(3))[0], T(-2));
  EXPECT_EQ(c.derivative(T(1.5))[0], T(4));
  EXPECT_EQ(c.derivative(T(2))[0], T(-8));  // right-hand derivative at the knot
  EXPECT_EQ(c.derivative(T(3))[0], T(-8));  // left-hand at the end of the domain
}

TYPED_TEST(bspline_test, boundary_policies) {
  using T = TypeParam;
  const splinekit::bspline<T> c(1, {0, 1, 2, 3, 4}, {2, 6, -2}, 1);
  EXPECT_EQ(c(T(0), splinekit::boundary::clamp)[0], T(2));
  EXPECT_EQ(c(T(10), splinekit::boundary::clamp)[0], T(-2));
  EXPECT_EQ(c(T(0.5), splinekit::boundary::extrapolate)[0], T(0));  // the first line, continued
  EXPECT_EQ(c(T(4), splinekit::boundary::extrapolate)[0], T(-10));
  EXPECT_THAT([&] { (void)c(T(3.5)); }, ThrowsMessage<splinekit::out_of_domain>(
                                            HasSubstr("u = 3.5 is outside the domain [1, 3]")));
  EXPECT_THAT([&] { (void)c(std::nextafter(T(1), T(0))); },
              ThrowsMessage<splinekit::out_of_domain>(HasSubstr("outside the domain [1, 3]")));
  const T nan = std::numeric_limits<T>::quiet_NaN();
  for (auto b :
       {splinekit::boundary::error, splinekit::boundary::clamp, splinekit::boundary::extrapolate}) {
    EXPECT_THAT([&] { (void)c(nan, b); },
                ThrowsMessage<splinekit::out_of_domain>(HasSubstr("is not finite")));
    EXPECT_THROW((void)c.derivative(nan, 1, b), splinekit::out_of_domain);
  }
}

TYPED_TEST(bspline_test, derivatives_of_a_cubic_bezier_in_bspline_form) {
  using T = TypeParam;
  // C(u) = (1-u)^3 P0 + 3u(1-u)^2 P1 + 3u^2(1-u) P2 + u^3 P3 with P = 0, 1, 3, 4 (1-D):
  // C = 3u + 3u^2 - 2u^3 ... computed: C(u) = 3u(1-u)^2 + 9u^2(1-u) + 4u^3 = 3u + 3u^2 - 2u^3.
  const splinekit::bspline<T> c(splinekit::knot_vector<T>::clamped(4, 3),
                                std::vector<T>{0, 1, 3, 4}, 1);
  std::vector<T> out(5);
  for (T u : {T(0), T(0.25), T(0.5), T(1)}) {
    c.derivatives(u, 4, out);
    // Roundings of O(10) values over 3 de Boor levels: 64 ulp.
    const T tol = 64 * std::numeric_limits<T>::epsilon();
    EXPECT_NEAR(out[0], 3 * u + 3 * u * u - 2 * u * u * u, tol);
    EXPECT_NEAR(out[1], 3 + 6 * u - 6 * u * u, tol);
    EXPECT_NEAR(out[2], 6 - 12 * u, tol);
    EXPECT_NEAR(out[3], T(-12), tol);
    EXPECT_EQ(out[4], T(0));  // above the degree: exactly zero
    EXPECT_NEAR(c.derivative(u, 2)[0], 6 - 12 * u, tol);
    EXPECT_NEAR(c.derivative_curve(1)(u)[0], out[1], tol);
  }
  EXPECT_EQ(c.derivative_curve(1).degree(), 2);
  EXPECT_EQ(c.derivative_curve(4).degree(), 0);
  EXPECT_EQ(c.derivative_curve(4)(T(0.5))[0], T(0));
}

TYPED_TEST(bspline_test, point_range_constructor) {
  using T = TypeParam;
  const std::vector<std::array<T, 2>> p{{0, 0}, {1, 2}, {3, 2}, {4, 0}};
  const splinekit::bspline<T> c(splinekit::knot_vector<T>::clamped(4, 3), p);
  EXPECT_EQ(c.dim(), 2U);
  EXPECT_EQ(c.size(), 4U);
  const auto mid = c(T(0.5));
  // (P0 + 3P1 + 3P2 + P3) / 8 = (2, 1.5): dyadic, exact.
  EXPECT_EQ(mid[0], T(2));
  EXPECT_EQ(mid[1], T(1.5));
}

TYPED_TEST(bspline_test, closed_curve_repeats_the_first_points) {
  using T = TypeParam;
  const std::vector<T> square{0, 0, 1, 0, 1, 1, 0, 1};
  const auto c = splinekit::bspline<T>::closed(3, square, 2);
  EXPECT_TRUE(c.is_closed());
  EXPECT_EQ(c.size(), 7U);
  const auto a = c(T(0)), b = c(T(1));
  // Start and end are the same combination (1/6, 2/3, 1/6) of the same points: O(eps).
  const T tol = 8 * std::numeric_limits<T>::epsilon();
  EXPECT_NEAR(a[0], b[0], tol);
  EXPECT_NEAR(a[1], b[1], tol);
  // At u = 0 = t_3 the active points are P_0, P_1, P_2 with the uniform cubic's weights
  // (1/6, 2/3, 1/6): (0,0)/6 + 4 (1,0)/6 + (1,1)/6 = (5/6, 1/6).
  EXPECT_NEAR(a[0], T(5) / 6, tol);
  EXPECT_NEAR(a[1], T(1) / 6, tol);
  EXPECT_TRUE(c.insert_knot(T(0.3)).is_closed());
}

TEST(bspline_robustness, valid_input_never_yields_nan) {
  // Hard but valid knots: every interior knot of multiplicity p + 1 (jumps, 0/0 everywhere in
  // the recursion), spans of 1e-9 next to spans of 1e6, unclamped ends. Every value and every
  // derivative up to p + 1, at every knot and its nextafter neighbours, must be finite.
  const double inf = std::numeric_limits<double>::infinity();
  for (int p = 0; p <= 5; ++p) {
    std::vector<double> t;
    const double sites[] = {-1e6, -1, -1 + 1e-9, 0, 1e-9, 1, 1e6};
    for (double x : sites)
      for (int i = 0; i <= p; ++i) t.push_back(x);
    const std::size_t n = t.size() - static_cast<std::size_t>(p) - 1;
    std::vector<double> cp(n * 2);
    for (std::size_t i = 0; i < cp.size(); ++i) cp[i] = static_cast<double>(i % 5) - 2;
    const splinekit::bspline<double> c(p, t, cp, 2);
    std::vector<double> out(static_cast<std::size_t>(p + 2) * 2);
    for (double x : sites)
      for (double u : {x, std::nextafter(x, -inf), std::nextafter(x, inf)}) {
        if (!c.domain().contains(u)) continue;
        c.derivatives(u, p + 1, out);
        for (double v : out) EXPECT_TRUE(std::isfinite(v)) << "p = " << p << ", u = " << u;
        for (double v : c(u)) EXPECT_TRUE(std::isfinite(v));
      }
    for (int k = 0; k <= p + 1; ++k)
      for (double v : c.derivative_curve(k)(0.5)) EXPECT_TRUE(std::isfinite(v)) << k;
  }
}

// --- errors ---------------------------------------------------------------------------------

TEST(bspline_errors, control_point_count_must_fit_knots_and_degree) {
  EXPECT_THAT(
      [] {
        splinekit::bspline<double>(1, {0, 1, 2, 3, 4}, {1, 2, 3, 4}, 1);
      },
      ThrowsMessage<splinekit::invalid_input>(
          HasSubstr("5 knots of degree 1 need 3 control points, got 4")));
  EXPECT_THAT(
      [] {
        splinekit::bspline<double>(1, {0, 1, 2, 3, 4}, {1, 2, 3, 4, 5}, 2);
      },
      ThrowsMessage<splinekit::invalid_input>(
          HasSubstr("control_points has 5 values, not a multiple of dim = 2")));
  EXPECT_THAT(
      [] {
        splinekit::bspline<double>(1, {0, 1, 2, 3, 4}, {1, 2, 3}, 0);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("dim = 0")));
}

TEST(bspline_errors, degree_at_least_the_number_of_control_points) {
  // Degree 3 and 3 control points: needs 7 knots but 8 are required for degree 3.
  EXPECT_THAT(
      [] {
        splinekit::bspline<double>(3, {0, 0, 0, 1, 1, 1, 1}, {1, 2, 3}, 1);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("degree 3 needs at least 8 knots")));
  EXPECT_THAT(
      [] {
        splinekit::bspline<double>(-1, {0, 1}, {1}, 1);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("degree = -1 must be >= 0")));
}

TEST(bspline_errors, non_finite_control_point_is_named) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT(
      [&] {
        splinekit::bspline<double>(1, {0, 0, 1, 2, 2}, {0, 0, 1, inf, 2, 2}, 2);
      },
      ThrowsMessage<splinekit::invalid_input>(
          HasSubstr("control_points[1][1] = inf is not finite")));
}

TEST(bspline_errors, decreasing_knots) {
  EXPECT_THAT(
      [] {
        splinekit::bspline<double>(1, {0, 1, 0.5, 3, 4}, {1, 2, 3}, 1);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("knots[1] = 1 and knots[2] = 0.5")));
}

TEST(bspline_errors, operations_check_their_arguments) {
  const splinekit::bspline<double> c(2, {0, 0, 0, 1, 2, 2, 2}, {0, 1, 3, 2}, 1);
  EXPECT_THAT([&] { (void)c.insert_knot(2.5); },
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("knot to insert 2.5 is outside the domain [0, 2]")));
  EXPECT_THAT([&] { (void)c.insert_knot(1, 3); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr(
                  "inserting knot 1 3 time(s) exceeds the largest multiplicity, degree + 1 = "
                  "3: it has multiplicity 1, so at most 2 more insertion(s) fit")));
  EXPECT_THAT([&] { (void)c.split(0); },
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("split parameter u = 0 must lie strictly inside (0, 2)")));
  EXPECT_THAT(
      [&] { (void)c.remove_knot(0.5, 1, 0.0); },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("u = 0.5 is not an interior knot")));
  EXPECT_THAT(
      [&] { (void)c.remove_knot(1, 1, -1.0); },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("tolerance = -1 must be finite and >= 0")));
  EXPECT_THAT([&] { (void)c.derivative(1.0, -1); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("derivative order = -1")));
  EXPECT_THAT([&] { (void)c.derivative_curve(-2); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("derivative order = -2")));
  EXPECT_THAT(
      [] {
        (void)splinekit::bspline<double>::closed(2, {0, 1, 2}, 2);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("not a multiple of dim = 2")));
}

TEST(bspline_remove, a_needed_knot_is_not_removed) {
  // The knot 1 of this quadratic carries a kink-free but genuinely piecewise curve.
  const splinekit::bspline<double> c(2, {0, 0, 0, 1, 2, 2, 2}, {0, 1, 3, 2}, 1);
  const auto r = c.remove_knot(1, 1, 1e-12);
  EXPECT_EQ(r.removed, 0U);
  EXPECT_EQ(r.curve.size(), c.size());
}

// Regression: removing a knot of multiplicity p + 1 twice or more overflowed A5.8's scratch
// array of 2p + 1 points (heap-buffer-overflow under ASan, "double free" without). Found by the
// property test (seed 5: degree 1, a new knot inserted twice, then removed twice).
TEST(bspline_remove, a_knot_of_multiplicity_p_plus_1_can_be_removed_completely) {
  using splinekit::rational;
  const splinekit::bspline<rational> c(1, {0, 1, 2, 3, 4}, {5, -1, 7}, 1);
  const rational u = rational(5) / rational(2);
  const auto ins = c.insert_knot(u, 2);
  ASSERT_EQ(ins.knots().multiplicity(u), 2U);
  const auto back = ins.remove_knot(u, 2, rational(0));
  EXPECT_EQ(back.removed, 2U);
  EXPECT_EQ(back.curve.knots(), c.knots());
  EXPECT_EQ(back.curve(u)[0], c(u)[0]);
  for (int p = 1; p <= 5; ++p) {
    const auto kd = splinekit::knot_vector<double>::clamped(static_cast<std::size_t>(p) + 3, p);
    std::vector<double> cp;
    for (int i = 0; i < p + 3; ++i) cp.push_back(i * i - 2.0 * i);
    const splinekit::bspline<double> cd(kd, cp, 1);
    const auto full = cd.insert_knot(0.3, static_cast<std::size_t>(p) + 1);
    const auto r = full.remove_knot(0.3, static_cast<std::size_t>(p) + 1, 1e-9);
    EXPECT_EQ(r.removed, static_cast<std::size_t>(p) + 1) << p;
    EXPECT_EQ(r.curve.knots(), cd.knots()) << p;
  }
}

TEST(bspline_exact, insertion_at_the_domain_ends_of_an_unclamped_curve) {
  // Degree 2 on uniform knots 0..7: domain [2, 5]. Inserting at the ends (up to multiplicity
  // p) keeps the curve and the domain, exactly.
  using splinekit::rational;
  std::vector<rational> t;
  for (int i = 0; i <= 7; ++i) t.emplace_back(i);
  const splinekit::bspline<rational> c(2, t, {0, 1, 3, -2, 5}, 1);
  for (const int end : {2, 5})
    for (std::size_t times : {1U, 2U}) {
      const auto r = c.insert_knot(rational(end), times);
      EXPECT_EQ(r.domain(), c.domain());
      for (int k = 0; k <= 12; ++k) {
        const rational u = rational(2) + rational(k) / rational(4);
        EXPECT_EQ(r(u), c(u)) << "end " << end << " x" << times << ", u = " << u.to_string();
      }
    }
}

TEST(bspline_exact, insertion_split_and_elevation_are_exact_in_rational) {
  using splinekit::rational;
  const std::vector<rational> t{0, 0, 0, 1, 2, 3, 3, 3};
  const splinekit::bspline<rational> c(2, t, {0, 1, 3, -2, 5}, 1);
  const auto ins = c.insert_knot(rational(1) / rational(3), 2);
  const auto el = c.elevate(2);
  const auto [l, r] = c.split(rational(5) / rational(2));
  for (int k = 0; k <= 30; ++k) {
    const rational u = rational(k) / rational(10);
    const rational v = c(u)[0];
    EXPECT_EQ(ins(u)[0], v) << u.to_string();
    EXPECT_EQ(el(u)[0], v) << u.to_string();
    EXPECT_EQ((u <= rational(5) / rational(2) ? l(u) : r(u))[0], v) << u.to_string();
  }
  const auto back = ins.remove_knot(rational(1) / rational(3), 2, rational(0));
  EXPECT_EQ(back.removed, 2U);
  EXPECT_EQ(back.curve.knots(), c.knots());
  EXPECT_EQ(
      std::vector<rational>(back.curve.control_points().begin(), back.curve.control_points().end()),
      std::vector<rational>(c.control_points().begin(), c.control_points().end()));
}

}  // namespace
