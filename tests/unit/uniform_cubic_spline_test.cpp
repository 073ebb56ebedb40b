// SPDX-License-Identifier: MIT
// uniform_cubic_spline: exact reproduction of cubics and lines, agreement with cubic_spline
// (itself checked against SciPy; the SciPy files for equally spaced x are in
// tests/reference/cubic_reference_test.cpp) for every end condition on large grids, batch ==
// scalar bit for bit on every path, the conversions, and every error.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <splinekit/batch.hpp>
#include <splinekit/uniform_cubic_spline.hpp>
#include <string>
#include <vector>

#include "random_values.hpp"

namespace {

using splinekit::boundary;
using splinekit::cubic_end;
using splinekit::uniform_cubic_spline;
using splinekit_test::random_values;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::vector<double> grid(double x0, double h, std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t k = 0; k < n; ++k) x[k] = x0 + static_cast<double>(k) * h;
  return x;
}

TEST(uniform_cubic_spline, reproduces_a_cubic_with_its_end_slopes) {
  // p(x) = 2 - x + 0.5 x^2 - 0.25 x^3: first-derivative ends with p' make s = p (a cubic is
  // its own interpolating spline); the tolerance is rounding in the solve, relative to max|p|
  auto p = [](double x) { return 2 - x + 0.5 * x * x - 0.25 * x * x * x; };
  auto dp = [](double x) { return -1 + x - 0.75 * x * x; };
  for (std::size_t n : {2u, 3u, 7u, 100u}) {
    const double x0 = -1.5, h = 3.0 / static_cast<double>(n - 1);
    std::vector<double> y;
    for (double x : grid(x0, h, n)) y.push_back(p(x));
    const uniform_cubic_spline<double> s(x0, h, y, 1, cubic_end<double>::first_derivative({dp(x0)}),
                                         cubic_end<double>::first_derivative({dp(x0 + 3.0)}));
    for (int i = 0; i <= 200; ++i) {
      const double u = x0 + 3.0 * i / 200.0;
      EXPECT_NEAR(s.value(u), p(u), 1e-13 * 8) << "n = " << n << " u = " << u;
      EXPECT_NEAR(s.value(u, 1), dp(u), 1e-12 * 8);
      EXPECT_NEAR(s.value(u, 2), 1 - 1.5 * u, 1e-11 * 8);
      EXPECT_NEAR(s.value(u, 3), -1.5, 1e-10 * 8);
      EXPECT_EQ(s.value(u, 4), 0.0);
    }
  }
}

TEST(uniform_cubic_spline, natural_ends_reproduce_a_line) {
  std::vector<double> y;
  for (double x : grid(10.0, 0.5, 40)) y.push_back(3.0 - 2.0 * x);
  const uniform_cubic_spline<double> s(10.0, 0.5, y);
  for (int i = 0; i <= 300; ++i) {
    const double u = 10.0 + 19.5 * i / 300.0;
    EXPECT_NEAR(s.value(u), 3.0 - 2.0 * u, 1e-13 * 40);
    EXPECT_NEAR(s.value(u, 1), -2.0, 1e-12);
    EXPECT_NEAR(s.value(u, 2), 0.0, 1e-11);
  }
}

TEST(uniform_cubic_spline, interpolates_its_samples) {
  // h = 0.25: the nodes are exact (f = 0), so what is left is the solve's rounding, a few
  // ulps of max|y| (diagonally dominant rows; measured <= 3 ulps, bound 16)
  const auto y = random_values<double>(1001, 5, -1.0, 1.0);
  const uniform_cubic_spline<double> s(-10.0, 0.25, y);
  for (std::size_t k = 0; k < y.size(); ++k)
    EXPECT_NEAR(s.value(-10.0 + static_cast<double>(k) * 0.25), y[k],
                16 * std::numeric_limits<double>::epsilon())
        << "k = " << k;
}

