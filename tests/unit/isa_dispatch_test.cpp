// SPDX-License-Identifier: MIT
// Every instruction-set level the build and the CPU have (isa.hpp: baseline, v3 = AVX2 + FMA,
// v4 = AVX-512) gives the baseline's bits: batch evaluation of every form that goes through
// the dispatched kernels (ppoly of orders 2-6 in 1-5 dimensions, which Hermite, Catmull-Rom
// and the cubic splines evaluate through; B-splines, NURBS; uniform cubic values and
// derivatives), sorted and random parameters, far from the origin
// and badly scaled; a centripetal Catmull-Rom curve (W4: eval_grid, sorted and random);
// the lane construction of long cubic splines (every end condition, 1 and
// 3 columns, float and double) and the uniform cubic solver; PCHIP, Akima and makima (and
// K8's underflow error: the same message); B-spline interpolation of degrees 1-7 (the banded
// LU), W5's cubic solvers and parameters, periodic cubic splines (the cyclic tridiagonal
// solve). Tolerance: none, the dispatched
// kernels do not contract multiply-adds, so each level must round as the baseline does. A
// level the CPU lacks is skipped (GTEST_SKIP), as is everything in a build whose flags fix
// the level (-march=native: no dispatch, isa_supported(baseline) is false).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <random>
#include <span>
#include <splinekit/batch.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/catmull_rom.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/error.hpp>
#include <splinekit/interpolate.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/monotone.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/uniform_cubic_spline.hpp>
#include <string>
#include <vector>

#include "random_values.hpp"

namespace {

using splinekit::isa;
using splinekit_test::random_values;

// Restores the level active before the test.
struct level_guard {
  isa saved = splinekit::active_isa();
  level_guard() = default;
  level_guard(const level_guard&) = delete;
  level_guard& operator=(const level_guard&) = delete;
  ~level_guard() { (void)splinekit::set_isa(saved); }
};

template <class Real>
bool same_bits(const std::vector<Real>& a, const std::vector<Real>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Real)) == 0;
}
template <class Real>
std::size_t first_difference(const std::vector<Real>& a, const std::vector<Real>& b) {
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && std::memcmp(&a[i], &b[i], sizeof(Real)) == 0) ++i;
  return i;
}

// f() at `level` must give f() at the baseline, bit for bit.
template <class F>
void expect_level_matches_baseline(isa level, F&& f, const std::string& what) {
  if (!splinekit::isa_supported(isa::baseline) || !splinekit::isa_supported(level))
    GTEST_SKIP() << "level " << splinekit::isa_name(level) << " not available here";
  level_guard g;
  (void)splinekit::set_isa(isa::baseline);
  const auto want = f();
  (void)splinekit::set_isa(level);
  ASSERT_EQ(splinekit::active_isa(), level);
  const auto got = f();
  ASSERT_EQ(got.size(), want.size()) << what;
  const std::size_t i = first_difference(got, want);
  EXPECT_TRUE(same_bits(got, want))
      << what << ": level " << splinekit::isa_name(level) << " differs first at value " << i << ": "
      << got[i] << " vs baseline " << want[i];
}

// Parameters in [lo, hi]: both ends, sorted or shuffled.
template <class Real>
std::vector<Real> params(std::size_t m, Real lo, Real hi, bool sorted, unsigned seed) {
  auto u = random_values<Real>(m, seed, lo, hi);
  u[0] = lo;
  u[m - 1] = hi;
  if (sorted)
    std::sort(u.begin(), u.end());
  else
    std::shuffle(u.begin(), u.end(), std::mt19937(seed));
  return u;
}

// Breakpoints from `offset`, spans scale * [0.5, 1.5): uniform when `uniform`.
template <class Real>
std::vector<Real> breakpoints(std::size_t n, Real offset, Real scale, bool uniform, unsigned seed) {
  const auto w = random_values<Real>(n, seed, Real(0.5), Real(1.5));
  std::vector<Real> x(n + 1);
  x[0] = offset;
  for (std::size_t i = 0; i < n; ++i) x[i + 1] = x[i] + scale * (uniform ? Real(1) : w[i]);
  return x;
}

class isa_levels : public ::testing::TestWithParam<isa> {};
INSTANTIATE_TEST_SUITE_P(dispatch, isa_levels, ::testing::Values(isa::v3, isa::v4),
                         [](const auto& p) { return std::string(isa_name(p.param)); });

