// SPDX-License-Identifier: MIT
// Unit tests for splinekit::rational and its integer splinekit::detail::bigint: exact arithmetic
// checked against int64 and long double computations on seeded random values, big values,
// parsing (every accepted and rejected form, with message text), exact conversion from and
// correctly rounded conversion to floating point, division by zero and ordering.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <compare>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <random>
#include <splinekit/rational.hpp>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using splinekit::rational;
using splinekit::detail::bigint;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr std::uint64_t test_seed = 0x5eed2024;  // printed by SCOPED_TRACE on failure

// Random values with the limb patterns that exercise carries, borrows and the rare add-back
// step of Knuth's division: limbs of 0, 1, 0x7fffffff, 0x80000000, 0xfffffffe, 0xffffffff.
class random_values {
 public:
  explicit random_values(std::uint64_t seed) : gen_(seed) {}

  std::uint64_t next() { return gen_(); }
  std::int64_t in(std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(gen_);
  }

  bigint big(int max_limbs) {
    static constexpr std::uint32_t patterns[] = {0,           1,           0x7fffffffU,
                                                 0x80000000U, 0xfffffffeU, 0xffffffffU};
    const auto limbs = static_cast<int>(in(1, max_limbs));
    bigint x;
    for (int i = 0; i < limbs; ++i) {
      const auto limb = in(0, 2) == 0 ? static_cast<std::uint32_t>(next()) : patterns[in(0, 5)];
      x = (x << 32) + bigint(limb);
    }
    return in(0, 1) == 0 ? x : -x;
  }

  rational ratio(int max_limbs) {
    bigint den = abs(big(max_limbs));
    if (den.is_zero()) den = 7;
    return {big(max_limbs), den};
  }

 private:
  std::mt19937_64 gen_;
};

// -------------------------------------------------------------------------------------------
// bigint

TEST(bigint, holds_every_integral_type_exactly) {
  EXPECT_EQ(bigint().to_string(), "0");
  EXPECT_EQ(bigint(static_cast<signed char>(-128)).to_string(), "-128");
  EXPECT_EQ(bigint(static_cast<unsigned short>(65535)).to_string(), "65535");
  EXPECT_EQ(bigint(INT_MIN).to_string(), "-2147483648");
  EXPECT_EQ(bigint(UINT_MAX).to_string(), "4294967295");
  EXPECT_EQ(bigint(LLONG_MIN).to_string(), "-9223372036854775808");
  EXPECT_EQ(bigint(LLONG_MAX).to_string(), "9223372036854775807");
  EXPECT_EQ(bigint(ULLONG_MAX).to_string(), "18446744073709551615");
  EXPECT_EQ(bigint(ULLONG_MAX) - bigint(ULLONG_MAX), 0);
  EXPECT_EQ(bigint(LLONG_MIN).to_int64(), LLONG_MIN);
  EXPECT_FALSE(bigint(ULLONG_MAX).to_int64().has_value());
  static_assert(!std::is_constructible_v<bigint, bool>);
  static_assert(!std::is_constructible_v<bigint, double>);
}

TEST(bigint, crosses_the_int64_boundary_both_ways) {
  const bigint max(LLONG_MAX), min(LLONG_MIN);
  const bigint above = max + 1, below = min - 1;
  EXPECT_EQ(above.to_string(), "9223372036854775808");
  EXPECT_EQ(below.to_string(), "-9223372036854775809");
  EXPECT_FALSE(above.to_int64().has_value());
  EXPECT_EQ(above - 1, max);  // back to one word: the representation is canonical
  EXPECT_EQ((above - 1).to_int64(), LLONG_MAX);
  EXPECT_EQ(below + 1, min);
  EXPECT_EQ((-min).to_string(), "9223372036854775808");
  EXPECT_EQ(-(-min), min);
  EXPECT_EQ(abs(min), above);
  EXPECT_EQ(min / -1, above);
  EXPECT_EQ(min % -1, 0);
  EXPECT_EQ(min * -1, above);
  EXPECT_EQ((min + min).to_string(), "-18446744073709551616");
  EXPECT_EQ((bigint(1LL << 32) * bigint(1LL << 31)).to_string(), "9223372036854775808");
  EXPECT_EQ(bigint(-(1LL << 32)) * bigint(1LL << 31), min);
  EXPECT_EQ((bigint(0xffffffffLL) * bigint(0xffffffffLL)).to_string(), "18446744065119617025");
  EXPECT_LT(min, max);
  EXPECT_LT(below, min);
  EXPECT_GT(above, max);
}

TEST(bigint, matches_int64_arithmetic_on_random_values) {
  SCOPED_TRACE(::testing::Message() << "seed " << test_seed);
  random_values rnd(test_seed);
  for (int t = 0; t < 2000; ++t) {
    // |a|, |b| < 2^31: sums, products and quotients fit in int64.
    const std::int64_t a = rnd.in(-(1LL << 31) + 1, (1LL << 31) - 1);
    std::int64_t b = rnd.in(-(1LL << 31) + 1, (1LL << 31) - 1);
    if (b == 0) b = 1;
    const bigint x(a), y(b);
    EXPECT_EQ(x + y, a + b);
    EXPECT_EQ(x - y, a - b);
    EXPECT_EQ(x * y, a * b);
    EXPECT_EQ(x / y, a / b);
    EXPECT_EQ(x % y, a % b);
    EXPECT_EQ(gcd(x, y), std::gcd(a, b));
    EXPECT_EQ(x <=> y, a <=> b);
    EXPECT_EQ(x >> 3, a >> 3);
    EXPECT_EQ(x << 20, a * (1LL << 20));
  }
}

