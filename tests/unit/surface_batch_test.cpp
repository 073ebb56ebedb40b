// SPDX-License-Identifier: MIT
// Batch evaluation of the surface forms (surface_batch.hpp): eval_grid and eval_batch give
// the bits of the point evaluation s.eval(u, v, out, ku, kv) — points and derivatives, B-spline
// and NURBS, on one and on several threads, far from the origin — and name a bad parameter.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <splinekit/splinekit.hpp>
#include <vector>

#include "surface_test_knots.hpp"

namespace {

namespace sk = splinekit;
using splinekit_test::random_knots;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

template <class S>
void expect_bits(const S& s, const std::vector<double>& us, const std::vector<double>& vs, int ku,
                 int kv, unsigned threads) {
  const std::size_t d = s.dim();
  std::vector<double> grid(us.size() * vs.size() * d), want(d);
  sk::eval_grid(s, us, vs, grid, ku, kv, {sk::boundary::error, threads});
  std::vector<double> uv;
  for (const double u : us)
    for (const double v : vs) uv.insert(uv.end(), {u, v});
  std::vector<double> scattered(grid.size());
  sk::eval_batch(s, uv, scattered, ku, kv, {sk::boundary::error, threads});
  for (std::size_t i = 0; i < us.size(); ++i)
    for (std::size_t j = 0; j < vs.size(); ++j) {
      s.eval(us[i], vs[j], want, ku, kv);
      for (std::size_t c = 0; c < d; ++c) {
        const std::size_t k = (i * vs.size() + j) * d + c;
        ASSERT_EQ(grid[k], want[c]) << i << " " << j << " " << ku << kv;  // bit for bit
        ASSERT_EQ(scattered[k], want[c]) << i << " " << j << " " << ku << kv;
      }
    }
}

// 60 random surfaces (degrees 1..4, repeated knots, points up to 1e6 from the origin), grids
// with the domain's ends and knots among the parameters; derivative orders up to 2 and above
// the degree; 1 and 2 threads (the grid is large enough to be shared: 200 x 100 points).
TEST(SurfaceBatch, GridAndScatteredHaveThePointEvaluationsBits) {
  std::mt19937 g(99);
  std::uniform_real_distribution<double> T(0, 1), X(-1, 1);
  for (int trial = 0; trial < 60; ++trial) {
    const int p = 1 + static_cast<int>(g() % 4), q = 1 + static_cast<int>(g() % 4);
    const std::size_t nu = static_cast<std::size_t>(p) + 1 + g() % 8;
    const std::size_t nv = static_cast<std::size_t>(q) + 1 + g() % 8;
    const double off = trial % 3 == 0 ? 1e6 : 0;
    std::vector<double> cp(nu * nv * 3), w(nu * nv);
    for (auto& x : cp) x = off + X(g);
    for (auto& x : w) x = 0.5 + T(g);
    const auto ku = random_knots(g, nu, p, 0, 1), kv = random_knots(g, nv, q, 0, 1);
    const sk::bspline_surface<double> s(sk::knot_vector<double>(ku, p),
                                        sk::knot_vector<double>(kv, q), cp, 3);
    const sk::nurbs_surface<double> n(sk::knot_vector<double>(ku, p),
                                      sk::knot_vector<double>(kv, q), cp, w, 3);
    const bool big = trial % 10 == 0;
    std::vector<double> us(big ? 200 : 13), vs(big ? 100 : 9);
    for (auto& x : us) x = T(g);
    for (auto& x : vs) x = T(g);
    us[0] = 0;
    us[1] = 1;
    us[2] = ku[static_cast<std::size_t>(p) + 1];
    vs[0] = 1;
    vs[1] = kv[static_cast<std::size_t>(q) + 1];
    for (const unsigned threads : {1u, 2u})
      for (const auto& [a, b] : {std::pair{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 1}, {5, 0}}) {
        expect_bits(s, us, vs, a, b, threads);
        expect_bits(n, us, vs, a, b, threads);
      }
  }
}

TEST(SurfaceBatch, BadParametersAreNamed) {
  const auto K = sk::knot_vector<double>::clamped(3, 2);
  const sk::bspline_surface<double> s(K, K, std::vector<double>(27, 1.0), 3);
  std::vector<double> out(100);
  const std::vector<double> us{0, 0.5, 1.5}, vs{0.2};
  EXPECT_THAT([&] { sk::eval_grid(s, us, vs, out); },
              ThrowsMessage<sk::out_of_domain>(HasSubstr("us[2] = 1.5 is outside the domain")));
  const std::vector<double> uv{0.1, 0.2, 0.3, std::nan("")};
  EXPECT_THAT([&] { sk::eval_batch(s, uv, out); },
              ThrowsMessage<sk::out_of_domain>(HasSubstr("uv[1].v = nan is not finite")));
  EXPECT_THAT(
      [&] {
        sk::eval_batch(s, std::vector<double>{0.1, 0.2, 0.3}, out);
      },
      ThrowsMessage<sk::invalid_input>(HasSubstr("uv has 3 values")));
  std::vector<double> small(2);
  EXPECT_THROW(sk::eval_grid(s, us, vs, small), sk::invalid_input);
  // clamp: the grid takes the clamped parameter, as s(u, v, clamp) does
  std::vector<double> c(3);
  sk::eval_grid(s, std::vector<double>{1.5}, std::vector<double>{-1.0}, c, 0, 0,
                {sk::boundary::clamp});
  EXPECT_EQ(c, s(1.0, 0.0));
}

}  // namespace
