// SPDX-License-Identifier: MIT
// Batch evaluation gives the plain evaluation's results: bit for bit where the algorithm is
// the same (ppoly Horner, bezier de Casteljau), within a stated bound where it is not
// (bspline/nurbs span polynomials vs de Boor). Every fast path is exercised: sorted runs,
// random order, uniform and non-uniform breakpoints (two-compare and bucket locators,
// including crowded buckets that take the bisection), every knot and its nextafter
// neighbours, clamping and extrapolation, threads, and the errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <span>
#include <splinekit/batch.hpp>
#include <splinekit/rational.hpp>
#include <vector>

#include "random_values.hpp"

namespace {

using splinekit::batch_evaluator;
using splinekit::batch_options;
using splinekit::boundary;
using ::testing::HasSubstr;

using splinekit_test::random_values;

// Parameters that hit every breakpoint, both its nextafter neighbours, the domain ends, and
// random points; returned sorted and shuffled.
template <class Real>
std::vector<Real> probe_parameters(std::span<const Real> breaks, std::size_t extra, unsigned seed) {
  std::vector<Real> u;
  const Real lo = breaks.front(), hi = breaks.back();
  for (Real b : breaks) {
    u.push_back(b);
    if (b > lo) u.push_back(std::nextafter(b, lo));
    if (b < hi) u.push_back(std::nextafter(b, hi));
  }
  const auto r = random_values<Real>(extra, seed, lo, hi);
  u.insert(u.end(), r.begin(), r.end());
  return u;
}

template <class Real>
splinekit::ppoly<Real> random_ppoly(std::vector<Real> x, std::size_t order, std::size_t dim,
                                    unsigned seed) {
  const std::size_t s = x.size() - 1;
  auto c = random_values<Real>(s * order * dim, seed, Real(-1), Real(1));
  return splinekit::ppoly<Real>(std::move(x), std::move(c), order, dim);
}

template <class Real>
std::vector<Real> uniform_breaks(std::size_t s) {
  std::vector<Real> x(s + 1);
  for (std::size_t i = 0; i <= s; ++i) x[i] = static_cast<Real>(i) * Real(0.25) - Real(3);
  return x;
}
// strongly non-uniform: a cluster of 40 breakpoints inside one bucket forces bisection
template <class Real>
std::vector<Real> clustered_breaks(std::size_t s, unsigned seed) {
  auto x = random_values<Real>(s + 1, seed, Real(0), Real(10));
  for (std::size_t i = 0; i < 40 && i < s; ++i) x[i] = Real(5) + static_cast<Real>(i) * Real(1e-4);
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
  return x;
}

template <class Real>
class batch_typed : public ::testing::Test {};
using float_types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(batch_typed, float_types);

// Reference: ppoly::eval point by point.
template <class Real>
void expect_ppoly_bitwise(const splinekit::ppoly<Real>& p, std::span<const Real> u, int m,
                          batch_options o = {}) {
  const std::size_t d = p.dim();
  std::vector<Real> got(u.size() * d), want(d);
  batch_evaluator<Real>(p, m)(u, got, o);
  for (std::size_t i = 0; i < u.size(); ++i) {
    p.eval(u[i], want, m, o.policy);
    for (std::size_t c = 0; c < d; ++c)
      ASSERT_EQ(got[i * d + c], want[c]) << "u[" << i << "] = " << u[i] << " c = " << c;
  }
}

TYPED_TEST(batch_typed, PpolyMatchesPlainBitwiseOnEveryPath) {
  using Real = TypeParam;
  for (std::size_t order : {std::size_t{1}, std::size_t{2}, std::size_t{4}, std::size_t{6}})
    for (std::size_t dim :
         {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{4}, std::size_t{5}})
      for (int layout = 0; layout < 2; ++layout) {
        const auto x = layout == 0 ? uniform_breaks<Real>(37) : clustered_breaks<Real>(300, 7);
        const auto p = random_ppoly(x, order, dim, static_cast<unsigned>(order * 10 + dim));
        auto u = probe_parameters<Real>(p.breakpoints(), 3000, 11);
        std::sort(u.begin(), u.end());
        for (int m : {0, 1, 2, 5}) expect_ppoly_bitwise<Real>(p, u, m);  // sorted runs
        std::shuffle(u.begin(), u.end(), std::mt19937(3));
        for (int m : {0, 1, 2, 5}) expect_ppoly_bitwise<Real>(p, u, m);  // random order
      }
}

// Cubic tables beyond 2^15 coefficients evaluate random parameters through the 64-byte
// segment records: the same segment and the same Horner sequence, so the same bits.
TYPED_TEST(batch_typed, LargeCubicTablesThroughRecordsMatchPlainBitwise) {
  using Real = TypeParam;
  for (std::size_t dim : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{4}})
    for (int layout = 0; layout < 2; ++layout) {
      const std::size_t s = dim == 1 ? 9000 : 4500;  // 4 * dim * s > 2^15
      const auto x = layout == 0 ? uniform_breaks<Real>(s) : clustered_breaks<Real>(s, 21);
      const auto p = random_ppoly(x, 4, dim, static_cast<unsigned>(dim + 40));
      auto u = probe_parameters<Real>(p.breakpoints(), 2000, 13);
      std::shuffle(u.begin(), u.end(), std::mt19937(5));
      expect_ppoly_bitwise<Real>(p, u, 0);
      const auto d = p.domain();
      std::vector<Real> outside{d.hi + Real(1), d.lo - Real(1), d.lo, d.hi, d.lo - Real(1e-3)};
      for (auto pol : {boundary::clamp, boundary::extrapolate})
        expect_ppoly_bitwise<Real>(p, outside, 0, {.policy = pol});
    }
}