TEST(bigint, division_identity_on_big_random_values) {
  SCOPED_TRACE(::testing::Message() << "seed " << test_seed);
  random_values rnd(test_seed + 1);
  for (int t = 0; t < 3000; ++t) {
    const bigint a = rnd.big(10);
    bigint b = rnd.big(6);
    if (b.is_zero()) b = -3;
    const auto [q, r] = divmod(a, b);
    ASSERT_EQ(q * b + r, a) << a << " / " << b;
    EXPECT_LT(abs(r), abs(b));
    EXPECT_TRUE(r.is_zero() || r.sign() == a.sign());  // truncation: remainder has a's sign
    EXPECT_EQ(divmod(a * b, b).quotient, a);
    EXPECT_EQ((a * b) % b, 0);
    // (a + b) - b == a, and the sign rules of * and -.
    EXPECT_EQ((a + b) - b, a);
    EXPECT_EQ(-(a * b), (-a) * b);
    EXPECT_EQ(a - b, -(b - a));
    // Shifts are multiplication and floor division by powers of two.
    const auto k = static_cast<std::size_t>(rnd.in(0, 100));
    const bigint p = pow(bigint(2), k);
    EXPECT_EQ(a << k, a * p);
    const auto [fq, fr] = divmod(a, p);
    EXPECT_EQ(a >> k, fr.sign() < 0 ? fq - 1 : fq);
  }
}

TEST(bigint, gcd_divides_both_and_leaves_coprime_cofactors) {
  SCOPED_TRACE(::testing::Message() << "seed " << test_seed);
  random_values rnd(test_seed + 2);
  for (int t = 0; t < 300; ++t) {
    const bigint common = abs(rnd.big(3)) + 1;
    const bigint a = rnd.big(5) * common, b = rnd.big(5) * common;
    const bigint g = gcd(a, b);
    if (a.is_zero() && b.is_zero()) {
      EXPECT_EQ(g, 0);
      continue;
    }
    ASSERT_GT(g, 0);
    EXPECT_EQ(a % g, 0);
    EXPECT_EQ(b % g, 0);
    EXPECT_EQ(g % common, 0);
    EXPECT_EQ(gcd(a / g, b / g), 1);
  }
  EXPECT_EQ(gcd(bigint(0), bigint(0)), 0);
  EXPECT_EQ(gcd(bigint(LLONG_MIN), bigint(0)).to_string(), "9223372036854775808");
  EXPECT_EQ(gcd(bigint(-12), bigint(18)), 6);
}

TEST(bigint, big_values_have_their_known_digits) {
  const bigint two200 = bigint(1) << 200;
  EXPECT_EQ(two200.to_string(), "1606938044258990275541962092341162602522202993782792835301376");
  EXPECT_EQ(pow(bigint(2), 200), two200);
  EXPECT_EQ(two200.bit_width(), 201U);
  EXPECT_EQ(two200.countr_zero(), 200U);
  EXPECT_EQ((two200 - 1).to_string(),
            "1606938044258990275541962092341162602522202993782792835301375");
  bigint factorial(1);
  for (int k = 2; k <= 50; ++k) factorial *= k;
  EXPECT_EQ(factorial.to_string(),
            "30414093201713378043612608166064768844377641568960512000000000000");
  EXPECT_EQ(gcd(factorial, two200), pow(bigint(2), 47));  // 25 + 12 + 6 + 3 + 1 factors of 2
  EXPECT_EQ(factorial / (factorial / 2450), 2450);
  EXPECT_EQ((-two200 >> 199), -2);
  EXPECT_EQ(((-two200 - 1) >> 199), -3);  // floor, like >> on int
}

TEST(bigint, decimal_text_round_trips) {
  SCOPED_TRACE(::testing::Message() << "seed " << test_seed);
  random_values rnd(test_seed + 3);
  for (int t = 0; t < 300; ++t) {
    const bigint x = rnd.big(12);
    EXPECT_EQ(bigint::parse(x.to_string()), x);
  }
  EXPECT_EQ(bigint::parse("+0000000000000000000000000000000042"), 42);
  EXPECT_EQ(bigint::parse("-0").to_string(), "0");
  EXPECT_EQ(bigint::parse("-9223372036854775808"), LLONG_MIN);
  EXPECT_EQ(bigint::parse("18446744073709551616"), bigint(1) << 64);
  std::ostringstream os;
  os << bigint(-12345);
  EXPECT_EQ(os.str(), "-12345");
}

TEST(bigint, parse_rejects_non_integers_with_the_text) {
  using E = splinekit::invalid_input;
  EXPECT_THAT([] { (void)bigint::parse(""); },
              ThrowsMessage<E>(HasSubstr("not an integer: \"\" (empty string)")));
  EXPECT_THAT([] { (void)bigint::parse("-"); }, ThrowsMessage<E>(HasSubstr("(no digits)")));
  EXPECT_THAT([] { (void)bigint::parse("12a"); },
              ThrowsMessage<E>(HasSubstr("not an integer: \"12a\" (unexpected 'a' at index 2)")));
  EXPECT_THAT([] { (void)bigint::parse("+-1"); }, ThrowsMessage<E>(HasSubstr("'-' at index 1")));
  EXPECT_THAT([] { (void)bigint::parse("1.0"); }, ThrowsMessage<E>(HasSubstr("'.' at index 1")));
}

TEST(bigint, division_by_zero_throws_numerical_error) {
  using E = splinekit::numerical_error;
  EXPECT_THAT([] { (void)(bigint(7) / bigint(0)); },
              ThrowsMessage<E>(HasSubstr("division by zero in exact arithmetic: 7 / 0")));
  EXPECT_THAT([] { (void)(bigint(7) % bigint(0)); },
              ThrowsMessage<E>(HasSubstr("division by zero")));
  EXPECT_THAT([] { (void)divmod(bigint(1) << 300, bigint(0)); },
              ThrowsMessage<E>(HasSubstr("division by zero")));
}

