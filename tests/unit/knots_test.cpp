// SPDX-License-Identifier: MIT
// knot_vector: validation and its messages, the constructors, the domain, multiplicities,
// breakpoints, and span lookup at every knot, on both nextafter sides and at the right end.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <splinekit/knots.hpp>
#include <splinekit/rational.hpp>
#include <string>
#include <utility>
#include <vector>

namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

template <class T>
class knots_test : public ::testing::Test {};
using reals = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(knots_test, reals);

// The half-open span rule, checked at u: t_k <= u < t_{k+1} inside the domain; at the right
// end the last non-empty span, whose right knot is the domain's end.
template <class T>
void expect_span_rule(const splinekit::knot_vector<T>& t, T u) {
  const std::size_t k = t.find_span(u);
  const auto d = t.domain();
  const auto p = static_cast<std::size_t>(t.degree());
  ASSERT_GE(k, p);
  ASSERT_LT(k, t.count());
  EXPECT_LT(t[k], t[k + 1]) << "empty span at u = " << u;
  if (u < d.hi) {
    EXPECT_LE(t[k], u) << "u = " << u;
    EXPECT_LT(u, t[k + 1]) << "u = " << u;
  } else {
    EXPECT_EQ(t[k + 1], d.hi);
    EXPECT_LE(t[k], u);
  }
}

TYPED_TEST(knots_test, span_lookup_at_every_knot_and_both_nextafter_sides) {
  using T = TypeParam;
  const T inf = std::numeric_limits<T>::infinity();
  const std::vector<std::vector<T>> cases{
      {0, 1, 2, 3, 4},                                        // p = 1, uniform
      {0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 3},                      // p = 3, clamped, a double knot
      {0, 0, 0, T(0.25), T(0.25), T(0.25), T(0.5), 1, 1, 1},  // p = 2, interior mult. p + 1
      {-3, -1, T(-0.5), 0, 0, T(0.1), 2, 7, 8, 9},            // p = 2, unclamped non-uniform
      {0, 1},                                                 // p = 0
      {0, 0, 1, 1, 2, 3, 3},  // p = 1, interior knot of multiplicity p + 1 (a jump)
  };
  const int degrees[] = {1, 3, 2, 2, 0, 1};
  for (std::size_t c = 0; c < cases.size(); ++c) {
    SCOPED_TRACE(c);
    const splinekit::knot_vector<T> t(cases[c], degrees[c]);
    const auto d = t.domain();
    for (std::size_t i = 0; i < t.size(); ++i) {
      const T x = t[i];
      for (const T u : {x, std::nextafter(x, -inf), std::nextafter(x, inf)})
        if (d.contains(u)) expect_span_rule(t, u);
    }
    expect_span_rule(t, d.hi);
    expect_span_rule(t, d.lo);
  }
}

TYPED_TEST(knots_test, span_lookup_outside_the_domain_uses_the_end_spans) {
  using T = TypeParam;
  const splinekit::knot_vector<T> t({0, 0, 0, 1, 2, 2, 3, 3, 3}, 2);
  EXPECT_EQ(t.find_span(T(-5)), 2U);
  EXPECT_EQ(t.find_span(std::nextafter(T(0), T(-1))), 2U);
  // Last non-empty span is [2, 3) at index 5 (knots[5] = 2, knots[6] = 3).
  EXPECT_EQ(t.find_span(T(3)), 5U);
  EXPECT_EQ(t.find_span(T(100)), 5U);
  EXPECT_EQ(t.find_span(std::nextafter(T(2), T(0))), 3U);  // [1, 2)
  EXPECT_EQ(t.find_span(T(2)), 5U);                        // [2, 3): the empty [2,2) skipped
}

