// SPDX-License-Identifier: MIT
// Tensor-product interpolation of gridded data (grid_spline.hpp): polynomial reproduction in
// exact rationals (2-D and 3-D, mixed degrees), the end conditions (natural, clamped slopes,
// periodic wrap), the grid, batch and surface views against the point evaluation, data far
// from the origin and badly scaled, and the messages of bad input. SciPy agreement is in
// tests/reference/grid_reference_test.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <span>
#include <splinekit/grid_spline.hpp>
#include <splinekit/rational.hpp>
#include <vector>

namespace {

namespace sk = splinekit;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using R = sk::rational;

std::vector<double> random_axis(std::mt19937& g, std::size_t n, double offset, double scale) {
  std::uniform_real_distribution<double> U(0.3, 1.5);
  std::vector<double> x(n);
  double s = 0;
  for (auto& v : x) v = offset + scale * (s += U(g));
  return x;
}

double max_abs(std::span<const double> v) {
  double m = 0;
  for (double a : v) m = std::max(m, std::abs(a));
  return m;
}

// A spline space containing the polynomials of degree p_a in x_a reproduces them (its
// interpolant is unique): exact in rationals at points between and off the grid lines, for
// the value and the mixed derivatives.
TEST(GridSpline, PolynomialsReproducedExactly) {
  const std::vector<R> x{R(0), R(1), R(5, 2), R(3), R(4), R(6)};
  const std::vector<R> y{R(-1), R(0), R(1, 3), R(2), R(3)};
  auto f = [](const R& a, const R& b) { return a * a * a * b * b - R(2) * a * b + R(1); };
  std::vector<R> z;
  for (const auto& a : x)
    for (const auto& b : y) z.push_back(f(a, b));
  const auto s = sk::interpolate_grid<R>(x, y, z, {{.degree = 3}, {.degree = 2}});
  for (int i = 0; i <= 12; ++i)
    for (int j = 0; j <= 8; ++j) {
      const R a = R(i, 2), b = R(-1) + R(j, 2);
      EXPECT_EQ(s(a, b), f(a, b));
      const R pt[2] = {a, b};
      const int d11[2] = {1, 1}, d30[2] = {3, 0};
      EXPECT_EQ(s.derivative(pt, d11), R(6) * a * a * b - R(2));
      EXPECT_EQ(s.derivative(pt, d30), R(6) * b * b);
    }
  // 3-D, degrees 3, 1, 2 (quadratic: midpoint knots), f cubic x linear x quadratic
  const std::vector<std::vector<R>> ax{
      {R(0), R(1), R(2), R(7, 2), R(5)}, {R(0), R(1, 2), R(2)}, {R(1), R(2), R(4), R(5)}};
  auto h = [](const R& a, const R& b, const R& c) { return a * a * a * b * c * c + a - c; };
  std::vector<R> w;
  for (const auto& a : ax[0])
    for (const auto& b : ax[1])
      for (const auto& c : ax[2]) w.push_back(h(a, b, c));
  const auto t = sk::interpolate_grid<R>(ax, w, {{.degree = 3}, {.degree = 1}, {.degree = 2}});
  for (int i = 0; i <= 10; ++i) {
    const R p[3] = {R(i, 2), R(i, 5), R(1) + R(2 * i, 5)};
    EXPECT_EQ(t(p), h(p[0], p[1], p[2]));
  }
}

// Natural ends: s_xx = 0 on the faces x = x_0 and x = x_{n-1}; clamped ends: s_y equals the
// slope on the faces y = y_0 and y = y_{m-1} (1e-12 relative to the data's size over the
// spacing's square or first power: the values of the derivatives' scales).
TEST(GridSpline, NaturalAndClampedEnds) {
  std::mt19937 g(20);
  std::normal_distribution<double> N(0, 1);
  const auto x = random_axis(g, 8, 0, 1), y = random_axis(g, 7, 0, 1);
  std::vector<double> z(x.size() * y.size());
  for (auto& v : z) v = N(g);
  const auto s =
      sk::interpolate_grid<double>(x, y, z,
                                   {{.start = sk::grid_end::natural, .end = sk::grid_end::natural},
                                    {.start = sk::grid_end::clamped,
                                     .end = sk::grid_end::clamped,
                                     .start_slope = 0.5,
                                     .end_slope = -2}});
  const int dxx[2] = {2, 0}, dy[2] = {0, 1};
  for (int k = 0; k <= 10; ++k) {
    const double b = y.front() + (y.back() - y.front()) * k / 10.0;
    const double a = x.front() + (x.back() - x.front()) * k / 10.0;
    for (const double e : {x.front(), x.back()}) {
      const double p[2] = {e, b};
      EXPECT_NEAR(s.derivative(p, dxx), 0.0, 1e-12 * 10);
    }
    const double p0[2] = {a, y.front()}, p1[2] = {a, y.back()};
    EXPECT_NEAR(s.derivative(p0, dy), 0.5, 1e-12 * 10);
    EXPECT_NEAR(s.derivative(p1, dy), -2.0, 1e-12 * 10);
  }
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < y.size(); ++j)
      EXPECT_NEAR(s(x[i], y[j]), z[i * y.size() + j], 1e-12 * max_abs(z));
}