TEST(bigint, converts_to_double_correctly_rounded) {
  EXPECT_EQ(bigint((1LL << 53) + 1).to<double>(), 9007199254740992.0);  // tie: to even
  EXPECT_EQ(bigint((1LL << 53) + 3).to<double>(), 9007199254740996.0);  // tie: to even
  EXPECT_EQ(static_cast<double>(bigint(LLONG_MIN)), -9223372036854775808.0);
  EXPECT_EQ(((bigint(1) << 1023) * 3).to<double>(), std::numeric_limits<double>::infinity());
  EXPECT_EQ((-(bigint(1) << 1024)).to<double>(), -std::numeric_limits<double>::infinity());
  // max + half an ulp - 1 rounds down to max; max + half an ulp is a tie and goes to 2^1024.
  const bigint max = ((bigint(1) << 53) - 1) << 971;
  EXPECT_EQ((max + (bigint(1) << 969) * 2 - 1).to<double>(), std::numeric_limits<double>::max());
  EXPECT_EQ((max + (bigint(1) << 970)).to<double>(), std::numeric_limits<double>::infinity());
  EXPECT_EQ((bigint(1) << 127).to<float>(), 0x1p127f);
  EXPECT_EQ((bigint(1) << 128).to<float>(), std::numeric_limits<float>::infinity());
}

// -------------------------------------------------------------------------------------------
// rational: construction and text

static_assert(std::is_nothrow_default_constructible_v<rational>);
static_assert(std::is_convertible_v<int, rational>);
static_assert(std::is_convertible_v<unsigned long long, rational>);
static_assert(std::is_convertible_v<signed char, rational>);
static_assert(!std::is_constructible_v<rational, bool>);
static_assert(!std::is_constructible_v<rational, double>);  // only through from_double
static_assert(!std::is_convertible_v<rational, double>);    // conversions are explicit
static_assert(std::is_constructible_v<double, rational>);
static_assert(std::is_constructible_v<float, rational>);
static_assert(std::is_constructible_v<long double, rational>);
static_assert(splinekit::is_exact_v<rational>);
static_assert(!splinekit::is_exact_v<double>);

TEST(rational, constructs_reduced_with_positive_denominator) {
  EXPECT_EQ(rational().to_string(), "0");
  EXPECT_EQ(rational(7).to_string(), "7");
  EXPECT_EQ(rational(2, 4).to_string(), "1/2");
  EXPECT_EQ(rational(2, -4).to_string(), "-1/2");
  EXPECT_EQ(rational(-2, -4).to_string(), "1/2");
  EXPECT_EQ(rational(0, -5).to_string(), "0");
  EXPECT_EQ(rational(0, -5).denominator(), 1);
  EXPECT_EQ(rational(-6, 3).to_string(), "-2");
  EXPECT_EQ(rational(LLONG_MIN).to_string(), "-9223372036854775808");
  EXPECT_EQ(rational(LLONG_MIN, -1).to_string(), "9223372036854775808");
  EXPECT_EQ(rational(1, LLONG_MIN).to_string(), "-1/9223372036854775808");
  EXPECT_EQ(rational(LLONG_MIN, LLONG_MIN), 1);
  EXPECT_EQ(rational(ULLONG_MAX, 3).to_string(), "6148914691236517205");
  EXPECT_EQ(-rational(LLONG_MIN), rational(bigint(1) << 63));
  EXPECT_EQ(abs(rational(LLONG_MIN)), rational(bigint(1) << 63));
  EXPECT_EQ(rational(LLONG_MIN) / -1, rational(bigint(1) << 63));
  const rational r(-3, 4);
  EXPECT_EQ(r.numerator(), -3);
  EXPECT_EQ(r.denominator(), 4);
  EXPECT_EQ(r.sign(), -1);
  EXPECT_FALSE(r.is_integer());
  EXPECT_TRUE(rational(8, 4).is_integer());
  EXPECT_TRUE(rational().is_zero());
  std::ostringstream os;
  os << r << ' ' << rational(5);
  EXPECT_EQ(os.str(), "-3/4 5");
}

TEST(rational, zero_denominator_is_invalid_input) {
  EXPECT_THAT([] { (void)rational(1, 0); },
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("rational(1, 0): the denominator must be nonzero")));
  EXPECT_THAT([] { (void)rational(0, 0); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("denominator must be nonzero")));
}

TEST(rational, parse_accepts_integers_fractions_and_decimals) {
  const std::pair<const char*, const char*> cases[] = {
      {"3", "3"},
      {"-7", "-7"},
      {"+2", "2"},
      {"0", "0"},
      {"-0", "0"},
      {"007", "7"},
      {"1/3", "1/3"},
      {"-1/2", "-1/2"},
      {"+1/2", "1/2"},
      {"6/4", "3/2"},
      {"0/5", "0"},
      {"-10/5", "-2"},
      {"0.25", "1/4"},
      {"-.5", "-1/2"},
      {"+.5", "1/2"},
      {"1.", "1"},
      {"0.1", "1/10"},
      {"1e-3", "1/1000"},
      {"-2.5E+2", "-250"},
      {"1.e3", "1000"},
      {"2.50", "5/2"},
      {"1e0", "1"},
      {"0.000", "0"},
      {"0e-7", "0"},
      {"123.456e-2", "3858/3125"},
      {"12.5e-1", "5/4"},
      {"-0.0625", "-1/16"},
      {"1e+2", "100"},
      {"1E2", "100"},
      {"1e00000000000000000002", "100"},
      {"3.14159", "314159/100000"},
      {"0.2e1", "2"},
      {"18446744073709551616", "18446744073709551616"},
      {"-9223372036854775808/9223372036854775807", "-9223372036854775808/9223372036854775807"},
      {"340282366920938463463374607431768211456/18446744073709551616", "18446744073709551616"},
  };
  for (const auto& [text, expected] : cases) {
    EXPECT_EQ(rational::parse(text).to_string(), expected) << text;
  }
}

