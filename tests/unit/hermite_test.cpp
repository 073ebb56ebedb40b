// SPDX-License-Identifier: MIT
// hermite_spline: the scope text's basis matrix, tangent scaling on non-unit intervals,
// incoming/outgoing tangents, closed curves, errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <splinekit/hermite.hpp>
#include <splinekit/rational.hpp>
#include <vector>

using splinekit::rational;
using ::testing::HasSubstr;

TEST(hermite, one_segment_is_the_scope_text_basis_matrix) {
  // P_k = (0, 2), P_{k+1} = (1, 3), P'_k = (-1, -3), P'_{k+1} = (-3, -2): the exercise's data.
  const std::vector<rational> p{0, 2, 1, 3}, m{-1, -3, -3, -2};
  const splinekit::hermite_spline<rational> h(p, m, 2);
  const auto q = h.segment(0);
  EXPECT_EQ(q.a, (std::vector<rational>{-6, -7}));
  EXPECT_EQ(q.b, (std::vector<rational>{8, 11}));
  // The ppoly form has the same coefficients on the unit interval (ascending powers).
  EXPECT_EQ(to_ppoly(h).coefficient(0, 3, 0), rational(-6));
  EXPECT_EQ(to_ppoly(h).coefficient(0, 2, 1), rational(11));
}

TEST(hermite, tangents_are_derivatives_in_the_key_parameter) {
  // y = u^3 on keys 0, 2, 5: values and slopes 3u^2 reproduce the cubic exactly.
  const std::vector<rational> u{0, 2, 5}, p{0, 8, 125}, m{0, 12, 75};
  const splinekit::hermite_spline<rational> h(p, m, 1, {.keys = u});
  for (long long k = 0; k <= 10; ++k) {
    const rational x = rational(k) / rational(2);
    EXPECT_EQ(h(x)[0], x * x * x);
    EXPECT_EQ(h.derivative(x)[0], rational(3) * x * x);
  }
  // segment(1): local v in [0, 1] on [2, 5], tangents times h = 3.
  const auto q = h.segment(1);
  EXPECT_EQ(q.c[0], rational(36));
  EXPECT_EQ(q.d[0], rational(8));
  EXPECT_EQ(q.a[0] + q.b[0] + q.c[0] + q.d[0], rational(125));
}

TEST(hermite, separate_tangents_break_c1_only_where_they_differ) {
  const std::vector<double> p{0, 1, 0}, in{1, 2, 3}, out{1, -2, 3};
  const splinekit::hermite_spline<double> h(p, in, out, 1);
  std::vector<double> left(1);
  to_ppoly(h).eval_segment(0, 1.0, left, 1);
  EXPECT_EQ(left[0], 2.0);                // arrives with the incoming tangent
  EXPECT_EQ(h.derivative(1.0)[0], -2.0);  // leaves with the outgoing one
  EXPECT_EQ(h(1.0)[0], 1.0);
}

TEST(hermite, closed_curve_adds_the_closing_segment) {
  const std::vector<std::array<double, 2>> p{{1, 0}, {0, 1}, {-1, 0}, {0, -1}},
      m{{0, 1}, {-1, 0}, {0, -1}, {1, 0}};
  const splinekit::hermite_spline<double> h(p, m, {.closed = true});
  EXPECT_EQ(h.segments(), 4u);
  EXPECT_EQ(h.domain().hi, 4.0);
  EXPECT_EQ(h(4.0), (std::vector<double>{1, 0}));
  EXPECT_EQ(h.derivative(4.0), (std::vector<double>{0, 1}));
}

TEST(hermite, errors_name_sizes_and_values) {
  const std::vector<double> p{0, 0, 1, 1}, m{1, 1, 1, 1};
  try {
    splinekit::hermite_spline<double> h(p, std::vector<double>{1, 1, 1}, 2);
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("points has 4 values, incoming tangents 3"));
  }
  try {
    splinekit::hermite_spline<double> h(
        p, std::vector<double>{1, 1, 1, std::numeric_limits<double>::quiet_NaN()}, 2);
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("incoming tangents[1][1] = nan is not finite"));
  }
  try {
    splinekit::hermite_spline<double> h(p, m, 2, {.keys = {1, 0}});
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("keys[0] = 1 and keys[1] = 0 (unsorted)"));
  }
  try {
    splinekit::hermite_spline<double> h(p, m, 2, {.keys = {0, 1}, .closed = true});
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("points of a closed curve need 3"));
  }
  try {
    splinekit::hermite_spline<double> h(p, m, 3);
    FAIL() << "expected invalid_input";
  } catch (const splinekit::invalid_input& e) {
    EXPECT_THAT(e.what(), HasSubstr("not a multiple of dim = 3"));
  }
  try {
    // A segment of length 1e-300: 1/h^2 overflows.
    splinekit::hermite_spline<double> h(std::vector<double>{0, 1}, std::vector<double>{0, 0}, 1,
                                        {.keys = {0, 1e-300}});
    FAIL() << "expected numerical_error";
  } catch (const splinekit::numerical_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("is too short"));
  }
  const splinekit::hermite_spline<double> h(p, m, 2);
  EXPECT_THROW((void)h.segment(1), splinekit::invalid_input);
  EXPECT_THROW((void)h.point(2), splinekit::invalid_input);
  EXPECT_THROW((void)h(std::numeric_limits<double>::quiet_NaN()), splinekit::out_of_domain);
  EXPECT_EQ(h(2.0, splinekit::boundary::clamp), (std::vector<double>{1, 1}));
}