// Every end condition, on grids long enough for the solver's pivots to settle, against
// cubic_spline on the same nodes: the same spline, so the values and derivatives agree to
// rounding (1e-12 of the derivative's scale max|y| / h^k; float: 1e-4, as both sides locate
// u on a grid of 1000 spans to float's rounding, ~1000 eps = 1.2e-4 of a span, and a
// derivative moves by about that fraction of the next one's scale).
template <class Real>
void expect_same_as_cubic_spline(std::size_t n, std::size_t cols, Real tol) {
  const Real x0 = Real(-2.5), h = Real(0.125);
  const auto x = [&] {
    std::vector<Real> v(n);
    for (std::size_t k = 0; k < n; ++k) v[k] = x0 + static_cast<Real>(k) * h;
    return v;
  }();
  auto y = random_values<Real>(n * cols, 11, Real(-2), Real(2));
  using E = cubic_end<Real>;
  const std::vector<Real> v1(cols, Real(0.75)), v2(cols, Real(-1.25));
  const std::vector<std::pair<E, E>> ends{
      {E::natural(), E::natural()},
      {E::first_derivative(v1), E::first_derivative(v2)},
      {E::second_derivative(v1), E::second_derivative(v2)},
      {E::not_a_knot(), E::not_a_knot()},
      {E::not_a_knot(), E::first_derivative(v2)},
      {E::second_derivative(v2), E::not_a_knot()},
      {E::periodic(), E::periodic()},
  };
  // random points, and every node (where a wrong coefficient anywhere would show)
  auto u = random_values<Real>(500, 12, x.front(), x.back());
  u.insert(u.end(), x.begin(), x.end());
  for (const auto& [l, r] : ends) {
    auto yy = y;
    if (l.kind == splinekit::cubic_end_kind::periodic)
      for (std::size_t c = 0; c < cols; ++c) yy[(n - 1) * cols + c] = yy[c];
    const uniform_cubic_spline<Real> s(x0, h, yy, cols, l, r);
    const auto p = splinekit::cubic_spline<Real>(x, yy, cols, l, r);
    std::vector<Real> a(cols), b(cols);
    for (int m = 0; m <= 3; ++m) {
      const Real scale = Real(2) / std::pow(h, Real(m)) * Real(8);
      for (Real t : u) {
        s.eval(t, a, m);
        p.eval(t, b, m);
        for (std::size_t c = 0; c < cols; ++c)
          ASSERT_NEAR(a[c], b[c], tol * scale)
              << "n = " << n << " ends " << static_cast<int>(l.kind) << "/"
              << static_cast<int>(r.kind) << " m = " << m << " u = " << t;
      }
    }
  }
}

TEST(uniform_cubic_spline, is_cubic_spline_on_large_grids) {
  expect_same_as_cubic_spline<double>(1000, 1, 1e-12);
  expect_same_as_cubic_spline<double>(4, 2, 1e-12);
  expect_same_as_cubic_spline<double>(257, 3, 1e-12);
  // long enough for the solver's interleaved pieces (>= 8192 settled rows), 1 and 2 columns
  expect_same_as_cubic_spline<double>(30011, 1, 1e-12);
  expect_same_as_cubic_spline<double>(12000, 2, 1e-12);
  expect_same_as_cubic_spline<float>(1000, 1, 1e-4f);
}

