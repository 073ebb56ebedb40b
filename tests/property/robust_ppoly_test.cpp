// SPDX-License-Identifier: MIT
// ppoly's checks, and the checks the streaming cubic_spline construction makes on the way
// (cubic_spline.hpp checks x and y while it reads them, and hands its result to ppoly's
// unchecked constructor): the errors must be exactly the ones the separate checks
// (detail::require_function_data, then the end conditions, then ppoly's constructor) give,
// whatever the construction had computed before it noticed.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/detail/cubic_hermite.hpp>
#include <splinekit/error.hpp>
#include <splinekit/monotone.hpp>
#include <splinekit/ppoly.hpp>
#include <string>
#include <vector>

namespace sk = splinekit;

namespace {

constexpr double pinf = std::numeric_limits<double>::infinity();
constexpr double qnan = std::numeric_limits<double>::quiet_NaN();

// What the separate data check says about (x, y) ("" when it passes).
std::string data_check(const std::vector<double>& x, const std::vector<double>& y,
                       std::size_t cols) {
  try {
    sk::detail::require_function_data(std::span<const double>(x), std::span<const double>(y), cols,
                                      2, "cubic_spline");
    return "";
  } catch (const sk::invalid_input& e) {
    return e.what();
  }
}

// f throws invalid_input whose message is exactly `want`.
template <class F>
void expect_message(F&& f, const std::string& want) {
  EXPECT_THAT(f, testing::ThrowsMessage<sk::invalid_input>(testing::StrEq(want)));
}

std::vector<double> ramp(std::size_t n, double step) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = static_cast<double>(i) * step;
  return x;
}

}  // namespace

// K7: segments * order * dim wrapped in std::size_t (2 * (SIZE_MAX / 2 + 2) == 2), so two
// coefficients passed for a curve of dimension ~9.2e18.
TEST(robust_ppoly, K7_size_product_that_wraps_is_invalid_input) {
  const std::size_t huge = SIZE_MAX / 2 + 2;
  EXPECT_THAT(
      [&] {
        (void)sk::ppoly<double>({0, 1, 2}, {0, 0}, 1, huge);
      },
      testing::ThrowsMessage<sk::invalid_input>(testing::HasSubstr(std::to_string(huge))));
  // the same wrap through the order, and through order * dim together
  EXPECT_THROW((void)sk::ppoly<double>({0, 1, 2}, {0, 0}, huge, 1), sk::invalid_input);
  EXPECT_THROW((void)sk::ppoly<double>({0, 1}, {0}, std::size_t{1} << 32, std::size_t{1} << 32),
               sk::invalid_input);
  // products that fit are still compared with the count
  EXPECT_THROW((void)sk::ppoly<double>({0, 1, 2}, {0, 0, 0}, 1, 2), sk::invalid_input);
  EXPECT_NO_THROW((void)sk::ppoly<double>({0, 1, 2}, {0, 0, 0, 0}, 1, 2));
}

TEST(robust_ppoly, mul_fits_detects_every_wrap) {
  std::size_t out = 7;
  EXPECT_TRUE(sk::detail::mul_fits(0, SIZE_MAX, out));
  EXPECT_EQ(out, 0u);
  EXPECT_TRUE(sk::detail::mul_fits(SIZE_MAX, 1, out));
  EXPECT_EQ(out, SIZE_MAX);
  EXPECT_TRUE(sk::detail::mul_fits(std::size_t{1} << 31, std::size_t{1} << 32, out));
  EXPECT_FALSE(sk::detail::mul_fits(std::size_t{1} << 32, std::size_t{1} << 32, out));
  EXPECT_FALSE(sk::detail::mul_fits(SIZE_MAX / 3 + 1, 3, out));
  EXPECT_TRUE(sk::detail::mul_fits(SIZE_MAX / 3, 3, out));
}