template <class Real>
void check_ppoly_batches(isa level) {
  // offsets 0 and 1e6, spans 1e-8 .. 1e8 (the last: far from the origin in absolute terms)
  const Real offsets[] = {Real(0), Real(1e6)};
  const Real scales[] = {Real(1), std::is_same_v<Real, double> ? Real(1e-8) : Real(1e-3),
                         Real(1e8)};
  // the dispatched shapes (order 4 in 1-4 dimensions, order 3 in 3) and two that stay at
  // the baseline (order 2 in 5, order 6 in 2); few segments (long sorted runs, the 3-D
  // kernel), 500 (a few points per segment: the 1-D walks, their groups across more than 4
  // segments), 9000 (short runs, record tables)
  struct shape {
    std::size_t order, dim;
  };
  const shape shapes[] = {{4, 1}, {4, 2}, {4, 3}, {4, 4}, {3, 3}, {2, 5}, {6, 2}};
  unsigned seed = 1;
  for (const shape& sh : shapes)
    for (const std::size_t segments : {std::size_t{7}, std::size_t{500}, std::size_t{9000}})
      for (const Real off : offsets)
        for (const Real sc : scales) {
          // spans of at least 100 ulps of the offset (float: no 1e-3 spans at 1e6)
          if (sc < off * Real(100) * std::numeric_limits<Real>::epsilon()) continue;
          ++seed;
          const bool uniform = seed % 2 == 0;
          auto x = breakpoints<Real>(segments, off, sc, uniform, seed);
          const std::size_t order = sh.order, dim = sh.dim;
          auto c = random_values<Real>(segments * order * dim, seed + 1, Real(-1), Real(1));
          const splinekit::ppoly<Real> p(std::move(x), std::move(c), order, dim);
          const auto dom = p.domain();
          for (const bool sorted : {true, false})
            for (const int deriv : {0, 1}) {
              // two blocks, the second partial
              const auto u = params<Real>(2048 + 37, dom.lo, dom.hi, sorted, seed + 2);
              for (const auto st :
                   {splinekit::batch_stores::cached, splinekit::batch_stores::streaming}) {
                auto run = [&] {
                  std::vector<Real> out(u.size() * dim);
                  splinekit::eval_batch(p, std::span<const Real>(u), std::span<Real>(out), deriv,
                                        {.stores = st});
                  return out;
                };
                expect_level_matches_baseline(
                    level, run,
                    "ppoly order " + std::to_string(order) + " dim " + std::to_string(dim) +
                        " segments " + std::to_string(segments) + " offset " + std::to_string(off) +
                        " scale " + std::to_string(sc) + (sorted ? " sorted" : " random") +
                        " derivative " + std::to_string(deriv));
                if (::testing::Test::HasFailure() || ::testing::Test::IsSkipped()) return;
              }
            }
        }
}

TEST_P(isa_levels, PpolyBatchesGiveTheBaselineBits) {
  check_ppoly_batches<double>(GetParam());
  if (!HasFailure() && !IsSkipped()) check_ppoly_batches<float>(GetParam());
}

TEST_P(isa_levels, BsplineAndNurbsBatchesGiveTheBaselineBits) {
  unsigned seed = 100;
  for (const int degree : {1, 2, 3, 5})
    for (const std::size_t dim : {std::size_t{1}, std::size_t{2}, std::size_t{3}}) {
      ++seed;
      const std::size_t n = 400;
      auto knots = breakpoints<double>(n - static_cast<std::size_t>(degree), 1e6, 0.25, false,
                                       seed);  // n + degree + 1 knots with the repeated ends
      knots.insert(knots.begin(), static_cast<std::size_t>(degree), knots.front());
      knots.insert(knots.end(), static_cast<std::size_t>(degree), knots.back());
      auto cp = random_values<double>(n * dim, seed + 1, -1.0, 1.0);
      auto w = random_values<double>(n, seed + 2, 0.5, 2.0);
      const splinekit::bspline<double> b(degree, knots, cp, dim);
      const splinekit::nurbs<double> r(degree, knots, cp, w, dim);
      const auto dom = b.domain();
      for (const bool sorted : {true, false}) {
        const auto u = params<double>(5000, dom.lo, dom.hi, sorted, seed + 3);
        for (const int deriv : {0, 1}) {
          expect_level_matches_baseline(
              GetParam(),
              [&] {
                std::vector<double> out(u.size() * dim);
                splinekit::eval_batch(b, std::span<const double>(u), std::span<double>(out), deriv);
                return out;
              },
              "bspline degree " + std::to_string(degree) + " dim " + std::to_string(dim));
          if (HasFailure() || IsSkipped()) return;
          expect_level_matches_baseline(
              GetParam(),
              [&] {
                std::vector<double> out(u.size() * dim);
                splinekit::eval_batch(r, std::span<const double>(u), std::span<double>(out), deriv);
                return out;
              },
              "nurbs degree " + std::to_string(degree) + " dim " + std::to_string(dim));
          if (HasFailure()) return;
        }
      }
    }
}

