// SPDX-License-Identifier: MIT
// Issue 12's elevation defects: bspline::elevate copied the knot vector and shifted every
// control point once per knot removal (O(n^2) for a long curve), and float elevation failed
// as "non-finite control point" where its binomial weights overflow float, instead of by the
// degree bound. The removal now runs on a window around each knot (one O(n q^2) pass); the
// result must be the one of removing from the whole curve, bit for bit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <span>
#include <splinekit/splinekit.hpp>
#include <vector>

namespace {

namespace sk = splinekit;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The elevation as it was before the windows: the Bézier pieces elevated and joined, then
// each interior knot removed from the whole curve (the reference the new pass must equal).
template <class Real>
sk::bspline<Real> elevate_whole_curve(const sk::bspline<Real>& c, std::size_t times) {
  const auto p = static_cast<std::size_t>(c.degree());
  const std::size_t q = p + times, dim = c.dim();
  const auto segments = c.bezier_segments();
  std::vector<Real> knots, cp;
  for (std::size_t i = 0; i <= q; ++i) knots.push_back(segments.front().range.lo);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    auto e = sk::detail::elevate_bezier(std::span<const Real>(segments[s].control_points), dim, p,
                                        times);
    const bool joined = s > 0 && std::equal(e.begin(), e.begin() + static_cast<std::ptrdiff_t>(dim),
                                            cp.end() - static_cast<std::ptrdiff_t>(dim));
    const bool jump = s > 0 && c.knots().multiplicity(segments[s].range.lo) >= p + 1;
    if (s > 0)
      for (std::size_t i = 0; i < (jump ? q + 1 : q); ++i) knots.push_back(segments[s].range.lo);
    const std::size_t skip = (s > 0 && !jump && joined) ? 1 : 0;
    if (s > 0 && !jump && !joined) cp.resize(cp.size() - dim);
    cp.insert(cp.end(), e.begin() + static_cast<std::ptrdiff_t>(skip * dim), e.end());
  }
  for (std::size_t i = 0; i <= q; ++i) knots.push_back(segments.back().range.hi);
  sk::knot_vector<Real> t(std::move(knots), static_cast<int>(q));
  for (std::size_t s = 1; s < segments.size(); ++s) {
    const Real u = segments[s].range.lo;
    const std::size_t want = std::min(c.knots().multiplicity(u) + times, q + 1);
    const std::size_t have = t.multiplicity(u);
    if (have > want) (void)sk::detail::remove_knot(t, cp, dim, u, have - want, Real(0), true);
  }
  return sk::bspline<Real>(std::move(t), std::move(cp), dim);
}

// A clamped curve of degree p with n control points, interior knots of random multiplicity
// 1..p + 1 (p + 1: a jump), far from the origin.
sk::bspline<double> random_curve(std::mt19937_64& g, int p, std::size_t n, std::size_t dim) {
  std::uniform_real_distribution<double> v(-1, 1), gap(0.1, 1);
  std::uniform_int_distribution<int> mult(1, p + 1);
  std::vector<double> knots(static_cast<std::size_t>(p) + 1, 1e6);
  double t = 1e6;
  while (knots.size() < n) {
    t += gap(g);
    const int m = std::min<int>(mult(g), static_cast<int>(n - knots.size()));
    for (int i = 0; i < m; ++i) knots.push_back(t);
  }
  t += gap(g);
  for (int i = 0; i <= p; ++i) knots.push_back(t);
  std::vector<double> cp(n * dim);
  for (auto& c : cp) c = v(g);
  return sk::bspline<double>(sk::knot_vector<double>(knots, p), cp, dim);
}

TEST(Elevation, WindowedRemovalEqualsTheWholeCurvesBitForBit) {
  std::mt19937_64 g(12);
  std::size_t cases = 0;
  for (int p = 1; p <= 5; ++p)
    for (std::size_t n :
         {std::size_t(p + 1), std::size_t(p + 2), std::size_t(12), std::size_t(150)})
      for (std::size_t dim : {1u, 3u})
        for (std::size_t times : {1u, 2u, 4u}) {
          const auto c = random_curve(g, p, n, dim);
          const auto e = c.elevate(times);
          const auto r = elevate_whole_curve(c, times);
          ASSERT_EQ(e.degree(), p + static_cast<int>(times));
          EXPECT_EQ(e.knots(), r.knots()) << "p " << p << " n " << n << " times " << times;
          const auto a = e.control_points(), b = r.control_points();
          ASSERT_EQ(a.size(), b.size());
          for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "i = " << i;
          ++cases;
        }
  EXPECT_EQ(cases, 5u * 4 * 2 * 3);
}

TEST(Elevation, LongCurveKeepsItsShape) {
  // 20000 control points (before: 20000 copies of a 20000-knot vector); the elevated curve
  // is the same curve: within 1e-12 of max|P| = 1 (elevation and exact removal round at the
  // ulp level per step; observed 2e-15)
  std::mt19937_64 g(99);
  const auto c = random_curve(g, 3, 20000, 2);
  const auto e = c.elevate(1);
  EXPECT_EQ(e.degree(), 4);
  const auto d = c.domain();
  for (int i = 0; i <= 1000; ++i) {
    const double u = d.lo + (d.hi - d.lo) * (i / 1000.0);
    const auto a = c(u), b = e(u);
    EXPECT_NEAR(a[0], b[0], 1e-12);
    EXPECT_NEAR(a[1], b[1], 1e-12);
  }
}

TEST(Elevation, FloatStopsAtItsDegreeBound) {
  const sk::bezier<float> b(std::vector<float>{0, 1, 3, 2}, 1);
  const sk::bspline<float> c(sk::knot_vector<float>({0, 0, 0, 0, 1, 1, 1, 1}, 3),
                             std::vector<float>{0, 1, 3, 2}, 1);
  // before: "non-finite control point" from the overflowing binomials of degree ~125
  EXPECT_THAT([&] { (void)c.elevate(200); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("largest elevated degree in float, 120")));
  EXPECT_THAT([&] { (void)b.elevate(118); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("largest elevated degree in float, 120")));
  const sk::nurbs<float> w(sk::knot_vector<float>({0, 0, 0, 0, 1, 1, 1, 1}, 3),
                           std::vector<float>{0, 1, 3, 2}, std::vector<float>{1, 2, 2, 1}, 1);
  EXPECT_THAT([&] { (void)w.elevate(118); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("largest elevated degree in float, 120")));
  static_assert(sk::max_elevated_degree_for<float>() == 120);
  static_assert(sk::max_elevated_degree_for<double>() == sk::max_elevated_degree);
  // at the bound: finite and the same curve (float: 1e-4 of max|P| = 3, the weights' and
  // the sums' rounding over 121 terms)
  const auto e = b.elevate(117);
  EXPECT_EQ(e.degree(), 120);
  for (float u : {0.0f, 0.25f, 0.5f, 0.9f, 1.0f}) EXPECT_NEAR(e(u)[0], b(u)[0], 3e-4f) << u;
  EXPECT_EQ(c.elevate(117).degree(), 120);
}

}  // namespace