TEST(rational, parse_rejects_other_text_and_says_why) {
  const std::pair<const char*, const char*> cases[] = {
      {"", "not an exact number: \"\" (empty string)"},
      {"1/0", "not an exact number: \"1/0\" (zero denominator)"},
      {"-5/000", "(zero denominator)"},
      {"0/0", "(zero denominator)"},
      {"abc", "not an exact number: \"abc\" (unexpected 'a' at index 0)"},
      {"1/2/3", "(unexpected '/' at index 3)"},
      {"3/-6", "(a sign is allowed only before the numerator)"},
      {"3/+6", "(a sign is allowed only before the numerator)"},
      {"1.5/2", "(a fraction n/d takes integers only)"},
      {"1/2.5", "(a fraction n/d takes integers only)"},
      {"1/2e3", "(a fraction n/d takes integers only)"},
      {"1e3/2", "(a fraction n/d takes integers only)"},
      {"inf", "(infinity and NaN have no exact value)"},
      {"-Infinity", "(infinity and NaN have no exact value)"},
      {"NaN", "(infinity and NaN have no exact value)"},
      {"nan(0x1)", "(infinity and NaN have no exact value)"},
      {" ", "(whitespace is not allowed)"},
      {"\t\n", "(whitespace is not allowed)"},
      {" 1", "(whitespace is not allowed)"},
      {"1 ", "(whitespace is not allowed)"},
      {"1 / 2", "(whitespace is not allowed)"},
      {"1x", "(unexpected 'x' at index 1)"},
      {"0x10", "(unexpected 'x' at index 1)"},
      {"1_000", "(unexpected '_' at index 1)"},
      {"1,5", "(unexpected ',' at index 1)"},
      {"1..2", "(unexpected '.' at index 2)"},
      {"1e5.5", "(unexpected '.' at index 3)"},
      {"--1", "(unexpected '-' at index 1)"},
      {"+-1", "(unexpected '-' at index 1)"},
      {"-", "(no digits)"},
      {"+", "(no digits)"},
      {".", "(no digits)"},
      {"-.", "(no digits)"},
      {".e5", "(unexpected 'e' at index 1)"},
      {"e5", "(unexpected 'e' at index 0)"},
      {"/2", "(expected digits before '/' at index 0)"},
      {"-/2", "(expected digits before '/' at index 1)"},
      {"1/", "(expected a digit after '/')"},
      {"1/x", "(expected a digit after '/', found 'x' at index 2)"},
      {"1e", "(expected a digit after the exponent marker)"},
      {"1e+", "(expected a digit after the exponent marker)"},
      {"1e-x", "(expected a digit after the exponent marker, found 'x' at index 3)"},
      {"1e999999999", "(exponent beyond the limit of 100000 in magnitude)"},
      {"1e-999999999999999999999999", "(exponent beyond the limit of 100000 in magnitude)"},
      {"1e100001", "(exponent beyond the limit of 100000 in magnitude)"},
      {"0e100001", "(exponent beyond the limit of 100000 in magnitude)"},
      {"\x01", R"x(not an exact number: "\x01" (unexpected '\x01' at index 0))x"},
      {R"x("1")x", R"x(not an exact number: "\"1\"" (unexpected '"' at index 0))x"},
  };
  for (const auto& c : cases) {
    EXPECT_THAT([&] { (void)rational::parse(c.first); },
                ThrowsMessage<splinekit::invalid_input>(HasSubstr(c.second)))
        << c.first;
  }
}

TEST(rational, parse_bounds_the_work_it_accepts) {
  // The exponent limit itself is accepted: 10^100000 has floor(100000 log2 10) + 1 bits.
  const rational big = rational::parse("1e100000");
  EXPECT_EQ(big.numerator().bit_width(), 332193U);
  EXPECT_EQ(big.numerator().countr_zero(), 100000U);
  const rational tiny = rational::parse("-1E-100000");
  EXPECT_EQ(tiny.numerator(), -1);
  EXPECT_EQ(tiny.denominator().bit_width(), 332193U);
  EXPECT_EQ(tiny * big, -1);
  EXPECT_EQ(static_cast<double>(big), std::numeric_limits<double>::infinity());
  EXPECT_EQ(static_cast<double>(tiny), 0.0);
  EXPECT_TRUE(std::signbit(static_cast<double>(tiny)));
  // The length limit: 100000 characters pass, one more does not, and the message quotes only
  // the two ends of the text.
  const std::string longest = std::string(rational::max_parse_length - 1, '0') + "1";
  EXPECT_EQ(rational::parse(longest), 1);
  const std::string too_long = longest + "0";
  EXPECT_THAT([&] { (void)rational::parse(too_long); },
              ThrowsMessage<splinekit::invalid_input>(::testing::AllOf(
                  HasSubstr("(longer than 100000 characters)"),
                  HasSubstr("..." + std::string(38, '0') + "10\" (100001 characters)"),
                  ::testing::ResultOf([](const std::string& m) { return m.size(); },
                                      ::testing::Lt(200U)))));
  // Long garbage is quoted in abbreviated form, too.
  EXPECT_THAT([] { (void)rational::parse(std::string(500, 'z')); },
              ThrowsMessage<splinekit::invalid_input>(
                  HasSubstr("\" (500 characters) (unexpected 'z' at index 0)")));
}

TEST(rational, parse_cancels_only_the_common_factors_of_ten) {
  EXPECT_EQ(rational::parse("0.00000000000000000000000000000000000000000000000000000000000008")
                .to_string(),
            "1/12500000000000000000000000000000000000000000000000000000000000");
  EXPECT_EQ(rational::parse("1220703125e-13"), rational(1, 8192));   // 5^13 / 10^13 = 1/2^13
  EXPECT_EQ(rational::parse("6103515625e-14"), rational(1, 16384));  // 5^14 / 10^14 = 1/2^14
  EXPECT_EQ(rational::parse("0.3e-1"), rational(3, 100));
  EXPECT_EQ(rational::parse("1024e-10"), rational(1, 9765625));  // 2^10 / (2^10 5^10)
  SCOPED_TRACE(::testing::Message() << "seed " << test_seed);
  random_values rnd(test_seed + 4);
  for (int t = 0; t < 300; ++t) {
    const std::int64_t mantissa = rnd.in(-99999999, 99999999);
    const auto exponent = static_cast<int>(rnd.in(-30, 30));
    const std::string text = std::to_string(mantissa) + "e" + std::to_string(exponent);
    const rational expected =
        exponent >= 0 ? rational(bigint(mantissa) * pow(bigint(10), std::size_t(exponent)))
                      : rational(mantissa, pow(bigint(10), std::size_t(-exponent)));
    EXPECT_EQ(rational::parse(text), expected) << text;
  }
}

