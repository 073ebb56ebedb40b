// SPDX-License-Identifier: MIT
// Regression tests for the bugs that fuzzing and the robustness tests found (docs/robustness.md,
// "Found"). A test of a bug that is not fixed yet is DISABLED_ with the bug's id; whoever fixes
// it removes the prefix.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <splinekit/batch.hpp>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/error.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/monotone.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>
#include <string>
#include <utility>
#include <vector>

namespace sk = splinekit;

namespace {

using ::testing::ThrowsMessage;
}  // namespace

// K1 (fuzz_construct): bspline::remove_knot(u, times, tol) with times larger than the
// multiplicity of u wrote past the end of A5.8's scratch array (heap-buffer-overflow in
// detail::remove_knot, bspline_algorithms.hpp: the loop ran `times` rounds, but temp holds
// p + s + 1 points, enough for s rounds only). Fixed: invalid_input naming the count and the
// multiplicity (and detail::remove_knot never runs more than s rounds). Under ASan the old
// code fails here with a heap-buffer-overflow.
TEST(robust_regression, K1_remove_knot_more_times_than_its_multiplicity) {
  const sk::bspline<double> c(3, {0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4}, {0, 1, 2, 3, 4, 5, 6}, 1);
  EXPECT_THAT([&] { (void)c.remove_knot(2.0, 5, 1e300); },
              ThrowsMessage<splinekit::invalid_input>(::testing::AllOf(
                  ::testing::HasSubstr("times = 5"), ::testing::HasSubstr("multiplicity 1"),
                  ::testing::HasSubstr("u = 2"))));
  // A knot of multiplicity 2 asked for 3 removals; and the NURBS form, which removes on the
  // homogeneous curve.
  const auto twice = c.insert_knot(2.0);
  EXPECT_THAT([&] { (void)twice.remove_knot(2.0, 3, 1e300); },
              ThrowsMessage<splinekit::invalid_input>(::testing::HasSubstr("multiplicity 2")));
  const sk::nurbs<double> n(c.knots(), {0, 1, 2, 3, 4, 5, 6}, {1, 2, 1, 2, 1, 2, 1}, 1);
  EXPECT_THROW((void)n.remove_knot(2.0, SIZE_MAX, 1e300), sk::invalid_input);
  // Exactly the multiplicity is allowed (with a huge tolerance every round succeeds).
  const auto r = twice.remove_knot(2.0, 2, 1e300);
  EXPECT_EQ(r.removed, 2U);
  EXPECT_EQ(r.curve.knots().multiplicity(2.0), 0U);
  EXPECT_EQ(r.curve.domain(), c.domain());
}

// Control for K1: removing a removable knot no more often than its multiplicity works.
TEST(robust_regression, remove_knot_within_its_multiplicity) {
  // Control points on a line at the Greville abscissae: the knot 2 is removable exactly.
  const sk::bspline<double> c(3, {0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4},
                              {0, 1.0 / 3, 1, 2, 3, 11.0 / 3, 4}, 1);
  const auto r = c.remove_knot(2.0, 1, 1e-12);
  EXPECT_EQ(r.removed, 1U);
  // The same line: 8 ulps at |value| <= 4.
  for (double u : {0.0, 0.5, 1.7, 2.0, 3.9, 4.0}) EXPECT_NEAR(r.curve(u)[0], u, 8 * 4 * 2.2e-16);
}