// Invalid x or y anywhere (first, middle, last point; each column count of the compile-time
// and the generic paths; each end condition): the message is the separate check's.
TEST(robust_ppoly, cubic_spline_bad_data_reports_the_data_check) {
  using end = sk::cubic_end<double>;
  const std::vector<end> ends{end::natural(), end::not_a_knot(), end::first_derivative(),
                              end::second_derivative()};
  const double bads[] = {qnan, pinf, -pinf};
  int checked = 0;
  for (std::size_t cols : {1u, 2u, 3u, 5u})
    for (std::size_t n : {2u, 3u, 4u, 70u, 200u})
      for (std::size_t at : {std::size_t{0}, n / 2, n - 1})
        for (double bad : bads)
          for (int which = 0; which < 4; ++which) {
            std::vector<double> x = ramp(n, 0.5), y(n * cols);
            for (std::size_t i = 0; i < y.size(); ++i) y[i] = static_cast<double>(i % 7) - 3.0;
            if (which == 0) x[at] = bad;                    // not finite
            if (which == 1 && at > 0) x[at] = x[at - 1];    // duplicate
            if (which == 1 && at == 0) x[0] = x[1] + 1.0;   // unsorted
            if (which == 2) y[at * cols + cols - 1] = bad;  // last column of point `at`
            if (which == 3) {                               // both: x reported first
              x[at] = bad;
              y[0] = bad;
            }
            const std::string want = data_check(x, y, cols);
            ASSERT_FALSE(want.empty());
            for (const end& e : ends) {
              SCOPED_TRACE(testing::Message() << "cols " << cols << " n " << n << " at " << at);
              expect_message([&] { (void)sk::cubic_spline<double>(x, y, cols, e, end::natural()); },
                             want);
              ++checked;
            }
          }
  EXPECT_GT(checked, 1000);
}

// A bad end value together with bad data: the data check comes first, as before.
TEST(robust_ppoly, cubic_spline_data_errors_precede_end_value_errors) {
  using end = sk::cubic_end<double>;
  std::vector<double> x = ramp(5, 1.0), y{0, 1, 0, 1, 0};
  const end bad_end = end::first_derivative({1.0, 2.0});  // 2 values for 1 column
  EXPECT_THAT([&] { (void)sk::cubic_spline<double>(x, y, 1, bad_end, end::natural()); },
              testing::ThrowsMessage<sk::invalid_input>(testing::HasSubstr("left end condition")));
  x[3] = qnan;
  expect_message([&] { (void)sk::cubic_spline<double>(x, y, 1, bad_end, end::natural()); },
                 data_check(x, y, 1));
  const end nan_end = end::second_derivative({qnan});
  x[3] = 3.0;
  y[4] = pinf;
  expect_message([&] { (void)sk::cubic_spline<double>(x, y, 1, end::natural(), nan_end); },
                 data_check(x, y, 1));
  // n = 1 with not-a-knot ends: the chord slope of bad data never reaches the user
  const std::vector<double> x2{0, qnan}, y2{0, 1};
  expect_message([&] { (void)sk::cubic_spline<double>(x2, y2, 1); }, data_check(x2, y2, 1));
}

// Valid data whose coefficients overflow (a large jump over a tiny span, K8): numerical_error
// naming the segment and its width, from every Hermite-form constructor and every path of
// the cubic spline (serial sweep, lanes, periodic), never invalid_input about a coefficient
// the caller did not pass.
TEST(robust_ppoly, cubic_spline_overflowing_coefficients_are_reported) {
  using testing::HasSubstr;
  const std::vector<double> x{0, 1e-300, 1}, y{0, 1e300, 0};
  EXPECT_THAT([&] { (void)sk::natural_cubic_spline<double>(x, y); },
              testing::ThrowsMessage<sk::numerical_error>(testing::AllOf(
                  HasSubstr("cubic_spline: segment 0 from x = 0 to 1e-300 (width 1e-300)"),
                  HasSubstr("rescale x"))));
  EXPECT_THAT([&] { (void)sk::pchip<double>(x, y); },
              testing::ThrowsMessage<sk::numerical_error>(HasSubstr("pchip: segment 0 ")));
  EXPECT_THAT([&] { (void)sk::akima<double>(x, y); },
              testing::ThrowsMessage<sk::numerical_error>(HasSubstr("akima: segment ")));
  // periodic (cyclic solve, then the shared Hermite step)
  const std::vector<double> xp{0, 1e-300, 1, 2}, yp{0, 1e300, 0, 0};
  EXPECT_THAT(
      [&] {
        (void)sk::cubic_spline<double>(xp, yp, 1, sk::cubic_end<double>::periodic(),
                                       sk::cubic_end<double>::periodic());
      },
      testing::ThrowsMessage<sk::numerical_error>(HasSubstr("cubic_spline: segment 0 ")));
  // long input (the lanes), the tiny span deep inside
  std::vector<double> xl(20000), yl(20000, 0.0);
  for (std::size_t i = 0; i < xl.size(); ++i) xl[i] = static_cast<double>(i);
  xl[12345] = std::nextafter(xl[12344], 2e4);  // a span of 1 ulp
  yl[12345] = 1e300;
  EXPECT_THAT([&] { (void)sk::natural_cubic_spline<double>(xl, yl); },
              testing::ThrowsMessage<sk::numerical_error>(HasSubstr("cubic_spline: segment ")));
}