TYPED_TEST(knots_test, domain_multiplicity_and_breakpoints) {
  using T = TypeParam;
  const splinekit::knot_vector<T> t({0, 0, 0, 1, 1, 2, 4, 4, 4}, 2);
  EXPECT_EQ(t.domain().lo, T(0));
  EXPECT_EQ(t.domain().hi, T(4));
  EXPECT_EQ(t.count(), 6U);
  EXPECT_EQ(t.multiplicity(T(0)), 3U);
  EXPECT_EQ(t.multiplicity(T(1)), 2U);
  EXPECT_EQ(t.multiplicity(T(2)), 1U);
  EXPECT_EQ(t.multiplicity(T(3)), 0U);
  // No epsilon snapping: the neighbour of a knot is not the knot.
  EXPECT_EQ(t.multiplicity(std::nextafter(T(1), T(2))), 0U);
  EXPECT_TRUE(t.is_clamped());
  EXPECT_EQ(t.breakpoints(), (std::vector<T>{0, 1, 2, 4}));
  EXPECT_FALSE(splinekit::knot_vector<T>({0, 1, 2, 3, 4}, 1).is_clamped());
}

TYPED_TEST(knots_test, uniform_and_clamped) {
  using T = TypeParam;
  const auto u = splinekit::knot_vector<T>::uniform(3, 1);
  EXPECT_EQ(u.vector(), (std::vector<T>{0, 1, 2, 3, 4}));
  EXPECT_EQ(u.domain().lo, T(1));
  EXPECT_EQ(u.domain().hi, T(3));
  const auto c = splinekit::knot_vector<T>::clamped(5, 3);
  EXPECT_EQ(c.vector(), (std::vector<T>{0, 0, 0, 0, T(0.5), 1, 1, 1, 1}));
  const auto c2 = splinekit::knot_vector<T>::clamped(3, 2, T(-1), T(3));
  EXPECT_EQ(c2.vector(), (std::vector<T>{-1, -1, -1, 3, 3, 3}));
  const auto s = splinekit::knot_vector<T>::uniform(4, 2, T(10), T(0.5));
  EXPECT_EQ(s.vector(), (std::vector<T>{10, T(10.5), 11, T(11.5), 12, T(12.5), 13}));
}

TYPED_TEST(knots_test, averaging_follows_eq_9_8) {
  using T = TypeParam;
  const std::vector<T> params{0, 1, 3, 4, 6};
  const auto t = splinekit::knot_vector<T>::averaging(params, 2);
  // Interior knots (u_j + u_{j+1}) / 2 for j = 1, 2: 2 and 3.5.
  EXPECT_EQ(t.vector(), (std::vector<T>{0, 0, 0, 2, T(3.5), 6, 6, 6}));
  const auto t0 = splinekit::knot_vector<T>::averaging(params, 0);
  EXPECT_EQ(t0.vector(), (std::vector<T>{0, T(0.5), 2, T(3.5), 5, 6}));
}

TYPED_TEST(knots_test, periodic_knots_are_uniform_with_exact_ends) {
  using T = TypeParam;
  const auto t = splinekit::knot_vector<T>::periodic(4, 3);
  ASSERT_EQ(t.size(), 4U + 2 * 3 + 1);
  EXPECT_EQ(t.domain().lo, T(0));
  EXPECT_EQ(t.domain().hi, T(1));
  EXPECT_EQ(t.count(), 7U);  // 4 unique points + 3 repeated
  // Spacing 1/4 is exact in binary floating point, so every knot is exact.
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ(t[i], (static_cast<T>(i) - 3) / 4) << i;
}

TYPED_TEST(knots_test, inserted_adds_the_knot_in_order) {
  using T = TypeParam;
  const splinekit::knot_vector<T> t({0, 0, 1, 2, 2}, 1);
  EXPECT_EQ(t.inserted(T(0.5)).vector(), (std::vector<T>{0, 0, T(0.5), 1, 2, 2}));
  EXPECT_EQ(t.inserted(T(1), 1).multiplicity(T(1)), 2U);
  EXPECT_THAT([&] { (void)t.inserted(T(1), 2); },
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("it has multiplicity 1, so at most 1 more insertion(s) fit")));
  // Regression: a knot outside the domain was accepted, against the documented contract.
  EXPECT_THAT([&] { (void)t.inserted(T(5)); },
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("knot to insert 5 is outside the domain [0, 2]")));
  EXPECT_THAT([&] { (void)t.inserted(std::nextafter(T(0), T(-1))); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("is outside the domain [0, 2]")));
}

