// SPDX-License-Identifier: MIT
// SPLINEKIT_DISPATCH_FMA (docs/dispatch.md, "FMA"): this executable alone is compiled with it
// (tests/CMakeLists.txt: unit_isa_fma; the macro must be the same in every translation unit of
// a program). The v3 and v4 wrappers then contract multiply-adds, so their results are no
// longer the baseline's bits; this file checks that they do differ (the option works) and
// that they stay within the documented bounds of the baseline's:
// - batch evaluation of ppoly pieces (Horner, order p + 1): both results are within
//   gamma_2p * sum_j |c_j| |s|^j of the exact value of the computed s (Higham, Accuracy and
//   Stability, 5.1; with fused steps the bound only shrinks), so they differ by at most
//   2 gamma_2p ~ 4p u of that sum: tested with 4p u + 2u per term (the derivative's own
//   coefficients j c_j included);
// - uniform cubic values: four B-spline weights of magnitude <= 4, each from terms <= 6 in at
//   most 5 roundings, then a 4-term sum: tested with 64 u * sum |p_i| (the four coefficients);
// - constructions (the lane construction of a long cubic spline, the uniform cubic solver,
//   W5's interpolation): diagonally dominant tridiagonal or banded systems solved without
//   pivoting are backward stable, and the forms' values are combinations of the solution
//   with weights of O(1); tested on values at 3000 points with 1e-12 of the data's magnitude
//   (about 4500 u: the ratio of the diagonals is >= 2, so the solves' growth is small; a
//   wrong kernel errs by O(1)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <span>
#include <splinekit/batch.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/interpolate.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/uniform_cubic_spline.hpp>
#include <string>
#include <vector>

#include "random_values.hpp"

