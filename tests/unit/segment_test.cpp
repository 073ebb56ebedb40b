// SPDX-License-Identifier: MIT
// segment_from_conditions and hermite_segment: the scope text's examples exactly, Pólya's
// condition against an independent exact determinant, and every error message.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <splinekit/rational.hpp>
#include <splinekit/segment.hpp>
#include <utility>
#include <vector>

namespace {

using splinekit::rational;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using cond = splinekit::segment_condition<rational>;

std::vector<rational> q(std::initializer_list<long long> v) {
  std::vector<rational> out;
  for (long long e : v) out.emplace_back(e);
  return out;
}

TEST(segment, scope_text_example_is_exact) {
  // Q(0) = (0, 0), Q'(0) = (1, -1), Q(1) = (1, 0)  =>  Q(u) = (u, u^2 - u)
  const auto s = splinekit::segment_from_conditions<rational>(
      std::vector<cond>{{0, 0, q({0, 0})}, {0, 1, q({1, -1})}, {1, 0, q({1, 0})}});
  EXPECT_EQ(s.order(), 3u);
  EXPECT_EQ(s.dim(), 2u);
  const std::vector<rational> want = q({0, 0, 1, -1, 0, 1});  // c, b, a of each coordinate
  ASSERT_EQ(s.coefficients().size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(s.coefficients()[i], want[i]) << i;
}

template <class T>
class segment_typed : public ::testing::Test {};
using reals = ::testing::Types<float, double>;
TYPED_TEST_SUITE(segment_typed, reals);

TYPED_TEST(segment_typed, scope_text_example_in_floating_point) {
  using T = TypeParam;
  using c = splinekit::segment_condition<T>;
  // Conditions listed in another order: the result must not depend on it.
  const auto s = splinekit::segment_from_conditions<T>(
      std::vector<c>{{1, 0, {1, 0}}, {0, 1, {1, -1}}, {0, 0, {0, 0}}});
  // Integers and halves only: every operation is exact in binary floating point.
  const std::vector<T> want{0, 0, 1, -1, 0, 1};
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(s.coefficients()[i], want[i]) << i;
  const auto mid = s(T(0.5));
  EXPECT_EQ(mid[0], T(0.5));
  EXPECT_EQ(mid[1], T(-0.25));
}

TEST(segment, four_conditions_give_the_hermite_cubic) {
  // The scope text's cardinal exercise: P1 = (0,2), P2 = (1,3), P1' = (-1,-3), P2' = (-3,-2)
  // gives a = (-6,-7), b = (8,11), c = (-1,-3), d = (0,2).
  const auto p0 = q({0, 2}), p1 = q({1, 3}), t0 = q({-1, -3}), t1 = q({-3, -2});
  const auto h = splinekit::hermite_segment<rational>(p0, p1, t0, t1);
  EXPECT_EQ(h.a, q({-6, -7}));
  EXPECT_EQ(h.b, q({8, 11}));
  EXPECT_EQ(h.c, q({-1, -3}));
  EXPECT_EQ(h.d, q({0, 2}));
  const auto s = splinekit::segment_from_conditions<rational>(
      std::vector<cond>{{0, 0, p0}, {1, 0, p1}, {0, 1, t0}, {1, 1, t1}});
  ASSERT_EQ(s.order(), 4u);
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_EQ(s.coefficient(0, 0, c), h.d[c]);
    EXPECT_EQ(s.coefficient(0, 1, c), h.c[c]);
    EXPECT_EQ(s.coefficient(0, 2, c), h.b[c]);
    EXPECT_EQ(s.coefficient(0, 3, c), h.a[c]);
  }
  const auto pp = splinekit::hermite_segment_ppoly<rational>(p0, p1, t0, t1);
  EXPECT_EQ(pp(rational(1, 2)), s(rational(1, 2)));
}

// Independent check of singularity: the exact determinant of the full condition matrix
// (row: condition, column: power j; entry d^m/du^m u^j at u = at) by fraction elimination.
bool exact_nonsingular(const std::vector<std::pair<int, int>>& cs) {
  const std::size_t n = cs.size();
  std::vector<std::vector<rational>> a(n, std::vector<rational>(n, rational(0)));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const auto m = static_cast<std::size_t>(cs[i].second);
      if (m > j) continue;
      long long f = 1;
      for (std::size_t k = j; k > j - m; --k) f *= static_cast<long long>(k);
      if (cs[i].first == 0) {
        a[i][j] = rational(j == m ? f : 0);
      } else {
        a[i][j] = rational(f);
      }
    }
  for (std::size_t p = 0; p < n; ++p) {
    std::size_t r = p;
    while (r < n && a[r][p] == rational(0)) ++r;
    if (r == n) return false;
    std::swap(a[r], a[p]);
    for (std::size_t i = p + 1; i < n; ++i) {
      const rational f = a[i][p] / a[p][p];
      for (std::size_t j = p; j < n; ++j) a[i][j] -= f * a[p][j];
    }
  }
  return true;
}