// Spans whose reciprocal is not a normal number (a subnormal width: 1 / h = inf) are valid
// input: the Hermite step divides there instead of multiplying by 1 / h (a flat segment
// would give 0 * inf = NaN), on the serial sweep, in the lanes, and in PCHIP and Akima.
TEST(robust_ppoly, subnormal_spans_are_valid_input) {
  const std::vector<double> x{0, 1e-310, 1, 2}, y{1, 1, 1, 1};
  for (const auto& s :
       {sk::natural_cubic_spline<double>(x, y), sk::pchip<double>(x, y), sk::akima<double>(x, y)}) {
    for (const double c : s.coefficients()) ASSERT_TRUE(std::isfinite(c));
    for (const double u : {0.0, 5e-311, 1e-310, 0.5, 1.5, 2.0}) EXPECT_EQ(s(u)[0], 1.0) << u;
  }
  const std::vector<float> xf{0, 1e-40f, 1, 2}, yf{1, 1, 1, 1};
  const auto f = sk::natural_cubic_spline<float>(xf, yf);
  for (const float c : f.coefficients()) ASSERT_TRUE(std::isfinite(c));
  EXPECT_EQ(f(0.5f)[0], 1.0f);
  // long input: the lanes, with and without streaming stores
  std::vector<double> xl(20000), yl(20000, 1.0);
  for (std::size_t i = 0; i < xl.size(); ++i) xl[i] = static_cast<double>(i);
  xl[1] = 1e-310;
  const auto l = sk::natural_cubic_spline<double>(xl, yl);
  for (const double c : l.coefficients()) ASSERT_TRUE(std::isfinite(c));
  EXPECT_EQ(l(0.5)[0], 1.0);
  EXPECT_EQ(l(12345.5)[0], 1.0);
}

// The unchecked result is the object the checked constructor builds from the same values.
TEST(robust_ppoly, streamed_result_equals_the_checked_construction) {
  for (std::size_t cols : {1u, 3u, 6u}) {
    const std::size_t n = 300;
    std::vector<double> x(n), y(n * cols);
    for (std::size_t i = 0; i < n; ++i)
      x[i] = static_cast<double>(i) + 0.25 * static_cast<double>(i % 3);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = static_cast<double>((i * 7919) % 101) / 17.0;
    const auto s = sk::cubic_spline<double>(x, y, cols);
    const std::vector<double> bx(s.breakpoints().begin(), s.breakpoints().end());
    const std::vector<double> c(s.coefficients().begin(), s.coefficients().end());
    const sk::ppoly<double> checked(bx, c, 4, cols);
    EXPECT_EQ(bx, x);
    EXPECT_EQ(checked.segments(), n - 1);
    EXPECT_EQ(s.dim(), cols);
    EXPECT_EQ(s.order(), 4u);
    for (double u : {0.0, 1.3, 150.5}) EXPECT_EQ(s(u), checked(u));
    // At the last key the interpolant returns its datum exactly (its end expansion,
    // detail/ppoly.hpp); the ppoly rebuilt from the coefficients has none and rounds there
    // by Horner's rule at s = h: a few ulps of the terms (|y| <= 6), held to 1e-13.
    const std::vector<double> last(y.end() - static_cast<std::ptrdiff_t>(cols), y.end());
    EXPECT_EQ(s(x.back()), last);
    for (std::size_t k = 0; k < cols; ++k) EXPECT_NEAR(checked(x.back())[k], last[k], 1e-13);
  }
}