// A periodic axis: s and its first p - 1 derivatives agree at both ends, and evaluation wraps
// the coordinate by the period (1e-12 relative; fmod wraps within an ulp of the coordinate).
TEST(GridSpline, PeriodicAxisWraps) {
  std::mt19937 g(21);
  std::normal_distribution<double> N(0, 1);
  const auto x = random_axis(g, 9, 0, 1), y = random_axis(g, 6, 0, 1);
  std::vector<double> z(x.size() * y.size());
  for (auto& v : z) v = N(g);
  for (std::size_t j = 0; j < y.size(); ++j) z[(x.size() - 1) * y.size() + j] = z[j];
  for (const int p : {2, 3, 5}) {
    const auto s = sk::interpolate_grid<double>(
        x, y, z,
        {{.degree = p, .start = sk::grid_end::periodic, .end = sk::grid_end::periodic},
         {.degree = 3}});
    EXPECT_TRUE(s.periodic(0));
    EXPECT_FALSE(s.periodic(1));
    const double T = x.back() - x.front();
    for (int k = 0; k <= 6; ++k) {
      const double b = y.front() + (y.back() - y.front()) * k / 6.0;
      for (int d = 0; d < p; ++d) {
        const int o[2] = {d, 0};
        const double lo[2] = {x.front(), b}, hi[2] = {x.back() - 1e-9 * T, b};
        const double scale = max_abs(z) * std::pow(3.0, d);
        EXPECT_NEAR(s.derivative(lo, o), s.derivative(hi, o), 1e-6 * scale) << p << " " << d;
      }
      const double a = x.front() + 0.37 * T;
      EXPECT_NEAR(s(a + 2 * T, b), s(a, b), 1e-12 * max_abs(z));
      EXPECT_NEAR(s(a - T, b), s(a, b), 1e-12 * max_abs(z));
    }
  }
}