// K3 (manual probe of huge counts): bspline::insert_knot(u, times) built a vector of `times`
// copies of u before checking the multiplicity, so a huge count escaped as std::length_error
// or std::bad_alloc instead of invalid_input. Fixed: the count is checked first (without
// forming multiplicity + times, which wraps for SIZE_MAX), in bspline, nurbs and
// knot_vector::inserted.
TEST(robust_regression, K3_insert_knot_with_a_huge_count_is_invalid_input) {
  const sk::bspline<double> c(3, {0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4}, {0, 1, 2, 3, 4, 5, 6}, 1);
  EXPECT_THAT([&] { (void)c.insert_knot(1.5, SIZE_MAX); },
              ThrowsMessage<splinekit::invalid_input>(::testing::HasSubstr(
                  "inserting knot 1.5 18446744073709551615 time(s) exceeds the "
                  "largest multiplicity, degree + 1 = 4: it has multiplicity "
                  "0, so at most 4 more insertion(s) fit")));
  // Knot 1 has multiplicity 1: 1 + SIZE_MAX would wrap to 0; no sum appears in the message.
  EXPECT_THAT([&] { (void)c.insert_knot(1.0, SIZE_MAX); },
              ThrowsMessage<splinekit::invalid_input>(
                  ::testing::AllOf(::testing::HasSubstr("it has multiplicity 1, so at most 3 more"),
                                   ::testing::Not(::testing::HasSubstr("multiplicity 0")))));
  EXPECT_THAT([&] { (void)c.insert_knot(1.0, 4); },
              ThrowsMessage<splinekit::invalid_input>(::testing::HasSubstr(
                  "4 time(s) exceeds the largest multiplicity, degree + 1 = 4: "
                  "it has multiplicity 1, so at most 3 more insertion(s) fit")));
  EXPECT_THROW((void)c.knots().inserted(1.5, SIZE_MAX), sk::invalid_input);
  const sk::nurbs<double> n(c.knots(), {0, 1, 2, 3, 4, 5, 6}, {1, 2, 1, 2, 1, 2, 1}, 1);
  EXPECT_THROW((void)n.insert_knot(1.5, SIZE_MAX), sk::invalid_input);
  // Up to degree + 1 still works.
  EXPECT_EQ(c.insert_knot(1.0, 3).knots().multiplicity(1.0), 4U);
  EXPECT_EQ(c.knots().inserted(1.5, 4).multiplicity(1.5), 4U);
}

// K4 (manual probe): bspline::elevate(times) did not bound the new degree: elevate(SIZE_MAX)
// wrapped p + times around and returned a degree-2 curve with 3 control points (silently
// wrong), and elevate(2^31) ran for minutes. Fixed: invalid_input when p + times exceeds
// max_elevated_degree (knots.hpp), for bspline, nurbs and bezier alike.
TEST(robust_regression, K4_elevate_with_a_huge_count_is_invalid_input) {
  const sk::bspline<double> c(3, {0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4}, {0, 1, 2, 3, 4, 5, 6}, 1);
  EXPECT_THAT([&] { (void)c.elevate(SIZE_MAX); },
              ThrowsMessage<splinekit::invalid_input>(
                  ::testing::HasSubstr("elevating degree 3 by times = 18446744073709551615 exceeds "
                                       "the largest elevated degree, max_elevated_degree = 1000")));
  EXPECT_THROW((void)c.elevate(std::size_t{1} << 31), sk::invalid_input);
  EXPECT_THROW((void)c.elevate(sk::max_elevated_degree - 2), sk::invalid_input);
  const sk::nurbs<double> n(c.knots(), {0, 1, 2, 3, 4, 5, 6}, {1, 2, 1, 2, 1, 2, 1}, 1);
  EXPECT_THROW((void)n.elevate(SIZE_MAX), sk::invalid_input);
  const sk::bezier<double> b({0, 1, 3, 2}, 1);
  EXPECT_THROW((void)b.elevate(SIZE_MAX), sk::invalid_input);
  EXPECT_THROW((void)b.elevate(sk::max_elevated_degree - 2), sk::invalid_input);
  // Up to the largest degree the curve is kept: a cubic Bezier (values <= 2.25) raised to
  // degree 1000, to 1e-12 (the weights C(p,j) C(t,i-j) / C(q,i) are rounded in double and
  // de Casteljau runs 1000 levels: measured 9.4e-14 over 101 parameters).
  const auto e = b.elevate(sk::max_elevated_degree - 3);
  EXPECT_EQ(e.degree(), 1000);
  for (double u : {0.0, 0.3, 0.5, 1.0}) EXPECT_NEAR(e(u)[0], b(u)[0], 1e-12) << u;
  EXPECT_EQ(c.elevate(2).degree(), 5);
}