namespace {

using splinekit::isa;
using splinekit_test::random_values;

constexpr double u_round = std::numeric_limits<double>::epsilon() / 2;

struct level_guard {
  isa saved = splinekit::active_isa();
  level_guard() = default;
  level_guard(const level_guard&) = delete;
  level_guard& operator=(const level_guard&) = delete;
  ~level_guard() { (void)splinekit::set_isa(saved); }
};

class isa_fma_levels : public ::testing::TestWithParam<isa> {
 protected:
  void SetUp() override {
    if (!splinekit::isa_supported(isa::baseline) || !splinekit::isa_supported(GetParam()))
      GTEST_SKIP() << "level " << splinekit::isa_name(GetParam()) << " not available here";
  }
};
INSTANTIATE_TEST_SUITE_P(dispatch, isa_fma_levels, ::testing::Values(isa::v3, isa::v4),
                         [](const auto& p) { return std::string(isa_name(p.param)); });

// f() at the baseline and at `level`.
template <class F>
std::pair<std::vector<double>, std::vector<double>> at_both(isa level, F&& f) {
  level_guard g;
  (void)splinekit::set_isa(isa::baseline);
  auto base = f();
  (void)splinekit::set_isa(level);
  auto got = f();
  return {std::move(base), std::move(got)};
}

std::vector<double> params(std::size_t m, double lo, double hi, bool sorted, unsigned seed) {
  auto u = random_values<double>(m, seed, lo, hi);
  u[0] = lo;
  u[m - 1] = hi;
  if (sorted)
    std::sort(u.begin(), u.end());
  else
    std::shuffle(u.begin(), u.end(), std::mt19937(seed));
  return u;
}

TEST(isa_fma, TheBuildContracts) {
  // this executable is compiled with SPLINEKIT_DISPATCH_FMA; without dispatch (a native
  // build, another compiler) the option has no effect and dispatch_fma() says so
  EXPECT_EQ(splinekit::dispatch_fma(), splinekit::isa_supported(isa::baseline) &&
                                           splinekit::detail::cpu_isa() != isa::baseline);
}

TEST_P(isa_fma_levels, PpolyBatchesStayWithinHornersBound) {
  std::size_t differing = 0, total = 0;
  unsigned seed = 7;
  for (const std::size_t order : {std::size_t{3}, std::size_t{4}})
    for (const std::size_t dim : {std::size_t{1}, std::size_t{3}})
      for (const double off : {0.0, 1e6})
        for (const double sc : {1e-8, 1.0, 1e8}) {
          if (sc < off * 100 * std::numeric_limits<double>::epsilon()) continue;
          if (order == 3 && dim == 1) continue;  // not a dispatched shape
          ++seed;
          const std::size_t n = 300;
          const auto w = random_values<double>(n, seed, 0.5, 1.5);
          std::vector<double> x(n + 1, off);
          for (std::size_t i = 0; i < n; ++i) x[i + 1] = x[i] + sc * w[i];
          // coefficients of mixed sizes (cancellation: the bound is of the terms, not the value)
          auto c = random_values<double>(n * order * dim, seed + 1, -1.0, 1.0);
          for (std::size_t i = 0; i < c.size(); ++i) c[i] *= std::pow(10.0, double(i % 5) - 2);
          const splinekit::ppoly<double> p(x, c, order, dim);
          for (const bool sorted : {true, false})
            for (const int deriv : {0, 1}) {
              const auto u = params(4099, x.front(), x.back(), sorted, seed + 2);
              const auto [base, got] = at_both(GetParam(), [&] {
                std::vector<double> out(u.size() * dim);
                splinekit::eval_batch(p, std::span<const double>(u), std::span<double>(out), deriv);
                return out;
              });
              ASSERT_EQ(base.size(), got.size());
              const double pdeg = double(order - 1 - static_cast<std::size_t>(deriv));
              for (std::size_t i = 0; i < u.size(); ++i) {
                const std::size_t k = p.find_segment(u[i]);
                const double s = u[i] - x[k];
                for (std::size_t cc = 0; cc < dim; ++cc) {
                  double terms = 0;  // sum_j |c_j| |s|^j of the evaluated polynomial
                  for (std::size_t j = static_cast<std::size_t>(deriv); j < order; ++j) {
                    const double cj =
                        deriv == 0 ? p.coefficient(k, j, cc) : double(j) * p.coefficient(k, j, cc);
                    terms += std::fabs(cj) * std::pow(std::fabs(s), double(j) - deriv);
                  }
                  const double tol = (4 * pdeg + 2) * u_round * terms;
                  const double d = std::fabs(got[i * dim + cc] - base[i * dim + cc]);
                  ++total;
                  if (d != 0) ++differing;
                  ASSERT_LE(d, tol) << "order " << order << " dim " << dim << " offset " << off
                                    << " scale " << sc << (sorted ? " sorted" : " random")
                                    << " derivative " << deriv << " point " << i << " u = " << u[i];
                }
              }
            }
        }
  // the option is on: some values must round differently (else the wrappers did not fuse;
  // GCC 12: 1-2 % of these values, Clang 14: 0.9 %)
  EXPECT_GT(differing, total / 1000) << differing << " of " << total << " values differ";
}

TEST_P(isa_fma_levels, UniformCubicValuesStayWithinTheirBound) {
  std::size_t differing = 0;
  for (const double x0 : {0.0, 1e6})
    for (const double h : {1e-8, 1.0, 1e8}) {
      const std::size_t n = 20000;
      const auto y = random_values<double>(n, static_cast<unsigned>(h > 1 ? 3 : 4), -1.0, 1.0);
      const splinekit::uniform_cubic_spline<double> s(x0, h, y, 1,
                                                      splinekit::cubic_end<double>::natural(),
                                                      splinekit::cubic_end<double>::natural());
      // the coefficients (the solver) within the construction bound
      {
        const auto [base, got] = at_both(GetParam(), [&] {
          const splinekit::uniform_cubic_spline<double> t(x0, h, y, 1,
                                                          splinekit::cubic_end<double>::natural(),
                                                          splinekit::cubic_end<double>::natural());
          const auto cp = t.control_points();
          return std::vector<double>(cp.begin(), cp.end());
        });
        ASSERT_EQ(base.size(), got.size());
        for (std::size_t i = 0; i < base.size(); ++i)
          ASSERT_LE(std::fabs(got[i] - base[i]), 1e-12 * 6) << "control point " << i;
      }
      const auto cp = s.control_points();
      double cmax = 0;
      for (const double v : cp) cmax = std::max(cmax, std::fabs(v));
      const auto dom = s.domain();
      for (const bool sorted : {true, false}) {
        const auto u = params(5003, dom.lo, dom.hi, sorted, 11);
        const auto [base, got] = at_both(GetParam(), [&] {
          std::vector<double> out(u.size());
          splinekit::eval_batch(s, std::span<const double>(u), std::span<double>(out), 0);
          return out;
        });
        for (std::size_t i = 0; i < u.size(); ++i) {
          const double d = std::fabs(got[i] - base[i]);
          if (d != 0) ++differing;
          // 64 u * sum |p_i| <= 64 u * 4 max |p|
          ASSERT_LE(d, 256 * u_round * cmax) << "x0 " << x0 << " h " << h << " point " << i;
        }
      }
    }
  EXPECT_GT(differing, std::size_t{0});
}

TEST_P(isa_fma_levels, ConstructionsStayWithinTheirBound) {
  std::size_t differing = 0;
  // the lane construction (>= 4096 points) of cubic_spline, 1 and 3 columns, far from 0
  for (const std::size_t cols : {std::size_t{1}, std::size_t{3}})
    for (const double off : {0.0, 1e6}) {
      const std::size_t n = 20000;
      const auto w = random_values<double>(n, 21, 0.5, 1.5);
      std::vector<double> x(n + 1, off);
      for (std::size_t i = 0; i < n; ++i) x[i + 1] = x[i] + 0.01 * w[i];
      const auto y = random_values<double>(x.size() * cols, 22, -1.0, 1.0);
      const auto u = params(3000, x.front(), x.back(), false, 23);
      for (const auto& e :
           {splinekit::cubic_end<double>::natural(), splinekit::cubic_end<double>::not_a_knot()}) {
        const auto [base, got] = at_both(GetParam(), [&] {
          const auto p = splinekit::cubic_spline(std::span<const double>(x),
                                                 std::span<const double>(y), cols, e, e);
          std::vector<double> v(u.size() * cols), o(cols);
          for (std::size_t i = 0; i < u.size(); ++i) {
            p.eval(u[i], o);  // point evaluation: the baseline code at both levels
            std::copy(o.begin(), o.end(), v.begin() + static_cast<std::ptrdiff_t>(i * cols));
          }
          return v;
        });
        for (std::size_t i = 0; i < base.size(); ++i) {
          const double d = std::fabs(got[i] - base[i]);
          if (d != 0) ++differing;
          ASSERT_LE(d, 1e-12) << "cubic_spline cols " << cols << " offset " << off << " value "
                              << i;  // |y| <= 1
        }
      }
    }
  // W5: cubic interpolation through 3-D points (banded and tridiagonal solves, parameters)
  for (const double ps : {1.0, 1e8}) {
    auto pts = random_values<double>(3 * 2003, 31, -1.0, 1.0);
    for (auto& v : pts) v = 1e6 + ps * v;
    const auto [base, got] = at_both(GetParam(), [&] {
      const auto b = splinekit::interpolate_curve(std::span<const double>(pts), 3,
                                                  splinekit::parameterization::chord_length);
      const auto c = b.control_points();
      return std::vector<double>(c.begin(), c.end());
    });
    ASSERT_EQ(base.size(), got.size());
    for (std::size_t i = 0; i < base.size(); ++i) {
      // control points of a chord-length interpolation of points within 1e6 +- ps: within
      // 1e-11 of the points' spread, plus 64 u of the offset (the solves work on values of
      // 1e6, whose rounding the fused and unfused forms pay differently)
      const double d = std::fabs(got[i] - base[i]);
      if (d != 0) ++differing;
      ASSERT_LE(d, 1e-12 * ps * 10 + 64 * u_round * 1e6)
          << "interpolate_curve scale " << ps << " control value " << i;
    }
  }
#if !defined(__clang__)
  // GCC contracts across statements (fp-contract=fast); Clang only within one expression
  // (its default, -ffp-contract=on), and the solves are written statement by statement, so
  // under Clang they may keep every bit (docs/dispatch.md, "FMA")
  EXPECT_GT(differing, std::size_t{0});
#endif
}

}  // namespace
