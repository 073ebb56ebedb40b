// SPDX-License-Identifier: MIT
// Surface interpolation and least-squares fitting on grids (surface_fit.hpp): a surface is
// rebuilt from its own samples, grid points are interpolated (uniform, chord-length,
// centripetal; near the origin, 1e6 from it and badly scaled), bi-polynomials are reproduced
// exactly in rationals, the separable least squares equals interpolation when the counts
// match and drops rows of weight zero, and bad grids are named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <span>
#include <splinekit/rational.hpp>
#include <splinekit/surface_fit.hpp>
#include <vector>

namespace {

namespace sk = splinekit;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::vector<double> sorted_params(std::mt19937& g, std::size_t n) {
  std::uniform_real_distribution<double> U(0.2, 1.5);
  std::vector<double> u(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) u[i] = u[i - 1] + U(g);
  for (auto& x : u) x /= u.back();
  u.back() = 1.0;
  return u;
}

double max_abs(std::span<const double> v) {
  double m = 0;
  for (double a : v) m = std::max(m, std::abs(a));
  return m;
}

struct place {
  double offset, scale;
};
// near the origin, 1e6 away, and coordinates from 1e-8 to 1e8 (each coordinate its own scale)
const place places[] = {{0, 1}, {1e6, 1}, {0, 1e-8}, {0, 1e8}};

// The samples at (u_k, v_l) of a random surface on averaging knots of those parameters give
// that surface's net back: interpolation with the same knots and parameters is the identity
// on the spline space (1e-12 relative to the largest coordinate: the collocation systems of
// at most 9 unknowns on random spacing have condition numbers below ~1e3).
TEST(SurfaceFit, InterpolationReproducesItsOwnSamples) {
  std::mt19937 g(16);
  std::normal_distribution<double> N(0, 1);
  const int degrees[][2] = {{1, 1}, {2, 3}, {3, 3}, {3, 2}, {5, 4}, {1, 3}};
  for (const auto& d : degrees)
    for (const auto& pl : places) {
      const std::size_t rows = 9, cols = 7;
      const auto u = sorted_params(g, rows), v = sorted_params(g, cols);
      auto U = sk::knot_vector<double>::averaging(std::span<const double>(u), d[0]);
      auto V = sk::knot_vector<double>::averaging(std::span<const double>(v), d[1]);
      std::vector<double> net(rows * cols * 3);
      for (std::size_t k = 0; k < net.size(); ++k) net[k] = pl.offset + pl.scale * N(g);
      const sk::bspline_surface<double> s(U, V, net, 3);
      std::vector<double> q;
      for (double a : u)
        for (double b : v) {
          const auto p = s(a, b);
          q.insert(q.end(), p.begin(), p.end());
        }
      const auto r = sk::interpolate_surface<double>(q, rows, cols, 3, u, v, d[0], d[1]);
      ASSERT_EQ(r.size_u(), rows);
      ASSERT_EQ(r.size_v(), cols);
      for (std::size_t i = 0; i < U.size(); ++i) EXPECT_EQ(r.knots_u()[i], U[i]);
      for (std::size_t j = 0; j < V.size(); ++j) EXPECT_EQ(r.knots_v()[j], V[j]);
      const double scale = max_abs(net);
      for (std::size_t k = 0; k < net.size(); ++k)
        EXPECT_NEAR(r.control_points()[k], net[k], 1e-12 * scale)
            << "degrees " << d[0] << "," << d[1] << " offset " << pl.offset << " scale " << pl.scale
            << " at " << k;
    }
}

// Grid points of a jittered, noisy sheet are interpolated at the surface's parameters
// (1e-12 relative to the largest coordinate, as above) for every parameterization.
TEST(SurfaceFit, GridPointsAreInterpolated) {
  std::mt19937 g(17);
  std::uniform_real_distribution<double> J(-0.2, 0.2);
  for (const auto kind : {sk::parameterization::uniform, sk::parameterization::chord_length,
                          sk::parameterization::centripetal})
    for (const auto& pl : places)
      for (const int p : {1, 2, 3, 4}) {
        const std::size_t rows = 8, cols = 11;
        std::vector<double> q;
        for (std::size_t i = 0; i < rows; ++i)
          for (std::size_t j = 0; j < cols; ++j) {
            const double x = static_cast<double>(i) + J(g), y = static_cast<double>(j) + J(g);
            q.insert(q.end(), {pl.offset + pl.scale * x, pl.offset + pl.scale * y,
                               pl.offset + pl.scale * (std::sin(x) * std::cos(y) + J(g))});
          }
        const auto uv = sk::surface_parameters<double>(q, rows, cols, 3, kind);
        const auto s = sk::interpolate_surface<double>(q, rows, cols, 3, p, 3 - p % 2, kind);
        const double scale = max_abs(q);
        for (std::size_t i = 0; i < rows; ++i)
          for (std::size_t j = 0; j < cols; ++j) {
            const auto pt = s(uv.u[i], uv.v[j]);
            for (std::size_t c = 0; c < 3; ++c)
              EXPECT_NEAR(pt[c], q[(i * cols + j) * 3 + c], 1e-12 * scale)
                  << "p " << p << " point " << i << "," << j << " scale " << pl.scale;
          }
      }
}

// Points (i, j, f(i, j)) with f of degree 2 in each variable on uniform parameters: x = 3u,
// y = 4v and z = f(3u, 4v) lie in the space of degrees (2, 2), so interpolation reproduces
// them exactly at any (u, v) (rationals; and degree 3 x 2 as well).
TEST(SurfaceFit, BiquadraticReproducedExactly) {
  using R = sk::rational;
  auto f = [](const R& x, const R& y) { return x * x * y * y - R(3) * x * y + R(2) * y + R(1); };
  std::vector<R> q;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 5; ++j) q.insert(q.end(), {R(i), R(j), f(R(i), R(j))});
  for (const auto& [p, qd] : {std::pair{2, 2}, std::pair{3, 2}, std::pair{2, 4}}) {
    const auto s = sk::interpolate_surface<R>(q, 4, 5, 3, p, qd, sk::parameterization::uniform);
    for (int a = 0; a <= 7; ++a)
      for (int b = 0; b <= 5; ++b) {
        const R u(a, 7), v(b, 5);
        const auto pt = s(u, v);
        EXPECT_EQ(pt[0], R(3) * u);
        EXPECT_EQ(pt[1], R(4) * v);
        EXPECT_EQ(pt[2], f(R(3) * u, R(4) * v)) << p << "," << qd;
      }
  }
  // bilinear data by degrees (1, 1): exact as well
  std::vector<R> b;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) b.insert(b.end(), {R(i), R(j), R(i * j) + R(i)});
  const auto s = sk::interpolate_surface<R>(b, 3, 3, 3, 1, 1, sk::parameterization::uniform);
  EXPECT_EQ(s(R(1, 3), R(3, 7))[2], R(2, 3) * R(6, 7) + R(2, 3));
}