// K5 (manual probe): bspline::derivative(u, order) allocated (order + 1) * dim values (and
// basis_derivatives (order + 1) * (p + 1)) even when order > p, where every derivative is
// zero: derivative(1.0, INT_MAX) asked for ~17 GB and escaped as std::bad_alloc. Fixed:
// orders above the degree give zeros without allocation proportional to the order, after the
// same domain checks. (Before the fix this test really tried to allocate ~17 GB.)
TEST(robust_regression, K5_derivative_of_huge_order_is_zero) {
  const sk::bspline<double> c(3, {0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4}, {0, 1, 2, 3, 4, 5, 6}, 1);
  const auto d = c.derivative(1.0, std::numeric_limits<int>::max());
  ASSERT_EQ(d.size(), 1U);
  EXPECT_EQ(d[0], 0);
  EXPECT_EQ(c.derivative(2.5, 4), std::vector<double>{0});
  EXPECT_NE(c.derivative(2.5, 3)[0], 0);  // the cubic's third derivative is not zero here
  // Outside the domain and at NaN it still throws, as for every order.
  EXPECT_THROW((void)c.derivative(5.0, std::numeric_limits<int>::max()), sk::out_of_domain);
  EXPECT_THROW((void)c.derivative(std::nan(""), 100), sk::out_of_domain);
  EXPECT_EQ(c.derivative(5.0, 100, sk::boundary::clamp), std::vector<double>{0});
  // derivatives(u, n, out) fills orders above p with zeros; its own scratch stops at p.
  std::vector<double> all(8, -1.0);
  c.derivatives(2.5, 7, all);
  for (std::size_t k = 4; k < 8; ++k) EXPECT_EQ(all[k], 0) << k;
  for (int k = 0; k <= 3; ++k) EXPECT_EQ(all[static_cast<std::size_t>(k)], c.derivative(2.5, k)[0]);
}

// K6 (manual probe): hermite_spline accepted keys whose span overflows (u_1 - u_0 = 2e308 =
// inf) and returned a wrong finite value: points 0 and 1 at keys -1e308 and 1e308 with unit
// tangents gave 1e308 at u = 0, where the cubic Hermite curve is 0.5. Fixed: invalid_input
// naming both keys (the span is not finite). Consecutive keys whose difference is finite stay
// accepted, even when the whole domain's length overflows.
TEST(robust_regression, K6_hermite_key_span_that_overflows_is_rejected) {
  sk::hermite_options<double> o;
  o.keys = {-1e308, 1e308};
  const std::vector<double> p{0, 1}, m{1, 1};
  EXPECT_THAT([&] { (void)sk::hermite_spline<double>(p, m, 1, o); },
              ThrowsMessage<splinekit::invalid_input>(
                  ::testing::AllOf(::testing::HasSubstr("keys[0] = -1e+308 and keys[1] = 1e+308"),
                                   ::testing::HasSubstr("is not finite"))));
  // The overflowing span in the middle of longer keys is named by its index.
  const std::vector<double> p4{0, 1, 2, 3}, m4{0, 0, 0, 0};
  o.keys = {-1.7e308, -1e308, 1e308, 1.7e308};
  EXPECT_THAT([&] { (void)sk::hermite_spline<double>(p4, m4, 1, o); },
              ThrowsMessage<splinekit::invalid_input>(
                  ::testing::HasSubstr("keys[1] = -1e+308 and keys[2] = 1e+308")));
  // Finite spans stay accepted even where the domain's length overflows (flat data: every
  // coefficient is exactly 0).
  const std::vector<double> flat{5, 5, 5}, m3{0, 0, 0};
  o.keys = {-1e308, 0, 1e308};
  EXPECT_NO_THROW((void)sk::hermite_spline<double>(flat, m3, 1, o));
  // Through changing points such spans are K8's underflow (a_3 ~ dp / 1e924): numerical_error,
  // not the keys' invalid_input.
  const std::vector<double> p3{0, 1, 2};
  EXPECT_THROW((void)sk::hermite_spline<double>(p3, m3, 1, o), sk::numerical_error);
}

