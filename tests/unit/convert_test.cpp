// SPDX-License-Identifier: MIT
// Conversions between ppoly, Bézier segments and B-splines: hand-derived Bernstein points,
// knot multiplicities from continuity, exact round trips (rational), and the error messages.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <splinekit/convert.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/rational.hpp>
#include <utility>
#include <vector>

namespace {

using splinekit::rational;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using pp = splinekit::ppoly<rational>;

std::vector<rational> q(std::initializer_list<long long> v) {
  std::vector<rational> out;
  for (long long e : v) out.emplace_back(e);
  return out;
}

TEST(convert, bernstein_points_by_hand) {
  // s^3 on [2, 4] (h = 2): b_3 = 8, P = (0, 0, 0, 8); plus 1 + s: P_i += 1 + 2 i / 3.
  const pp p(q({2, 4}), q({1, 1, 0, 1}), 4, 1);
  const auto segs = p.bezier_segments();
  ASSERT_EQ(segs.size(), 1u);
  EXPECT_EQ(segs[0].range.lo, rational(2));
  EXPECT_EQ(segs[0].range.hi, rational(4));
  const std::vector<rational> want{rational(1), rational(5, 3), rational(7, 3), rational(11)};
  EXPECT_EQ(segs[0].control_points, want);
  const auto back = splinekit::to_ppoly(segs);
  EXPECT_EQ(std::vector<rational>(back.coefficients().begin(), back.coefficients().end()),
            q({1, 1, 0, 1}));
}

TEST(convert, scope_text_segment_as_bezier) {
  // Q(u) = (u, u^2 - u) on [0, 1]: the quadratic Bézier points (0,0), (1/2,-1/2), (1,0).
  const pp p(q({0, 1}), q({0, 0, 1, -1, 0, 1}), 3, 2);
  const auto segs = p.bezier_segments();
  const std::vector<rational> want{rational(0),     rational(0), rational(1, 2),
                                   rational(-1, 2), rational(1), rational(0)};
  EXPECT_EQ(segs[0].control_points, want);
  const splinekit::bezier<rational> b(segs[0].control_points, 2);
  EXPECT_EQ(splinekit::to_ppoly(b).coefficients()[5], rational(1));
}

TEST(convert, knot_multiplicity_follows_continuity) {
  using e = splinekit::cubic_end<rational>;
  const auto x = q({0, 1, 3, 4, 6}), y = q({1, -1, 2, 0, 3});
  const auto s = splinekit::cubic_spline<rational>(x, y, 1, e::natural(), e::natural());
  const auto b = splinekit::to_bspline(s);
  EXPECT_EQ(b.degree(), 3);
  EXPECT_EQ(b.knots().size(), 4u + 3u + 4u);  // C2: simple interior knots
  for (std::size_t i = 1; i + 1 < x.size(); ++i) EXPECT_EQ(b.knots().multiplicity(x[i]), 1u);
  const auto c0 = splinekit::to_bspline(s, splinekit::bspline_knots::bezier);
  for (std::size_t i = 1; i + 1 < x.size(); ++i) EXPECT_EQ(c0.knots().multiplicity(x[i]), 3u);
  for (rational t(0); t <= rational(6); t += rational(1, 5)) {
    EXPECT_EQ(b(t), s(t)) << t;
    EXPECT_EQ(c0(t), s(t)) << t;
  }
  // the C0 form's control points are the Bézier points
  const auto segs = s.bezier_segments();
  EXPECT_EQ(c0.control_point(3)[0], segs[1].control_points[0]);
  EXPECT_EQ(c0.control_point(4)[0], segs[1].control_points[1]);
}

TEST(convert, jumps_kinks_and_removable_breakpoints) {
  // Three quadratic pieces: u on [0, 1]; 1 + 2s + s^2 on [1, 2] (s = u - 1: value 1 as on the
  // left, slope 2 against 1: C0 only, multiplicity 2); on [2, 3] the same polynomial
  // continued (value 4, slope 4, s^2 coefficient 1): the breakpoint 2 is dropped.
  const pp p(q({0, 1, 2, 3}), q({0, 1, 0, 1, 2, 1, 4, 4, 1}), 3, 1);
  const auto b = splinekit::to_bspline(p);
  EXPECT_EQ(b.knots().multiplicity(rational(1)), 2u);  // C0, not C1
  EXPECT_EQ(b.knots().multiplicity(rational(2)), 0u);  // one polynomial across 2
  for (rational t(0); t <= rational(3); t += rational(1, 8)) EXPECT_EQ(b(t), p(t)) << t;
  const pp jump(q({0, 1, 2}), q({0, 1, 5, 1}), 2, 1);  // 0 + s, then 5 + s
  const auto bj = splinekit::to_bspline(jump);
  EXPECT_EQ(bj.knots().multiplicity(rational(1)), 2u);  // p + 1: a jump
  EXPECT_EQ(bj(rational(1)), q({5}));
  EXPECT_EQ(bj(rational(3, 4)), jump(rational(3, 4)));
  EXPECT_EQ(bj(rational(3, 2)), jump(rational(3, 2)));
}

TEST(convert, bspline_to_ppoly_round_trip) {
  // A cubic B-spline with a double and a simple interior knot.
  const splinekit::bspline<rational> b(3, q({0, 0, 0, 0, 1, 2, 2, 4, 4, 4, 4}),
                                       q({1, 3, -2, 0, 5, 1, 2}), 1);
  const auto p = splinekit::to_ppoly(b);
  EXPECT_EQ(p.segments(), 3u);
  for (rational t(0); t <= rational(4); t += rational(1, 9)) EXPECT_EQ(p(t), b(t)) << t;
  const auto again = splinekit::to_bspline(p);
  EXPECT_EQ(again.knots().multiplicity(rational(1)), 1u);
  EXPECT_EQ(again.knots().multiplicity(rational(2)), 2u);
  const auto cp = again.control_points();
  EXPECT_EQ(std::vector<rational>(cp.begin(), cp.end()), q({1, 3, -2, 0, 5, 1, 2}));
}

TEST(convert, errors) {
  using list = std::vector<splinekit::bezier_piece<double>>;
  using piece = splinekit::bezier_piece<double>;
  const auto one = [](double lo, double hi, std::vector<double> cp, std::size_t dim) {
    return piece{{lo, hi}, dim, std::move(cp), {}};
  };
  EXPECT_THAT([] { (void)splinekit::to_ppoly(list{}); },
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("no Bézier")));
  EXPECT_THAT(
      [&] {
        (void)splinekit::to_ppoly(list{one(0, 1, {1, 2}, 0)});
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("dim = 0")));
  EXPECT_THAT(
      [&] {
        (void)splinekit::to_ppoly(list{one(0, 1, {1, 2, 3}, 2)});
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("not a positive multiple of dim = 2")));
  EXPECT_THAT(
      [&] {
        (void)splinekit::to_ppoly(list{one(0, 1, {1, 2}, 1), one(1.5, 2, {2, 3}, 1)});
      },
      ThrowsMessage<splinekit::invalid_input>(
          HasSubstr("segments[1] starts at 1.5 but segments[0] ends at 1")));
  EXPECT_THAT(
      [&] {
        (void)splinekit::to_ppoly(list{one(0, 1, {1, 2}, 1), one(1, 2, {2, 3, 4}, 1)});
      },
      ThrowsMessage<splinekit::invalid_input>(
          HasSubstr("segments[1] has 3 control values, but segments[0] has 2")));
  EXPECT_THAT(
      [&] {
        (void)splinekit::to_ppoly(list{one(1, 1, {1, 2}, 1)});
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("it must have lo < hi")));
  EXPECT_THAT(
      [&] {
        (void)splinekit::to_ppoly(list{one(0, 1, {1, 2}, 1), one(1, 2, {2, 3}, 2)});
      },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("segments[1] has dim = 2")));
  EXPECT_THAT(([&] {
                auto r = one(0, 1, {1, 2}, 1);
                r.weights = {1, 2};
                (void)splinekit::to_ppoly(list{r});
              }),
              ThrowsMessage<splinekit::invalid_input>(HasSubstr("is rational")));
  const splinekit::ppoly<double> p({0, 1}, {0, 1}, 2, 1);
  EXPECT_THAT(
      [&] { (void)splinekit::to_bspline(p, splinekit::bspline_knots::minimal, -1.0); },
      ThrowsMessage<splinekit::invalid_input>(HasSubstr("tolerance = -1 must be finite and >= 0")));
}

}  // namespace