TEST(batch, CopiesEvaluateIndependentlyOfTheOriginal) {
  const auto p = random_ppoly(clustered_breaks<double>(9000, 3), 4, 1, 4);
  auto u = random_values<double>(5000, 6, 0.5, 9.5);
  std::vector<double> want(u.size()), got(u.size());
  auto original = std::make_unique<batch_evaluator<double>>(p);
  (*original)(u, want);
  const batch_evaluator<double> copy(*original);
  batch_evaluator<double> assigned(random_ppoly(uniform_breaks<double>(3), 4, 1, 1));
  assigned = *original;
  original.reset();  // the copies must not refer to the original's tables
  copy(u, got);
  EXPECT_EQ(got, want);
  assigned(u, got);
  EXPECT_EQ(got, want);
  const batch_evaluator<double> moved(std::move(assigned));
  moved(u, got);
  EXPECT_EQ(got, want);
}

TYPED_TEST(batch_typed, UniformDetection) {
  using Real = TypeParam;
  EXPECT_TRUE(batch_evaluator<Real>(random_ppoly(uniform_breaks<Real>(50), 4, 1, 1)).uniform());
  EXPECT_FALSE(
      batch_evaluator<Real>(random_ppoly(clustered_breaks<Real>(200, 2), 4, 1, 1)).uniform());
}

TYPED_TEST(batch_typed, ClampAndExtrapolateMatchPlain) {
  using Real = TypeParam;
  const auto p = random_ppoly(clustered_breaks<Real>(100, 5), 4, 3, 9);
  const auto d = p.domain();
  std::vector<Real> u{d.lo - Real(2), d.lo, Real(1), d.hi + Real(0.5), d.hi, Real(2)};
  for (auto pol : {boundary::clamp, boundary::extrapolate})
    expect_ppoly_bitwise<Real>(p, u, 0, {.policy = pol});
  std::sort(u.begin(), u.end());
  for (auto pol : {boundary::clamp, boundary::extrapolate})
    expect_ppoly_bitwise<Real>(p, u, 1, {.policy = pol});
}

TEST(batch, ThreadsGiveTheSameBits) {
  const auto p = random_ppoly(clustered_breaks<double>(1000, 4), 4, 3, 2);
  auto u = random_values<double>(100000, 8, 0.0, 10.0);
  u.erase(std::remove_if(u.begin(), u.end(), [&](double v) { return !p.domain().contains(v); }),
          u.end());
  const batch_evaluator<double> ev(p);
  std::vector<double> one(u.size() * 3), two(u.size() * 3), four(u.size() * 3);
  ev(u, one);
  ev(u, two, {.threads = 2});
  ev(u, four, {.threads = 4});
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, four);
}

