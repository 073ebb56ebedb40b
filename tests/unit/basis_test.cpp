// SPDX-License-Identifier: MIT
// Basis functions: the scope-text recursion `basis`, the efficient `basis_functions` and
// `basis_derivatives` (A2.2/A2.3), and the exact pieces of `basis_polynomial`, on textbook
// values; right-end behaviour; error messages.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/rational.hpp>
#include <string>
#include <vector>

namespace {

using splinekit::rational;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

rational q(int a, int b = 1) { return rational(a) / rational(b); }

template <class T>
class basis_test : public ::testing::Test {};
using reals = ::testing::Types<float, double>;
TYPED_TEST_SUITE(basis_test, reals);

TYPED_TEST(basis_test, uniform_cubic_at_a_knot_is_one_sixth_two_thirds_one_sixth) {
  using T = TypeParam;
  const splinekit::knot_vector<T> t({0, 1, 2, 3, 4, 5, 6, 7}, 3);
  std::vector<T> n(4);
  const T u = 3;
  splinekit::basis_functions(t, t.find_span(u), u, std::span<T>(n));
  // A few roundings of numbers of size 1: 4 ulp.
  const T tol = 4 * std::numeric_limits<T>::epsilon();
  EXPECT_NEAR(n[0], T(1) / 6, tol);
  EXPECT_NEAR(n[1], T(2) / 3, tol);
  EXPECT_NEAR(n[2], T(1) / 6, tol);
  EXPECT_NEAR(n[3], 0, tol);
  // The derivatives of the uniform cubic at a knot: -1/2, 0, 1/2, 0 and 1, -2, 1, 0.
  std::vector<T> d(4 * 4);
  splinekit::basis_derivatives(t, t.find_span(u), u, 3, std::span<T>(d));
  const T expect1[] = {T(-0.5), 0, T(0.5), 0}, expect2[] = {1, -2, 1, 0},
          expect3[] = {-1, 3, -3, 1};  // on [3, 4): the pieces -(u-3)^3/6 ... (u-3)^3/6
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(d[static_cast<std::size_t>(4 + j)], expect1[j], tol) << j;
    EXPECT_NEAR(d[static_cast<std::size_t>(8 + j)], expect2[j], tol) << j;
    EXPECT_NEAR(d[static_cast<std::size_t>(12 + j)], expect3[j], 4 * tol) << j;
  }
}

TYPED_TEST(basis_test, recursion_and_efficient_form_agree_on_a_clamped_quadratic) {
  using T = TypeParam;
  const std::vector<T> kv{0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5};  // The NURBS Book, ex. 2.3
  const splinekit::knot_vector<T> t(kv, 2);
  std::vector<T> n(3);
  for (int s = 0; s <= 100; ++s) {
    const T u = T(5) * static_cast<T>(s) / 100;
    const std::size_t k = t.find_span(u);
    splinekit::basis_functions(t, k, u, std::span<T>(n));
    for (std::size_t i = 0; i < t.count(); ++i) {
      const T want = (i + 2 >= k && i <= k) ? n[i + 2 - k] : T(0);
      // Both are O(p) roundings of values <= 1: 8 ulp.
      EXPECT_NEAR(splinekit::basis(std::span<const T>(kv), 2, i, u), want,
                  8 * std::numeric_limits<T>::epsilon())
          << "i = " << i << ", u = " << u;
    }
  }
  // The book's value N_{4,2}(5/2) = 1/8 (span [2, 3)).
  EXPECT_NEAR(splinekit::basis(std::span<const T>(kv), 2, 4, T(2.5)), T(0.125),
              4 * std::numeric_limits<T>::epsilon());
}

TYPED_TEST(basis_test, right_end_of_a_clamped_domain_sums_to_one) {
  using T = TypeParam;
  for (int p = 0; p <= 5; ++p) {
    const auto t = splinekit::knot_vector<T>::clamped(8, p);
    const T u = t.domain().hi;
    std::vector<T> n(static_cast<std::size_t>(p) + 1);
    splinekit::basis_functions(t, t.find_span(u), u, std::span<T>(n));
    // At the clamped end the last function is exactly 1 and the others exactly 0.
    for (int j = 0; j < p; ++j) EXPECT_EQ(n[static_cast<std::size_t>(j)], T(0)) << p;
    EXPECT_EQ(n.back(), T(1)) << p;
    EXPECT_EQ(splinekit::basis(t.values(), p, t.count() - 1, u), T(1)) << p;
    EXPECT_EQ(splinekit::basis(t.values(), p, t.count() - 2, u), T(0)) << p;
  }
}