TEST_P(isa_levels, EvalGridGivesTheBaselineBits) {
  // the grid's parameters are computed at the level too (a division per point)
  for (const std::size_t dim : {std::size_t{1}, std::size_t{3}}) {
    auto x = breakpoints<double>(999, 1e6, 0.5, true, 11);
    auto c = random_values<double>(999 * 4 * dim, 12, -1.0, 1.0);
    const splinekit::ppoly<double> p(std::move(x), std::move(c), 4, dim);
    const splinekit::batch_evaluator<double> ev(p);
    expect_level_matches_baseline(
        GetParam(),
        [&] {
          std::vector<double> out(100003 * dim);
          ev.eval_grid(p.domain(), 100003, out);
          return out;
        },
        "eval_grid dim " + std::to_string(dim));
    if (HasFailure() || IsSkipped()) return;
  }
}

TEST_P(isa_levels, CentripetalCatmullRomGivesTheBaselineBits) {
  // W4's form: a centripetal Catmull-Rom curve in 3-D (non-uniform breakpoints: the
  // parameter steps are |dQ|^(1/2)), its batch evaluator's grid and sorted and random
  // batches of values and first derivatives; points far from the origin (offset 1e6) and
  // badly scaled (spreads 1e-8 .. 1e8), 300 points so that each block crosses segments
  unsigned seed = 40;
  for (const double off : {0.0, 1e6})
    for (const double sc : {1e-8, 1.0, 1e8}) {
      if (sc < off * 100 * std::numeric_limits<double>::epsilon()) continue;
      ++seed;
      auto q = random_values<double>(3 * 300, seed, -1.0, 1.0);
      for (double& v : q) v = off + sc * v;
      splinekit::catmull_rom_options<double> o;
      o.alpha = 0.5;
      const auto h = splinekit::catmull_rom<double>(std::span<const double>(q), 3, o);
      for (const int deriv : {0, 1}) {
        const splinekit::batch_evaluator<double> ev(h, deriv);
        const auto dom = ev.domain();
        const std::string what = "centripetal Catmull-Rom offset " + std::to_string(off) +
                                 " scale " + std::to_string(sc) + " derivative " +
                                 std::to_string(deriv);
        // more than one block per thread chunk, the last one partial
        expect_level_matches_baseline(
            GetParam(),
            [&] {
              std::vector<double> out(3 * 20011);
              ev.eval_grid(dom, 20011, out);
              return out;
            },
            what + " eval_grid");
        if (HasFailure() || IsSkipped()) return;
        for (const bool sorted : {true, false}) {
          const auto u = params<double>(2 * 2048 + 5, dom.lo, dom.hi, sorted, seed + 7);
          expect_level_matches_baseline(
              GetParam(),
              [&] {
                std::vector<double> out(3 * u.size());
                ev(std::span<const double>(u), out);
                return out;
              },
              what + (sorted ? " sorted" : " random"));
          if (HasFailure()) return;
        }
      }
    }
}