TEST(uniform_cubic_spline, batch_equals_scalar_bit_for_bit) {
  // 100000 points: whole vector groups, partial blocks, sorted runs (the permute path and,
  // near sparse stretches, the gather path), random blocks with prefetch; every derivative
  // order, 1 and 2 threads, and parameters outside the domain under clamp and extrapolate
  const std::size_t n = 5000;
  const auto y = random_values<double>(n, 21, -1.0, 1.0);
  const uniform_cubic_spline<double> s(1.0, 0.003, y);
  const auto dom = s.domain();
  auto random_u = random_values<double>(100000, 22, dom.lo, dom.hi);
  random_u[17] = dom.lo;
  random_u[18] = dom.hi;
  auto sorted_u = random_u;
  std::sort(sorted_u.begin(), sorted_u.end());
  std::vector<double> sparse(20000);
  for (std::size_t i = 0; i < sparse.size(); ++i)
    sparse[i] = std::min(dom.hi, dom.lo + (dom.hi - dom.lo) * static_cast<double>(i) / 19999.0);
  std::vector<double> out;
  for (const auto* u : {&random_u, &sorted_u, &sparse})
    for (int m = 0; m <= 4; ++m)
      for (unsigned threads : {1u, 2u}) {
        out.assign(u->size(), -7.0);
        eval_batch(s, *u, out, m, {.threads = threads});
        for (std::size_t i = 0; i < u->size(); ++i)
          ASSERT_EQ(out[i], s.value((*u)[i], m)) << "m = " << m << " i = " << i;
      }
  for (boundary b : {boundary::clamp, boundary::extrapolate}) {
    std::vector<double> u = random_values<double>(9000, 23, dom.lo - 2.0, dom.hi + 2.0);
    out.assign(u.size(), 0.0);
    s.eval(u, out, 0, b);
    for (std::size_t i = 0; i < u.size(); ++i)
      ASSERT_EQ(out[i], s.value(u[i], 0, b)) << "u = " << u[i];
  }
}

TEST(uniform_cubic_spline, columns_batch_and_scalar_agree) {
  const std::size_t n = 300, cols = 3;
  const auto y = random_values<double>(n * cols, 31, -1.0, 1.0);
  const uniform_cubic_spline<double> s(0.0, 1.0, y, cols);
  const auto u = random_values<double>(5000, 32, 0.0, 299.0);
  std::vector<double> out(u.size() * cols), one(cols);
  s.eval(u, out, 1);
  for (std::size_t i = 0; i < u.size(); ++i) {
    s.eval(u[i], one, 1);
    for (std::size_t c = 0; c < cols; ++c) ASSERT_EQ(out[i * cols + c], one[c]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    s.eval(static_cast<double>(k), one);
    for (std::size_t c = 0; c < cols; ++c) EXPECT_NEAR(one[c], y[k * cols + c], 1e-15);
  }
}

TEST(uniform_cubic_spline, conversions_are_the_same_spline) {
  const auto y = random_values<double>(64, 41, -3.0, 3.0);
  const uniform_cubic_spline<double> s(-1.0, 0.25, y, 1, cubic_end<double>::not_a_knot(),
                                       cubic_end<double>::first_derivative({2.0}));
  const auto b = to_bspline(s);
  const auto p = to_ppoly(s);
  EXPECT_EQ(b.degree(), 3);
  EXPECT_EQ(b.domain().lo, s.domain().lo);
  EXPECT_EQ(b.domain().hi, s.domain().hi);
  EXPECT_EQ(p.domain().hi, s.domain().hi);
  for (int i = 0; i <= 1000; ++i) {
    const double u = s.domain().lo + (s.domain().hi - s.domain().lo) * i / 1000.0;
    EXPECT_NEAR(b(u)[0], s.value(u), 1e-13 * 3);
    EXPECT_NEAR(b.derivative(u)[0], s.value(u, 1), 1e-12 * 3 * 4);
    EXPECT_NEAR(p(u)[0], s.value(u), 1e-13 * 3);
    EXPECT_NEAR(p.derivative(u, 2)[0], s.value(u, 2), 1e-11 * 3 * 16);
  }
  // extrapolation continues the end pieces, as the ppoly form does
  for (double u : {-3.0, -1.1, 15.0, 16.5})
    EXPECT_NEAR(s.value(u, 0, boundary::extrapolate), p(u, boundary::extrapolate)[0], 1e-11);
  EXPECT_EQ(s.value(-3.0, 0, boundary::clamp), s.value(-1.0));
}

TEST(uniform_cubic_spline, equally_spaced_abscissas_and_the_tolerance) {
  // k * step (the W3u grid) is equally spaced to rounding: accepted, domain exactly [x0, x_n]
  std::vector<double> x(100001), y(100001);
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] = static_cast<double>(k) * 1e-3;
    y[k] = std::sin(x[k]);
  }
  const uniform_cubic_spline<double> s(x, y);
  EXPECT_EQ(s.domain().lo, 0.0);
  EXPECT_EQ(s.domain().hi, x.back());
  EXPECT_NEAR(s.value(50.0005), std::sin(50.0005), 1e-12);
  // one abscissa 1e-9 off: rejected by default (naming it), accepted with a tolerance
  x[777] += 1e-9;
  EXPECT_THAT([&] { (void)uniform_cubic_spline<double>(x, y); },
              ThrowsMessage<std::exception>(HasSubstr("x[777] = 0.777000001")));
  EXPECT_NO_THROW((void)uniform_cubic_spline<double>(x, y, 1, cubic_end<double>::natural(),
                                                     cubic_end<double>::natural(), 1e-8));
}