TEST(basis_exact, uniform_cubic_pieces_are_the_textbook_polynomials) {
  std::vector<rational> t;
  for (int i = 0; i <= 4; ++i) t.push_back(rational(i));
  const auto pieces = splinekit::basis_polynomial(std::span<const rational>(t), 3, 0);
  ASSERT_EQ(pieces.size(), 4U);
  // B_{0,3} on [0,1,2,3,4]: u^3/6; (-3u^3 + 12u^2 - 12u + 4)/6; (3u^3 - 24u^2 + 60u - 44)/6;
  // (4 - u)^3 / 6 = (64 - 48u + 12u^2 - u^3)/6 (de Boor, "A Practical Guide", ch. IX).
  const std::vector<std::vector<rational>> want{{0, 0, 0, q(1, 6)},
                                                {q(4, 6), q(-12, 6), q(12, 6), q(-3, 6)},
                                                {q(-44, 6), q(60, 6), q(-24, 6), q(3, 6)},
                                                {q(64, 6), q(-48, 6), q(12, 6), q(-1, 6)}};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(pieces[k].lo, rational(static_cast<int>(k)));
    EXPECT_EQ(pieces[k].coefficients, want[k]) << k;
  }
}

TEST(basis_exact, efficient_form_matches_recursion_exactly) {
  const std::vector<rational> kv{0, 0, 0, q(1, 3), q(1, 2), q(1, 2), 1, 1, 1};
  const splinekit::knot_vector<rational> t(kv, 2);
  std::vector<rational> n(3), d(3 * 3);
  for (int s = 0; s <= 24; ++s) {
    const rational u = q(s, 24);
    const std::size_t k = t.find_span(u);
    splinekit::basis_functions(t, k, u, std::span<rational>(n));
    splinekit::basis_derivatives(t, k, u, 2, std::span<rational>(d));
    rational sum(0);
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_EQ(n[j], splinekit::basis(std::span<const rational>(kv), 2, k - 2 + j, u));
      EXPECT_EQ(d[j], n[j]);
      sum += n[j];
    }
    EXPECT_EQ(sum, rational(1)) << u.to_string();
    EXPECT_EQ(d[3] + d[4] + d[5], rational(0));  // derivative of the partition of unity
  }
}

// basis_values: exact against the scope-text recursion and the pieces of basis_polynomial on
// knots with multiplicities above p + 1, every derivative order, every knot and between.
TEST(basis_values, exact_mode_equals_the_recursion_and_the_exact_pieces) {
  const std::vector<rational> kv{0, 0, q(1, 3), q(1, 3), q(1, 3), q(1, 2), 1, 2, 2, 2, 2, 3};
  const std::span<const rational> t(kv);
  for (int p = 0; p <= 3; ++p) {
    const std::size_t count = kv.size() - static_cast<std::size_t>(p) - 1;
    for (int s = -3; s <= 3 * 24 + 3; ++s) {
      const rational u = q(s, 24);
      const auto v = splinekit::basis_values(t, p, u);
      ASSERT_EQ(v.size(), count);
      for (std::size_t i = 0; i < count; ++i)
        EXPECT_EQ(v[i], splinekit::basis(t, p, i, u)) << p << " " << i << " " << u.to_string();
      for (int k = 1; k <= p + 1; ++k) {
        const auto d = splinekit::basis_values(t, p, u, k);
        const std::size_t at = splinekit::knot_interval(t, p, u);
        for (std::size_t i = 0; i < count; ++i) {
          // The k-th derivative of the exact piece on the interval knot_interval picks.
          rational want(0);
          if (at != static_cast<std::size_t>(-1))
            for (const auto& piece : splinekit::basis_polynomial(t, p, i))
              if (piece.lo == kv[at]) {
                std::vector<rational> c = piece.coefficients;
                for (int r = 0; r < k; ++r) {
                  for (std::size_t j = 1; j < c.size(); ++j)
                    c[j - 1] = c[j] * rational(static_cast<int>(j));
                  if (!c.empty()) c.pop_back();
                }
                for (std::size_t j = c.size(); j-- > 0;) want = want * u + c[j];
              }
          EXPECT_EQ(d[i], want) << "p " << p << " k " << k << " i " << i << " u " << u.to_string();
        }
      }
    }
  }
}

// Knots far from zero (issue 12: the power form in the global u printed -32 here).
TEST(basis_values, knots_far_from_zero_keep_their_digits) {
  std::vector<double> t;
  for (int i = 0; i <= 7; ++i) t.push_back(1e6 + i);
  const auto v = splinekit::basis_values(std::span<const double>(t), 3, 1e6 + 3.5);
  // Uniform cubic B-splines half way through a span: 1/48, 23/48, 23/48, 1/48.
  ASSERT_EQ(v.size(), 4U);
  EXPECT_NEAR(v[0], 1.0 / 48, 1e-16);
  EXPECT_NEAR(v[1], 23.0 / 48, 1e-16);
  EXPECT_NEAR(v[2], 23.0 / 48, 1e-16);
  EXPECT_NEAR(v[3], 1.0 / 48, 1e-16);
}