TEST_P(isa_levels, UniformCubicGivesTheBaselineBits) {
  for (const std::size_t cols : {std::size_t{1}, std::size_t{2}})
    for (const double x0 : {0.0, 1e6})
      for (const double h : {1e-8, 1e8})  // badly scaled both ways
        for (const std::size_t n : {std::size_t{5}, std::size_t{100},
                                    std::size_t{30000}}) {  // 30000: the settled sweeps' lanes
          const auto y =
              random_values<double>(n * cols, static_cast<unsigned>(n + cols), -1.0, 1.0);
          for (const auto& end :
               {splinekit::cubic_end<double>::natural(), splinekit::cubic_end<double>::not_a_knot(),
                splinekit::cubic_end<double>::first_derivative(std::vector<double>(cols, 0.5))}) {
            const std::string what = "uniform cubic cols " + std::to_string(cols) + " x0 " +
                                     std::to_string(x0) + " h " + std::to_string(h) + " n " +
                                     std::to_string(n);
            expect_level_matches_baseline(
                GetParam(),
                [&] {
                  const splinekit::uniform_cubic_spline<double> s(x0, h, y, cols, end, end);
                  const auto cp = s.control_points();
                  return std::vector<double>(cp.begin(), cp.end());
                },
                what + " coefficients");
            if (HasFailure() || IsSkipped()) return;
            const splinekit::uniform_cubic_spline<double> s(x0, h, y, cols, end, end);
            const auto dom = s.domain();
            for (const bool sorted : {true, false})
              for (const int deriv : {0, 1, 2, 3}) {
                const auto u = params<double>(2048 + 2048 / 2 + 3, dom.lo, dom.hi, sorted,
                                              static_cast<unsigned>(n));
                expect_level_matches_baseline(
                    GetParam(),
                    [&] {
                      std::vector<double> out(u.size() * cols);
                      splinekit::eval_batch(s, std::span<const double>(u), std::span<double>(out),
                                            deriv);
                      return out;
                    },
                    what + (sorted ? " sorted" : " random") + " derivative " +
                        std::to_string(deriv));
                if (HasFailure()) return;
              }
          }
        }
}

template <class Real>
void check_cubic_construction(isa level) {
  using end = splinekit::cubic_end<Real>;
  unsigned seed = 300;
  // 20000 points: the lanes (cubic_lanes_apply: >= 4096 points and more than a block)
  for (const std::size_t cols : {std::size_t{1}, std::size_t{3}})
    for (const Real off : {Real(0), Real(1e6)})
      for (const auto& e : {end::natural(), end::not_a_knot(),
                            end::first_derivative(std::vector<Real>(cols, Real(0.25))),
                            end::second_derivative(std::vector<Real>(cols, Real(-1)))}) {
        ++seed;
        // spans of 0.01, or 1000 ulps of the offset where that is more (float at 1e6)
        const Real sc =
            std::max(Real(0.01), off * Real(1000) * std::numeric_limits<Real>::epsilon());
        const auto x = breakpoints<Real>(19999, off, sc, false, seed);
        const auto y = random_values<Real>(x.size() * cols, seed + 1, Real(-1), Real(1));
        expect_level_matches_baseline(
            level,
            [&] {
              const auto p = splinekit::cubic_spline(std::span<const Real>(x),
                                                     std::span<const Real>(y), cols, e, e);
              const auto c = p.coefficients();
              return std::vector<Real>(c.begin(), c.end());
            },
            "cubic_spline cols " + std::to_string(cols) + " offset " + std::to_string(off) +
                " end kind " + std::to_string(static_cast<int>(e.kind)));
        if (::testing::Test::HasFailure() || ::testing::Test::IsSkipped()) return;
      }
}

TEST_P(isa_levels, CubicConstructionGivesTheBaselineBits) {
  check_cubic_construction<double>(GetParam());
  if (!HasFailure() && !IsSkipped()) check_cubic_construction<float>(GetParam());
}

// A constructor's coefficients, or the bytes of its error's message (kind and text), so
// that a level must also throw where the baseline throws, with the same words.
template <class Real, class F>
std::vector<Real> coefficients_or_message(F&& build) {
  try {
    return build();
  } catch (const splinekit::numerical_error& e) {
    const std::string m = std::string("numerical_error: ") + e.what();
    return std::vector<Real>(m.begin(), m.end());
  } catch (const splinekit::invalid_input& e) {
    const std::string m = std::string("invalid_input: ") + e.what();
    return std::vector<Real>(m.begin(), m.end());
  }
}

// Monotone data with flat runs, sign changes and repeated values (PCHIP's zero slopes), or
// plain random values: y scaled by `ys`.
template <class Real>
std::vector<Real> shaped_values(std::size_t n, unsigned seed, Real ys, bool flats) {
  auto y = random_values<Real>(n, seed, Real(-1), Real(1));
  if (flats)
    for (std::size_t i = 0; i < n; ++i)
      if (i % 7 < 3 && i > 0) y[i] = y[i - 1];
  for (auto& v : y) v *= ys;
  return y;
}