// --- errors ---------------------------------------------------------------------------------

TEST(knots_errors, decreasing_knot_names_both_values_and_indices) {
  EXPECT_THAT(
      [] {
        splinekit::knot_vector<double>({0, 1, 3, 2, 4, 5}, 1);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("knots[2] = 3 and knots[3] = 2")));
}

TEST(knots_errors, nan_and_inf_are_named_with_their_index) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT(
      [&] {
        splinekit::knot_vector<double>({0, 1, nan, 3}, 1);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("knots[2] = nan is not finite")));
  EXPECT_THAT(
      [&] {
        splinekit::knot_vector<double>({0, 1, 2, inf}, 1);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("knots[3] = inf is not finite")));
  EXPECT_THAT(
      [&] {
        splinekit::knot_vector<double>({-inf, 1, 2, 3}, 1);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("knots[0] = -inf is not finite")));
}

TEST(knots_errors, negative_degree) {
  EXPECT_THAT(
      [] {
        splinekit::knot_vector<double>({0, 1, 2}, -1);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("degree = -1 must be >= 0")));
  EXPECT_THAT([] { (void)splinekit::knot_vector<double>::uniform(4, -2); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("degree = -2")));
  EXPECT_THAT([] { (void)splinekit::knot_vector<double>::clamped(4, -1); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("degree = -1")));
}

TEST(knots_errors, too_few_knots_for_the_degree) {
  // Degree 3 with 6 knots would mean 2 control points: degree >= number of control points.
  EXPECT_THAT(
      [] {
        splinekit::knot_vector<double>({0, 0, 0, 1, 1, 1}, 3);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("degree 3 needs at least 8 knots")));
  EXPECT_THAT([] { (void)splinekit::knot_vector<double>::clamped(3, 3); },
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("degree 3 needs at least 4 control points, got 3")));
}

TEST(knots_errors, multiplicity_above_order_and_empty_domain) {
  EXPECT_THAT(
      [] {
        splinekit::knot_vector<double>({0, 1, 1, 1, 2, 3}, 1);
      },
      ThrowsMessage<splinekit::invalid_input>(
          HasSubstr("knots[1] = 1 has multiplicity 3, above degree + 1 = 2")));
  EXPECT_THAT(
      [] {
        splinekit::knot_vector<double>({0, 1, 1, 1, 1, 2}, 2);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("knots[1] = 1 has multiplicity 4")));
  // [t_p, t_n] empty: degree 1 on {0, 1, 1, 2} has domain [1, 1].
  EXPECT_THAT(
      [] {
        splinekit::knot_vector<double>({0, 1, 1, 2}, 1);
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("is empty")));
}

TEST(knots_errors, bad_constructor_arguments) {
  EXPECT_THAT([] { (void)splinekit::knot_vector<double>::uniform(4, 2, 0.0, 0.0); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("knot step = 0")));
  EXPECT_THAT([] { (void)splinekit::knot_vector<double>::clamped(4, 2, 1.0, 1.0); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("[1, 1]")));
  const std::vector<double> params{0, 2, 1};
  EXPECT_THAT([&] { (void)splinekit::knot_vector<double>::averaging(params, 1); },
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("parameters[1] = 2 and parameters[2] = 1")));
  EXPECT_THAT([] { (void)splinekit::knot_vector<double>::periodic(1, 1); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("got 1")));
}

TEST(knots_rational, exact_clamped_knots_and_spans) {
  using splinekit::rational;
  const auto t = splinekit::knot_vector<rational>::clamped(6, 2);
  EXPECT_EQ(t[3], rational(1) / rational(4));
  EXPECT_EQ(t[5], rational(3) / rational(4));
  EXPECT_EQ(t.find_span(rational(1)), 5U);
  EXPECT_EQ(t.find_span(rational(1) / rational(4)), 3U);
  EXPECT_EQ(t.find_span(rational(1) / rational(4) - rational(1) / rational(1000000)), 2U);
}

}  // namespace
