// SPDX-License-Identifier: MIT
// ppoly: the scope text's Q(u) = (u, u^2 - u), segment lookup at and beside breakpoints,
// derivatives (values and as a ppoly), left limits via eval_segment, exactness, errors.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <splinekit/detail/storage.hpp>
#include <splinekit/ppoly.hpp>
#include <splinekit/rational.hpp>
#include <string>
#include <vector>

namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ppoly, scope_text_boundary_condition_example) {
  // Q(u) = (u, u^2 - u): Q(0) = 0, Q'(0) = (1, -1), Q(1) = (1, 0). Coefficients ascending.
  const splinekit::ppoly<double> q({0, 1}, {0, 0, 1, -1, 0, 1}, 3, 2);
  EXPECT_EQ(q(0.0), (std::vector<double>{0, 0}));
  EXPECT_EQ(q(1.0), (std::vector<double>{1, 0}));
  EXPECT_EQ(q(0.5), (std::vector<double>{0.5, -0.25}));
  EXPECT_EQ(q.derivative(0.0), (std::vector<double>{1, -1}));
  EXPECT_EQ(q.derivative(0.25, 2), (std::vector<double>{0, 2}));
  EXPECT_EQ(q.derivative(0.25, 3), (std::vector<double>{0, 0}));
  EXPECT_EQ(q.degree(), 2);
}

TEST(ppoly, segments_are_half_open_and_the_last_is_closed) {
  // Two segments: 1 + s on [0, 1), then 5 - 2s on [1, 3] (a jump at 1).
  const splinekit::ppoly<double> q({0, 1, 3}, {1, 1, 5, -2}, 2, 1);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(q.find_segment(0.0), 0U);
  EXPECT_EQ(q.find_segment(std::nextafter(1.0, -inf)), 0U);
  EXPECT_EQ(q.find_segment(1.0), 1U);
  EXPECT_EQ(q.find_segment(std::nextafter(1.0, inf)), 1U);
  EXPECT_EQ(q.find_segment(3.0), 1U);
  EXPECT_EQ(q.find_segment(-5.0), 0U);
  EXPECT_EQ(q.find_segment(10.0), 1U);
  EXPECT_EQ(q(1.0)[0], 5.0);  // right segment at a breakpoint
  EXPECT_EQ(q(3.0)[0], 1.0);  // last segment at the end
  std::vector<double> left(1);
  q.eval_segment(0, 1.0, left);  // left limit at x = 1
  EXPECT_EQ(left[0], 2.0);
  EXPECT_EQ(q(-1.0, splinekit::boundary::extrapolate)[0], 0.0);
  EXPECT_EQ(q(4.0, splinekit::boundary::extrapolate)[0], -1.0);
  EXPECT_EQ(q(4.0, splinekit::boundary::clamp)[0], 1.0);
  EXPECT_THAT([&] { (void)q(3.5); },
              ThrowsMessage<std::exception>(HasSubstr("u = 3.5 is outside the domain [0, 3]")));
  EXPECT_THROW((void)q(std::numeric_limits<double>::quiet_NaN(), splinekit::boundary::extrapolate),
               splinekit::out_of_domain);
}

TEST(ppoly, derivative_curve_matches_derivative) {
  const splinekit::ppoly<double> q({0, 0.5, 2}, {1, -2, 3, 4, 0.5, 0, -1, 2}, 4, 1);
  const auto d1 = q.derivative_curve(1), d2 = q.derivative_curve(2), d5 = q.derivative_curve(5);
  EXPECT_EQ(d1.order(), 3U);
  for (int k = 0; k <= 16; ++k) {
    const double u = k / 8.0;
    EXPECT_EQ(d1(u)[0], q.derivative(u, 1)[0]) << u;  // same Horner steps on the same numbers
    EXPECT_EQ(d2(u)[0], q.derivative(u, 2)[0]) << u;
    EXPECT_EQ(d5(u)[0], 0.0);
  }
}

