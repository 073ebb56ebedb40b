// SPDX-License-Identifier: MIT
// Batch evaluation of the surface forms (surface_batch.hpp): eval_grid gives the bits of the
// point evaluation s.eval(u, v, out, ku, kv) — points and derivatives, B-spline and NURBS, on
// one and on several threads, far from the origin — and so does eval_batch for derivatives;
// eval_batch's points (the division-free span_poly kernel) agree with s.eval to the stated
// rounding bound; bad parameters are named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <random>
#include <span>
#include <splinekit/splinekit.hpp>
#include <type_traits>
#include <utility>
#include <vector>

#include "surface_test_knots.hpp"
#include "test_build.hpp"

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
        if (ku != 0 || kv != 0)
          ASSERT_EQ(scattered[k], want[c]) << i << " " << j << " " << ku << kv;
        else  // the points: to rounding (SurfaceBatch.ScatteredPointsWithinTheRoundingBound)
          ASSERT_NEAR(scattered[k], want[c], 1e-9 * (1 + std::abs(want[c])));
      }
    }
}

// 60 random surfaces (degrees 1..4, repeated knots, points up to 1e6 from the origin), grids
// with the domain's ends and knots among the parameters; derivative orders up to 2 and above
// the degree; 1 and 2 threads (the grid is large enough to be shared: 200 x 100 points).
TEST(SurfaceBatch, GridAndScatteredHaveThePointEvaluationsBits) {
  std::mt19937 g(99);
  std::uniform_real_distribution<double> T(0, 1), X(-1, 1);
  // under ASan/UBSan (-O0) the first 15 of the 60 random surfaces, both large cases (trials
  // 0 and 10) among them
  for (int trial = 0; trial < splinekit::test::random_trials(60, 4); ++trial) {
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

// The largest |P| (or |P w| and w) over the (p + 1)(q + 1) control points active at (u, v).
template <class S>
std::pair<double, double> active_max(const S& s, double u, double v, std::span<const double> net,
                                     std::size_t stride, std::size_t nv) {
  const std::size_t su = s.knots_u().find_span(u), sv = s.knots_v().find_span(v);
  const auto p = static_cast<std::size_t>(s.degree_u()), q = static_cast<std::size_t>(s.degree_v());
  double m = 0, w = 0;
  for (std::size_t i = su - p; i <= su; ++i)
    for (std::size_t j = sv - q; j <= sv; ++j)
      for (std::size_t c = 0; c < stride; ++c) {
        const double x = std::abs(net[(i * nv + j) * stride + c]);
        if (c + 1 < stride || stride == 1 || !std::is_same_v<S, sk::nurbs_surface<double>>)
          m = std::max(m, x);
        else
          w = std::max(w, x);
      }
  return {m, w};
}

// eval_batch's points (span_poly: the basis in power form per span, no division; u
// contracted first) against the point evaluation in long double (Cox-de Boor, 64-bit
// mantissa: a reference 2^11 times finer than double) on 240 random surfaces: B-spline and
// NURBS (weights 0.2..5), degrees 1..5 in each direction, non-uniform knots with repeated
// interior knots, domains [0, 1], [1e6, 1e6 + 1] and [0, 1e-8 .. 1e8] (badly scaled), nets
// near the origin and 1e6 away; 1 and 2 threads; pairs include the domain's ends and knots.
// Bound (stated in surface_batch.hpp and docs/surfaces.md): B-spline |batch - exact| <=
// 32 eps M, M = max |P| over the active control points — a sum of (p + 1)(q + 1) products
// of basis values (each a sum of positive Bernstein terms, a few ulps of itself) with
// control points, whose rounding grows with (p + 1)(q + 1); NURBS 32 eps (M_w + |S| w_max)
// / w(u, v), M_w = max |P w|, from the homogeneous point and the weight. The double point
// evaluation s.eval is held to the same bound, and the largest ratios of both are printed
// (seed 2026: batch 8.0, point 5.0; degree 5 in both directions 7.0: the bound has a 4x
// margin for other seeds, while a wrong kernel errs by O(1); the power form on [0, 1] that
// was tried first reached 65 at degree 5).
TEST(SurfaceBatch, ScatteredPointsWithinTheRoundingBound) {
  std::mt19937 g(2026);
  std::uniform_real_distribution<double> T(0, 1), X(-1, 1);
  const double eps = std::numeric_limits<double>::epsilon();
  double worst_batch = 0, worst_point = 0;
  using L = long double;
  const auto wide = [](const std::vector<double>& x) { return std::vector<L>(x.begin(), x.end()); };
  for (int trial = 0; trial < 240; ++trial) {
    const int p = 1 + trial % 5, q = 1 + (trial / 5) % 5;
    const std::size_t nu = static_cast<std::size_t>(p) + 1 + g() % 9;
    const std::size_t nv = static_cast<std::size_t>(q) + 1 + g() % 9;
    const int kind = (trial / 25) % 4;  // domain: [0, 1], 1e6 offset, 1e-8, 1e8 wide
    const double a = kind == 1 ? 1e6 : 0, width = kind == 2 ? 1e-8 : kind == 3 ? 1e8 : 1;
    const double off = trial % 3 == 0 ? 1e6 : 0;
    std::vector<double> cp(nu * nv * 3), w(nu * nv);
    for (auto& x : cp) x = off + X(g);
    for (auto& x : w) x = std::exp(1.6 * X(g));  // 0.2 .. 5
    const auto ku = random_knots(g, nu, p, a, a + width), kv = random_knots(g, nv, q, 0, 1);
    const sk::bspline_surface<double> s(sk::knot_vector<double>(ku, p),
                                        sk::knot_vector<double>(kv, q), cp, 3);
    const sk::nurbs_surface<double> r(sk::knot_vector<double>(ku, p),
                                      sk::knot_vector<double>(kv, q), cp, w, 3);
    const sk::knot_vector<L> kul(wide(ku), p), kvl(wide(kv), q);
    const sk::bspline_surface<L> sl(kul, kvl, wide(cp), 3);
    const sk::nurbs_surface<L> rl(kul, kvl, wide(cp), wide(w), 3);
    std::vector<double> uv;
    std::uniform_real_distribution<double> U(a, a + width);
    for (int k = 0; k < 300; ++k) uv.insert(uv.end(), {U(g), T(g)});
    uv.insert(uv.end(), {a, 0.0, a + width, 1.0, ku[static_cast<std::size_t>(p) + 1],
                         kv[static_cast<std::size_t>(q) + 1]});
    const std::size_t n = uv.size() / 2;
    std::vector<double> hw(nu * nv * 4);  // the NURBS surface's homogeneous net
    for (std::size_t k = 0; k < nu * nv; ++k) {
      for (std::size_t c = 0; c < 3; ++c) hw[4 * k + c] = cp[3 * k + c] * w[k];
      hw[4 * k + 3] = w[k];
    }
    const unsigned threads = trial % 2 ? 2u : 1u;
    std::vector<double> bs(n * 3), bn(n * 3), point(3);
    std::vector<L> exact(3), hom(4);
    sk::eval_batch(s, uv, bs, 0, 0, {sk::boundary::error, threads});
    sk::eval_batch(r, uv, bn, 0, 0, {sk::boundary::error, threads});
    const auto check = [&](double got, double pt, L ref, double unit, const char* what,
                           std::size_t i) {
      const double eb = static_cast<double>(std::abs(static_cast<L>(got) - ref)) / unit;
      const double ep = static_cast<double>(std::abs(static_cast<L>(pt) - ref)) / unit;
      worst_batch = std::max(worst_batch, eb);
      worst_point = std::max(worst_point, ep);
      ASSERT_LE(eb, 32) << what << " trial " << trial << " pair " << i;
      ASSERT_LE(ep, 32) << what << " (the point evaluation) trial " << trial << " pair " << i;
    };
    for (std::size_t i = 0; i < n; ++i) {
      const double u = uv[2 * i], v = uv[2 * i + 1];
      s.eval(u, v, point);
      sl.eval(u, v, exact);
      const double m = active_max(s, u, v, cp, 3, nv).first;
      for (std::size_t c = 0; c < 3; ++c) check(bs[3 * i + c], point[c], exact[c], eps * m, "B", i);
      r.eval(u, v, point);
      rl.eval(u, v, exact);
      rl.homogeneous().eval(u, v, hom);
      const auto [mw, wmax] = active_max(r, u, v, hw, 4, nv);
      for (std::size_t c = 0; c < 3; ++c)
        check(bn[3 * i + c], point[c], exact[c],
              eps * (mw + std::abs(point[c]) * wmax) / static_cast<double>(hom[3]), "NURBS", i);
    }
  }
  std::printf("largest error / (eps M): batch %.2f, point evaluation %.2f\n", worst_batch,
              worst_point);
}

// A net of degree 6 and exact arithmetic take the point evaluation's arithmetic: its bits.
TEST(SurfaceBatch, HighDegreeAndExactScatteredHaveThePointBits) {
  std::mt19937 g(5);
  std::uniform_real_distribution<double> T(0, 1), X(-1, 1);
  const auto ku = random_knots(g, 9, 6, 0, 1), kv = random_knots(g, 5, 2, 0, 1);
  std::vector<double> cp(9 * 5 * 2);
  for (auto& x : cp) x = X(g);
  const sk::bspline_surface<double> s(sk::knot_vector<double>(ku, 6),
                                      sk::knot_vector<double>(kv, 2), cp, 2);
  std::vector<double> uv(200), out(200), want(2);
  for (auto& x : uv) x = T(g);
  sk::eval_batch(s, uv, out);
  for (std::size_t i = 0; i < 100; ++i) {
    s.eval(uv[2 * i], uv[2 * i + 1], want);
    EXPECT_EQ(out[2 * i], want[0]);
    EXPECT_EQ(out[2 * i + 1], want[1]);
  }
  using Q = sk::rational;
  const auto K = sk::knot_vector<Q>::clamped(4, 3);
  std::vector<Q> qp;
  for (int k = 0; k < 16; ++k) qp.push_back(Q(k * k - 7, 3 + k));
  const sk::bspline_surface<Q> e(K, K, qp, 1);
  const std::vector<Q> quv{Q(1, 3), Q(2, 7), Q(0), Q(1), Q(5, 9), Q(1, 2)};
  std::vector<Q> qo(3), qw(1);
  sk::eval_batch(e, quv, qo);
  for (std::size_t i = 0; i < 3; ++i) {
    e.eval(quv[2 * i], quv[2 * i + 1], qw);
    EXPECT_EQ(qo[i], qw[0]);  // exact
  }
}

// A closed form: a bicubic whose control points are the Greville abscissae of its knots
// reproduces S(u, v) = (u, v) (linear precision), here through the batch kernel, near the
// origin and 1e6 away.
TEST(SurfaceBatch, ScatteredReproducesTheGrevilleNet) {
  for (const double off : {0.0, 1e6}) {
    const std::size_t n = 12;
    const auto K = sk::knot_vector<double>::clamped(n, 3);
    std::vector<double> knots(K.values().begin(), K.values().end());
    for (auto& t : knots) t += off;
    const sk::knot_vector<double> Ko(knots, 3);
    std::vector<double> cp;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        double gi = 0, gj = 0;
        for (std::size_t k = 1; k <= 3; ++k) {
          gi += knots[i + k];
          gj += knots[j + k];
        }
        cp.insert(cp.end(), {gi / 3, gj / 3});
      }
    const sk::bspline_surface<double> s(Ko, Ko, cp, 2);
    std::mt19937 g(7);
    std::uniform_real_distribution<double> T(off, off + 1);
    std::vector<double> uv(2000), out(2000);
    for (auto& x : uv) x = T(g);
    sk::eval_batch(s, uv, out);
    // 32 eps of the coordinates' size (the bound above; the net is at most off + 1)
    const double tol = 32 * std::numeric_limits<double>::epsilon() * (off + 1);
    for (std::size_t k = 0; k < uv.size(); ++k) ASSERT_NEAR(out[k], uv[k], tol) << k;
  }
}

// The boundary policies of the batch kernel against s.eval with the same policy: clamp and
// periodic map the pair into the domain (then the 32 eps bound holds: 1e-14 (1 + |S|) here,
// |P| <= 1);
// extrapolate evaluates the end spans' polynomials up to 0.3 domain widths outside, where
// the Bernstein terms are no longer all positive, the values grow (to ~1e3 at degree 5 on
// random knots) and both sides' rounding with them: 1e-13 (1 + |S|).
TEST(SurfaceBatch, ScatteredPoliciesAgreeWithThePoint) {
  std::mt19937 g(17);
  std::uniform_real_distribution<double> X(-1, 1), T(-0.3, 1.3);
  for (const int p : {0, 1, 2, 3, 5}) {
    const auto ku = random_knots(g, 9, std::max(p, 1), 0, 1);
    const auto K = p == 0 ? sk::knot_vector<double>::clamped(6, 0) : sk::knot_vector<double>(ku, p);
    std::vector<double> cp(K.count() * K.count() * 2);
    for (auto& x : cp) x = X(g);
    const sk::bspline_surface<double> s(K, K, cp, 2);
    std::vector<double> uv(400), out(400), want(2);
    for (auto& x : uv) x = T(g);
    for (const auto b : {sk::boundary::clamp, sk::boundary::periodic, sk::boundary::extrapolate}) {
      sk::eval_batch(s, uv, out, 0, 0, {b});
      const double tol = b == sk::boundary::extrapolate ? 1e-13 : 1e-14;
      for (std::size_t i = 0; i < 200; ++i) {
        s.eval(uv[2 * i], uv[2 * i + 1], want, 0, 0, b);
        ASSERT_NEAR(out[2 * i], want[0], tol * (1 + std::abs(want[0]))) << p << " " << i;
        ASSERT_NEAR(out[2 * i + 1], want[1], tol * (1 + std::abs(want[1]))) << p << " " << i;
      }
    }
  }
}

// The kernels run through isa_invoke: every instruction-set level the build and the CPU
// have gives the bits of the first one (no contraction, the same operations in the same
// order, docs/dispatch.md) — scattered points of a bicubic 3-D, a NURBS (dim 4 homogeneous)
// and a degree (2, 5) surface, and the grid. A native build has one level: nothing to compare.
TEST(SurfaceBatch, EveryIsaLevelGivesTheSameBits) {
  std::mt19937 g(31);
  std::uniform_real_distribution<double> T(0, 1), X(-1, 1);
  const std::vector<double> ku = random_knots(g, 20, 3, 0, 1), kv = random_knots(g, 17, 3, 0, 1);
  const std::vector<double> k2 = random_knots(g, 20, 2, 0, 1), k5 = random_knots(g, 17, 5, 0, 1);
  std::vector<double> cp(20 * 17 * 3), w(20 * 17), uv(2000), us(37), vs(41);
  for (auto& x : cp) x = 1e3 + X(g);
  for (auto& x : w) x = 0.5 + T(g);
  for (auto& x : uv) x = T(g);
  for (auto& x : us) x = T(g);
  for (auto& x : vs) x = T(g);
  const sk::knot_vector<double> U(ku, 3), V(kv, 3);
  const sk::bspline_surface<double> s(U, V, cp, 3);
  const sk::nurbs_surface<double> r(U, V, cp, w, 3);
  const sk::bspline_surface<double> t(sk::knot_vector<double>(k2, 2),
                                      sk::knot_vector<double>(k5, 5), cp, 3);
  const auto run = [&] {
    std::vector<double> a(3000), b(3000), c(3000), d(us.size() * vs.size() * 3);
    sk::eval_batch(s, uv, a);
    sk::eval_batch(r, uv, b);
    sk::eval_batch(t, uv, c);
    sk::eval_grid(s, us, vs, d);
    a.insert(a.end(), b.begin(), b.end());
    a.insert(a.end(), c.begin(), c.end());
    a.insert(a.end(), d.begin(), d.end());
    return a;
  };
  const sk::isa before = sk::active_isa();
  std::vector<double> first;
  for (const auto level : {sk::isa::baseline, sk::isa::v3, sk::isa::v4}) {
    if (!sk::isa_supported(level)) continue;
    sk::set_isa(level);
    const auto got = run();
    if (first.empty())
      first = got;
    else
      for (std::size_t k = 0; k < got.size(); ++k)
        ASSERT_EQ(got[k], first[k]) << sk::isa_name(level) << " " << k;
  }
  sk::set_isa(before);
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
