// SPDX-License-Identifier: MIT
// curve_edit.hpp: reverse, subcurve, join, transform, extend, continuity_at_knots and
// reduce_degree, on many random curves (fixed seeds, 1e6 offsets, scales 1e-8..1e8) in double
// and exactly in splinekit::rational.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <span>
#include <splinekit/rational.hpp>
#include <splinekit/splinekit.hpp>
#include <vector>

namespace {

namespace sk = splinekit;
using sk::rational;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
constexpr double eps = std::numeric_limits<double>::epsilon();

// A random clamped B-spline: degree 1..5, dyadic knots (integers times 2^e on an offset, so
// sums and mirrors of knots are exact in double), control points offset + scale * U(-1, 1).
struct random_curve {
  sk::bspline<double> s;
  double size;   // the largest control-point coordinate
  double scale;  // the spread of the control points about their offset
};

std::vector<double> splinekit_test_values(std::size_t n, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> d(-1, 1);
  std::vector<double> v(n);
  for (auto& x : v) x = d(g);
  return v;
}

random_curve make_curve(std::mt19937_64& g, std::size_t dim, int degree = -1, int scale = -1,
                        double spread = 0) {
  std::uniform_int_distribution<int> deg(1, 5), extra(0, 6), step(1, 4), pick(0, 2);
  std::uniform_real_distribution<double> u(-1, 1);
  const int p = degree > 0 ? degree : deg(g);
  const std::size_t n = static_cast<std::size_t>(p + 1 + extra(g));
  const double scales[3] = {std::ldexp(1.0, -27), 1.0, std::ldexp(1.0, 27)};  // ~1e-8, 1, ~1e8
  const int sp = pick(g);
  const double ks = scales[scale >= 0 ? scale : sp], cs0 = std::pow(10.0, 8.0 * u(g));
  const double cs = spread > 0 ? spread : cs0;
  const double ko = pick(g) == 0 ? 0.0 : 1048576.0 * ks, co = pick(g) == 0 ? 0.0 : 1e6 * cs;
  std::vector<double> t(static_cast<std::size_t>(p + 1), ko);
  double x = ko;
  for (std::size_t i = 0; i + static_cast<std::size_t>(p) + 1 < n; ++i) {
    x += step(g) * ks;
    t.push_back(x);
  }
  x += step(g) * ks;
  t.insert(t.end(), static_cast<std::size_t>(p + 1), x);
  std::vector<double> cp(n * dim);
  double size = 0;
  for (auto& c : cp) {
    c = co + cs * u(g);
    size = std::max(size, std::fabs(c));
  }
  return {sk::bspline<double>(p, std::move(t), std::move(cp), dim), size, cs};
}

std::vector<rational> points_of(const sk::bspline<double>& s) {
  std::vector<rational> out;
  for (double v : s.control_points()) out.push_back(rational::from_double(v));
  return out;
}

sk::bspline<rational> exact(const sk::bspline<double>& s) {
  std::vector<rational> t;
  for (double v : s.knots().values()) t.push_back(rational::from_double(v));
  return sk::bspline<rational>(s.degree(), std::move(t), points_of(s), s.dim());
}

std::vector<double> params(const sk::interval<double>& d, std::size_t n) {
  std::vector<double> u;
  for (std::size_t i = 0; i <= n; ++i)
    u.push_back(i == n ? d.hi
                       : d.lo + (d.hi - d.lo) * static_cast<double>(i) / static_cast<double>(n));
  return u;
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

// ---- reverse ---------------------------------------------------------------------------------

TEST(CurveEditReverse, TwiceIsTheIdentityBitForBit) {
  std::mt19937_64 g(1701);
  for (int trial = 0; trial < 300; ++trial) {
    const auto [s, size, spread] = make_curve(g, static_cast<std::size_t>(1 + trial % 3));
    const auto rr = sk::reverse(sk::reverse(s));
    ASSERT_TRUE(std::ranges::equal(rr.knots().values(), s.knots().values())) << trial;
    ASSERT_TRUE(std::ranges::equal(rr.control_points(), s.control_points())) << trial;
    const sk::bezier<double> b(
        std::vector<double>(s.control_points().begin(), s.control_points().end()), s.dim());
    ASSERT_TRUE(
        std::ranges::equal(sk::reverse(sk::reverse(b)).control_points(), b.control_points()));
    std::vector<double> w(s.size());
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = 0.5 + static_cast<double>(i % 3);
    const sk::nurbs<double> n(
        s.knots(), std::vector<double>(s.control_points().begin(), s.control_points().end()), w,
        s.dim());
    const auto nn = sk::reverse(sk::reverse(n));
    ASSERT_TRUE(std::ranges::equal(nn.weights(), n.weights()));
    ASSERT_TRUE(
        std::ranges::equal(nn.homogeneous().control_points(), n.homogeneous().control_points()));
  }
}

TEST(CurveEditReverse, RunsBackwardsOnTheSameDomain) {
  std::mt19937_64 g(42);
  for (int trial = 0; trial < 200; ++trial) {
    const auto [s, size, spread] = make_curve(g, 2);
    const auto r = sk::reverse(s);
    const auto d = s.domain();
    ASSERT_EQ(r.domain().lo, d.lo);
    ASSERT_EQ(r.domain().hi, d.hi);
    // the knots mirror exactly (dyadic), the basis sums round: p + 1 convex combinations of
    // points of size `size`, each step a few eps: 16 p eps size.
    const double tol = 16 * (s.degree() + 1) * eps * size;
    for (double u : params(d, 50)) ASSERT_LE(max_abs_diff(r(d.lo + d.hi - u), s(u)), tol) << u;
  }
}

TEST(CurveEditReverse, ExactInRationals) {
  std::mt19937_64 g(7);
  for (int trial = 0; trial < 20; ++trial) {
    const auto s = exact(make_curve(g, 2, 1 + trial % 4).s);
    const auto r = sk::reverse(s);
    const auto d = s.domain();
    for (int i = 0; i <= 7; ++i) {
      const rational u = d.lo + (d.hi - d.lo) * rational(i, 7);
      ASSERT_EQ(r(d.lo + d.hi - u), s(u));
      ASSERT_EQ(r.derivative(d.lo + d.hi - u, 1)[0], -s.derivative(u, 1)[0]);
    }
    const auto rr = sk::reverse(r);
    ASSERT_TRUE(std::ranges::equal(rr.knots().values(), s.knots().values()));
    ASSERT_TRUE(std::ranges::equal(rr.control_points(), s.control_points()));
  }
  // a ppoly: the Taylor shift is exact
  sk::ppoly<rational> p({0, rational(1, 3), 2}, {1, 2, -3, rational(1, 7), 0, 5}, 3, 1);
  const auto rp = sk::reverse(p);
  for (int i = 0; i < 12; ++i) {
    const rational u = rational(i, 6) + rational(1, 100);  // off the breakpoints (p jumps)
    EXPECT_EQ(rp(rational(2) - u)[0], p(u)[0]) << i;
  }
  EXPECT_EQ(sk::reverse(rp).coefficients()[4], p.coefficients()[4]);
}

TEST(CurveEditReverse, PpolyInDouble) {
  std::mt19937_64 g(11);
  for (int trial = 0; trial < 100; ++trial) {
    const auto [s, size, spread] = make_curve(g, 2);
    const auto p = sk::to_ppoly(s);
    const auto r = sk::reverse(p);
    const auto d = p.domain();
    // the shift p(h - s) sums binomial terms of size ~ the curve's: 64 p^2 eps size
    const double tol = 64 * (s.degree() + 1) * (s.degree() + 1) * eps * size;
    for (double u : params(d, 40)) ASSERT_LE(max_abs_diff(r(d.lo + d.hi - u), p(u)), tol);
  }
}

// ---- subcurve --------------------------------------------------------------------------------

TEST(CurveEditSubcurve, EvaluatesAsTheCurve) {
  std::mt19937_64 g(99);
  std::uniform_real_distribution<double> f(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const auto [s, size, spread] = make_curve(g, static_cast<std::size_t>(1 + trial % 3));
    const auto d = s.domain();
    double a = d.lo + (d.hi - d.lo) * f(g), b = d.lo + (d.hi - d.lo) * f(g);
    if (a > b) std::swap(a, b);
    if (trial % 5 == 0) a = d.lo;
    if (trial % 7 == 0) b = d.hi;
    if (!(a < b)) continue;
    const auto c = sk::subcurve(s, a, b);
    ASSERT_EQ(c.domain().lo, a);
    ASSERT_EQ(c.domain().hi, b);
    // knot insertion is a chain of convex combinations: 16 p eps size
    const double tol = 16 * (s.degree() + 1) * eps * size;
    for (double u : params({a, b}, 30)) ASSERT_LE(max_abs_diff(c(u), s(u)), tol) << trial;
  }
}

TEST(CurveEditSubcurve, ExactInRationalsForEveryForm) {
  std::mt19937_64 g(5);
  for (int trial = 0; trial < 15; ++trial) {
    const auto s = exact(make_curve(g, 2, 1 + trial % 4).s);
    const auto d = s.domain();
    const rational a = d.lo + (d.hi - d.lo) * rational(1, 5),
                   b = d.lo + (d.hi - d.lo) * rational(4, 7);
    const auto c = sk::subcurve(s, a, b);
    for (int i = 0; i <= 6; ++i) {
      const rational u = a + (b - a) * rational(i, 6);
      ASSERT_EQ(c(u), s(u));
    }
    const auto pc = sk::subcurve(sk::to_ppoly(s), a, b);
    ASSERT_EQ(pc(b), s(b));
    std::vector<rational> w(s.size(), rational(1));
    w[0] = rational(3, 2);
    const sk::nurbs<rational> n(
        s.knots(), std::vector<rational>(s.control_points().begin(), s.control_points().end()), w,
        2);
    const auto nc = sk::subcurve(n, a, b);
    ASSERT_EQ(nc(a + (b - a) * rational(1, 3)), n(a + (b - a) * rational(1, 3)));
  }
  const sk::bezier<rational> z({0, 0, 1, 3, 4, -1, 2, 2}, 2);
  const auto zs = sk::subcurve(z, rational(1, 4), rational(2, 3));
  for (int i = 0; i <= 5; ++i) {
    const rational t(i, 5);
    EXPECT_EQ(zs(t), z(rational(1, 4) + t * (rational(2, 3) - rational(1, 4))));
  }
}

TEST(CurveEditSubcurve, ClampsAnUnclampedCurve) {
  const sk::bspline<double> s(2, {0, 1, 2, 3, 4, 5}, {0, 0, 1, 2, 3, 0}, 2);
  const auto c = sk::subcurve(s, s.domain().lo, s.domain().hi);
  EXPECT_EQ(c.knots().multiplicity(c.domain().lo), 3U);
  for (double u : params(s.domain(), 20)) EXPECT_LE(max_abs_diff(c(u), s(u)), 8 * eps * 3);
}

TEST(CurveEditSubcurve, RefusesBadRanges) {
  const sk::bspline<double> s(1, {0, 0, 1, 1}, {0, 1}, 1);
  EXPECT_THAT([&] { (void)sk::subcurve(s, 0.5, 0.5); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("a < b")));
  EXPECT_THAT([&] { (void)sk::subcurve(s, -0.5, 0.5); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("a = -0.5 is outside")));
}

// ---- join ------------------------------------------------------------------------------------

// b translated so that it starts exactly where a ends (an exact shift of its points).
sk::bspline<double> attached(const sk::bspline<double>& a, const sk::bspline<double>& b) {
  const auto e = a.control_points().last(a.dim());
  const auto s0 = b.control_points().first(b.dim());
  std::vector<std::vector<double>> m(a.dim(), std::vector<double>(a.dim() + 1, 0.0));
  for (std::size_t i = 0; i < a.dim(); ++i) {
    m[i][i] = 1;
    m[i][a.dim()] = e[i] - s0[i];
  }
  auto r = sk::transform(b, m);
  std::vector<double> cp(r.control_points().begin(), r.control_points().end());
  std::copy(e.begin(), e.end(), cp.begin());
  return sk::bspline<double>(r.knots(), std::move(cp), r.dim());
}

// derivative of order k just left and right of the joint u (the pieces meeting there)
std::pair<std::vector<double>, std::vector<double>> sides(const sk::bspline<double>& s, double u,
                                                          int k) {
  const auto segs = s.bezier_segments();
  for (std::size_t i = 0; i + 1 < segs.size(); ++i)
    if (segs[i].range.hi == u) {
      const auto l = sk::detail::piece_curve(segs[i]), r = sk::detail::piece_curve(segs[i + 1]);
      return {l.derivative(u, k), r.derivative(u, k)};
    }
  ADD_FAILURE() << "no joint at " << u;
  return {};
}

// The rounding of a k-th derivative from control points of size `size`: each order divides
// differences by a span h (times p), so 64 eps size (p / h_min)^k.
double noise(const sk::bspline<double>& s, int k, double size) {
  double h = 1e300;
  const auto bp = s.breakpoints();
  for (std::size_t i = 0; i + 1 < bp.size(); ++i) h = std::min(h, bp[i + 1] - bp[i]);
  return 64 * eps * size * std::pow(s.degree() / h, k);
}

double norm(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

TEST(CurveEditJoin, ReachesTheContinuityAtTheJoint) {
  std::mt19937_64 g(2024);
  const sk::continuity cs[4] = {sk::continuity::c0, sk::continuity::g1, sk::continuity::c1,
                                sk::continuity::c2};
  for (int trial = 0; trial < 200; ++trial) {
    const auto dim = static_cast<std::size_t>(2 + trial % 2);
    // the same knot scale for both (a span of 1e-8 vanishes next to a joint at 1e14)
    const auto ra = make_curve(g, dim, 2 + trial % 4, trial % 3);
    // and the same spread: b's shape must not drown in the rounding of a's coordinates
    auto rb = make_curve(g, dim, 2 + (trial / 4) % 4, trial % 3, ra.scale);
    const auto b = attached(ra.s, rb.s);
    const auto c = cs[trial % 4];
    if (c == sk::continuity::g1) {  // b heading back against a: refused
      const auto ta = ra.s.derivative(ra.s.domain().hi, 1);
      double dotp = 0;
      for (std::size_t i = 0; i < dim; ++i)
        dotp += ta[i] * (b.control_points()[dim + i] - b.control_points()[i]);
      if (dotp <= 0) {
        EXPECT_THAT([&] { (void)sk::join(ra.s, b, c, 0.0); },
                    ThrowsMessage<sk::invalid_input>(HasSubstr("points against")));
        continue;
      }
    }
    const auto j = sk::join(ra.s, b, c, 0.0);
    const double u = ra.s.domain().hi, size = std::max(ra.size, rb.size * 2 + ra.size);
    // a's part is a's (knot removal at the joint rounds: 64 p eps size)
    for (double v : params(ra.s.domain(), 20))
      ASSERT_LE(max_abs_diff(j.curve(v), ra.s(v)), 64 * 6 * eps * size) << trial;
    const auto [l0, r0] = sides(j.curve, u, 0);
    if (j.curve.knots().multiplicity(u) == 0) continue;  // the joint became an ordinary point
    ASSERT_LE(max_abs_diff(l0, r0), 64 * eps * size);
    const auto [l1, r1] = sides(j.curve, u, 1);
    if (c == sk::continuity::g1) {  // unit tangents equal: |l1 x r1| small against |l1||r1|
      double dotp = 0;
      for (std::size_t i = 0; i < dim; ++i) dotp += l1[i] * r1[i];
      ASSERT_NEAR(dotp / (norm(l1) * norm(r1)), 1.0, 1e-9) << trial;
    }
    // derivatives from differences of 1e6-offset points round: see noise()
    if (c == sk::continuity::c1 || c == sk::continuity::c2) {
      ASSERT_LE(max_abs_diff(l1, r1), 1e-12 * norm(l1) + noise(j.curve, 1, size)) << trial;
    }
    if (c == sk::continuity::c2) {
      const auto [l2, r2] = sides(j.curve, u, 2);
      ASSERT_LE(max_abs_diff(l2, r2), 1e-12 * norm(l2) + noise(j.curve, 2, size)) << trial;
    }
  }
}

TEST(CurveEditJoin, C1ReparameterizesParallelTangents) {
  // a ends along +x with speed 3; b starts along +x with speed 1.5: b's spans are halved
  const sk::bspline<double> a(1, {0, 0, 1, 1}, {0, 0, 3, 0}, 2);
  const sk::bspline<double> b(2, {0, 0, 0, 2, 2, 2}, {3, 0, 4.5, 0, 5, 2}, 2);
  const auto j = sk::join(a, b, sk::continuity::c1, 1e-12);
  EXPECT_EQ(j.scale, 0.5);
  EXPECT_EQ(j.moved, 0.0);
  EXPECT_EQ(j.curve.domain().hi, 2.0);  // [1, 1 + 0.5 * 2]
  for (int i = 0; i <= 10; ++i) {
    const double v = 2.0 * i / 10;
    EXPECT_LE(max_abs_diff(j.curve(1 + 0.5 * v), b(v)), 8 * eps * 5);  // b's shape is kept
  }
}

TEST(CurveEditJoin, ExactC2InRationals) {
  std::mt19937_64 g(3);
  for (int trial = 0; trial < 10; ++trial) {
    const auto a = exact(make_curve(g, 2, 3).s);
    auto b0 = make_curve(g, 2, 2 + trial % 3).s;
    const auto b = exact(attached(make_curve(g, 2, 3).s, b0));
    // move b onto a's end exactly (rational translation)
    std::vector<rational> cp(b.control_points().begin(), b.control_points().end());
    const auto e = a.control_points().last(2);
    const rational dx = e[0] - cp[0], dy = e[1] - cp[1];
    for (std::size_t i = 0; i < cp.size(); i += 2) {
      cp[i] += dx;
      cp[i + 1] += dy;
    }
    const sk::bspline<rational> bb(b.knots(), std::move(cp), 2);
    const auto j = sk::join(a, bb, sk::continuity::c2, rational(0));
    const rational u = a.domain().hi;
    // the joint is a C2 knot: multiplicity p - 2
    ASSERT_EQ(j.curve.knots().multiplicity(u), static_cast<std::size_t>(j.curve.degree() - 2));
    for (int k = 0; k <= 2; ++k) ASSERT_EQ(j.curve.derivative(u, k), a.derivative(u, k));
    ASSERT_EQ(j.curve(a.domain().lo + (u - a.domain().lo) * rational(1, 3)),
              a(a.domain().lo + (u - a.domain().lo) * rational(1, 3)));
  }
}

TEST(CurveEditJoin, RefusesWithAClearMessage) {
  const sk::bspline<double> a(1, {0, 0, 1, 1}, {0, 0, 1, 0}, 2);
  const sk::bspline<double> b(1, {0, 0, 1, 1}, {1.5, 0, 2, 1}, 2);
  EXPECT_THAT([&] { (void)sk::join(a, b, sk::continuity::c0, 1e-3); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("ends do not meet")));
  const sk::bspline<double> b2(1, {0, 0, 1, 1}, {1, 0, 2, 1}, 2);
  EXPECT_THAT([&] { (void)sk::join(a, b2, sk::continuity::c2, 1e-3); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("c2 needs degree >= 2")));
  const sk::bspline<double> back(1, {0, 0, 1, 1}, {1, 0, 0, 1}, 2);
  EXPECT_THAT([&] { (void)sk::join(a, back, sk::continuity::g1, 1e-3); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("points against")));
  const sk::bspline<double> b3(1, {0, 0, 1, 1}, {1, 0, 0, 2, 1, 3}, 3);  // 3-D
  EXPECT_THROW((void)sk::join(a, b3, sk::continuity::c0, 1.0), sk::invalid_input);
}

TEST(CurveEditJoin, NurbsC0KeepsBothCurves) {
  const auto arc = sk::circular_arc<double>({0, 0}, 1.0, 0, 90, sk::angle_unit::degrees);
  const auto arc2 = sk::circular_arc<double>({0, 2}, 1.0, 270, 180, sk::angle_unit::degrees);
  const auto j = sk::join(arc, arc2, sk::continuity::c0, 1e-12);
  for (int i = 0; i <= 20; ++i) {
    const double v = i / 20.0;
    EXPECT_LE(max_abs_diff(j.curve(v), arc(v)), 4 * eps);
    EXPECT_LE(max_abs_diff(j.curve(1 + v), arc2(v)), 8 * eps);
  }
  EXPECT_THAT([&] { (void)sk::join(arc, arc2, sk::continuity::c1, 1e-12); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("not supported")));
}

// ---- transform -------------------------------------------------------------------------------

TEST(CurveEditTransform, CommutesWithEvaluationExactly) {
  std::mt19937_64 g(77);
  const std::vector<std::vector<rational>> m{{2, rational(-1, 3), 7}, {rational(5, 4), 1, -2}};
  for (int trial = 0; trial < 10; ++trial) {
    const auto s = exact(make_curve(g, 2, 1 + trial % 4).s);
    const auto d = s.domain();
    const auto t = sk::transform(s, m);
    const auto tp = sk::transform(sk::to_ppoly(s), m);
    const sk::bezier<rational> z(
        std::vector<rational>(s.control_points().begin(), s.control_points().end()), 2);
    const auto tz = sk::transform(z, m);
    for (int i = 0; i <= 5; ++i) {
      const rational u = d.lo + (d.hi - d.lo) * rational(i, 5);
      const auto p = s(u);
      const std::vector<rational> want{m[0][0] * p[0] + m[0][1] * p[1] + m[0][2],
                                       m[1][0] * p[0] + m[1][1] * p[1] + m[1][2]};
      ASSERT_EQ(t(u), want);
      ASSERT_EQ(tp(u), want);
      const auto q = z(rational(i, 5));
      ASSERT_EQ(tz(rational(i, 5)),
                (std::vector<rational>{m[0][0] * q[0] + m[0][1] * q[1] + m[0][2],
                                       m[1][0] * q[0] + m[1][1] * q[1] + m[1][2]}));
    }
  }
}

TEST(CurveEditTransform, ProjectiveNurbsExactly) {
  const sk::nurbs<rational> n(2, {0, 0, 0, 1, 1, 1}, {1, 0, 1, 1, 0, 1}, {1, rational(1, 2), 1}, 2);
  const std::vector<std::vector<rational>> m{{1, 2, 0}, {0, 1, 3}, {rational(1, 4), 0, 1}};
  const auto t = sk::transform(n, m);
  for (int i = 0; i <= 8; ++i) {
    const rational u(i, 8);
    const auto p = n(u);
    const rational w = m[2][0] * p[0] + m[2][1] * p[1] + m[2][2];
    EXPECT_EQ(t(u), (std::vector<rational>{(m[0][0] * p[0] + m[0][1] * p[1] + m[0][2]) / w,
                                           (m[1][0] * p[0] + m[1][1] * p[1] + m[1][2]) / w}));
  }
  const std::vector<std::vector<rational>> bad{{1, 0, 0}, {0, 1, 0}, {-2, 0, 1}};
  EXPECT_THAT([&] { (void)sk::transform(n, bad); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("weights[0] = -1")));
  const sk::bspline<double> s(1, {0, 0, 1, 1}, {0, 0, 1, 1}, 2);
  EXPECT_THAT(
      [&] {
        (void)sk::transform(s, {{1, 0, 0}, {0, 1, 0}, {1, 0, 1}});
      },
      ThrowsMessage<sk::invalid_input>(HasSubstr("must be (0, ..., 0, 1)")));
  EXPECT_THAT(
      [&] {
        (void)sk::transform(s, {{1, 0}, {0, 1, 0}});
      },
      ThrowsMessage<sk::invalid_input>(HasSubstr("row 0 has 2 entries")));
}

TEST(CurveEditTransform, DoublesToRounding) {
  std::mt19937_64 g(8);
  std::uniform_real_distribution<double> f(-2, 2);
  double worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const auto [s, size, spread] = make_curve(g, 3);
    std::vector<std::vector<double>> m(3, std::vector<double>(4));
    for (auto& row : m)
      for (auto& x : row) x = f(g);
    m[0][3] *= size;
    const auto t = sk::transform(s, m);
    for (double u : params(s.domain(), 20)) {
      const auto p = s(u), q = t(u);
      for (std::size_t i = 0; i < 3; ++i) {
        double want = m[i][3], scale = std::fabs(m[i][3]);
        for (std::size_t j = 0; j < 3; ++j) {
          want += m[i][j] * p[j];
          scale += std::fabs(m[i][j]) * size;
        }
        worst = std::max(worst, std::fabs(q[i] - want) / scale);
      }
    }
  }
  // relative to sum |A_ij| max|P| + |t_i|: de Boor's p + 1 convex steps on either side
  EXPECT_LE(worst, 1e-15);
}

// ---- extend ----------------------------------------------------------------------------------

TEST(CurveEditExtend, ReachesThePointWithTheContinuity) {
  std::mt19937_64 g(31);
  std::uniform_real_distribution<double> f(-1, 1);
  for (int trial = 0; trial < 120; ++trial) {
    const auto [s, size, spread] = make_curve(g, 2, 1 + trial % 4);
    const std::vector<double> q{s.control_points()[0] + size * f(g), size * f(g)};
    const auto c = trial % 2 == 0 ? sk::continuity::c1 : sk::continuity::c2;
    const auto at = trial % 3 == 0 ? sk::curve_end::start : sk::curve_end::end;
    const auto e = sk::extend(s, std::span<const double>(q), c, at);
    const auto d = e.domain();
    ASSERT_EQ(e(at == sk::curve_end::end ? d.hi : d.lo), q);  // the new end point, exactly
    const double u = at == sk::curve_end::end ? s.domain().hi : s.domain().lo;
    for (int k = 0; k <= (c == sk::continuity::c2 ? 2 : 1); ++k) {
      const auto [l, r] = sides(e, u, k);
      ASSERT_LE(max_abs_diff(l, r), 1e-12 * std::max(norm(l), norm(r)) + noise(e, k, size))
          << trial << " " << k;
    }
  }
}

// ---- continuity ------------------------------------------------------------------------------

TEST(CurveEditContinuity, ReportsTheKnotMultiplicities) {
  // cubic, random points: knot 1 simple (C2), 2 double (C1), 3 triple (C0, a kink)
  const auto cp = splinekit_test_values(20, 4);
  const sk::bspline<double> s(3, {0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 4, 4, 4, 4}, cp, 2);
  const auto k = sk::continuity_at_knots(s, 1e-9);
  ASSERT_EQ(k.size(), 3U);
  EXPECT_EQ(k[0].u, 1.0);
  EXPECT_EQ(k[0].c, 2);
  EXPECT_EQ(k[0].g, 2);
  EXPECT_EQ(k[1].c, 1);
  EXPECT_EQ(k[1].g, 1);
  EXPECT_EQ(k[2].c, 0);
  EXPECT_EQ(k[2].g, 0);
  // a joint along +x on both sides with speeds 3 and 6: G1, not C1
  const sk::bspline<double> g1(3, {0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2},
                               {0, 1, 1, 2, 2, 0, 3, 0, 5, 0, 6, 3, 7, 1}, 2);
  const auto kg = sk::continuity_at_knots(g1, 1e-9);
  ASSERT_EQ(kg.size(), 1U);
  EXPECT_EQ(kg[0].c, 0);
  EXPECT_EQ(kg[0].g, 1);
}

TEST(CurveEditContinuity, SeesAGap) {
  const sk::bspline<double> s(1, {0, 0, 1, 1, 2, 2}, {0, 0, 1, 0, 1, 1, 2, 1}, 2);
  const auto k = sk::continuity_at_knots(s, 1e-9);
  ASSERT_EQ(k.size(), 1U);
  EXPECT_EQ(k[0].c, -1);
}

// ---- degree reduction ------------------------------------------------------------------------

double sampled_distance(const auto& a, const auto& b, std::size_t n) {
  double m = 0;
  for (double u : params(a.domain(), n))
    m = std::max(m, norm([&] {
                   auto p = a(u), q = b(u);
                   for (std::size_t i = 0; i < p.size(); ++i) p[i] -= q[i];
                   return p;
                 }()));
  return m;
}

TEST(CurveEditReduceDegree, RecoversAnElevatedCurve) {
  std::mt19937_64 g(12);
  for (int trial = 0; trial < 100; ++trial) {
    const auto [s, size, spread] = make_curve(g, 2, 2 + trial % 4);
    const auto r = sk::reduce_degree(s.elevate(), 1e-6 * size);
    ASSERT_EQ(r.curve.degree(), s.degree());
    // the reduction inverts the elevation up to rounding of the 1/alpha recurrences
    ASSERT_LE(r.error_bound, 1e-9 * size) << trial;
    ASSERT_LE(sampled_distance(r.curve, s, 400), r.error_bound + 64 * eps * size);
    for (const double u : s.breakpoints())  // the original continuity comes back
      ASSERT_EQ(r.curve.knots().multiplicity(u), s.knots().multiplicity(u)) << trial;
  }
}

TEST(CurveEditReduceDegree, TheBoundHoldsOnRandomCurves) {
  std::mt19937_64 g(13);
  for (int trial = 0; trial < 100; ++trial) {
    const auto [s, size, spread] = make_curve(g, 2, 2 + trial % 4);
    const auto z = sk::bezier<double>(
        std::vector<double>(s.control_points().begin(), s.control_points().end()), 2);
    const auto rz = sk::reduce_degree(z, 1e9 * size);
    ASSERT_LE(sampled_distance(z, rz.curve, 2000), rz.error_bound * (1 + 1e-12)) << trial;
    ASSERT_EQ(rz.curve(0), z(0));
    ASSERT_EQ(rz.curve(1), z(1));
    const auto rs = sk::reduce_degree(s, 1e9 * size);
    ASSERT_LE(sampled_distance(s, rs.curve, 2000), rs.error_bound * (1 + 1e-12)) << trial;
  }
}

TEST(CurveEditReduceDegree, RefusesBeyondTheTolerance) {
  const sk::bezier<double> z({0, 0, 1, 2, 2, -2, 3, 0}, 2);
  EXPECT_THAT([&] { (void)sk::reduce_degree(z, 1e-3); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("more than tolerance = 0.001")));
  const sk::bezier<double> line({0, 0, 1, 1}, 2);
  EXPECT_THAT([&] { (void)sk::reduce_degree(line, 1.0); },
              ThrowsMessage<sk::invalid_input>(HasSubstr("degree 1 cannot be reduced")));
}

}  // namespace