// K8 (found by the control of K6): the piecewise-polynomial form stores each piece in powers
// of the unnormalized local variable s = u - x_k, so a cubic's coefficients scale like
// y / h^3. For spans h far from 1 they underflow or overflow although every value is
// representable: keys {0, 1e110}, points {0, 1}, zero tangents (smoothstep) give 0.75 instead
// of 0.5 at the midpoint (c3 = -2 / h^3 underflows to 0). Expected: values to rounding, e.g.
// by storing pieces in t = s / h, or numerical_error at construction.
TEST(robust_regression, K8_hermite_on_a_huge_span_is_right) {
  sk::hermite_options<double> o;
  o.keys = {0, 1e110};
  const std::vector<double> p{0, 1}, m{0, 0};
  try {
    const sk::hermite_spline<double> h(p, m, 1, o);
    EXPECT_NEAR(h(5e109)[0], 0.5, 4 * 2.2e-16);  // smoothstep at its midpoint, to rounding
  } catch (const sk::numerical_error&) {
  }
}

// Control for K8: the same smoothstep on a span of 1e100 (c3 = -2e-300, still normal).
TEST(robust_regression, hermite_on_a_large_span) {
  sk::hermite_options<double> o;
  o.keys = {0, 1e100};
  const std::vector<double> p{0, 1}, m{0, 0};
  const sk::hermite_spline<double> h(p, m, 1, o);
  EXPECT_NEAR(h(5e99)[0], 0.5, 16 * 2.2e-16);  // 16 ulps: products of 1e±300 magnitudes
}

// K7 (manual probe): ppoly's coefficient-count check multiplies segments * order * dim in
// std::size_t without overflow detection: ppoly({0, 1, 2}, {0, 0}, 1, SIZE_MAX / 2 + 2) passes
// (2 * (SIZE_MAX / 2 + 2) wraps to 2) and builds a curve of dimension ~9.2e18 whose
// evaluation allocates or reads out of bounds. Expected: invalid_input.
TEST(robust_regression, K7_ppoly_size_overflow_is_invalid_input) {
  EXPECT_THROW((void)sk::ppoly<double>({0, 1, 2}, {0, 0}, 1, SIZE_MAX / 2 + 2), sk::invalid_input);
}

// K10 (fuzz_construct): batch_evaluator built each span's Taylor expansion from
// basis_derivatives, i.e. coefficients ~ P / h^j up to j = p; on spans a few ulps wide (here
// h ~ 1e-81 at knots near -6.2e-66, degree 8) they overflowed and the batch returned NaN
// where de Boor's algorithm (bspline::operator()) gives 56.32. Fixed: such spans are found
// when the evaluator is built (detail::taylor_span_widths, plus a finiteness check of the
// coefficients) and evaluated by the curve itself, so the batch equals bspline::operator()
// there; the test keeps the documented bound 1e-13 * max|P| (batch.hpp) all the same.
TEST(robust_regression, K10_batch_on_ulp_wide_spans_matches_de_boor) {
  const std::vector<double> knots{-6.2131189407734064e-66,
                                  -6.2131189407734064e-66,
                                  -6.2131189407734064e-66,
                                  -6.2131189407734064e-66,
                                  -6.2131189407734053e-66,
                                  -6.2131189407734043e-66,
                                  -6.2131189407734032e-66,
                                  -6.2131189407734022e-66,
                                  -6.2131189407734011e-66,
                                  -6.2131189407734001e-66,
                                  -6.213118940773399e-66,
                                  -6.213118940773398e-66,
                                  -6.2131189407733969e-66,
                                  -6.2131189407733958e-66,
                                  -6.2131189407733948e-66,
                                  -6.2131189407733937e-66,
                                  -6.2131189407733927e-66,
                                  -6.2131189407733916e-66,
                                  -6.2131189407733916e-66,
                                  -6.2131189407733906e-66,
                                  -6.2131189407733906e-66,
                                  -6.2131189407733906e-66,
                                  -6.2131189407733906e-66,
                                  -6.2131189407733906e-66,
                                  4};
  std::vector<double> cp;
  for (int i = 2; i <= 17; ++i) cp.push_back(4.0 * i);
  const sk::bspline<double> c(8, knots, cp, 1);
  const double u[1] = {-6.2131189407733927e-66};
  double out[1] = {0};
  const sk::batch_evaluator<double> ev(c);
  EXPECT_GT(ev.fallback_segments(), 0U);
  ev(std::span<const double>(u), std::span<double>(out));
  const double plain = c(u[0])[0];
  ASSERT_TRUE(std::isfinite(plain));
  EXPECT_NEAR(out[0], plain, 1e-13 * 68);  // batch.hpp: 1e-13 * max|P| for values
  // Every breakpoint, its neighbours and the far end, sorted and not, clamped, on 2 threads:
  // finite and within the bound everywhere.
  std::vector<double> v;
  for (double b : c.knots().breakpoints())
    v.insert(v.end(), {b, std::nextafter(b, -1.0), std::nextafter(b, 5.0)});
  v.push_back(2.0);
  std::vector<double> got(v.size());
  ev(v, got, {.policy = sk::boundary::clamp, .threads = 2});
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double want = c(v[i], sk::boundary::clamp)[0];
    EXPECT_TRUE(std::isfinite(got[i])) << v[i];
    EXPECT_NEAR(got[i], want, 1e-13 * 68) << v[i];
  }
}