TEST(segment, polya_condition_matches_the_exact_determinant_for_every_set_up_to_degree_4) {
  int solvable = 0, singular = 0;
  for (std::size_t n = 1; n <= 5; ++n) {
    // every set of n distinct (at, order) pairs with order <= n (one above the degree too)
    std::vector<std::pair<int, int>> all;
    for (int at = 0; at <= 1; ++at)
      for (int m = 0; m <= static_cast<int>(n); ++m) all.emplace_back(at, m);
    const std::size_t total = all.size();
    for (unsigned mask = 0; mask < (1u << total); ++mask) {
      if (static_cast<std::size_t>(std::popcount(mask)) != n) continue;
      std::vector<std::pair<int, int>> cs;
      std::vector<cond> conds;
      for (std::size_t i = 0; i < total; ++i)
        if (mask & (1u << i)) {
          cs.push_back(all[i]);
          conds.push_back({all[i].first, all[i].second, q({static_cast<long long>(i) - 3})});
        }
      const bool want = exact_nonsingular(cs);
      bool got = true;
      try {
        const auto s = splinekit::segment_from_conditions<rational>(conds);
        // The solution meets every condition exactly.
        std::vector<rational> out(1);
        for (const auto& c : conds) {
          s.eval_segment(0, rational(c.at), out, static_cast<std::size_t>(c.derivative));
          EXPECT_EQ(out[0], c.value[0]);
        }
      } catch (const splinekit::invalid_input& e) {
        got = false;
        EXPECT_THAT(e.what(), HasSubstr("singular"));
      }
      EXPECT_EQ(got, want) << "n = " << n << ", mask = " << mask;
      (want ? solvable : singular)++;
    }
  }
  EXPECT_GT(solvable, 20);  // the enumeration really covers both outcomes
  EXPECT_GT(singular, 20);
}

TEST(segment, errors_name_the_condition) {
  using c = splinekit::segment_condition<double>;
  const auto solve = [](std::vector<c> v) {
    return [v] { (void)splinekit::segment_from_conditions<double>(v); };
  };
  EXPECT_THAT(solve({}), ThrowsMessage<splinekit::invalid_input>(HasSubstr("no conditions")));
  EXPECT_THAT(solve({{0, 0, {}}}), ThrowsMessage<splinekit::invalid_input>(HasSubstr("empty")));
  EXPECT_THAT(
      solve({{0, 0, {1}}, {2, 0, {1}}}),
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("conditions[1].at = 2 must be 0 or 1")));
  EXPECT_THAT(solve({{0, 0, {1}}, {1, -1, {1}}}),
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("conditions[1].derivative = -1 must be >= 0")));
  EXPECT_THAT(solve({{0, 0, {1, 2}}, {1, 0, {1}}}),
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("conditions[1].value has 1 values but conditions[0].value has 2")));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(solve({{0, 0, {1}}, {1, 0, {nan}}}),
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("conditions[1].value[0] = nan is not finite")));
  EXPECT_THAT(solve({{1, 1, {1}}, {1, 1, {2}}}),
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("conditions[0] and conditions[1] both fix derivative 1 at u = 1")));
  // Q'(0) = 1, Q'(1) = 2 for a line: no condition on the value
  EXPECT_THAT(solve({{0, 1, {1}}, {1, 1, {2}}}),
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("only 0 conditions fix derivatives of order < 1")));
  // Q(0), Q''(0), Q''(1) for a parabola: order 2 twice, order 1 never
  EXPECT_THAT(solve({{0, 0, {1}}, {0, 2, {1}}, {1, 2, {1}}}),
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("Pólya")));
}

TEST(segment, hermite_errors) {
  const std::vector<double> two{0, 1}, one{0}, none{}, bad{0, std::nan("")};
  EXPECT_THAT([&] { (void)splinekit::hermite_segment<double>(none, none, none, none); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("p0 is empty")));
  EXPECT_THAT([&] { (void)splinekit::hermite_segment<double>(two, two, one, two); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("t0 has 1")));
  EXPECT_THAT([&] { (void)splinekit::hermite_segment<double>(two, two, two, bad); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("t1[1] = nan is not finite")));
}

}  // namespace