TEST(uniform_cubic_spline, bad_input_is_named) {
  const std::vector<double> y{0, 1, 0, 2};
  using E = cubic_end<double>;
  using splinekit::invalid_input;
  using splinekit::out_of_domain;
  EXPECT_THROW((void)uniform_cubic_spline<double>(0.0, 0.0, y), invalid_input);
  EXPECT_THAT([&] { (void)uniform_cubic_spline<double>(0.0, -1.0, y); },
              ThrowsMessage<std::exception>(HasSubstr("h = -1")));
  EXPECT_THAT([&] { (void)uniform_cubic_spline<double>(0.0, std::nan(""), y); },
              ThrowsMessage<std::exception>(HasSubstr("h = nan")));
  EXPECT_THAT(
      [&] { (void)uniform_cubic_spline<double>(std::numeric_limits<double>::infinity(), 1.0, y); },
      ThrowsMessage<std::exception>(HasSubstr("x0 = inf")));
  EXPECT_THAT(
      [&] {
        (void)uniform_cubic_spline<double>(0.0, 1.0, {0, 1, std::nan(""), 2});
      },
      ThrowsMessage<std::exception>(HasSubstr("y[2]")));
  EXPECT_THAT([&] { (void)uniform_cubic_spline<double>(0.0, 1.0, {5.0}); },
              ThrowsMessage<std::exception>(
                  HasSubstr("uniform_cubic_spline: 1 sample given; these end conditions need at "
                            "least 2")));
  // A duplicate abscissa is named as a duplicate, not as a grid that is "not equally spaced".
  EXPECT_THAT(
      [&] {
        (void)uniform_cubic_spline<double>(std::vector<double>{0, 1, 1, 3}, {0, 1, 2, 3});
      },
      ThrowsMessage<std::exception>(HasSubstr("x[1] = 1 and x[2] = 1 (duplicate)")));
  EXPECT_THAT(
      [&] {
        (void)uniform_cubic_spline<double>(std::vector<double>{0, 2, 1, 3}, {0, 1, 2, 3});
      },
      ThrowsMessage<std::exception>(HasSubstr("x[1] = 2 and x[2] = 1 (unsorted)")));
  // A tolerance wide enough to accept the grid does not let a duplicate or a NaN through.
  EXPECT_THAT(
      [&] {
        (void)uniform_cubic_spline<double>(std::vector<double>{0, 1, 1, 3}, {0, 1, 2, 3}, 1,
                                           E::natural(), E::natural(), 0.75);
      },
      ThrowsMessage<std::exception>(HasSubstr("x[1] = 1 and x[2] = 1 (duplicate)")));
  EXPECT_THAT(
      [&] {
        (void)uniform_cubic_spline<double>(std::vector<double>{0, std::nan(""), 2, 3}, {0, 1, 2, 3},
                                           1, E::natural(), E::natural(), 10.0);
      },
      ThrowsMessage<std::exception>(HasSubstr("x[1] = nan is not finite")));
  EXPECT_THAT(
      [&] {
        (void)uniform_cubic_spline<double>(
            std::vector<double>{0, 1, 2, std::numeric_limits<double>::infinity()}, {0, 1, 2, 3});
      },
      ThrowsMessage<std::exception>(HasSubstr("x[3] = inf is not finite")));
  EXPECT_THAT([&] { (void)uniform_cubic_spline<double>(0.0, 1.0, y, 3); },
              ThrowsMessage<std::exception>(HasSubstr("not a multiple of columns = 3")));
  EXPECT_THAT([&] { (void)uniform_cubic_spline<double>(0.0, 1.0, y, 0); },
              ThrowsMessage<std::exception>(HasSubstr("columns = 0")));
  EXPECT_THAT(
      [&] { (void)uniform_cubic_spline<double>(0.0, 1.0, y, 1, E::periodic(), E::natural()); },
      ThrowsMessage<std::exception>(HasSubstr("one end only")));
  EXPECT_THAT(
      [&] { (void)uniform_cubic_spline<double>(0.0, 1.0, y, 1, E::periodic(), E::periodic()); },
      ThrowsMessage<std::exception>(HasSubstr("y[0] = 0 but y[3] = 2")));
  EXPECT_THAT(
      [&] {
        (void)uniform_cubic_spline<double>(0.0, 1.0, y, 1, E::first_derivative({1.0, 2.0}),
                                           E::natural());
      },
      ThrowsMessage<std::exception>(HasSubstr("2 values")));
  EXPECT_THAT(
      [&] {
        (void)uniform_cubic_spline<double>(std::vector<double>{0, 1, 3}, {1, 2, 3});
      },
      ThrowsMessage<std::exception>(HasSubstr("x[1] = 1")));
  EXPECT_THAT(
      [&] {
        (void)uniform_cubic_spline<double>(std::vector<double>{0, 1}, {1, 2, 3});
      },
      ThrowsMessage<std::exception>(HasSubstr("y has 3 values, but x has 2")));
  EXPECT_THAT(
      [&] {
        (void)uniform_cubic_spline<double>(std::vector<double>{1, 0}, {1, 2});
      },
      ThrowsMessage<std::exception>(HasSubstr("x[0] = 1 and x[1] = 0 (unsorted)")));
  const uniform_cubic_spline<double> s(0.0, 1.0, y);
  EXPECT_THAT([&] { (void)s.value(3.5); },
              ThrowsMessage<std::exception>(HasSubstr("u = 3.5 is outside the domain [0, 3]")));
  EXPECT_THROW((void)s.value(std::nan("")), out_of_domain);
  EXPECT_THROW((void)s.value(std::nan(""), 0, boundary::clamp), out_of_domain);
  EXPECT_THAT([&] { (void)s.value(1.0, -1); },
              ThrowsMessage<std::exception>(HasSubstr("derivative order = -1")));
  std::vector<double> u{0.5, 1.0, std::nan(""), 2.0}, out(4);
  EXPECT_THAT([&] { s.eval(u, out); }, ThrowsMessage<std::exception>(HasSubstr("u[2] = nan")));
  u[2] = 7.0;
  EXPECT_THAT([&] { s.eval(u, out); },
              ThrowsMessage<std::exception>(HasSubstr("u[2] = 7 is outside")));
  out.resize(3);
  EXPECT_THAT([&] { s.eval(u, out); },
              ThrowsMessage<std::exception>(HasSubstr("out has 3 values")));
  const uniform_cubic_spline<double> two(0.0, 1.0, y, 2);
  EXPECT_THAT([&] { (void)two.value(0.5); }, ThrowsMessage<std::exception>(HasSubstr("dim = 2")));
  EXPECT_EQ(two(0.5).size(), 2u);
}

}  // namespace