// The same fallback for NURBS (homogeneous Taylor coefficients) and on spans far wider than
// the data's scale, where the coefficients P / h^3 underflow (h = 1e120: 1e-360): the batch
// agrees with plain evaluation to 1e-13 * max|P|, and an ordinary curve has no fallback
// segment (its speed is the fast path's).
TEST(robust_regression, K10_batch_fallback_for_nurbs_and_for_huge_spans) {
  const sk::bspline<double> wide(3, {0, 0, 0, 0, 1e120, 2e120, 2e120, 2e120, 2e120},
                                 {0, 1, -1, 2, 1}, 1);
  const sk::batch_evaluator<double> ev(wide);
  EXPECT_EQ(ev.fallback_segments(), 2U);
  const std::vector<double> u{0, 3e119, 1e120, 1.5e120, 2e120};
  std::vector<double> out(u.size());
  ev(u, out);
  for (std::size_t i = 0; i < u.size(); ++i) EXPECT_NEAR(out[i], wide(u[i])[0], 2e-13) << u[i];
  sk::batch_evaluator<double>(wide, 1)(u, out);
  for (std::size_t i = 0; i < u.size(); ++i)
    EXPECT_EQ(out[i], wide.derivative(u[i], 1)[0]) << u[i];  // the same code: bit for bit
  const sk::nurbs<double> n(wide.knots(), {0, 1, -1, 2, 1}, {1, 2, 1, 3, 1}, 1);
  const sk::batch_evaluator<double> en(n), en1(n, 1);
  EXPECT_EQ(en.fallback_segments(), 2U);
  en(u, out);
  for (std::size_t i = 0; i < u.size(); ++i) EXPECT_NEAR(out[i], n(u[i])[0], 2e-13) << u[i];
  en1(u, out);
  for (std::size_t i = 0; i < u.size(); ++i)
    EXPECT_EQ(out[i], n.derivative(u[i], 1)[0]) << u[i];  // the same code: bit for bit
  // The widths on which the Taylor form is kept (batch_kernels.hpp): everything from 1e-30
  // to 1e30 at degree 8 and unit data, nothing as narrow as K10's 1e-81; at degree 3 the
  // K8-like 1e100 span still fits (1e-300 coefficients are normal), 1e120 does not.
  const auto w8 = sk::detail::taylor_span_widths(68.0, 8, 0);
  EXPECT_TRUE(w8.contains(1e-30) && w8.contains(1.0) && w8.contains(1e30));
  EXPECT_FALSE(w8.contains(1e-81));
  const auto w3 = sk::detail::taylor_span_widths(1.0, 3, 0);
  EXPECT_TRUE(w3.contains(1e100) && w3.contains(1e-100));
  EXPECT_FALSE(w3.contains(1e120) || w3.contains(1e-120));
  // The unit-scale control: no fallback.
  const sk::bspline<double> c(3, {0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4}, {0, 1, 2, 3, 4, 5, 6}, 1);
  EXPECT_EQ(sk::batch_evaluator<double>(c).fallback_segments(), 0U);
  EXPECT_EQ(sk::batch_evaluator<double>(c, 2).fallback_segments(), 0U);
}