TEST(rational, to_string_and_parse_round_trip) {
  SCOPED_TRACE(::testing::Message() << "seed " << test_seed);
  random_values rnd(test_seed + 5);
  for (int t = 0; t < 300; ++t) {
    const rational x = rnd.ratio(6);
    EXPECT_EQ(rational::parse(x.to_string()), x);
  }
}

// -------------------------------------------------------------------------------------------
// rational: arithmetic

TEST(rational, matches_int64_fraction_arithmetic_on_random_values) {
  SCOPED_TRACE(::testing::Message() << "seed " << test_seed);
  random_values rnd(test_seed + 6);
  // Numerators and denominators below 2^15 in magnitude: every cross product below fits.
  const auto reduced = [](std::int64_t n, std::int64_t d) {
    if (d < 0) n = -n, d = -d;
    const std::int64_t g = std::gcd(n, d);
    return std::to_string(n / g) + (d / g == 1 ? "" : "/" + std::to_string(d / g));
  };
  for (int t = 0; t < 3000; ++t) {
    const std::int64_t n1 = rnd.in(-32767, 32767), d1 = rnd.in(1, 32767);
    const std::int64_t n2 = rnd.in(-32767, 32767), d2 = rnd.in(1, 32767);
    const rational a(n1, d1), b(n2, d2);
    EXPECT_EQ(a.to_string(), reduced(n1, d1));
    EXPECT_EQ((a + b).to_string(), reduced(n1 * d2 + n2 * d1, d1 * d2));
    EXPECT_EQ((a - b).to_string(), reduced(n1 * d2 - n2 * d1, d1 * d2));
    EXPECT_EQ((a * b).to_string(), reduced(n1 * n2, d1 * d2));
    if (n2 != 0) {
      EXPECT_EQ((a / b).to_string(), reduced(n1 * d2, d1 * n2));
    }
    EXPECT_EQ(a <=> b, n1 * d2 <=> n2 * d1);
    EXPECT_EQ(a == b, n1 * d2 == n2 * d1);
    EXPECT_EQ((-a).to_string(), reduced(-n1, d1));
    EXPECT_EQ(abs(a).to_string(), reduced(n1 < 0 ? -n1 : n1, d1));
    // Integers on either side go through the implicit constructor.
    EXPECT_EQ(a + 3, rational(n1 + 3 * d1, d1));
    EXPECT_EQ(3 - a, rational(3 * d1 - n1, d1));
    EXPECT_EQ(a * 2, rational(2 * n1, d1));
    EXPECT_EQ(1 < a, d1 < n1);
    EXPECT_EQ(a <= -1, n1 <= -d1);
  }
}

TEST(rational, field_identities_hold_exactly_on_big_random_values) {
  SCOPED_TRACE(::testing::Message() << "seed " << test_seed);
  random_values rnd(test_seed + 7);
  for (int t = 0; t < 400; ++t) {
    const rational a = rnd.ratio(5), b = rnd.ratio(5), c = rnd.ratio(3);
    ASSERT_GT(a.denominator(), 0);
    EXPECT_EQ(gcd(a.numerator(), a.denominator()), a.is_zero() ? a.denominator() : 1);
    EXPECT_EQ(a + b, b + a);
    EXPECT_EQ(a * b, b * a);
    EXPECT_EQ((a + b) + c, a + (b + c));
    EXPECT_EQ((a * b) * c, a * (b * c));
    EXPECT_EQ(a * (b + c), a * b + a * c);
    EXPECT_EQ((a + b) - b, a);
    EXPECT_EQ(a - a, 0);
    EXPECT_EQ(a + (-a), 0);
    if (!b.is_zero()) {
      EXPECT_EQ((a * b) / b, a);
      EXPECT_EQ((a / b) * b, a);
      EXPECT_EQ(b / b, 1);
      EXPECT_EQ(1 / (1 / b), b);
    }
    rational x = a;
    const rational& same = x;  // compound forms whose operand is the target itself
    x += same;
    EXPECT_EQ(x, 2 * a);
    x -= same;
    EXPECT_EQ(x, 0);
    x = a;
    x *= same;
    EXPECT_EQ(x, a * a);
    if (!a.is_zero()) {
      x /= same;
      EXPECT_EQ(x, 1);
    }
  }
}

TEST(rational, agrees_with_long_double_arithmetic) {
  SCOPED_TRACE(::testing::Message() << "seed " << test_seed);
  random_values rnd(test_seed + 8);
  using ld = long double;
  // Each operand converts with relative error <= eps/2, the long double operation adds eps/2
  // and so does the conversion of the exact result: 1.5 eps relative to |a| + |b| (for + and
  // -) or to |a b| (for * and /), rounded up to 2 eps.
  const ld eps = std::numeric_limits<ld>::epsilon();
  for (int t = 0; t < 1000; ++t) {
    const rational a(rnd.big(4), abs(rnd.big(3)) + 1), b(rnd.big(4), abs(rnd.big(3)) + 1);
    const ld x = a.to<ld>(), y = b.to<ld>();
    // EXPECT_NEAR works in double; these differences need long double.
    EXPECT_LE(std::fabs((a + b).to<ld>() - (x + y)), 2 * eps * (std::fabs(x) + std::fabs(y))) << a;
    EXPECT_LE(std::fabs((a - b).to<ld>() - (x - y)), 2 * eps * (std::fabs(x) + std::fabs(y))) << a;
    EXPECT_LE(std::fabs((a * b).to<ld>() - x * y), 2 * eps * std::fabs(x * y)) << a;
    if (!b.is_zero()) {
      EXPECT_LE(std::fabs((a / b).to<ld>() - x / y), 2 * eps * std::fabs(x / y)) << a;
    }
    // Rounding is monotonic: x < y implies a < b (and x > y implies a > b).
    if (x != y) {
      EXPECT_EQ(a < b, x < y);
    }
  }
}