// PCHIP, Akima and makima: the slope and Hermite passes (monotone.hpp, cubic_hermite.hpp)
// are dispatched; 2, 3 and 5001 points (the vector loops' remainders), 1 and 3 columns,
// offsets 0 and 1e6, spans 1e-8 .. 1e8 and values 1e-8 .. 1e8, and spans so wide for their
// values (1e200 wide, values 1e-300) that K8's underflow error is raised.
template <class Real>
void check_monotone_construction(isa level) {
  const bool dbl = std::is_same_v<Real, double>;
  unsigned seed = 700;
  struct scale {
    Real off, xs, ys;
  };
  std::vector<scale> scales = {{Real(0), Real(1), Real(1)},
                               {Real(1e6), Real(1), Real(1e8)},
                               {Real(0), dbl ? Real(1e-8) : Real(1e-3), Real(1e-8)},
                               {Real(0), Real(1e8), Real(1)}};
  if (dbl) scales.push_back({Real(0), Real(1e200), Real(1e-300)});  // K8: throws
  for (const std::size_t n : {std::size_t{2}, std::size_t{3}, std::size_t{5001}})
    for (const std::size_t cols : {std::size_t{1}, std::size_t{3}})
      for (const auto& sc : scales)
        for (const bool flats : {false, true})
          for (int method = 0; method < 3; ++method) {
            ++seed;
            // spans of at least 1000 ulps of the offset (float at 1e6)
            const Real w =
                std::max(sc.xs, sc.off * Real(1000) * std::numeric_limits<Real>::epsilon());
            const auto x = breakpoints<Real>(n - 1, sc.off, w, false, seed);
            const auto y = shaped_values<Real>(n * cols, seed + 1, sc.ys, flats);
            const std::span<const Real> xs(x), ys(y);
            expect_level_matches_baseline(
                level,
                [&] {
                  return coefficients_or_message<Real>([&] {
                    const auto p = method == 0   ? splinekit::pchip(xs, ys, cols)
                                   : method == 1 ? splinekit::akima(xs, ys, cols)
                                                 : splinekit::makima(xs, ys, cols);
                    const auto c = p.coefficients();
                    std::vector<Real> r(c.begin(), c.end());
                    const auto last = p(x.back());  // the pinned last key
                    r.insert(r.end(), last.begin(), last.end());
                    return r;
                  });
                },
                std::string(method == 0   ? "pchip"
                            : method == 1 ? "akima"
                                          : "makima") +
                    " n " + std::to_string(n) + " cols " + std::to_string(cols) + " x scale " +
                    std::to_string(sc.xs) + (flats ? " flats" : ""));
            if (::testing::Test::HasFailure() || ::testing::Test::IsSkipped()) return;
          }
}

TEST_P(isa_levels, MonotoneConstructionGivesTheBaselineBits) {
  check_monotone_construction<double>(GetParam());
  if (!HasFailure() && !IsSkipped()) check_monotone_construction<float>(GetParam());
}