// K11 (found while fixing K5): nurbs::derivative(u, k) allocates (k + 1) * dim values (and
// the homogeneous derivatives (k + 1) * (dim + 1)) and does O(k^2 dim) work for every k: a
// rational curve has non-zero derivatives of every order, so K5's "zero above the degree"
// does not apply, and derivative(1.0, INT_MAX) asks for ~34 GB (batch_evaluator(nurbs,
// INT_MAX) likewise per call). Expected: invalid_input for an order beyond a documented
// bound (the values overflow long before: k! grows past DBL_MAX at k = 171), or a result
// without work proportional to k. Fixed: orders above max_rational_derivative_order (1000,
// nurbs.hpp) are invalid_input in nurbs::derivative, derivatives and batch_evaluator.
TEST(robust_regression, K11_nurbs_derivative_of_huge_order_is_bounded) {
  const auto c = sk::nurbs<double>::circle({0, 0}, 1);
  EXPECT_THROW((void)c.derivative(0.3, std::numeric_limits<int>::max()), sk::invalid_input);
  EXPECT_THROW((void)c.derivative(0.3, sk::max_rational_derivative_order + 1), sk::invalid_input);
  EXPECT_THROW((void)sk::batch_evaluator<double>(c, std::numeric_limits<int>::max()),
               sk::invalid_input);
  // Within the bound: a finite result or numerical_error (k! overflows near k = 171), never
  // a non-finite value.
  for (int k : {20, 150, 400, sk::max_rational_derivative_order}) {
    try {
      for (double v : c.derivative(0.3, k)) EXPECT_TRUE(std::isfinite(v)) << "order " << k;
    } catch (const sk::numerical_error&) {
    }
  }
}

// K12 (found while measuring K10's fallback): batch_evaluator's Taylor form of a B-spline
// span loses accuracy as the degree grows: the monomial coefficients a_i h^i of a basis
// function grow like 3^p (Bernstein to power basis), so rounding errs by ~3^p eps max|P|
// and batch.hpp's bound 1e-13 * max|P| holds only up to degree ~11. Measured on clamped
// uniform knots, 60 control points in [-1, 1], 5000 parameters: degree 8 9.4e-15, 12 4.6e-13,
// 16 4.6e-12, 20 5.8e-11. Expected: the documented bound at every degree (e.g. the K10
// fallback, or a scaled local form, for high degrees), or a bound that grows with p. Fixed:
// above batch_evaluator::max_taylor_degree (10) every span is evaluated by the curve itself.
TEST(robust_regression, K12_batch_matches_de_boor_at_high_degree) {
  for (int p : {9, 10, 11, 12, 16, 20}) {
    std::vector<double> cp(60);
    for (std::size_t i = 0; i < cp.size(); ++i) cp[i] = std::sin(7.0 * static_cast<double>(i));
    const sk::bspline<double> c(sk::knot_vector<double>::clamped(cp.size(), p), cp, 1);
    const sk::batch_evaluator<double> ev(c);
    std::vector<double> u(2001), out(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) u[i] = static_cast<double>(i) / 2000.0;
    ev(u, out);
    for (std::size_t i = 0; i < u.size(); ++i)
      ASSERT_NEAR(out[i], c(u[i])[0], 1e-13) << "degree " << p << ", u = " << u[i];
  }
}