// grid() contracts one axis at a time and eval() one point at a time: the same values to
// rounding (4e-16 relative: different summation orders of at most 16 products), and the
// surface view S(u, v) = (u, v, s(u, v)) (Greville abscissae reproduce u; 1e-13 relative to
// the coordinate's size), near the origin, 1e6 away and with axes scaled 1e-6 and 1e6.
TEST(GridSpline, GridBatchAndSurfaceAgree) {
  std::mt19937 g(22);
  std::normal_distribution<double> N(0, 1);
  const double offsets[][2] = {{0, 0}, {1e6, -1e6}, {0, 0}};
  const double scales[][2] = {{1, 1}, {1, 1}, {1e-6, 1e6}};
  for (int c = 0; c < 3; ++c) {
    const auto x = random_axis(g, 10, offsets[c][0], scales[c][0]);
    const auto y = random_axis(g, 12, offsets[c][1], scales[c][1]);
    std::vector<double> z(x.size() * y.size());
    for (auto& v : z) v = N(g);
    const auto s = sk::interpolate_grid<double>(x, y, z, {{.degree = 3}, {.degree = 5}});
    // the grid points are interpolated (1e-12 relative, as the SciPy reference)
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t j = 0; j < y.size(); ++j)
        EXPECT_NEAR(s(x[i], y[j]), z[i * y.size() + j], 1e-12 * max_abs(z));
    std::uniform_real_distribution<double> A(x.front(), x.back()), B(y.front(), y.back());
    std::vector<double> gx(7), gy(9);
    for (auto& v : gx) v = A(g);
    for (auto& v : gy) v = B(g);
    std::sort(gx.begin(), gx.end());
    const auto grid = s.grid({gx, gy});
    std::vector<double> pts, out(gx.size() * gy.size());
    for (double a : gx)
      for (double b : gy) pts.insert(pts.end(), {a, b});
    s.eval(pts, out);
    const double scale = max_abs(out);
    for (std::size_t k = 0; k < out.size(); ++k) {
      EXPECT_NEAR(grid[k], out[k], 4e-16 * 16 * scale);
      EXPECT_EQ(out[k], s(pts[2 * k], pts[2 * k + 1]));  // the batch is the point, bit for bit
    }
    const auto surf = s.to_surface();
    for (std::size_t k = 0; k < out.size(); ++k) {
      const auto p = surf(pts[2 * k], pts[2 * k + 1]);
      EXPECT_NEAR(p[0], pts[2 * k], 1e-13 * std::abs(pts[2 * k]) + 1e-13 * scales[c][0]);
      EXPECT_NEAR(p[1], pts[2 * k + 1], 1e-13 * std::abs(pts[2 * k + 1]) + 1e-13 * scales[c][1]);
      EXPECT_NEAR(p[2], out[k], 1e-14 * scale);
    }
    // derivatives on the grid equal the pointwise ones
    const int o[2] = {1, 2};
    const auto dg = s.grid({gx, gy}, o);
    std::vector<double> dp(out.size());
    s.eval(pts, dp, o);
    for (std::size_t k = 0; k < out.size(); ++k) EXPECT_NEAR(dg[k], dp[k], 1e-14 * max_abs(dp));
  }
}

// eval() of many points of a 2-D spline takes the surfaces' division-free scattered kernel
// (span_poly, Bernstein form per span): against the one-point evaluation s(x, y) (Cox-de
// Boor) within 64 eps max |c| — each within 32 eps max |c| of the exact value (the bound of
// tests/unit/surface_batch_test.cpp, which checks it against long double) — for degrees 1..5,
// a periodic axis (coordinates beyond it wrap), axes 1e6 from the origin and scaled 1e-6 /
// 1e6, values 1e6 from zero; with clamp, points outside the domain take the clamped value.
TEST(GridSpline, ManyPointsAgreeWithThePointEvaluation) {
  std::mt19937 g(23);
  std::normal_distribution<double> N(0, 1);
  const double eps = std::numeric_limits<double>::epsilon();
  for (int c = 0; c < 6; ++c) {
    const double off = c % 2 ? 1e6 : 0, sc = c == 2 ? 1e-6 : c == 3 ? 1e6 : 1;
    const auto x = random_axis(g, 14, off, sc), y = random_axis(g, 11, -off, 1 / sc);
    std::vector<double> z(x.size() * y.size());
    for (auto& v : z) v = (c == 4 ? 1e6 : 0) + N(g);
    const bool per = c == 5;
    if (per)
      for (std::size_t j = 0; j < y.size(); ++j) z[(x.size() - 1) * y.size() + j] = z[j];
    const int p = 1 + c % 5, q = 5 - c % 5;
    const sk::grid_axis<double> ax{.degree = p,
                                   .start = per ? sk::grid_end::periodic : sk::grid_end::not_a_knot,
                                   .end = per ? sk::grid_end::periodic : sk::grid_end::not_a_knot};
    const auto s = sk::interpolate_grid<double>(x, y, z, {ax, {.degree = q}});
    const double T = x.back() - x.front();
    std::uniform_real_distribution<double> A(x.front() - (per ? 2 * T : 0),
                                             x.back() + (per ? T : 0)),
        B(y.front(), y.back());
    std::vector<double> pts;
    for (int k = 0; k < 500; ++k) pts.insert(pts.end(), {A(g), B(g)});
    pts.insert(pts.end(), {x.front(), y.back(), x.back(), y.front(), x[3], y[4]});
    std::vector<double> out(pts.size() / 2);
    s.eval(pts, out);
    const double tol = 64 * eps * max_abs(s.coefficients());
    for (std::size_t k = 0; k < out.size(); ++k)
      ASSERT_NEAR(out[k], s(pts[2 * k], pts[2 * k + 1]), tol) << c << " " << k;
    if (per) continue;
    std::vector<double> outside(2 * 100);  // beyond both ends
    for (std::size_t k = 0; k < 100; ++k) {
      outside[2 * k] = k % 2 ? x.back() + T : x.front() - T;
      outside[2 * k + 1] = B(g);
    }
    std::vector<double> co(100);
    s.eval(outside, co, {}, sk::boundary::clamp);
    for (std::size_t k = 0; k < co.size(); ++k)
      ASSERT_NEAR(co[k], s(k % 2 ? x.back() : x.front(), outside[2 * k + 1]), tol) << k;
    EXPECT_THAT([&] { s.eval(outside, co); }, ThrowsMessage<sk::out_of_domain>(HasSubstr("x = ")));
  }
}