// B-spline: span polynomials vs de Boor / A2.3. Both are backward stable; the span
// polynomial's terms a_j s^j are each bounded by a small multiple of max|P| h^-k for the k-th
// derivative on spans of width h (cubic, moderate knot ratios), so their rounding errors
// are a few hundred ulps of that scale at most: bound 1e-13 * max|P| * h_min^-k in double,
// 2e-5 in float (the same count of ulps of FLT_EPSILON ~ 1.2e-7).
template <class Real>
Real bspline_bound(int k, Real hmin) {
  const Real rel = std::is_same_v<Real, float> ? Real(2e-5) : Real(1e-13);
  return rel * std::pow(hmin, -static_cast<Real>(k));
}

template <class Real>
void expect_bspline_close(const splinekit::bspline<Real>& c, std::span<const Real> u, int k,
                          Real hmin, batch_options o = {}) {
  const std::size_t d = c.dim();
  std::vector<Real> got(u.size() * d);
  batch_evaluator<Real>(c, k)(u, got, o);
  Real scale(0);
  for (Real v : c.control_points()) scale = std::max(scale, std::abs(v));
  const Real tol = bspline_bound<Real>(k, hmin) * scale;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto want = c.derivative(u[i], k, o.policy);
    for (std::size_t cc = 0; cc < d; ++cc)
      ASSERT_NEAR(got[i * d + cc], want[cc], tol) << "u = " << u[i] << " k = " << k;
  }
}

TYPED_TEST(batch_typed, BsplineMatchesDeBoorWithinBound) {
  using Real = TypeParam;
  for (int p : {1, 2, 3, 5})
    for (std::size_t dim : {std::size_t{1}, std::size_t{3}, std::size_t{4}, std::size_t{6}}) {
      const std::size_t n = 40;
      // clamped uniform knots, and non-uniform ones with a double interior knot
      std::vector<Real> t(static_cast<std::size_t>(p) + 1, Real(0));
      auto inner =
          random_values<Real>(n - static_cast<std::size_t>(p) - 2, 17, Real(0.05), Real(0.95));
      inner.push_back(Real(0.5));
      std::sort(inner.begin(), inner.end());
      t.insert(t.end(), inner.begin(), inner.end());
      t.insert(t.end(), static_cast<std::size_t>(p) + 1, Real(1));
      Real hmin(1);
      for (std::size_t i = 0; i + 1 < t.size(); ++i)
        if (t[i + 1] > t[i]) hmin = std::min(hmin, t[i + 1] - t[i]);
      const auto cp = random_values<Real>(n * dim, 23, Real(-2), Real(2));
      const splinekit::bspline<Real> nonuniform(p, t, cp, dim);
      const splinekit::bspline<Real> uniform(splinekit::knot_vector<Real>::clamped(n, p), cp, dim);
      const Real hu = Real(1) / static_cast<Real>(n - static_cast<std::size_t>(p));
      for (int k = 0; k <= std::min(p, 2); ++k) {
        const auto bu = uniform.knots().breakpoints();
        auto u = probe_parameters<Real>(bu, 500, 3);
        std::sort(u.begin(), u.end());
        expect_bspline_close<Real>(uniform, u, k, hu);
        std::shuffle(u.begin(), u.end(), std::mt19937(1));
        expect_bspline_close<Real>(uniform, u, k, hu);
        const auto bn = nonuniform.knots().breakpoints();
        auto v = probe_parameters<Real>(bn, 500, 4);
        expect_bspline_close<Real>(nonuniform, v, k, hmin);
        std::sort(v.begin(), v.end());
        expect_bspline_close<Real>(nonuniform, v, k, hmin);
      }
    }
}

TEST(batch, BsplineDerivativeAboveDegreeIsZero) {
  const splinekit::bspline<double> c(splinekit::knot_vector<double>::clamped(5, 2),
                                     std::vector<double>{0, 1, 3, 2, 5}, 1);
  std::vector<double> u{0.0, 0.3, 1.0}, out(3, 7.0);
  batch_evaluator<double>(c, 3)(u, out);
  EXPECT_THAT(out, ::testing::Each(0.0));
}

