// SPDX-License-Identifier: MIT
// Cardinal splines: the scope text's t = 3 exercise exactly, tangent formula, end rules,
// closed loops, errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <splinekit/cardinal.hpp>
#include <splinekit/rational.hpp>
#include <vector>

using splinekit::rational;
using ::testing::HasSubstr;

namespace {
std::vector<rational> r(std::initializer_list<long long> v) {
  std::vector<rational> out;
  for (auto x : v) out.emplace_back(x);
  return out;
}
}  // namespace

TEST(cardinal, scope_text_exercise_is_exact_in_rational) {
  const auto p = r({0, 0, 0, 2, 1, 3, 3, 4});  // P0..P3
  const auto s = splinekit::cardinal<rational>(p, 2, rational(3));
  const auto q = s.segment(1);  // between P1 and P2
  EXPECT_EQ(q.a, r({-6, -7}));
  EXPECT_EQ(q.b, r({8, 11}));
  EXPECT_EQ(q.c, r({-1, -3}));
  EXPECT_EQ(q.d, r({0, 2}));
  // The scope text's intermediate tangents P'_1 = (-1, -3), P'_2 = (-3, -2).
  const auto t1 = s.outgoing_tangent(1), t2 = s.incoming_tangent(2);
  EXPECT_EQ(std::vector<rational>(t1.begin(), t1.end()), r({-1, -3}));
  EXPECT_EQ(std::vector<rational>(t2.begin(), t2.end()), r({-3, -2}));
  // The ppoly form agrees with Q(u) on the unit segment: Q(1/2) = a/8 + b/4 + c/2 + d.
  const rational half(1, 2);
  const auto v = s(rational(1) + half);
  EXPECT_EQ(v[0],
            rational(-6) / rational(8) + rational(8) / rational(4) + rational(-1) / rational(2));
  EXPECT_EQ(v[1], rational(-7) / rational(8) + rational(11) / rational(4) +
                      rational(-3) / rational(2) + rational(2));
}

TEST(cardinal, scope_text_exercise_in_double) {
  const std::vector<double> p{0, 0, 0, 2, 1, 3, 3, 4};
  const auto q = splinekit::cardinal<double>(p, 2, 3.0).segment(1);
  // Small integers: every operation is exact in double.
  EXPECT_EQ(q.a, (std::vector<double>{-6, -7}));
  EXPECT_EQ(q.b, (std::vector<double>{8, 11}));
  EXPECT_EQ(q.c, (std::vector<double>{-1, -3}));
  EXPECT_EQ(q.d, (std::vector<double>{0, 2}));
}

TEST(cardinal, end_rules_give_the_documented_tangents) {
  const auto p = r({0, 0, 2, 4, 3, 4});
  const rational t(1, 2);  // (1 - t) / 2 = 1/4
  const auto refl = splinekit::cardinal<rational>(p, 2, t);
  // reflect: P_{-1} = 2 P0 - P1 = (-2, -4): tangent (1/4)(P1 - P_{-1}) = (1, 2)
  auto m0 = refl.outgoing_tangent(0);
  EXPECT_EQ(std::vector<rational>(m0.begin(), m0.end()), r({1, 2}));
  const auto dup = splinekit::cardinal<rational>(p, 2, t, {.ends = splinekit::end_rule::duplicate});
  // duplicate: P_{-1} = P0: tangent (1/4)(P1 - P0) = (1/2, 1); at the end (1/4)(P2 - P1)
  m0 = dup.outgoing_tangent(0);
  EXPECT_EQ(std::vector<rational>(m0.begin(), m0.end()),
            (std::vector<rational>{rational(1, 2), 1}));
  auto m2 = dup.incoming_tangent(2);
  EXPECT_EQ(std::vector<rational>(m2.begin(), m2.end()),
            (std::vector<rational>{rational(1, 4), 0}));
}