template <class F>
void expect_message(F f, const char* text) {
  EXPECT_THAT(f, ThrowsMessage<sk::invalid_input>(HasSubstr(text)));
}

TEST(GridSpline, BadInputIsNamed) {
  const std::vector<double> x{0, 1, 2, 3, 4}, y{0, 1, 2, 3};
  std::vector<double> z(20, 1.0);
  expect_message(
      [&] { (void)sk::interpolate_grid<double>(x, y, std::span<const double>(z).first(19)); },
      "values has 19; the grid 5 x 4 needs 20");
  expect_message(
      [&] {
        (void)sk::interpolate_grid<double>(x, {0, 1, 1, 3}, z);
      },
      "axes[1] must be strictly increasing, but axes[1][1] = 1 and axes[1][2] = 1");
  expect_message([&] { (void)sk::interpolate_grid<double>(x, y, z, {{.degree = 4}}); },
                 "axis 1: degree 4 needs at least 5 conditions");
  expect_message(
      [&] {
        (void)sk::interpolate_grid<double>(
            x, y, z, {{.degree = 2, .start = sk::grid_end::natural, .end = sk::grid_end::natural}});
      },
      "axis 0: natural and clamped ends need degree 3, got 2");
  expect_message(
      [&] { (void)sk::interpolate_grid<double>(x, y, z, {{.start = sk::grid_end::clamped}}); },
      "axis 0: not-a-knot at one end needs not-a-knot at the other");
  expect_message(
      [&] { (void)sk::interpolate_grid<double>(x, y, z, {{.end = sk::grid_end::periodic}}); },
      "axis 0: periodic needs both ends periodic");
  auto zp = z;
  zp[19] = 2;  // last line along y differs from the first at x = 4
  expect_message(
      [&] {
        (void)sk::interpolate_grid<double>(
            x, y, zp,
            {{.degree = 3},
             {.degree = 3, .start = sk::grid_end::periodic, .end = sk::grid_end::periodic}});
      },
      "axis 1: ");
  z[7] = INFINITY;
  expect_message([&] { (void)sk::interpolate_grid<double>(x, y, z); },
                 "values[7] = inf is not finite");
  z[7] = 1;
  const auto s = sk::interpolate_grid<double>(x, y, z);
  EXPECT_THAT([&] { (void)s(1.0, 3.5); },
              ThrowsMessage<sk::out_of_domain>(HasSubstr("y = 3.5 is outside the domain [0, 3]")));
  EXPECT_NEAR(s(1.0, 3.5, sk::boundary::clamp), 1.0, 1e-15);
  expect_message([&] { (void)s.grid({x}); }, "grid: 1 axes for a spline of 2 variables");
  const int o[3] = {1, 1, 1};
  const double p[2] = {1, 1};
  expect_message([&] { (void)s.derivative(p, o); }, "orders has 3 values for 2 variables");
  expect_message([&] { (void)sk::interpolate_grid<double>(std::vector<std::vector<double>>{}, z); },
                 "interpolate_grid: no axes");
}

}  // namespace
