// SPDX-License-Identifier: MIT
// pchip, akima, makima: hand-derived slopes exactly (rational), shape preservation, makima's
// relation to akima, and the error messages.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <splinekit/monotone.hpp>
#include <splinekit/rational.hpp>
#include <utility>
#include <vector>

namespace {

using splinekit::rational;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::vector<rational> q(std::initializer_list<long long> v) {
  std::vector<rational> out;
  for (long long e : v) out.emplace_back(e);
  return out;
}
rational slope(const splinekit::ppoly<rational>& s, long long x) {
  return s.derivative(rational(x))[0];
}

TEST(pchip, slopes_by_hand) {
  // x = 0, 1, 2; y = 0, 1, 3: m = 1, 2; h = 1, 1.
  // inside: w1 = w2 = 3, d1 = 6 / (3/1 + 3/2) = 4/3 (weighted harmonic mean)
  // ends: d0 = ((2 + 1) 1 - 1 * 2) / 2 = 1/2, d2 = ((2 + 1) 2 - 1) / 2 = 5/2
  const auto s = splinekit::pchip<rational>(q({0, 1, 2}), q({0, 1, 3}));
  EXPECT_EQ(slope(s, 0), rational(1, 2));
  EXPECT_EQ(slope(s, 1), rational(4, 3));
  EXPECT_EQ(slope(s, 2), rational(5, 2));
}

TEST(pchip, extrema_and_end_rules) {
  // a local maximum at x = 1 gets slope 0; at the end m0 = 2, m1 = -1 give
  // ((2h0 + h1) m0 - h0 m1) / (h0 + h1) = 7/2: the signs of m differ, but 7/2 <= 3 |m0|: kept.
  const auto s = splinekit::pchip<rational>(q({0, 1, 2}), q({0, 2, 1}));
  EXPECT_EQ(slope(s, 1), rational(0));
  EXPECT_EQ(slope(s, 0), rational(7, 2));
  // m0 = 1, m1 = -5: d0 = (3 - (-5)) / 2 = 4 > 3 |m0| with a sign change: limited to 3 m0.
  const auto t = splinekit::pchip<rational>(q({0, 1, 2}), q({0, 1, -4}));
  EXPECT_EQ(slope(t, 0), rational(3));
  // m0 = 1, m1 = 5: d0 = (3 - 5) / 2 = -1 has the wrong sign: set to 0.
  const auto u = splinekit::pchip<rational>(q({0, 1, 2}), q({0, 1, 6}));
  EXPECT_EQ(slope(u, 0), rational(0));
  // two points: the line
  const auto l = splinekit::pchip<rational>(q({1, 3}), q({1, 5}));
  EXPECT_EQ(l(rational(2))[0], rational(3));
}

TEST(pchip, monotone_data_gives_a_monotone_curve) {
  const std::vector<double> x{0, 0.1, 0.5, 2, 2.1, 4, 7}, y{0, 0, 0.1, 5, 5.05, 9, 9};
  const auto s = splinekit::pchip<double>(x, y);
  double prev = s(0.0)[0];
  for (double t = 0.001; t <= 7; t += 0.001) {
    const double v = s(t)[0];
    // no decrease beyond rounding (1e-14 of the data's range 9)
    EXPECT_GE(v, prev - 1e-13) << t;
    EXPECT_GE(v, -1e-13);
    EXPECT_LE(v, 9 + 1e-13);
    prev = v;
  }
}

TEST(akima, slopes_by_hand) {
  // x = 0..5, y = 0 0 0 1 2 3: d = 0 0 1 1 1, extrapolated d_-1 = d_-2 = 0, d_5 = d_6 = 1.
  // node 2: both Akima weights vanish (d_0 = d_1, d_2 = d_3): the mean (0 + 1) / 2 = 1/2.
  // node 1: f1 = |d_2 - d_1| = 1, f2 = |d_0 - d_-1| = 0: slope d_0 = 0.
  const auto x = q({0, 1, 2, 3, 4, 5}), y = q({0, 0, 0, 1, 2, 3});
  const auto a = splinekit::akima<rational>(x, y);
  EXPECT_EQ(slope(a, 1), rational(0));
  EXPECT_EQ(slope(a, 2), rational(1, 2));
  EXPECT_EQ(slope(a, 3), rational(1));
  // makima: node 2: w1 = |d3 - d2| + |d3 + d2| / 2 = 1, w2 = |d1 - d0| + |d1 + d0| / 2 = 0:
  // slope d_1 = 0; so the flat run stays flat.
  const auto m = splinekit::makima<rational>(x, y);
  EXPECT_EQ(slope(m, 2), rational(0));
  EXPECT_EQ(slope(m, 3), rational(1));
  // Akima undershoots the flat run on [1, 2]; makima does not.
  EXPECT_LT(a(rational(3, 2))[0], rational(0));
  for (rational t(0); t <= rational(2); t += rational(1, 16)) EXPECT_EQ(m(t)[0], rational(0));
}

TEST(makima, equals_akima_where_the_added_terms_vanish) {
  // y steps by (-1)^i h_i, so every slope is +1 or -1 and d_i + d_{i+1} = 0 inside: makima's
  // extra terms vanish at nodes 2..n-2, and there the two agree (exactly, with rational).
  const auto x = q({0, 1, 3, 4, 7, 8, 10, 13});
  std::vector<rational> y{rational(0)};
  for (std::size_t i = 1; i < x.size(); ++i)
    y.push_back(y.back() + (i % 2 == 1 ? 1 : -1) * (x[i] - x[i - 1]));
  const auto a = splinekit::akima<rational>(x, y), m = splinekit::makima<rational>(x, y);
  for (std::size_t i = 2; i + 2 < x.size(); ++i)
    EXPECT_EQ(a.derivative(x[i])[0], m.derivative(x[i])[0]) << i;
  // at the ends the extrapolated slopes differ, so do the results
  EXPECT_NE(a.derivative(x[0])[0], m.derivative(x[0])[0]);
}

TEST(makima, step_data_does_not_overshoot) {
  const std::vector<double> x{0, 1, 2, 3, 4, 5, 6, 7}, y{0, 0, 0, 0, 1, 1, 1, 1};
  const auto m = splinekit::makima<double>(x, y);
  for (double t = 0; t <= 7; t += 0.01) {
    const double v = m(t)[0];
    EXPECT_GE(v, 0.0) << t;  // flat runs stay exactly flat; the step itself is monotone
    EXPECT_LE(v, 1.0) << t;
  }
}

template <class T>
class monotone_typed : public ::testing::Test {};
using reals = ::testing::Types<float, double>;
TYPED_TEST_SUITE(monotone_typed, reals);

TYPED_TEST(monotone_typed, all_reproduce_linear_data_and_interpolate) {
  using T = TypeParam;
  const std::vector<T> x{0, T(0.5), 2, T(3.25), 7}, y{-1, T(0.5), 5, T(8.75), 20};  // 3x - 1
  const T tol = 64 * std::numeric_limits<T>::epsilon() * 20;  // 64 ulp at |y| <= 20
  for (const auto& s :
       {splinekit::pchip<T>(x, y), splinekit::akima<T>(x, y), splinekit::makima<T>(x, y)}) {
    for (T t = 0; t <= 7; t += T(0.125)) EXPECT_NEAR(s(t)[0], 3 * t - 1, tol) << t;
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(s(x[i])[0], y[i], tol);
  }
}

TEST(monotone, errors) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> x3{0, 1, 2}, bad{0, 2, 1}, dup{0, 1, 1}, y3{0, 1, 0}, y2{0, 1};
  const std::vector<double> ynan{0, nan, 0}, one{0};
  EXPECT_THAT([&] { (void)splinekit::pchip(bad, y3); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("(unsorted)")));
  EXPECT_THAT(
      [&] { (void)splinekit::akima(dup, y3); },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("x[1] = 1 and x[2] = 1 (duplicate)")));
  EXPECT_THAT([&] { (void)splinekit::makima(x3, ynan); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("y[1][0] = nan is not finite")));
  EXPECT_THAT(
      [&] { (void)splinekit::pchip(one, one); },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("pchip needs at least 2 points, got 1")));
  EXPECT_THAT([&] { (void)splinekit::akima(x3, y2); },
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("akima: y has 2 values, but 3 points of 1 columns need 3")));
  EXPECT_THAT([&] { (void)splinekit::makima(x3, y3, 0); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("columns = 0")));
}

}  // namespace