// The right end t_n of unclamped and partially clamped knots: sum_i P_i B_i^(k)(t_n) is the
// curve's k-th derivative there (the left-hand limit), and basis() agrees with basis_values.
TEST(basis_values, right_end_of_the_domain_follows_the_curve) {
  const std::vector<std::vector<double>> knot_sets{
      {0, 1, 2, 3, 4, 5, 6, 7, 8, 9},         // unclamped, degree 3: domain [3, 6]
      {0, 0, 0, 0, 1, 2, 3, 4, 5, 6},         // clamped at the left only
      {0, 1, 2, 3, 3, 4, 5, 6, 7, 8},         // a double knot inside
      {0, 1, 2, 3, 4, 5, 5, 5, 6, 7},         // t_n repeated, knots go on past it
      {-2, -1, 0, 1.5, 2, 2.5, 3, 3, 3, 3}};  // clamped at the right
  for (const auto& kv : knot_sets) {
    const int p = 3;
    const std::span<const double> t(kv);
    const std::size_t n = kv.size() - 4;  // control points
    std::vector<double> cp;
    for (std::size_t i = 0; i < n; ++i) cp.push_back(std::cos(1.7 * static_cast<double>(i)) + 2);
    const splinekit::bspline<double> curve(p, kv, cp, 1);
    const double hi = kv[n];
    for (int k = 0; k <= p; ++k) {
      const auto b = splinekit::basis_values(t, p, hi, k);
      double sum = 0;
      for (std::size_t i = 0; i < n; ++i) sum += cp[i] * b[i];
      const double want = k == 0 ? curve(hi)[0] : curve.derivative(hi, k)[0];
      EXPECT_NEAR(sum, want, 1e-12 * (1 + std::abs(want))) << kv[5] << " k = " << k;
      if (k == 0) {
        for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(b[i], splinekit::basis(t, p, i, hi)) << i;
      }
    }
    EXPECT_EQ(splinekit::knot_interval(t, p, hi),
              splinekit::knot_vector<double>(kv, p).find_span(hi));
  }
}

TEST(knot_interval, one_rule_inside_and_outside_the_domain) {
  const std::vector<double> kv{0, 1, 2, 3, 4, 5, 6, 7};
  const std::span<const double> t(kv);
  const auto npos = static_cast<std::size_t>(-1);
  EXPECT_EQ(splinekit::knot_interval(t, 3, 4.0), 3U);  // t_n: the domain's last span
  EXPECT_EQ(splinekit::knot_interval(t, 3, 4.5), 4U);
  EXPECT_EQ(splinekit::knot_interval(t, 3, 3.0), 3U);
  EXPECT_EQ(splinekit::knot_interval(t, 3, 0.0), 0U);
  EXPECT_EQ(splinekit::knot_interval(t, 3, 2.0), 2U);  // half-open outside the domain
  EXPECT_EQ(splinekit::knot_interval(t, 3, 7.0), 6U);  // closed at t_m
  EXPECT_EQ(splinekit::knot_interval(t, 3, -0.5), npos);
  EXPECT_EQ(splinekit::knot_interval(t, 3, 7.5), npos);
  EXPECT_EQ(splinekit::knot_interval(t, 3, std::nan("")), npos);
  const std::vector<double> flat{1, 1, 1};
  EXPECT_EQ(splinekit::knot_interval(std::span<const double>(flat), 0, 1.0), npos);
  const std::vector<double> rep{0, 0, 1, 1, 2, 2};  // degree 1: domain [0, 2]
  EXPECT_EQ(splinekit::knot_interval(std::span<const double>(rep), 1, 1.0), 3U);
  EXPECT_EQ(splinekit::knot_interval(std::span<const double>(rep), 1, 2.0), 3U);
}

TEST(basis_errors, messages_name_the_value_and_index) {
  const std::vector<double> bad{0, 2, 1, 3};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> withnan{0, 1, nan, 3};
  const std::vector<double> ok{0, 1, 2, 3};
  EXPECT_THAT([&] { (void)splinekit::basis(std::span<const double>(bad), 1, 0, 0.5); },
              ThrowsMessage<std::exception>(HasSubstr("knots[1] = 2 and knots[2] = 1")));
  EXPECT_THAT([&] { (void)splinekit::basis(std::span<const double>(withnan), 1, 0, 0.5); },
              ThrowsMessage<std::exception>(HasSubstr("knots[2] = nan")));
  EXPECT_THAT([&] { (void)splinekit::basis(std::span<const double>(ok), -1, 0, 0.5); },
              ThrowsMessage<std::exception>(HasSubstr("degree = -1")));
  EXPECT_THAT([&] { (void)splinekit::basis(std::span<const double>(ok), 1, 2, 0.5); },
              ThrowsMessage<std::exception>(HasSubstr("basis index 2 is out of range")));
  EXPECT_THAT([&] { (void)splinekit::basis(std::span<const double>(ok), 3, 0, 0.5); },
              ThrowsMessage<std::exception>(HasSubstr("degree 3 needs at least 5 knots, got 4")));
  EXPECT_THAT([&] { (void)splinekit::basis_polynomial(std::span<const double>(ok), 1, 5); },
              ThrowsMessage<std::exception>(HasSubstr("basis index 5")));
  EXPECT_THROW((void)splinekit::basis(std::span<const double>(ok), 1, 0, nan),
               splinekit::out_of_domain);
  EXPECT_THROW((void)splinekit::basis(std::span<const double>(bad), 1, 0, 0.5),
               splinekit::invalid_input);
}

}  // namespace