// K13 (fuzz_construct, CI run of 2026-12-15): a knot vector spanning [-DBL_MAX, DBL_MAX]
// (bezier::to_bspline(-DBL_MAX, DBL_MAX) of a degree-14 curve) was accepted, and de Boor's
// ratio (u - t_i) / (t_{i+p+1} - t_i) at u = DBL_MAX became inf / inf = NaN. Fixed: a knot
// range t_last - t_0 beyond the largest finite value is invalid_input.
TEST(robust_regression, K13_knot_range_that_overflows_is_invalid_input) {
  const double big = std::numeric_limits<double>::max();
  EXPECT_THROW((void)sk::knot_vector<double>({-big, -big, big, big}, 1), sk::invalid_input);
  const sk::bezier<double> b({4, 8, 12}, 1);
  EXPECT_THROW((void)to_bspline(b, -big, big), sk::invalid_input);
  // The widest accepted range still evaluates finitely at both ends.
  const auto c = to_bspline(b, -big / 2, big / 2);
  for (const double u : {-big / 2, 0.0, big / 2}) EXPECT_TRUE(std::isfinite(c(u)[0])) << u;
  // ppoly and Hermite (K6) reject the same overflowing widths.
  EXPECT_THROW((void)sk::ppoly<double>({-big, big}, {1, 0}, 2, 1), sk::invalid_input);
}

// K8's underflow half in the function constructors: a span so wide that a cubic coefficient
// (~ dy / h^3) leaves the normal range is numerical_error naming the segment, in the serial
// sweep (3 points), the Hermite-family builder (PCHIP) and the cubic spline's vector lanes
// (5000 points with one gap of 1e110: the lanes notice and rerun the serial sweep).
TEST(robust_regression, K8_underflow_is_numerical_error_in_the_function_constructors) {
  const std::vector<double> x{0, 1e110, 2e110}, y{0, 1, 0};
  EXPECT_THAT([&] { (void)sk::natural_cubic_spline<double>(x, y); },
              ThrowsMessage<sk::numerical_error>(
                  ::testing::HasSubstr("cubic_spline: segment 0 from x = 0 to 1e+110")));
  // PCHIP: either numerical_error or the curve of the data with x scaled to 0..2, to rounding
  // (through these points its pieces are quadratics, a_3 = 0 exactly: it builds, and is right)
  for (const std::vector<double>& yy : {y, std::vector<double>{0, 1, 3}}) {
    try {
      const auto p = sk::pchip<double>(x, yy);
      const auto q = sk::pchip<double>(std::vector<double>{0, 1, 2}, yy);
      for (double f : {0.1, 0.5, 0.77, 1.3, 1.9})
        EXPECT_NEAR(p(f * 1e110)[0], q(f)[0], 1e-14) << "f = " << f;
    } catch (const sk::numerical_error&) {
    }
  }
  // 5000 points 1e110 apart (the lanes' size): every a_3 ~ 1e-330
  std::vector<double> xl(5000), yl(5000);
  for (std::size_t k = 0; k < xl.size(); ++k) {
    xl[k] = static_cast<double>(k) * 1e110;
    yl[k] = std::sin(static_cast<double>(k));
  }
  EXPECT_THAT([&] { (void)sk::natural_cubic_spline<double>(xl, yl); },
              ThrowsMessage<sk::numerical_error>(
                  ::testing::HasSubstr("underflow the double range; rescale x")));
  // 1e100 apart they are ~1e-300, normal: the lanes build it, the same curve as on x / 1e100
  for (std::size_t k = 0; k < xl.size(); ++k) xl[k] = static_cast<double>(k) * 1e100;
  const auto wide = sk::natural_cubic_spline<double>(xl, yl);
  for (auto& v : xl) v /= 1e100;
  const auto unit = sk::natural_cubic_spline<double>(xl, yl);
  for (double f : {0.5, 1234.25, 4998.75})
    EXPECT_NEAR(wide(f * 1e100)[0], unit(f)[0], 1e-13) << "f = " << f;
}