TEST(rational, reduces_products_of_many_factors) {
  // prod_{k=2}^{40} (1 - 1/k^2) = 41/80 and sum_{k=1}^{60} 1/(k (k+1)) = 60/61 (telescoping).
  rational product = 1, sum = 0;
  for (int k = 2; k <= 40; ++k) product *= 1 - rational(1, k * k);
  for (int k = 1; k <= 60; ++k) sum += rational(1, k * (k + 1));
  EXPECT_EQ(product.to_string(), "41/80");
  EXPECT_EQ(sum.to_string(), "60/61");
  rational harmonic = 0;
  for (int k = 1; k <= 30; ++k) harmonic += rational(1, k);
  EXPECT_EQ(harmonic.to_string(), "9304682830147/2329089562800");
  const bigint two200 = bigint(1) << 200;
  EXPECT_EQ(rational(two200 * 7, (bigint(1) << 150) * 21), rational(bigint(1) << 50, 3));
  EXPECT_EQ(rational(two200, pow(bigint(3), 50)) * rational(pow(bigint(3), 51), two200 >> 1), 6);
  EXPECT_EQ(rational(two200 + 1, two200) - 1, rational(1, two200));
  EXPECT_GT(rational(two200), LLONG_MAX);
  EXPECT_LT(-rational(two200), LLONG_MIN);
  EXPECT_LT(rational(1, two200), rational(1, LLONG_MAX));
}

// A generic Gauss-Jordan inversion, as a library template would write it.
template <class Real>
std::vector<std::vector<Real>> inverse(std::vector<std::vector<Real>> a) {
  const std::size_t n = a.size();
  std::vector<std::vector<Real>> inv(n, std::vector<Real>(n, Real(0)));
  for (std::size_t i = 0; i < n; ++i) inv[i][i] = Real(1);
  for (std::size_t c = 0; c < n; ++c) {
    const Real pivot = a[c][c];
    for (std::size_t j = 0; j < n; ++j) {
      a[c][j] /= pivot;
      inv[c][j] /= pivot;
    }
    for (std::size_t r = 0; r < n; ++r) {
      if (r == c) continue;
      const Real f = a[r][c];
      for (std::size_t j = 0; j < n; ++j) {
        a[r][j] -= f * a[c][j];
        inv[r][j] -= f * inv[c][j];
      }
    }
  }
  return inv;
}

TEST(rational, inverts_the_hilbert_matrix_digit_for_digit) {
  std::vector<std::vector<rational>> h(4, std::vector<rational>(4));
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) h[i][j] = rational(1, i + j + 1);
  }
  const int expected[4][4] = {{16, -120, 240, -140},
                              {-120, 1200, -2700, 1680},
                              {240, -2700, 6480, -4200},
                              {-140, 1680, -4200, 2800}};
  const auto inv = inverse(h);
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) EXPECT_EQ(inv[i][j], expected[i][j]) << i << ", " << j;
  }
}

TEST(rational, division_by_zero_is_numerical_error) {
  using E = splinekit::numerical_error;
  EXPECT_THAT([] { (void)(rational(1, 3) / 0); },
              ThrowsMessage<E>(HasSubstr("division by zero in exact arithmetic: 1/3 / 0")));
  EXPECT_THAT([] { (void)(rational(0) / rational(0)); },
              ThrowsMessage<E>(HasSubstr("division by zero in exact arithmetic")));
  EXPECT_THAT(
      [] {
        rational x(5);
        x /= 0;
      },
      ThrowsMessage<E>(HasSubstr("division by zero in exact arithmetic")));
  // A huge dividend is shortened in the message.
  EXPECT_THAT([] { (void)(rational(bigint(1) << 1000) / 0); },
              ThrowsMessage<E>(HasSubstr(
                  "division by zero in exact arithmetic: 10715086071862673209...(302 chars) / 0")));
}

TEST(rational, orders_values_totally) {
  SCOPED_TRACE(::testing::Message() << "seed " << test_seed);
  random_values rnd(test_seed + 9);
  std::vector<rational> values;
  values.reserve(303);
  for (int t = 0; t < 300; ++t) values.push_back(rnd.ratio(3));
  values.emplace_back(LLONG_MIN);
  values.emplace_back(1, LLONG_MIN);
  values.emplace_back(0);
  std::sort(values.begin(), values.end());
  for (std::size_t i = 1; i < values.size(); ++i) {
    EXPECT_LE(values[i - 1], values[i]);
    // Independent check: the difference of neighbours is never negative.
    EXPECT_GE((values[i] - values[i - 1]).sign(), 0);
  }
  static_assert(std::is_same_v<decltype(rational(1) <=> rational(2)), std::strong_ordering>);
  EXPECT_EQ(rational(2, 4) <=> rational(1, 2), std::strong_ordering::equal);
  EXPECT_EQ(rational(-1, 3) <=> rational(-1, 2), std::strong_ordering::greater);
  EXPECT_TRUE(rational(7, 2) > 3);
  EXPECT_TRUE(4 > rational(7, 2));
  EXPECT_TRUE(rational(6, 3) == 2);
  EXPECT_TRUE(2 == rational(6, 3));
  EXPECT_TRUE(rational(1, 3) != rational(1, 2));
  EXPECT_LT(rational(-1, 2), rational(1, 1000000));
}

// -------------------------------------------------------------------------------------------
// rational: floating point

