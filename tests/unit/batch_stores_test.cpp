// SPDX-License-Identifier: MIT
// How a batch writes its results must not change them: streaming (non-temporal) stores,
// plain stores and the automatic choice give the same bits on every path (sorted runs of
// every length, short-run walks, random blocks, record tables), for outputs at any
// alignment and lengths that are not multiples of the vector width, in float and double,
// on one thread and several. eval_grid gives operator()'s bits at the grid's parameters.
// The block check that decides "sorted" is exercised at its edges (NaN inside a sorted run,
// infinities, values just outside the domain at either end of a block).
//
// This file is also compiled with -march=native (target unit_batch_stores_native), so that
// the AVX-512 kernels are tested on machines that have them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <span>
#include <splinekit/batch.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>
#include <vector>

#include "random_values.hpp"

namespace {

using splinekit::batch_evaluator;
using splinekit::batch_stores;
using splinekit::boundary;
using ::testing::HasSubstr;

using splinekit_test::random_values;

template <class Real>
splinekit::ppoly<Real> random_ppoly(std::size_t segments, std::size_t order, std::size_t dim,
                                    bool uniform, unsigned seed) {
  std::vector<Real> x(segments + 1);
  if (uniform) {
    for (std::size_t i = 0; i <= segments; ++i) x[i] = static_cast<Real>(i) * Real(0.5);
  } else {
    x = random_values<Real>(segments + 1, seed, Real(0), Real(segments) * Real(0.5));
    std::sort(x.begin(), x.end());
    x.erase(std::unique(x.begin(), x.end()), x.end());
  }
  const std::size_t s = x.size() - 1;
  auto c = random_values<Real>(s * order * dim, seed + 1, Real(-1), Real(1));
  return splinekit::ppoly<Real>(std::move(x), std::move(c), order, dim);
}

// Evaluates u with every store mode into outputs at offsets 0..7 values from a 64-byte
// boundary and compares with the plain point-by-point ppoly::eval.
template <class Real>
void expect_same_bits(const splinekit::ppoly<Real>& p, const std::vector<Real>& u,
                      unsigned threads = 1, boundary policy = boundary::error) {
  const std::size_t d = p.dim();
  const batch_evaluator<Real> ev(p);
  std::vector<Real> want(u.size() * d), tmp(d);
  for (std::size_t i = 0; i < u.size(); ++i) {
    p.eval(u[i], tmp, 0, policy);
    std::copy(tmp.begin(), tmp.end(), want.begin() + static_cast<std::ptrdiff_t>(i * d));
  }
  for (auto st : {batch_stores::cached, batch_stores::streaming, batch_stores::automatic})
    for (std::size_t off = 0; off < 8; off += (st == batch_stores::streaming ? 1 : 7)) {
      std::vector<Real> buf(u.size() * d + 16 + 64 / sizeof(Real));
      // first value `off` values past a 64-byte boundary inside buf
      const auto addr = reinterpret_cast<std::uintptr_t>(buf.data());
      const std::size_t lead = (64 - addr % 64) % 64 / sizeof(Real);
      std::span<Real> out(buf.data() + lead + off, u.size() * d);
      ev(u, out, {.policy = policy, .threads = threads, .stores = st});
      for (std::size_t i = 0; i < want.size(); ++i)
        ASSERT_EQ(out[i], want[i]) << "store mode " << static_cast<int>(st) << " offset " << off
                                   << " value " << i << " (u = " << u[i / d] << ")";
    }
}

template <class Real>
class stores_typed : public ::testing::Test {};
using float_types = ::testing::Types<float, double>;
TYPED_TEST_SUITE(stores_typed, float_types);

TYPED_TEST(stores_typed, EveryPathGivesTheSameBitsWhateverTheStores) {
  using Real = TypeParam;
  for (std::size_t dim :
       {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{4}, std::size_t{5}})
    for (std::size_t order : {std::size_t{2}, std::size_t{3}, std::size_t{4}})
      for (bool uniform : {true, false}) {
        const unsigned seed = static_cast<unsigned>(dim * 10 + order + (uniform ? 100 : 0));
        // few segments: long sorted runs (the 3-D direct kernel, heads and tails of every
        // run); 500: a few points per segment (the 1-D 8-point walk, its groups that span
        // more than 4 segments, the last segment); many: short runs and record tables
        for (std::size_t segments : {std::size_t{7}, std::size_t{500}, std::size_t{1500},
                                     std::size_t{3000}, std::size_t{9000}}) {
          const auto p = random_ppoly<Real>(segments, order, dim, uniform, seed);
          const auto dom = p.domain();
          for (std::size_t m : {std::size_t{1}, std::size_t{13}, std::size_t{2048 + 37},
                                std::size_t{3 * 2048 + 5}}) {
            auto u = random_values<Real>(m, seed + 7, dom.lo, dom.hi);
            u[0] = dom.lo;
            if (m > 1) u[m - 1] = dom.hi;
            std::sort(u.begin(), u.end());
            expect_same_bits(p, u);
            std::shuffle(u.begin(), u.end(), std::mt19937(seed));
            expect_same_bits(p, u);
          }
        }
      }
}

TEST(stores, ThreadsAndPoliciesGiveTheSameBits) {
  const auto p = random_ppoly<double>(50, 4, 3, true, 3);
  const auto dom = p.domain();
  auto u = random_values<double>(70000, 9, dom.lo - 1.0, dom.hi + 1.0);
  std::sort(u.begin(), u.end());
  for (auto pol : {boundary::clamp, boundary::extrapolate}) {
    expect_same_bits(p, u, 1, pol);
    expect_same_bits(p, u, 3, pol);
  }
}

// The automatic choice streams from batch_stream_bytes on: the W1 shape (3-D cubic, 10^6
// sorted parameters, 24 MB) takes the streaming path and must give the cached path's bits.
TEST(stores, LargeBatchAutomaticMatchesCached) {
  std::vector<double> knots{0, 0, 0, 0};
  const std::size_t n = 1000;
  for (std::size_t j = 1; j < n - 3; ++j) knots.push_back(double(j) / double(n - 3));
  knots.insert(knots.end(), {1, 1, 1, 1});
  const auto cp = random_values<double>(3 * n, 5, -1.0, 1.0);
  const splinekit::bspline<double> c(3, knots, cp, 3);
  const batch_evaluator<double> ev(c);
  const std::size_t m = 1000000;
  ASSERT_GE(m * 3 * sizeof(double), splinekit::batch_stream_bytes);
  std::vector<double> u(m);
  for (std::size_t i = 0; i < m; ++i) u[i] = double(i) / double(m - 1);
  std::vector<double> a(3 * m), b(3 * m), g(3 * m);
  ev(u, a, {.stores = batch_stores::cached});
  ev(u, b);  // automatic: streaming
  EXPECT_EQ(a, b);
  ev.eval_grid({0.0, 1.0}, m, g);
  EXPECT_EQ(a, g);
  std::vector<double> two(3 * m);
  ev(u, two, {.threads = 2});
  EXPECT_EQ(a, two);
}

// A sorted-looking block is trusted only when it is non-decreasing and NaN-free: a NaN
// between equal neighbours, an infinity at an end, and values a hair outside the domain at
// the first or last position of a block are all caught, at the right index.
TEST(stores, BlockCheckEdges) {
  const auto p = random_ppoly<double>(10, 4, 3, true, 1);  // domain [0, 5]
  const batch_evaluator<double> ev(p);
  std::vector<double> u(5000, 2.0), out(3 * 5000);
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = 5.0 * double(i) / double(u.size() - 1);
  auto expect_error = [&](std::vector<double> v, const char* what) {
    for (auto st : {batch_stores::cached, batch_stores::streaming}) try {
        ev(v, out, {.stores = st});
        ADD_FAILURE() << "no error for " << what;
      } catch (const splinekit::out_of_domain& e) {
        EXPECT_THAT(e.what(), HasSubstr(what));
      }
  };
  auto v = u;
  v[3000] = std::numeric_limits<double>::quiet_NaN();
  expect_error(v, "u[3000] = nan is not finite");
  v = u;
  v[4999] = std::numeric_limits<double>::infinity();
  expect_error(v, "u[4999] = inf is not finite");
  v = u;
  v[0] = -std::numeric_limits<double>::infinity();
  expect_error(v, "u[0] = -inf is not finite");
  v = u;
  v[2048] = std::nextafter(0.0, -1.0);  // first value of the second block, below the domain
  for (std::size_t i = 0; i < 2048; ++i) v[i] = -1.0;
  expect_error(v, "u[0] = -1 is outside the domain [0, 5]");
  v = u;
  v[4095] = std::nextafter(5.0, 6.0);  // last value of the second block, above the domain
  for (std::size_t i = 4096; i < v.size(); ++i) v[i] = 6.0;
  expect_error(v, "u[4095] = 5.000000000000001 is outside the domain [0, 5]");
  // a NaN as the very first value, alone or in a block
  expect_error({std::numeric_limits<double>::quiet_NaN()}, "u[0] = nan is not finite");
  expect_error({std::numeric_limits<double>::quiet_NaN(), 1.0}, "u[0] = nan is not finite");
  // sorted with repeats: fine
  std::vector<double> rep(3000, 2.5), got(9000), want(3);
  ev(rep, got);
  p.eval(2.5, want);
  for (std::size_t i = 0; i < rep.size(); ++i) ASSERT_EQ(got[3 * i + 1], want[1]);
}

template <class Real>
std::vector<Real> grid_parameters(Real lo, Real hi, std::size_t m) {
  std::vector<Real> u(m);
  for (std::size_t i = 0; i < m; ++i)
    u[i] = lo + (hi - lo) * (static_cast<Real>(i) / static_cast<Real>(m - 1));
  if (m > 0) u[m - 1] = hi;
  return u;
}

TYPED_TEST(stores_typed, GridMatchesOperatorAtTheSameParameters) {
  using Real = TypeParam;
  for (std::size_t dim : {std::size_t{1}, std::size_t{3}, std::size_t{6}}) {
    const auto p = random_ppoly<Real>(40, 4, dim, false, static_cast<unsigned>(dim));
    const batch_evaluator<Real> ev(p, 1);
    const auto dom = p.domain();
    const Real mid = (dom.lo + dom.hi) / 2;
    for (std::size_t m : {std::size_t{2}, std::size_t{5}, std::size_t{2048}, std::size_t{4099}})
      for (auto r :
           {splinekit::interval<Real>{dom.lo, dom.hi}, splinekit::interval<Real>{mid, dom.hi},
            splinekit::interval<Real>{dom.lo, mid}})
        for (unsigned threads : {1u, 2u}) {
          const auto u = grid_parameters(r.lo, r.hi, m);
          std::vector<Real> want(m * dim), got(m * dim);
          ev(u, want);
          ev.eval_grid(r, m, got, {.threads = threads});
          ASSERT_EQ(got, want) << "m = " << m << " range [" << r.lo << ", " << r.hi << "]";
        }
    // m = 1: the range's low end (a point range is allowed)
    std::vector<Real> one(dim), want(dim);
    ev.eval_grid({mid, mid}, 1, one);
    ev(std::vector<Real>{mid}, want);
    EXPECT_EQ(one, want);
    ev.eval_grid({mid, dom.hi}, 1, one);
    EXPECT_EQ(one, want) << "m = 1 evaluates at lo, not hi";
    std::vector<Real> none;
    EXPECT_NO_THROW(ev.eval_grid({dom.lo, dom.hi}, 0, none));
  }
}

TEST(stores, GridOnCurvesAndPolicies) {
  // a NURBS circle quarter (rational path) and a B-spline of degree 12 (de Boor fallback)
  const splinekit::nurbs<double> arc(2, {0, 0, 0, 1, 1, 1}, {1, 0, 1, 1, 0, 1},
                                     {1, std::sqrt(0.5), 1}, 2);
  const batch_evaluator<double> ea(arc);
  const auto u = grid_parameters(0.0, 1.0, 3001);
  std::vector<double> want(2 * 3001), got(2 * 3001);
  ea(u, want);
  ea.eval_grid({0.0, 1.0}, 3001, got);
  EXPECT_EQ(got, want);

  std::vector<double> knots(13, 0.0), cps(26);
  knots.resize(26, 1.0);
  for (std::size_t i = 0; i < cps.size(); ++i) cps[i] = std::sin(double(i));
  const splinekit::bspline<double> high(12, knots, cps, 2);
  const batch_evaluator<double> eh(high);
  ASSERT_GT(eh.fallback_segments(), 0u);
  eh(u, want);
  eh.eval_grid({0.0, 1.0}, 3001, got);
  EXPECT_EQ(got, want);

  // clamp and extrapolate accept a range beyond the domain, as operator() does
  const auto p = random_ppoly<double>(10, 4, 2, true, 4);  // domain [0, 5]
  const batch_evaluator<double> ev(p);
  const auto wide = grid_parameters(-1.0, 6.0, 777);
  std::vector<double> w(2 * 777), g(2 * 777);
  for (auto pol : {boundary::clamp, boundary::extrapolate}) {
    ev(wide, w, {.policy = pol});
    ev.eval_grid({-1.0, 6.0}, 777, g, {.policy = pol});
    EXPECT_EQ(g, w);
  }
}

// Above max_taylor_degree every span is evaluated by the curve itself, and the all-zero
// table is no longer evaluated first: the same values as the curve, the same checks.
TEST(stores, HighDegreeCurvesAreEvaluatedByTheCurveWithTheSameChecks) {
  std::vector<double> knots(13, 0.0), cps(40);
  for (int j = 1; j <= 27; ++j) knots.push_back(double(j) / 28.0);
  knots.resize(knots.size() + 13, 1.0);
  for (std::size_t i = 0; i < cps.size(); ++i) cps[i] = std::cos(3.0 * double(i));
  const splinekit::bspline<double> c(12, knots, cps, 1);
  const batch_evaluator<double> ev(c), d1(c, 1);
  ASSERT_EQ(ev.fallback_segments(), ev.segments());
  auto u = random_values<double>(5000, 3, 0.0, 1.0);
  u[0] = 0.0;
  u[1] = 1.0;
  std::vector<double> got(u.size()), want(1), dgot(u.size());
  ev(u, got, {.threads = 2});
  d1(u, dgot);
  for (std::size_t i = 0; i < u.size(); ++i) {
    c.eval(u[i], want);
    ASSERT_EQ(got[i], want[0]) << "u = " << u[i];
    ASSERT_EQ(dgot[i], c.derivative(u[i], 1)[0]) << "u = " << u[i];
  }
  // clamp evaluates at the nearest end; errors name the index
  std::vector<double> outside{-0.5, 0.25, 1.5}, o3(3);
  ev(outside, o3, {.policy = boundary::clamp});
  EXPECT_EQ(o3[0], c(0.0)[0]);
  EXPECT_EQ(o3[2], c(1.0)[0]);
  try {
    ev(outside, o3);
    ADD_FAILURE() << "no error";
  } catch (const splinekit::out_of_domain& e) {
    EXPECT_THAT(e.what(), HasSubstr("u[0] = -0.5 is outside the domain [0, 1]"));
  }
  outside[1] = std::numeric_limits<double>::quiet_NaN();
  try {
    ev(outside, o3, {.policy = boundary::extrapolate});
    ADD_FAILURE() << "no error";
  } catch (const splinekit::out_of_domain& e) {
    EXPECT_THAT(e.what(), HasSubstr("u[1] = nan is not finite"));
  }
}

TEST(stores, GridErrors) {
  const auto p = random_ppoly<double>(10, 4, 2, true, 1);  // domain [0, 5]
  const batch_evaluator<double> ev(p);
  std::vector<double> out(20);
  auto expect = [&](auto f, const char* what) {
    try {
      f();
      ADD_FAILURE() << "no error, expected: " << what;
    } catch (const std::exception& e) {
      EXPECT_THAT(e.what(), HasSubstr(what));
    }
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expect(
      [&] {
        ev.eval_grid({0.0, 6.0}, 10, out);
      },
      "eval_grid: the range [0, 6] is outside the domain [0, 5]");
  expect(
      [&] {
        ev.eval_grid({nan, 1.0}, 10, out);
      },
      "eval_grid: the range [nan, 1] must be finite, with lo <= hi and hi - lo finite");
  expect(
      [&] {
        ev.eval_grid({0.0, inf}, 10, out, {.policy = boundary::clamp});
      },
      "the range [0, inf] must be finite");
  expect([&] { ev.eval_grid({2.0, 1.0}, 10, out); }, "the range [2, 1] must be finite");
  const double big = std::numeric_limits<double>::max();
  expect(
      [&] {
        ev.eval_grid({-big, big}, 10, out, {.policy = boundary::clamp});
      },
      "hi - lo finite");
  expect(
      [&] {
        ev.eval_grid({0.0, 5.0}, 11, out);
      },
      "out has 20 values; 11 parameters in 2 dimensions need 22");
  EXPECT_THROW(ev.eval_grid({0.0, 6.0}, 10, out), splinekit::out_of_domain);
}

}  // namespace
