// SPDX-License-Identifier: MIT
// The lane construction of long cubic splines (detail/cubic_lanes.hpp, detail::cubic_lanes):
// Thomas' chains split across 8 lanes, each started early from a guess and verified bit for
// bit, against the serial sweep (the same function with the lanes switched off, itself
// compared with the plain assembly in cubic_stream_test.cpp; in FMA builds, where the two
// may be contracted differently, against another lane configuration). Knobs shrink the
// warmups and blocks (detail::cubic_lane_tuning, a parameter of detail::cubic_spline_impl,
// which cubic_spline calls with the defaults) so that every recomputation path runs: a lane's
// forward chain, a lane's back substitution, a whole block at the end, and chains of such repairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/error.hpp>
#include <string>
#include <vector>

#include "cubic_test_data.hpp"

namespace {

using splinekit::cubic_end;
namespace detail = splinekit::detail;

detail::cubic_lane_tuning serial() {
  detail::cubic_lane_tuning t;
  t.min_points = std::numeric_limits<std::size_t>::max();
  return t;
}
detail::cubic_lane_tuning tuned(std::size_t rows, std::size_t warm, std::size_t back) {
  detail::cubic_lane_tuning t;
  t.lane_rows = rows;
  t.warmup = warm;
  t.back_warmup = back;
  t.min_points = 0;
  return t;
}
// t with every coefficient array written by streaming stores through the pending buffer
// (by default only arrays of 4 MiB and more are).
detail::cubic_lane_tuning streamed(detail::cubic_lane_tuning t) {
  t.stream_bytes = 0;
  return t;
}

using cubic_test::data;
using cubic_test::ends;
using cubic_test::make_data;

// True when the build contracts multiply-adds (FMA): the serial sweep and the lanes are then
// different code that the compiler may contract differently, so that their last bits may
// differ; every lane configuration still agrees with every other, bit for bit.
#ifdef __FP_FAST_FMA
constexpr bool fused = true;
#else
constexpr bool fused = false;
#endif
// Whether cubic_spline takes the lanes for `points` points and `cols` columns under t.
bool uses_lanes(std::size_t points, std::size_t cols, const detail::cubic_lane_tuning& t) {
#ifdef SPLINEKIT_CUBIC_LANES
  const std::size_t k = (std::max<std::size_t>(t.lane_rows, 1) + 7) / 8 * 8;
  const bool want = points >= t.min_points && points - 1 > 1 + std::min(t.back_warmup, k) + 8 * k;
  EXPECT_EQ(detail::cubic_lanes_apply(t, points), want);
  return cols >= 1 && cols <= 3 && want;
#else
  (void)points;
  (void)cols;
  (void)t;
  return false;
#endif
}
// What a build under t must equal bit for bit: the serial sweep, or (FMA builds, when t takes
// the lanes) another lane configuration (forward chains converged, back substitution not:
// lanes and blocks recomputed).
detail::cubic_lane_tuning reference(std::size_t points, std::size_t cols,
                                    const detail::cubic_lane_tuning& t) {
  if (fused && uses_lanes(points, cols, t)) return tuned(8, 64, 8);
  return serial();
}

template <class Real>
void expect_same(const splinekit::ppoly<Real>& got, const splinekit::ppoly<Real>& want,
                 const std::string& what) {
  const auto g = got.coefficients();
  const auto w = want.coefficients();
  ASSERT_EQ(g.size(), w.size()) << what;
  for (std::size_t i = 0; i < w.size(); ++i)
    ASSERT_EQ(g[i], w[i]) << what << ": coefficient " << i << " (segment " << i / 4 / got.dim()
                          << ")";
  ASSERT_EQ(std::vector<Real>(got.breakpoints().begin(), got.breakpoints().end()),
            std::vector<Real>(want.breakpoints().begin(), want.breakpoints().end()))
      << what;
}

template <class Real>
splinekit::ppoly<Real> build(const data<Real>& d, std::size_t cols, const cubic_end<Real>& lo,
                             const cubic_end<Real>& hi, const detail::cubic_lane_tuning& t) {
  return detail::cubic_spline_impl(std::span<const Real>(d.x), detail::uninit_vector<Real>{},
                                   std::span<const Real>(d.y), cols, lo, hi, t);
}
// cubic_spline(x, y, 2, nat, nat) under t.
splinekit::ppoly<double> build2(const data<double>& d, const detail::cubic_lane_tuning& t) {
  const auto nat = cubic_end<double>::natural();
  return build(d, 2, nat, nat, t);
}

TEST(CubicLanes, DefaultKnobsBitIdenticalToSerialSweep) {
  for (std::size_t cols : {1U, 2U, 3U, 4U})
    for (std::size_t points : {4096U, 4200U, 9000U, 40000U, 100001U}) {
      const auto d = make_data<double>(points, cols, 31 * points + cols);
      const auto all = ends(cols);
      for (const auto& lo : all)
        for (const auto& hi : all) {
          if (points > 50000 && (lo.kind != hi.kind || &lo != &all[1])) continue;  // natural
          const detail::cubic_lane_tuning t{};
          const auto want = build(d, cols, lo, hi, reference(points, cols, t));
          const std::string what = "cols " + std::to_string(cols) + " points " +
                                   std::to_string(points) + " ends " +
                                   std::to_string(static_cast<int>(lo.kind)) + "/" +
                                   std::to_string(static_cast<int>(hi.kind));
          expect_same(build(d, cols, lo, hi, t), want, what);
          expect_same(build(d, cols, lo, hi, streamed(t)), want, what + " streamed");
        }
    }
}

TEST(CubicLanes, ForcedRecomputationsStayBitIdentical) {
  // Warmups of 0 or 1 row never converge: every lane is recomputed, forward and back, and
  // every block is repaired at the end (each repair changing the value the block before it
  // is checked against). Small lanes give many blocks; odd sizes round up to 8 rows.
  const detail::cubic_lane_tuning cases[] = {tuned(8, 0, 0),  tuned(8, 1, 1),  tuned(5, 0, 3),
                                             tuned(16, 2, 0), tuned(16, 0, 9), tuned(32, 48, 0),
                                             tuned(32, 0, 48)};
  for (std::size_t cols : {1U, 2U, 3U})
    for (std::size_t points : {300U, 1001U, 5000U}) {
      const auto d = make_data<double>(points, cols, 7 * points + cols);
      const auto all = ends(cols);
      for (const auto& lo : all)
        for (const auto& hi : {all[0], all[1], all[4]}) {
          const auto want = build(d, cols, lo, hi, reference(points, cols, cases[0]));
          for (const auto& t0 : cases)
            for (const auto& t : {t0, streamed(t0)})
              expect_same(build(d, cols, lo, hi, t), want,
                          "cols " + std::to_string(cols) + " points " + std::to_string(points) +
                              " rows " + std::to_string(t.lane_rows) + " warmup " +
                              std::to_string(t.warmup) + "/" + std::to_string(t.back_warmup) +
                              (t.stream_bytes == 0 ? " streamed" : ""));
        }
    }
}

TEST(CubicLanes, WildStepsAndFloat) {
  // Steps over 12 binades (slower contraction, more recomputations), and float.
  for (std::size_t cols : {1U, 3U}) {
    const auto d = make_data<double>(60000, cols, 99 + cols, true);
    const auto nat = cubic_end<double>::natural();
    const auto want = build(d, cols, nat, nat, reference(60000, cols, tuned(8, 4, 4)));
    expect_same(build(d, cols, nat, nat, detail::cubic_lane_tuning{}), want, "wild");
    expect_same(build(d, cols, nat, nat, tuned(8, 4, 4)), want, "wild, short warmups");
    expect_same(build(d, cols, nat, nat, streamed(detail::cubic_lane_tuning{})), want,
                "wild, streamed");
    const auto f = make_data<float>(30000, cols, 5 + cols);
    const auto fn = cubic_end<float>::natural();
    const auto fw = build(f, cols, fn, fn, reference(30000, cols, tuned(8, 0, 0)));
    expect_same(build(f, cols, fn, fn, detail::cubic_lane_tuning{}), fw, "float");
    expect_same(build(f, cols, fn, fn, tuned(8, 0, 0)), fw, "float, no warmups");
    expect_same(build(f, cols, fn, fn, streamed(tuned(8, 0, 0))), fw, "float, streamed");
  }
}

TEST(CubicLanes, CurvesMoveTheirParameters) {
  // cubic_spline_curve hands its parameter vector over (no breakpoint copy).
  const auto d = make_data<double>(20000, 3, 11);
  const auto nat = cubic_end<double>::natural();
  for (const auto& t : {detail::cubic_lane_tuning{}, tuned(8, 0, 0)}) {
    const auto curve = [&](const detail::cubic_lane_tuning& k) {
      return detail::cubic_spline_curve_impl(std::span<const double>(d.y), 3,
                                             splinekit::parameterization::centripetal, nat, nat, k);
    };
    expect_same(curve(t), curve(reference(20000, 3, t)), "curve");
  }
}

// The error (type and message) of f, or "" when it returns.
template <class F>
std::string error_of(F&& f) {
  try {
    (void)f();
  } catch (const splinekit::invalid_input& e) {
    return std::string("invalid_input: ") + e.what();
  } catch (const splinekit::numerical_error& e) {
    return std::string("numerical_error: ") + e.what();
  }
  return "";
}

TEST(CubicLanes, ErrorsAreTheSerialSweepsErrors) {
  const auto base = make_data<double>(20000, 2, 3);
  const auto nat = cubic_end<double>::natural();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<data<double>> bad;
  for (std::size_t at : {1U, 4097U, 9000U, 19990U, 19999U}) {
    auto d = base;
    d.y[2 * at + 1] = nan;  // a NaN ordinate
    bad.push_back(d);
    d = base;
    d.y[2 * at] = inf;
    bad.push_back(d);
    d = base;
    d.x[at] = d.x[at - 1];  // x not increasing
    bad.push_back(d);
    d = base;
    d.x[at] = nan;
    bad.push_back(d);
  }
  {
    // Steps that overflow: finite, increasing x whose pivot is infinite (numerical_error).
    auto d = base;
    for (std::size_t i = 0; i < d.x.size(); ++i)
      d.x[i] = -1.7e308 + static_cast<double>(i) * (1.7e308 / 10000.0);
    d.x[10000] = 1.0e308;
    d.x[10001] = 1.5e308;
    for (std::size_t i = 10002; i < d.x.size(); ++i) d.x[i] = std::nextafter(d.x[i - 1], inf);
    bad.push_back(d);
  }
  for (std::size_t b = 0; b < bad.size(); ++b)
    for (const auto& t : {detail::cubic_lane_tuning{}, tuned(8, 0, 0)}) {
      const auto& d = bad[b];
      const std::string want = error_of([&] { return build2(d, serial()); });
      ASSERT_NE(want, "") << "case " << b;
      EXPECT_EQ(error_of([&] { return build2(d, t); }), want) << "case " << b;
      if (t.lane_rows == detail::cubic_lane_tuning{}.lane_rows) {  // the public entry: defaults
        EXPECT_EQ(error_of([&] { return splinekit::cubic_spline(d.x, d.y, 2, nat, nat); }), want)
            << "case " << b;
      }
    }
}

// Segments the lanes' Hermite step (products with 1 / h) cannot give send the construction
// to the serial sweep, for every column count and wherever they are (the first segment, a
// block's pieces, a piece's last lanes, the tail): a subnormal chord slope, a span wider
// than 2^53, spans whose coefficients overflow. The result (or error) is the serial one.
TEST(CubicLanes, HermiteChecksSendTheSerialSweep) {
  for (std::size_t cols : {1U, 2U, 3U}) {
    const std::size_t points = 20000;
    const auto base = make_data<double>(points, cols, 17 + cols);
    const auto nat = cubic_end<double>::natural();
    std::vector<std::pair<std::string, data<double>>> cases;
    for (std::size_t at : {0U, 5U, 4098U, 4103U, 9001U, 19990U, 19997U}) {
      auto d = base;
      for (std::size_t c = 0; c < cols; ++c) {
        d.y[at * cols + c] = 0.0;
        d.y[(at + 1) * cols + c] = 3e-310;  // chord slope ~ 5e-310: subnormal
      }
      cases.emplace_back("subnormal slope at " + std::to_string(at), d);
      d = base;
      for (std::size_t i = at + 1; i < points; ++i) d.x[i] += 1e17;  // h > 2^53
      cases.emplace_back("wide span at " + std::to_string(at), d);
    }
    {
      auto d = base;  // every span 1e-300: a_3 ~ dy / h^3 overflows
      for (std::size_t i = 0; i < points; ++i) d.x[i] = static_cast<double>(i) * 1e-300;
      cases.emplace_back("overflowing coefficients", d);
    }
    const auto t = detail::cubic_lane_tuning{};
    ASSERT_TRUE(uses_lanes(points, cols, t) || cols > 3);
    for (const auto& wc : cases) {
      const std::string& what = wc.first;
      const data<double>& d = wc.second;  // (Clang 14: no lambda capture of a structured binding)
      const auto lanes = [&] { return build(d, cols, nat, nat, t); };
      const auto ref = [&] { return build(d, cols, nat, nat, reference(points, cols, t)); };
      const std::string want = error_of(ref);
      EXPECT_EQ(error_of(lanes), want) << what << ", " << cols << " columns";
      if (want.empty())
        expect_same(lanes(), ref(), what + ", " + std::to_string(cols) + " columns");
    }
  }
}

}  // namespace