TEST(rational, from_double_is_the_exact_binary_value) {
  EXPECT_EQ(rational::from_double(0.1).to_string(), "3602879701896397/36028797018963968");
  EXPECT_EQ(rational::from_double(0.5).to_string(), "1/2");
  EXPECT_EQ(rational::from_double(-0.75).to_string(), "-3/4");
  EXPECT_EQ(rational::from_double(1e15).to_string(), "1000000000000000");
  EXPECT_EQ(rational::from_double(-0.0).to_string(), "0");
  EXPECT_EQ(rational::from_double(-0.0).sign(), 0);
  const rational denorm_min = rational::from_double(std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(denorm_min, rational(1, bigint(1) << 1074));
  EXPECT_EQ(rational::from_double(-std::numeric_limits<double>::min()),
            rational(-1, bigint(1) << 1022));
  EXPECT_EQ(rational::from_double(std::numeric_limits<double>::max()),
            rational(((bigint(1) << 53) - 1) << 971));
  EXPECT_EQ(rational::from_floating(0.1f).to_string(), "13421773/134217728");
  EXPECT_EQ(rational::from_floating(0.1L).to_string(),
            "14757395258967641293/147573952589676412928");
  EXPECT_EQ(rational::from_floating(std::numeric_limits<long double>::denorm_min()).denominator(),
            bigint(1) << 16445);
}

TEST(rational, from_double_rejects_non_finite_values) {
  using E = splinekit::invalid_input;
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THAT([&] { (void)rational::from_double(inf); },
              ThrowsMessage<E>(HasSubstr("not an exact number: inf (infinite or NaN)")));
  EXPECT_THAT([&] { (void)rational::from_double(-inf); },
              ThrowsMessage<E>(HasSubstr("not an exact number: -inf")));
  EXPECT_THAT([] { (void)rational::from_double(std::nan("")); },
              ThrowsMessage<E>(HasSubstr("(infinite or NaN)")));
  EXPECT_THAT([] { (void)rational::from_floating(HUGE_VALL); },
              ThrowsMessage<E>(HasSubstr("(infinite or NaN)")));
}

template <class T>
T from_bits_random(random_values& rnd) {
  if constexpr (std::is_same_v<T, double>) {
    const std::uint64_t bits = rnd.next();
    double x = 0;
    std::memcpy(&x, &bits, sizeof x);
    return x;
  } else if constexpr (std::is_same_v<T, float>) {
    const auto bits = static_cast<std::uint32_t>(rnd.next());
    float x = 0;
    std::memcpy(&x, &bits, sizeof x);
    return x;
  } else {
    // Any exponent in range and a full 64-bit significand.
    const auto mantissa = static_cast<long double>(rnd.next() | (std::uint64_t{1} << 63));
    const auto e = static_cast<int>(rnd.in(-16508, 16320));  // subnormal to near max
    return (rnd.in(0, 1) == 0 ? 1 : -1) * std::ldexp(mantissa, e);
  }
}

template <class T>
class rational_floating_test : public ::testing::Test {};
using floating_types = ::testing::Types<float, double, long double>;
TYPED_TEST_SUITE(rational_floating_test, floating_types);

TYPED_TEST(rational_floating_test, round_trips_every_finite_value) {
  using T = TypeParam;
  SCOPED_TRACE(::testing::Message() << "seed " << test_seed);
  random_values rnd(test_seed + 10);
  for (int t = 0; t < 3000; ++t) {
    const T x = from_bits_random<T>(rnd);
    if (!std::isfinite(x)) continue;
    const rational r = rational::from_floating(x);
    EXPECT_EQ(r.to<T>(), x) << r;  // exact value back: no tolerance
    if (x != 0) {
      EXPECT_EQ(std::signbit(r.to<T>()), std::signbit(x));
    }
    EXPECT_EQ(gcd(r.numerator(), r.denominator()), 1);
  }
}

// x must be the T nearest to r, ties to even: checked with exact distances to x and to its
// two neighbours, independently of the conversion's algorithm.
template <class T>
void expect_correctly_rounded(const rational& r, T x) {
  using lim = std::numeric_limits<T>;
  const T inf = lim::infinity();
  static const rational max = rational::from_floating(lim::max());
  static const rational half_ulp_at_max =
      (max - rational::from_floating(std::nextafter(lim::max(), T(0)))) / 2;
  if (std::isinf(x)) {
    EXPECT_EQ(x > 0, r > 0) << r;
    EXPECT_GE(abs(r), max + half_ulp_at_max) << r;
    return;
  }
  if (abs(r) >= max) {
    EXPECT_LT(abs(r), max + half_ulp_at_max) << r;
  }
  if (x == 0) {
    EXPECT_EQ(std::signbit(x), r < 0) << r;
  }
  const rational error = abs(r - rational::from_floating(x));
  for (const T neighbour : {std::nextafter(x, inf), std::nextafter(x, -inf)}) {
    if (std::isinf(neighbour)) continue;
    const rational other = abs(r - rational::from_floating(neighbour));
    EXPECT_LE(error, other) << r << " -> " << x;
    if (error == other) {
      // A tie: x's last significand bit must be 0, i.e. x / ulp(x) is even.
      const T magnitude = std::fabs(x);
      const T ulp = std::nextafter(magnitude, inf) - magnitude;
      EXPECT_EQ(std::fmod(magnitude / ulp, T(2)), 0) << r << " -> " << x;
    }
  }
}

TYPED_TEST(rational_floating_test, conversion_is_correctly_rounded) {
  using T = TypeParam;
  using lim = std::numeric_limits<T>;
  SCOPED_TRACE(::testing::Message() << "seed " << test_seed);
  random_values rnd(test_seed + 11);
  // Shifts spread the values over the whole range, subnormals and overflow included.
  const std::int64_t reach = std::int64_t{lim::max_exponent} - lim::min_exponent + lim::digits;
  for (int t = 0; t < 600; ++t) {
    bigint num = rnd.big(4), den = abs(rnd.big(4)) + 1;
    const std::int64_t shift = rnd.in(-reach - 8, lim::max_exponent + 8);
    if (shift >= 0) {
      num <<= static_cast<std::size_t>(shift);
    } else {
      den <<= static_cast<std::size_t>(-shift);
    }
    const rational r(num, den);
    expect_correctly_rounded(r, r.to<T>());
    // Small parts take the one-division fast path; check it just as strictly.
    const rational s(rnd.in(-(1LL << 62), 1LL << 62), rnd.in(1, 1LL << 62));
    expect_correctly_rounded(s, s.to<T>());
    const rational u(rnd.in(-(1LL << 20), 1LL << 20), rnd.in(1, 1LL << 20));
    expect_correctly_rounded(u, u.to<T>());
  }
  // Exact ties halfway between neighbours, and values a hair above and below them (where
  // rounding twice would go wrong), in the normal and the subnormal range.
  for (int t = 0; t < 300; ++t) {
    T x = std::fabs(from_bits_random<T>(rnd));
    if (t % 3 == 0) {  // subnormal: a random multiple of the smallest one
      x = static_cast<T>(rnd.in(0, (1LL << (std::min(lim::digits, 62) - 1)) - 1)) *
          lim::denorm_min();
    }
    if (!std::isfinite(x) || x == lim::max()) continue;
    const rational low = rational::from_floating(x);
    const rational step = rational::from_floating(std::nextafter(x, lim::infinity())) - low;
    const rational mid = low + step / 2;
    const rational hair = step / (bigint(1) << 80);
    for (const rational& r : {mid, mid + hair, mid - hair}) {
      expect_correctly_rounded(r, r.to<T>());
      expect_correctly_rounded(-r, (-r).to<T>());
    }
  }
}

TEST(rational, to_double_known_values) {
  const double inf = std::numeric_limits<double>::infinity();
  // Expected values from Python's float(Fraction(n, d)), which rounds correctly.
  EXPECT_EQ(static_cast<double>(rational(1, 3)), 0x1.5555555555555p-2);
  EXPECT_EQ(static_cast<double>(rational(2, 3)), 0x1.5555555555555p-1);
  EXPECT_EQ(static_cast<double>(rational(-1, 10)), -0.1);
  EXPECT_EQ(static_cast<double>(rational(3, bigint(1) << 1076)), 0x0.0000000000001p-1022);
  EXPECT_EQ(static_cast<double>(rational(1, bigint(1) << 1075)), 0.0);  // tie to even: 0
  EXPECT_TRUE(std::signbit(static_cast<double>(rational(-1, bigint(1) << 1075))));
  EXPECT_EQ(static_cast<double>(rational((bigint(1) << 200) + 1, bigint(1) << 1275)),
            std::numeric_limits<double>::denorm_min());  // just above the tie
  EXPECT_EQ(static_cast<double>(rational(pow(bigint(10), 400), pow(bigint(10), 92) + 7)),
            0x1.1ccf385ebc8a0p+1023);
  EXPECT_EQ(static_cast<double>(rational((bigint(1) << 1024) - (bigint(1) << 970))), inf);
  EXPECT_EQ(static_cast<double>(rational((bigint(1) << 1024) - (bigint(1) << 970) - 1)),
            std::numeric_limits<double>::max());
  EXPECT_EQ(static_cast<double>(rational::parse("-1e400")), -inf);
  EXPECT_EQ(static_cast<double>(rational::parse("1e-400")), 0.0);
  EXPECT_EQ(static_cast<double>(rational::parse("2.2250738585072014e-308")),
            std::numeric_limits<double>::min());
  EXPECT_EQ(static_cast<double>(rational::parse("0.1")), 0.1);
  EXPECT_EQ(static_cast<float>(rational::parse("0.1")), 0.1f);
  EXPECT_EQ(static_cast<long double>(rational::parse("0.1")), 0.1L);
  EXPECT_EQ(rational(1, 3).to<double>(), static_cast<double>(rational(1, 3)));
}

TEST(rational, exact_integer_from_floating_splits_into_limbs) {
  EXPECT_EQ(splinekit::detail::exact_integer_from_floating(0.0), 0);
  EXPECT_EQ(splinekit::detail::exact_integer_from_floating(0x1p100 + 0x1p48),
            (bigint(1) << 100) + (bigint(1) << 48));
  EXPECT_EQ(splinekit::detail::exact_integer_from_floating(0x1p24f), 1 << 24);
  EXPECT_EQ(splinekit::detail::exact_integer_from_floating(18446744073709551615.0L),
            bigint(ULLONG_MAX));
  SCOPED_TRACE(::testing::Message() << "seed " << test_seed);
  random_values rnd(test_seed + 12);
  for (int t = 0; t < 200; ++t) {
    const std::uint64_t m = rnd.next() >> 11;  // 53 bits: exact in double
    const auto e = static_cast<int>(rnd.in(0, 900));
    EXPECT_EQ(splinekit::detail::exact_integer_from_floating(std::ldexp(static_cast<double>(m), e)),
              bigint(m) << static_cast<std::size_t>(e));
  }
}

// Generic code reaches abs and isfinite through argument-dependent lookup.
template <class Real>
bool generic_is_small(const Real& x) {
  using std::abs;
  using std::isfinite;
  return isfinite(x) && abs(x) < Real(1);
}

TEST(rational, works_in_generic_code_through_adl) {
  EXPECT_TRUE(generic_is_small(rational(-1, 2)));
  EXPECT_FALSE(generic_is_small(rational(-3, 2)));
  EXPECT_TRUE(generic_is_small(-0.5));
  EXPECT_TRUE(isfinite(rational(1, 3)));
  EXPECT_FALSE(isnan(rational(1, 3)));
  EXPECT_FALSE(isinf(rational(1, 3)));
  EXPECT_EQ(splinekit::detail::cat("x = ", rational(-1, 2)), "x = -1/2");
}

}  // namespace