// B-spline interpolation: the banded LU (degrees 1-7, end derivatives), the cubic solvers of
// W5 (not-a-knot, averaging knots, natural ends) and the chord and centripetal
// parameters, the cyclic tridiagonal solve of periodic cubic splines; 1 and 3 dimensions,
// offsets 0 and 1e6, spacing 1e-8 .. 1e8.
template <class Real>
void check_interpolation(isa level) {
  using splinekit::knot_placement;
  using splinekit::parameterization;
  const bool dbl = std::is_same_v<Real, double>;
  unsigned seed = 900;
  for (const std::size_t dim : {std::size_t{1}, std::size_t{3}})
    for (const Real off : {Real(0), Real(1e6)})
      for (const Real xs : {Real(1), dbl ? Real(1e-8) : Real(1e-3), Real(1e8)})
        for (int degree = 1; degree <= 7; ++degree)
          for (int variant = 0; variant < 3; ++variant) {
            ++seed;
            const std::size_t n = 1500 + seed % 7;
            const Real w = std::max(xs, off * Real(1000) * std::numeric_limits<Real>::epsilon());
            const auto x = breakpoints<Real>(n - 1, off, w, false, seed);
            const auto y = random_values<Real>(n * dim, seed + 1, Real(-1), Real(1));
            splinekit::interpolation_options<Real> o;
            o.degree = degree;
            o.placement = variant == 1 ? knot_placement::averaging : knot_placement::scipy;
            if (variant == 2 && degree >= 2) {  // derivatives at both ends
              o.start = {{1, std::vector<Real>(dim, Real(0.5))}};
              o.end = {{2, std::vector<Real>(dim, Real(-0.25))}};
              if (degree >= 5) o.end.push_back({1, std::vector<Real>(dim, Real(0.125))});
            }
            expect_level_matches_baseline(
                level,
                [&] {
                  return coefficients_or_message<Real>([&] {
                    const auto b = splinekit::interpolate(std::span<const Real>(x),
                                                          std::span<const Real>(y), dim, o);
                    const auto c = b.control_points();
                    return std::vector<Real>(c.begin(), c.end());
                  });
                },
                "interpolate degree " + std::to_string(degree) + " dim " + std::to_string(dim) +
                    " variant " + std::to_string(variant) + " x scale " + std::to_string(xs));
            if (::testing::Test::HasFailure() || ::testing::Test::IsSkipped()) return;
          }
  // W5's three cases through interpolate_curve, points far from the origin and badly scaled
  for (const Real off : {Real(0), Real(1e6)})
    for (const Real ps : {Real(1), dbl ? Real(1e-6) : Real(1e-2), Real(1e8)})
      for (int variant = 0; variant < 4; ++variant) {
        ++seed;
        auto p = random_values<Real>(3 * 2003, seed, Real(-1), Real(1));
        for (auto& v : p) v = off + ps * v;
        splinekit::interpolation_options<Real> o;
        auto kind = parameterization::chord_length;
        if (variant == 0) o.placement = knot_placement::scipy;
        if (variant == 1) o.placement = knot_placement::averaging;
        if (variant == 2) {
          kind = parameterization::uniform;
          o.placement = knot_placement::scipy;
          o.start = {{2, std::vector<Real>(3, Real(0))}};
          o.end = {{2, std::vector<Real>(3, Real(0))}};
        }
        if (variant == 3) kind = parameterization::centripetal;
        expect_level_matches_baseline(
            level,
            [&] {
              return coefficients_or_message<Real>([&] {
                const auto b = splinekit::interpolate_curve(std::span<const Real>(p), 3, kind, o);
                const auto c = b.control_points();
                std::vector<Real> r(c.begin(), c.end());
                const auto t = b.knots().values();
                r.insert(r.end(), t.begin(), t.end());
                return r;
              });
            },
            "interpolate_curve variant " + std::to_string(variant) + " scale " +
                std::to_string(ps));
        if (::testing::Test::HasFailure() || ::testing::Test::IsSkipped()) return;
      }
  // periodic cubic splines: the cyclic tridiagonal solve
  for (const std::size_t cols : {std::size_t{1}, std::size_t{3}}) {
    ++seed;
    const auto x = breakpoints<Real>(3000, Real(1e6), Real(0.5), false, seed);
    auto y = random_values<Real>(x.size() * cols, seed + 1, Real(-1), Real(1));
    for (std::size_t c = 0; c < cols; ++c) y[(x.size() - 1) * cols + c] = y[c];
    const auto e = splinekit::cubic_end<Real>::periodic();
    expect_level_matches_baseline(
        level,
        [&] {
          const auto s = splinekit::cubic_spline(std::span<const Real>(x), std::span<const Real>(y),
                                                 cols, e, e);
          const auto c = s.coefficients();
          return std::vector<Real>(c.begin(), c.end());
        },
        "periodic cubic_spline cols " + std::to_string(cols));
    if (::testing::Test::HasFailure() || ::testing::Test::IsSkipped()) return;
  }
}

TEST_P(isa_levels, InterpolationGivesTheBaselineBits) {
  check_interpolation<double>(GetParam());
  if (!HasFailure() && !IsSkipped()) check_interpolation<float>(GetParam());
}

TEST(isa, NamesLevelsAndRefusesWhatIsMissing) {
  EXPECT_EQ(splinekit::isa_name(isa::baseline), "baseline");
  EXPECT_EQ(splinekit::isa_name(isa::v3), "v3");
  EXPECT_EQ(splinekit::isa_name(isa::v4), "v4");
  EXPECT_TRUE(splinekit::isa_supported(splinekit::active_isa()));
  level_guard g;
  for (const isa l : {isa::baseline, isa::v3, isa::v4}) {
    if (splinekit::isa_supported(l)) {
      (void)splinekit::set_isa(l);
      EXPECT_EQ(splinekit::active_isa(), l);
    } else {
      const isa before = splinekit::active_isa();
      try {
        (void)splinekit::set_isa(l);
        ADD_FAILURE() << "set_isa(" << splinekit::isa_name(l) << ") did not throw";
      } catch (const splinekit::invalid_input& e) {
        EXPECT_NE(std::string(e.what()).find(std::string(splinekit::isa_name(l))),
                  std::string::npos)
            << e.what();
      }
      EXPECT_EQ(splinekit::active_isa(), before);  // unchanged
    }
  }
}

}  // namespace
