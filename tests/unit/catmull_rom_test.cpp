// SPDX-License-Identifier: MIT
// Catmull–Rom with alpha: reduction to the cardinal spline, hand-derived non-uniform tangents,
// centripetal keys, repeated and near-duplicate points, errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <splinekit/cardinal.hpp>
#include <splinekit/catmull_rom.hpp>
#include <splinekit/rational.hpp>
#include <vector>

using splinekit::rational;
using ::testing::HasSubstr;

TEST(catmull_rom, alpha_zero_is_the_cardinal_spline_with_t_zero_exactly) {
  const std::vector<rational> p{0, 0, 0, 2, 1, 3, 3, 4, 5, 1};
  const auto a = splinekit::catmull_rom<rational>(p, 2);
  const auto b = splinekit::cardinal<rational>(p, 2, rational(0));
  for (std::size_t k = 0; k < a.segments(); ++k) {
    const auto qa = a.segment(k), qb = b.segment(k);
    EXPECT_EQ(qa.a, qb.a);
    EXPECT_EQ(qa.b, qb.b);
    EXPECT_EQ(qa.c, qb.c);
    EXPECT_EQ(qa.d, qb.d);
  }
}

TEST(catmull_rom, chordal_tangent_is_barry_goldman) {
  // 1-D points 0, 1, 4 with alpha = 1: keys 0, 1, 4. Hand-derived tangent at P1:
  // (1-0)/1 - (4-0)/4 + (4-1)/3 = 1.
  const std::vector<double> p{0, 1, 4};
  const auto s = splinekit::catmull_rom<double>(p, 1, {.alpha = 1.0});
  EXPECT_EQ(s.breakpoints()[2], 4.0);
  EXPECT_DOUBLE_EQ(s.derivative(1.0)[0], 1.0);  // 1 ulp: three divisions and sums
  // reflect end: phantom -1 at key -1: (0+1)/1 - (1+1)/2 + 1/1 = 1.
  EXPECT_DOUBLE_EQ(s.derivative(0.0)[0], 1.0);
}

TEST(catmull_rom, centripetal_keys_are_square_roots_of_chords) {
  const std::vector<double> p{0, 0, 3, 4, 3, 8};  // chords 5 and 4
  const auto s = splinekit::catmull_rom<double>(p, 2, {.alpha = 0.5});
  EXPECT_DOUBLE_EQ(s.breakpoints()[1], std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(s.breakpoints()[2], std::sqrt(5.0) + 2.0);
  EXPECT_EQ(s(s.breakpoints()[2]), (std::vector<double>{3, 8}));
}

TEST(catmull_rom, duplicate_end_rule_keeps_the_phantom_step) {
  // duplicate: m_0 = (P1 - P0) / (2 h) with h = |P1 - P0|^alpha = 2 (alpha = 1, chord 2).
  const std::vector<double> p{0, 2, 3};
  const auto s =
      splinekit::catmull_rom<double>(p, 1, {.alpha = 1.0, .ends = splinekit::end_rule::duplicate});
  EXPECT_DOUBLE_EQ(s.derivative(0.0)[0], 0.5);
}

TEST(catmull_rom, near_duplicate_points_stay_finite) {
  for (double eps : {1e-6, 1e-12, 1e-100, 1e-300}) {
    const std::vector<double> p{0, 0, 1, 0, 1 + eps, eps, 2, 1};
    for (double alpha : {0.5, 1.0}) {
      try {
        const auto s = splinekit::catmull_rom<double>(p, 2, {.alpha = alpha});
        const auto d = s.domain();
        for (int i = 0; i <= 64; ++i) {
          const double u = d.lo + (d.hi - d.lo) * i / 64.0;
          for (double v : s(u)) EXPECT_TRUE(std::isfinite(v)) << eps << " " << alpha << " " << u;
          for (double v : s.derivative(u)) EXPECT_TRUE(std::isfinite(v));
        }
        for (std::size_t k = 0; k <= s.segments(); ++k) {
          const auto pt = s(s.breakpoints()[k]);
          EXPECT_NEAR(pt[0], p[2 * k], 1e-15 * 2);  // interpolation to rounding at |P| <= 2
        }
      } catch (const splinekit::numerical_error& e) {
        // Allowed only where the documented limit is reached: a step below rounding of the
        // key or coefficients overflowing (chordal at 1e-300 gives 1/h^2 = 1e600).
        EXPECT_TRUE(eps <= 1e-100) << e.what();
      }
    }
  }
}

TEST(catmull_rom, errors) {
  const std::vector<double> p{0, 0, 1, 1, 1, 1, 2, 0};
  try {
    (void)splinekit::catmull_rom<double>(p, 2, {.alpha = 0.5});
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("points[1] and points[2] are equal"));
  }
  EXPECT_NO_THROW((void)splinekit::catmull_rom<double>(p, 2));  // uniform: no division by chords
  try {
    (void)splinekit::catmull_rom<double>(std::vector<double>{0, 1, 2}, 1, {.alpha = 1.5});
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("alpha = 1.5 must lie in [0, 1]"));
  }
  EXPECT_THROW((void)splinekit::catmull_rom<double>(std::vector<double>{0, 1, 2}, 1,
                                                    {.alpha = std::nan("")}),
               splinekit::invalid_input);
  try {
    (void)splinekit::catmull_rom<rational>(std::vector<rational>{0, 1, 2}, 1,
                                           {.alpha = rational(1, 2)});
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("needs square roots"));
  }
  try {  // closed: the closing chord from the last point to the first must not vanish either
    (void)splinekit::catmull_rom<double>(std::vector<double>{0, 1, 2, 0}, 1,
                                         {.alpha = 0.5, .closed = true});
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("points[3] and points[0] are equal"));
  }
}