// With as many control points as data the least-squares surface interpolates (1e-10: the
// fitting knots of an exact fit may be closer together than averaging ones); and a surface
// in the space of the fitting knots, sampled on a finer grid, is fitted back to 1e-12.
TEST(SurfaceFit, FitInterpolatesWhenCountsMatchAndReproducesItsSpace) {
  std::mt19937 g(18);
  std::normal_distribution<double> N(0, 1);
  const std::size_t rows = 12, cols = 10;
  std::vector<double> q(rows * cols * 3);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j)
      q[(i * cols + j) * 3] = static_cast<double>(i),
                         q[(i * cols + j) * 3 + 1] = static_cast<double>(j),
                         q[(i * cols + j) * 3 + 2] = N(g);
  const auto uv = sk::surface_parameters<double>(q, rows, cols, 3);
  const auto s = sk::fit_surface<double>(q, rows, cols, 3, rows, cols, 3, 3);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j)
      EXPECT_NEAR(s(uv.u[i], uv.v[j])[2], q[(i * cols + j) * 3 + 2], 1e-10);

  const auto u = sorted_params(g, 40), v = sorted_params(g, 30);
  auto U = sk::fitting_knots(std::span<const double>(u), 8, 3);
  auto V = sk::fitting_knots(std::span<const double>(v), 6, 2);
  std::vector<double> net(8 * 6 * 2);
  for (auto& c : net) c = 1e6 + N(g);
  const sk::bspline_surface<double> t(U, V, net, 2);
  std::vector<double> z;
  for (double a : u)
    for (double b : v) {
      const auto p = t(a, b);
      z.insert(z.end(), p.begin(), p.end());
    }
  const auto r = sk::fit_surface<double>(z, 40, 30, 2, u, v, U, V);
  for (std::size_t k = 0; k < net.size(); ++k)
    EXPECT_NEAR(r.control_points()[k], net[k], 1e-12 * 1e6) << k;
}

