// SPDX-License-Identifier: MIT
// Lifetimes (issue 19): no public type keeps a pointer into an object it did not copy. Each
// case below read freed memory before the fix (AddressSanitizer: heap-use-after-free in the
// batch kernel); run them under the asan preset. Without ASan they still check the values
// against an evaluator built from a curve that stays alive.

#include <gtest/gtest.h>

#include <cmath>
#include <splinekit/batch.hpp>
#include <splinekit/catmull_rom.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/uniform_cubic_spline.hpp>
#include <type_traits>
#include <vector>

namespace {

std::vector<double> grid(double lo, double hi, std::size_t n) {
  std::vector<double> u(n);
  for (std::size_t i = 0; i < n; ++i)
    u[i] = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
  return u;
}

// Overwrites freed heap blocks of the sizes just released, so that a dangling read sees
// garbage even without ASan (and ASan reports it either way).
void churn() {
  std::vector<std::vector<double>> junk;
  for (std::size_t n = 1; n < 4096; n *= 2) junk.emplace_back(n, -1e300);
}

TEST(BatchLifetime, EvaluatorOfATemporaryPpoly) {
  const std::vector<double> x{0, 1, 2, 3, 4, 5}, y{0, 1, 0, -1, 0, 2};
  const auto u = grid(0, 5, 101);
  // The line: the evaluator kept a pointer into the temporary's coefficients.
  splinekit::batch_evaluator<double> ev(splinekit::natural_cubic_spline(x, y));
  churn();
  std::vector<double> got(u.size());
  ev(u, got);
  const auto keep = splinekit::natural_cubic_spline(x, y);
  for (std::size_t i = 0; i < u.size(); ++i) EXPECT_EQ(got[i], keep(u[i])[0]) << "u = " << u[i];
}

TEST(BatchLifetime, EvaluatorOfATemporaryHermiteSpline) {
  // docs/batch.md's example in one line (formerly through .pieces(), a reference into the
  // temporary): the Hermite spline itself, and its ppoly moved out of the temporary.
  const std::vector<double> keys{0, 0, 1, 2, 3, 1, 4, 0, 5, 3};
  const auto u = grid(0, 1, 57);
  const auto keep = splinekit::catmull_rom(keys, 2, {.alpha = 0.5});
  const auto d = keep.domain();
  std::vector<double> v(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) v[i] = d.lo + (d.hi - d.lo) * u[i];
  splinekit::batch_evaluator<double> a(splinekit::catmull_rom(keys, 2, {.alpha = 0.5}));
  splinekit::batch_evaluator<double> b(to_ppoly(splinekit::catmull_rom(keys, 2, {.alpha = 0.5})));
  churn();
  std::vector<double> ga(v.size() * 2), gb(v.size() * 2);
  a(v, ga);
  b(v, gb);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto want = keep(v[i]);
    EXPECT_EQ(ga[2 * i], want[0]) << i;
    EXPECT_EQ(ga[2 * i + 1], want[1]) << i;
    EXPECT_EQ(gb[2 * i], want[0]) << i;
    EXPECT_EQ(gb[2 * i + 1], want[1]) << i;
  }
}

TEST(BatchLifetime, EvaluatorOfATemporaryUniformSplinePpoly) {
  const std::vector<double> y{0, 1, 4, 9, 16, 25, 36};
  const splinekit::uniform_cubic_spline<double> s(0.0, 0.5, y);
  splinekit::batch_evaluator<double> ev(to_ppoly(s));
  churn();
  const auto u = grid(0, 3, 61);
  std::vector<double> got(u.size());
  ev(u, got);
  for (std::size_t i = 0; i < u.size(); ++i) EXPECT_NEAR(got[i], s.value(u[i]), 1e-13 * 36) << i;
}

TEST(BatchLifetime, CopiesAndMovesOwnTheirTables) {
  const std::vector<double> x{0, 1, 2, 3}, y{1, 2, 0, 1};
  const auto u = grid(0, 3, 31);
  std::vector<double> want(u.size()), got(u.size());
  std::optional<splinekit::batch_evaluator<double>> first;
  first.emplace(splinekit::natural_cubic_spline(x, y));
  (*first)(u, want);
  const splinekit::batch_evaluator<double> copy = *first;
  splinekit::batch_evaluator<double> moved = std::move(*first);
  first.reset();
  churn();
  copy(u, got);
  EXPECT_EQ(got, want);
  moved(u, got);
  EXPECT_EQ(got, want);
}

TEST(BatchLifetime, ReferenceAccessorsOfTemporariesDoNotDangle) {
  // nurbs::homogeneous(), bspline::knots(), nurbs::knots(): on an rvalue they return the
  // member by value, so a reference bound to them is lifetime-extended.
  static_assert(!std::is_reference_v<decltype(std::declval<splinekit::bspline<double>>().knots())>);
  static_assert(std::is_reference_v<decltype(std::declval<splinekit::bspline<double>&>().knots())>);
  static_assert(
      !std::is_reference_v<decltype(std::declval<splinekit::nurbs<double>>().homogeneous())>);
  static_assert(!std::is_reference_v<decltype(std::declval<splinekit::nurbs<double>>().knots())>);
  const auto make = [] { return splinekit::nurbs<double>::circle({0, 0}, 2.0); };
  const auto& hom = make().homogeneous();
  const auto& knots = make().knots();
  churn();
  EXPECT_EQ(hom.dim(), 3u);
  EXPECT_EQ(knots.size(), 12u);
  EXPECT_EQ(knots[11], 1.0);
  const auto p = hom(0.0);
  EXPECT_EQ(p[0], 2.0);  // w x at u = 0: weight 1, x = 2
}

}  // namespace