// The coefficients may come as anything a std::vector<double> converts from (the storage is
// a vector of another allocator type): lvalues, rvalues, braced and named initializer lists,
// types with a conversion operator, and the library's own storage type.
TEST(ppoly, constructor_accepts_what_converts_to_a_vector) {
  const std::vector<double> x{0, 1}, c{1, 2};
  struct conv {
    operator std::vector<double>() const { return {1, 2}; }
  };
  const std::initializer_list<double> il{1, 2};
  splinekit::detail::uninit_vector<double> own(2);
  own[0] = 1;
  own[1] = 2;
  std::vector<double> moved = c;
  const std::vector<splinekit::ppoly<double>> all{
      splinekit::ppoly<double>(x, c, 2, 1),
      splinekit::ppoly<double>(x, std::move(moved), 2, 1),
      splinekit::ppoly<double>(x, {1, 2}, 2, 1),
      splinekit::ppoly<double>(x, il, 2, 1),
      splinekit::ppoly<double>(x, conv{}, 2, 1),
      splinekit::ppoly<double>(x, std::move(own), 2, 1),
  };
  for (const auto& p : all) {
    ASSERT_EQ(p.coefficients().size(), 2u);
    EXPECT_EQ(p.coefficients()[0], 1.0);
    EXPECT_EQ(p.coefficients()[1], 2.0);
    EXPECT_EQ(p(0.5)[0], 2.0);
  }
  const splinekit::ppoly<double> copy = all[0];
  EXPECT_EQ(copy(0.25)[0], 1.5);
}

TEST(ppoly, exact_in_rational) {
  using splinekit::rational;
  const rational third = rational(1) / rational(3);
  const splinekit::ppoly<rational> q({0, third, 1}, {1, third, 0, 2, -1, 3}, 3, 1);
  // Segment 1 at u = 1/2: s = 1/6, 2 - 1/6 + 3/36 = 23/12.
  EXPECT_EQ(q(rational(1) / rational(2))[0], rational(23) / rational(12));
  EXPECT_EQ(q.derivative(rational(1) / rational(2))[0], rational(-1) + rational(6) / rational(6));
}

TEST(ppoly, errors_name_the_value_and_index) {
  EXPECT_THAT(
      [] {
        splinekit::ppoly<double>({0, 1, 1}, {0, 0}, 1, 1);
      },
      ThrowsMessage<std::exception>(
          HasSubstr("breakpoints[1] = 1 and breakpoints[2] = 1 (duplicate)")));
  EXPECT_THAT(
      [] {
        splinekit::ppoly<double>({0, 2, 1}, {0, 0}, 1, 1);
      },
      ThrowsMessage<std::exception>(
          HasSubstr("breakpoints[1] = 2 and breakpoints[2] = 1 (unsorted)")));
  EXPECT_THAT(
      [] {
        splinekit::ppoly<double>({0, std::numeric_limits<double>::quiet_NaN()}, {0}, 1, 1);
      },
      ThrowsMessage<std::exception>(HasSubstr("breakpoints[1] = nan is not finite")));
  EXPECT_THAT(
      [] {
        splinekit::ppoly<double>({0, 1}, {0, 0, 0}, 2, 1);
      },
      ThrowsMessage<std::exception>(
          HasSubstr("coefficients has 3 values; 1 segments of order 2 in 1 dimensions need 2")));
  EXPECT_THAT(
      [] {
        splinekit::ppoly<double>({0, 1}, {0, std::numeric_limits<double>::infinity()}, 2, 1);
      },
      ThrowsMessage<std::exception>(HasSubstr("coefficients[1] = inf is not finite")));
  EXPECT_THAT([] { splinekit::ppoly<double>({0}, {}, 1, 1); },
              ThrowsMessage<std::exception>(HasSubstr("at least 2 breakpoints, got 1")));
  EXPECT_THAT(
      [] {
        splinekit::ppoly<double>({0, 1}, {0}, 0, 1);
      },
      ThrowsMessage<std::exception>(HasSubstr("order = 0")));
  EXPECT_THAT(
      [] {
        splinekit::ppoly<double>({0, 1}, {0}, 1, 0);
      },
      ThrowsMessage<std::exception>(HasSubstr("dim = 0")));
  const splinekit::ppoly<double> q({0, 1}, {0, 1}, 2, 1);
  EXPECT_THAT([&] { (void)q.derivative(0.5, -1); },
              ThrowsMessage<std::exception>(HasSubstr("derivative order = -1")));
}

}  // namespace