// A row of weight zero (here an outlier row) does not change the fit: the same as fitting the
// grid without it (1e-12 relative).
TEST(SurfaceFit, ZeroWeightRowIsIgnored) {
  std::mt19937 g(19);
  std::normal_distribution<double> N(0, 1);
  const std::size_t rows = 15, cols = 12;
  const auto u = sorted_params(g, rows), v = sorted_params(g, cols);
  std::vector<double> z(rows * cols);
  for (auto& c : z) c = N(g);
  for (std::size_t j = 0; j < cols; ++j) z[7 * cols + j] = 1e3;  // the outlier row
  std::vector<double> wu(rows, 1.0), wv(cols, 1.0);
  wu[7] = 0;
  std::vector<double> u2, z2;
  for (std::size_t i = 0; i < rows; ++i) {
    if (i == 7) continue;
    u2.push_back(u[i]);
    z2.insert(z2.end(), z.begin() + static_cast<std::ptrdiff_t>(i * cols),
              z.begin() + static_cast<std::ptrdiff_t>((i + 1) * cols));
  }
  auto U = sk::fitting_knots(std::span<const double>(u2), 6, 3);
  auto V = sk::fitting_knots(std::span<const double>(v), 5, 3);
  const auto a = sk::fit_surface<double>(z, rows, cols, 1, u, v, U, V, wu, wv);
  const auto b = sk::fit_surface<double>(z2, rows - 1, cols, 1, u2, v, U, V);
  const double scale = max_abs(b.control_points());
  for (std::size_t k = 0; k < a.control_points().size(); ++k)
    EXPECT_NEAR(a.control_points()[k], b.control_points()[k], 1e-12 * scale);
}

template <class F>
void expect_message(F f, const char* text) {
  EXPECT_THAT(f, ThrowsMessage<sk::invalid_input>(HasSubstr(text)));
}

TEST(SurfaceFit, BadGridsAreNamed) {
  std::vector<double> q(4 * 5 * 3, 0.0);
  for (std::size_t k = 0; k < q.size(); ++k)
    q[k] = static_cast<double>(k % 7) + static_cast<double>(k / 3);
  expect_message(
      [&] {
        (void)sk::interpolate_surface<double>(std::span<const double>(q).first(59), 4, 5, 3, 3, 3);
      },
      "points has 59 values; a 4 x 5 grid in dim 3 needs 60");
  expect_message([&] { (void)sk::interpolate_surface<double>(q, 4, 5, 3, 4, 3); },
                 "degree 4 needs at least 5 conditions");
  expect_message([&] { (void)sk::interpolate_surface<double>(q, 4, 5, 3, 3, 5); },
                 "degree 5 needs at least 6 conditions");
  auto bad = q;
  bad[(2 * 5 + 3) * 3 + 1] = std::nan("");
  expect_message([&] { (void)sk::interpolate_surface<double>(bad, 4, 5, 3, 3, 3); },
                 "points[2][3][1] = nan is not finite");
  auto same = q;  // rows 1 and 2 equal: no parameters between them
  std::copy(same.begin() + 15, same.begin() + 30, same.begin() + 30);
  expect_message([&] { (void)sk::interpolate_surface<double>(same, 4, 5, 3, 3, 3); },
                 "the grid's lines 1 and 2 along u coincide");
  expect_message([&] { (void)sk::fit_surface<double>(q, 4, 5, 3, 5, 3, 3, 2); },
                 "5 control points need at least as many data points, got 4");
  expect_message([&] { (void)sk::interpolate_surface<double>(q, 1, 20, 3, 1, 1); },
                 "a grid needs at least 2 points along u, got 1");
}

}  // namespace