TEST(cardinal, given_end_tangents_and_closed_loops) {
  const auto p = r({0, 0, 2, 4, 3, 4});
  const auto g = splinekit::cardinal<rational>(
      p, 2, rational(0),
      {.ends = splinekit::end_rule::tangent, .start_tangent = r({5, 6}), .end_tangent = r({7, 8})});
  auto m = g.outgoing_tangent(0);
  EXPECT_EQ(std::vector<rational>(m.begin(), m.end()), r({5, 6}));
  EXPECT_EQ(g.derivative(rational(2)), r({7, 8}));
  const auto c = splinekit::cardinal<rational>(p, 2, rational(0), {.closed = true});
  EXPECT_EQ(c.segments(), 3u);
  EXPECT_EQ(c(rational(3)), r({0, 0}));  // back at P0
  // Tangent at P0 wraps: (P1 - P2) / 2 = (-1/2, 0), on both sides of the seam.
  EXPECT_EQ(c.derivative(rational(0)), (std::vector<rational>{rational(-1, 2), 0}));
  std::vector<rational> left(2);
  to_ppoly(c).eval_segment(2, rational(1), left, 1);
  EXPECT_EQ(left, (std::vector<rational>{rational(-1, 2), 0}));
}

TEST(cardinal, non_uniform_keys_use_the_central_difference) {
  const auto p = r({0, 1, 5});  // 1-D
  const auto s = splinekit::cardinal<rational>(p, 1, rational(0), {.keys = r({0, 1, 3})});
  // (1 - t)(P2 - P0) / (u2 - u0) = 5/3
  EXPECT_EQ(s.derivative(rational(1))[0], rational(5, 3));
  EXPECT_EQ(s(rational(3))[0], rational(5));
  // segment(1) is on the local [0, 1] with tangents times h = 2.
  EXPECT_EQ(s.segment(1).c[0], rational(10, 3));
}

TEST(cardinal, tension_one_gives_zero_tangents) {
  const std::vector<double> p{0, 0, 1, 2, 3, 1};
  const auto s = splinekit::cardinal<double>(p, 2, 1.0);
  for (double u : {0.0, 1.0, 2.0}) EXPECT_EQ(s.derivative(u), (std::vector<double>{0, 0}));
}

TEST(cardinal, accepts_std_array_points) {
  const std::vector<std::array<double, 2>> p{{0, 0}, {0, 2}, {1, 3}, {3, 4}};
  const auto s = splinekit::cardinal(p, 3.0);
  EXPECT_EQ(s.segment(1).a, (std::vector<double>{-6, -7}));
}

TEST(cardinal, errors_name_the_problem) {
  const std::vector<double> p{0, 0, 1, 1, 2, 0};
  try {
    (void)splinekit::cardinal<double>(p, 2, std::numeric_limits<double>::quiet_NaN());
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("tension = nan is not finite"));
  }
  try {
    (void)splinekit::cardinal<double>(std::vector<double>{0, 0}, 2, 0.0);
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("at least 2 points, got 1"));
  }
  try {
    (void)splinekit::cardinal<double>(
        std::vector<double>{0, 0, 1, std::numeric_limits<double>::infinity()}, 2, 0.0);
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("points[1][1] = inf is not finite"));
  }
  try {
    (void)splinekit::cardinal<double>(p, 2, 0.0, {.keys = {0, 1, 1}});
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("keys[1] = 1 and keys[2] = 1 (duplicate)"));
  }
  try {
    (void)splinekit::cardinal<double>(p, 2, 0.0, {.keys = {0, 1}});
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("keys has 2 values; 3 points need 3"));
  }
  try {
    (void)splinekit::cardinal<double>(p, 2, 0.0,
                                      {.ends = splinekit::end_rule::tangent, .start_tangent = {1}});
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("dim = 2 values each, got 1 and 0"));
  }
  try {
    (void)splinekit::cardinal<double>(p, 2, 0.0, {.start_tangent = {1, 1}});
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("not end_rule::tangent"));
  }
  try {
    (void)splinekit::cardinal<double>(std::vector<double>{0, 0, 1, 1, 0, 0}, 2, 0.0,
                                      {.closed = true});
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("points[2] repeats points[0]"));
  }
  const auto s = splinekit::cardinal<double>(p, 2, 0.0);
  EXPECT_THROW((void)s.segment(2), splinekit::invalid_input);
  EXPECT_THROW((void)s(2.5), splinekit::out_of_domain);
}