TEST(batch, NurbsMatchesPlainWithinBound) {
  const auto circle = splinekit::nurbs<double>::circle({1.0, -2.0}, 3.0);
  auto u = probe_parameters<double>(circle.knots().breakpoints(), 400, 5);
  for (int k = 0; k <= 2; ++k) {
    std::vector<double> got(u.size() * 2);
    batch_evaluator<double>(circle, k)(u, got);
    for (std::size_t i = 0; i < u.size(); ++i) {
      const auto want = circle.derivative(u[i], k);
      // quotient rule on homogeneous values each within ~1e-15 * 3 * 4^k (spans of 1/4):
      // 1e-12 leaves two decades of margin
      for (std::size_t c = 0; c < 2; ++c) ASSERT_NEAR(got[i * 2 + c], want[c], 1e-12) << u[i];
    }
  }
  // and the values lie on the circle
  std::vector<double> pts(u.size() * 2);
  splinekit::eval_batch(circle, std::span<const double>(u), std::span<double>(pts));
  for (std::size_t i = 0; i < u.size(); ++i)
    EXPECT_NEAR(std::hypot(pts[2 * i] - 1.0, pts[2 * i + 1] + 2.0), 3.0, 1e-14);
}

TYPED_TEST(batch_typed, BezierMatchesDeCasteljauBitwise) {
  using Real = TypeParam;
  for (std::size_t npts : {std::size_t{1}, std::size_t{4}, std::size_t{9}})
    for (std::size_t dim : {std::size_t{1}, std::size_t{3}, std::size_t{8}}) {
      const splinekit::bezier<Real> b(random_values<Real>(npts * dim, 31, Real(-1), Real(1)), dim);
      auto u = random_values<Real>(300, 2, Real(0), Real(1));
      u.push_back(Real(0));
      u.push_back(Real(1));
      for (int k = 0; k <= 2; ++k) {
        std::vector<Real> got(u.size() * dim);
        splinekit::eval_batch(b, std::span<const Real>(u), std::span<Real>(got), k);
        for (std::size_t i = 0; i < u.size(); ++i) {
          const auto want = b.derivative(u[i], k);
          for (std::size_t c = 0; c < dim; ++c) ASSERT_EQ(got[i * dim + c], want[c]);
        }
      }
    }
}

TEST(batch, ExactTypesFallBackToPlainEvaluation) {
  using splinekit::rational;
  const splinekit::ppoly<rational> p({rational(0), rational(1), rational(2)},
                                     {rational(1), rational(2), rational(3), rational(-1)}, 2, 1);
  const std::vector<rational> u{rational::parse("1/3"), rational(2)};
  std::vector<rational> out(2);
  splinekit::eval_batch(p, std::span<const rational>(u), std::span<rational>(out));
  EXPECT_EQ(out[0], rational::parse("5/3"));  // 1 + 2 * 1/3
  EXPECT_EQ(out[1], rational(2));             // 3 - 1 * (2 - 1)
}

TEST(batch, Errors) {
  const auto p = random_ppoly(uniform_breaks<double>(10), 4, 2, 1);  // domain [-3, -0.5]
  const batch_evaluator<double> ev(p);
  std::vector<double> out(6);
  std::vector<double> u{-1.0, 5.0, -2.0};
  try {
    ev(u, out);
    FAIL();
  } catch (const splinekit::out_of_domain& e) {
    EXPECT_THAT(e.what(), HasSubstr("u[1] = 5 is outside the domain [-3, -0.5]"));
  }
  u[1] = std::numeric_limits<double>::quiet_NaN();
  for (auto pol : {boundary::error, boundary::clamp, boundary::extrapolate}) {
    try {
      ev(u, out, {.policy = pol});
      FAIL();
    } catch (const splinekit::out_of_domain& e) {
      EXPECT_THAT(e.what(), HasSubstr("u[1] = nan is not finite"));
    }
  }
  std::vector<double> small(5);
  std::vector<double> ok{-1.0, -2.0, -3.0};
  try {
    ev(ok, small);
    FAIL();
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("out has 5 values; 3 parameters in 2 dimensions need 6"));
  }
  EXPECT_THROW(batch_evaluator<double>(p, -1), splinekit::invalid_input);
  // an error thrown on a worker thread reaches the caller
  std::vector<double> big(100000, -1.0), bigout(200000);
  big[77777] = 1.0;
  try {
    ev(big, bigout, {.threads = 2});
    FAIL();
  } catch (const splinekit::out_of_domain& e) {
    EXPECT_THAT(e.what(), HasSubstr("u[77777] = 1"));
  }
  EXPECT_NO_THROW(ev(std::span<const double>(), std::span<double>()));
}

}  // namespace
