// SPDX-License-Identifier: MIT
// One vocabulary (docs/vocabulary.md): every form answers the same verbs with the same
// meaning. Each check runs on all six forms built to describe related curves, against the
// form's own point evaluation and against independent closed forms.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <splinekit/splinekit.hpp>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

namespace sk = splinekit;

namespace {

// Six forms, 1-D and 2-D, each with a few interior breakpoints.
struct forms {
  sk::bspline<double> bs{sk::knot_vector<double>({0, 0, 0, 0, 1, 2, 3, 3, 3, 3}, 3),
                         std::vector<double>{0, 0, 1, 2, 3, 1, 4, 4, 5, 0, 6, 2}, 2};
  sk::nurbs<double> nu = sk::nurbs<double>::circle({1, -1}, 2.0);
  sk::bezier<double> bz{std::vector<double>{0, 0, 1, 3, 3, 3, 4, 0}, 2};
  sk::ppoly<double> pp =
      sk::natural_cubic_spline(std::vector<double>{0, 1, 2.5, 4}, std::vector<double>{1, -1, 2, 0});
  sk::hermite_spline<double> he = sk::catmull_rom(std::vector<double>{0, 0, 1, 2, 3, 1, 5, 2}, 2);
  sk::uniform_cubic_spline<double> un{0.0, 0.5, std::vector<double>{0, 1, 0, -1, 0, 2}};
};

template <class F>
void for_each_form(const forms& f, F&& fn) {
  fn(f.bs, "bspline");
  fn(f.nu, "nurbs");
  fn(f.bz, "bezier");
  fn(f.pp, "ppoly");
  fn(f.he, "hermite_spline");
  fn(f.un, "uniform_cubic_spline");
}

template <class S>
std::vector<double> samples(const S& s, std::size_t n) {
  const auto d = s.domain();
  std::vector<double> u(n);
  for (std::size_t i = 0; i < n; ++i)
    u[i] = d.lo + (d.hi - d.lo) * static_cast<double>(i) / static_cast<double>(n - 1);
  u.back() = d.hi;
  return u;
}

TEST(Vocabulary, PointShapesAgreeBitForBit) {
  const forms f;
  for_each_form(f, [](const auto& s, const std::string& name) {
    const std::size_t d = s.dim();
    for (const double u : samples(s, 23))
      for (int k = 0; k <= 4; ++k) {
        const std::vector<double> v = k == 0 ? s(u) : s.derivative(u, k);
        ASSERT_EQ(v.size(), d) << name;
        std::vector<double> out(d + 1, 7.0);  // larger than needed: the tail stays
        s.eval(u, std::span<double>(out), k);
        for (std::size_t c = 0; c < d; ++c)
          EXPECT_EQ(out[c], v[c]) << name << " u=" << u << " k=" << k;
        EXPECT_EQ(out[d], 7.0) << name;
        if (d == 1) {
          EXPECT_EQ(s.value(u, k), v[0]) << name;
          EXPECT_EQ(s.template at<1>(u, k)[0], v[0]) << name;
        } else {
          const auto a = s.template at<2>(u, k);
          EXPECT_EQ(a[0], v[0]) << name;
          EXPECT_EQ(a[1], v[1]) << name;
          EXPECT_THROW((void)s.value(u, k), sk::invalid_input) << name;
        }
        EXPECT_THROW((void)s.template at<3>(u, k), sk::invalid_input) << name;
      }
  });
}

TEST(Vocabulary, SpanEvaluationIsThePointEvaluationOnEveryForm) {
  const forms f;
  for_each_form(f, [](const auto& s, const std::string& name) {
    const std::size_t d = s.dim();
    const auto u = samples(s, 41);
    for (int k = 0; k <= 3; ++k) {
      std::vector<double> out(u.size() * d);
      if (k == 0)
        s(std::span<const double>(u), std::span<double>(out));
      else
        s.eval(std::span<const double>(u), std::span<double>(out), k);
      for (std::size_t i = 0; i < u.size(); ++i) {
        const auto v = s.derivative(u[i], k);
        for (std::size_t c = 0; c < d; ++c) EXPECT_EQ(out[i * d + c], v[c]) << name << " i=" << i;
      }
      // the batch path: same values (bit for bit where docs/vocabulary.md says so)
      std::vector<double> batch(u.size() * d);
      sk::eval_batch(s, u, batch, k);
      for (std::size_t i = 0; i < u.size() * d; ++i)
        EXPECT_NEAR(batch[i], out[i], 1e-11 * (1 + std::fabs(out[i]))) << name << " k=" << k;
    }
    // the one error rule: out too small, an index named for a bad parameter
    std::vector<double> small(u.size() * d - 1);
    EXPECT_THROW(s.eval(std::span<const double>(u), std::span<double>(small)), sk::invalid_input)
        << name;
    std::vector<double> bad = u, out(u.size() * d);
    bad[5] = s.domain().hi + 1;
    try {
      s.eval(std::span<const double>(bad), std::span<double>(out));
      ADD_FAILURE() << name << ": no exception";
    } catch (const sk::out_of_domain& e) {
      EXPECT_NE(std::string(e.what()).find("u[5]"), std::string::npos) << name << ": " << e.what();
    }
    s.eval(std::span<const double>(bad), std::span<double>(out), 0, sk::boundary::clamp);
    const auto end = s(s.domain().hi);
    for (std::size_t c = 0; c < d; ++c) EXPECT_EQ(out[5 * d + c], end[c]) << name;
  });
}

TEST(Vocabulary, DerivativesAllOrders) {
  const forms f;
  for_each_form(f, [](const auto& s, const std::string& name) {
    const std::size_t d = s.dim();
    for (const double u : samples(s, 9)) {
      std::vector<double> all(4 * d);
      s.derivatives(u, 3, std::span<double>(all));
      for (int k = 0; k <= 3; ++k) {
        const auto v = s.derivative(u, k);
        for (std::size_t c = 0; c < d; ++c)
          EXPECT_NEAR(all[k * d + c], v[c], 1e-12 * (1 + std::fabs(v[c]))) << name << " k=" << k;
      }
    }
    std::vector<double> tiny(d);
    EXPECT_THROW(s.derivatives(s.domain().lo, 1, std::span<double>(tiny)), sk::invalid_input)
        << name;
    EXPECT_THROW((void)s.derivative(s.domain().lo, -1), sk::invalid_input) << name;
  });
}

TEST(Vocabulary, CommonAccessors) {
  const forms f;
  for_each_form(f, [](const auto& s, const std::string& name) {
    const bool is_nurbs = std::is_same_v<std::decay_t<decltype(s)>, sk::nurbs<double>>;
    EXPECT_EQ(s.degree(), is_nurbs ? 2 : 3) << name;
    const auto b = s.breakpoints();
    ASSERT_GE(b.size(), 2u) << name;
    EXPECT_EQ(b.front(), s.domain().lo) << name;
    EXPECT_EQ(b.back(), s.domain().hi) << name;
    for (std::size_t i = 1; i < b.size(); ++i) EXPECT_LT(b[i - 1], b[i]) << name;
    // one Bézier piece per breakpoint interval, each reproducing the curve on its range
    const auto pieces = s.bezier_segments();
    ASSERT_EQ(pieces.size(), b.size() - 1) << name;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      const auto& p = pieces[k];
      EXPECT_EQ(p.range.lo, b[k]) << name;
      EXPECT_EQ(p.range.hi, b[k + 1]) << name;
      EXPECT_EQ(p.dim, s.dim()) << name;
      // de Casteljau on the (homogeneous) piece at t = 0.3
      const std::size_t n = p.size(), d = p.dim;
      std::vector<double> w(n * (d + 1));
      for (std::size_t i = 0; i < n; ++i) {
        const double wt = p.is_rational() ? p.weights[i] : 1.0;
        for (std::size_t c = 0; c < d; ++c) w[i * (d + 1) + c] = wt * p.control_points[i * d + c];
        w[i * (d + 1) + d] = wt;
      }
      const double t = 0.3;
      for (std::size_t r = 1; r < n; ++r)
        for (std::size_t i = 0; i + r < n; ++i)
          for (std::size_t c = 0; c <= d; ++c)
            w[i * (d + 1) + c] = (1 - t) * w[i * (d + 1) + c] + t * w[(i + 1) * (d + 1) + c];
      const auto want = s(p.range.lo + (p.range.hi - p.range.lo) * t);
      for (std::size_t c = 0; c < d; ++c)
        EXPECT_NEAR(w[c] / w[d], want[c], 1e-12 * (1 + std::fabs(want[c]))) << name << " k=" << k;
    }
  });
}

TEST(Vocabulary, DerivativeCurveOnEveryPolynomialForm) {
  const forms f;
  const auto check = [](const auto& s, const std::string& name) {
    for (int k = 0; k <= 4; ++k) {
      const auto dc = s.derivative_curve(k);
      for (const double u : samples(s, 13)) {
        const auto a = dc(u), b = s.derivative(u, k);
        for (std::size_t c = 0; c < s.dim(); ++c)
          EXPECT_NEAR(a[c], b[c], 1e-11 * (1 + std::fabs(b[c]))) << name << " k=" << k;
      }
    }
  };
  check(f.bs, "bspline");
  check(f.bz, "bezier");
  check(f.pp, "ppoly");
  check(f.he, "hermite_spline");
  check(f.un, "uniform_cubic_spline");
  static_assert(std::is_same_v<decltype(f.pp.derivative_curve(1)), sk::ppoly<double>>);
  static_assert(std::is_same_v<decltype(f.he.derivative_curve(1)), sk::ppoly<double>>);
  static_assert(std::is_same_v<decltype(f.un.derivative_curve(1)), sk::bspline<double>>);
}

TEST(Vocabulary, PpolySplitAndElevateExactly) {
  using sk::rational;
  // Q(u) = 1 - 2s + 3s^2 - s^3 on [0, 2] and 5 + s on [2, 3], in exact arithmetic.
  const sk::ppoly<rational> p({rational(0), rational(2), rational(3)},
                              {rational(1), rational(-2), rational(3), rational(-1), rational(5),
                               rational(1), rational(0), rational(0)},
                              4, 1);
  for (const rational& at : {rational(1, 3), rational(2), rational(5, 2)}) {
    const auto [l, r] = p.split(at);
    EXPECT_EQ(l.domain().hi, at);
    EXPECT_EQ(r.domain().lo, at);
    for (const rational& u : {rational(0), rational(1, 7), rational(1, 3), rational(1), rational(2),
                              rational(9, 4), rational(5, 2), rational(3)}) {
      const auto& half = u < at ? l : r;
      for (int k = 0; k <= 3; ++k)
        EXPECT_EQ(half.derivative(u, k)[0], p.derivative(u, k)[0])
            << "split at " << at << ", u = " << u << ", k = " << k;
    }
  }
  EXPECT_THROW((void)p.split(rational(0)), sk::invalid_input);
  EXPECT_THROW((void)p.split(rational(3)), sk::invalid_input);
  const auto e = p.elevate(2);
  EXPECT_EQ(e.order(), 6u);
  EXPECT_EQ(e.degree(), 5);
  for (const rational& u : {rational(0), rational(1, 3), rational(2), rational(3)})
    for (int k = 0; k <= 5; ++k) EXPECT_EQ(e.derivative(u, k)[0], p.derivative(u, k)[0]);
}

TEST(Vocabulary, BezierEvaluatesDerivativesWithoutTheDerivativeCurve) {
  // B(u) = (1-u)^3 P0 + 3u(1-u)^2 P1 + 3u^2(1-u) P2 + u^3 P3 with P = 0, 1, 3, 4 (1-D):
  // B = 3u + 3u^2 - 2u^3, B' = 3 + 6u - 6u^2, B'' = 6 - 12u, B''' = -12.
  const sk::bezier<double> b(std::vector<double>{0, 1, 3, 4}, 1);
  for (const double u : {0.0, 0.25, 0.5, 1.0}) {
    EXPECT_NEAR(b.value(u), 3 * u + 3 * u * u - 2 * u * u * u, 1e-15);
    EXPECT_NEAR(b.value(u, 1), 3 + 6 * u - 6 * u * u, 1e-14);
    EXPECT_NEAR(b.value(u, 2), 6 - 12 * u, 1e-14);
    EXPECT_EQ(b.value(u, 3), -12.0);
    EXPECT_EQ(b.value(u, 4), 0.0);
  }
}

TEST(Vocabulary, UniformCubicSplineSpeaksTheSameLanguage) {
  const std::vector<double> y{0, 1, 0, -1, 0, 2, 1, 0};  // 4 samples of 2 columns
  const sk::uniform_cubic_spline<double> s(1.0, 0.5, y, 2);
  EXPECT_EQ(s.dim(), 2u);
  EXPECT_EQ(s.control_points().size(), (4u + 2u) * 2u);
  EXPECT_EQ(s.breakpoints(), (std::vector<double>{1.0, 1.5, 2.0, 2.5}));
  const auto b = to_bspline(s);
  const auto p = to_ppoly(s);
  for (const double u : samples(s, 17)) {
    const auto v = s(u);
    ASSERT_EQ(v.size(), 2u);
    const auto vb = b(u), vp = p(u);
    for (std::size_t c = 0; c < 2; ++c) {
      EXPECT_NEAR(v[c], vb[c], 1e-14);
      EXPECT_NEAR(v[c], vp[c], 1e-14);
    }
  }
  // through its samples, column by column
  for (std::size_t k = 0; k < 4; ++k) {
    const auto v = s(1.0 + 0.5 * static_cast<double>(k));
    EXPECT_NEAR(v[0], y[2 * k], 1e-15);
    EXPECT_NEAR(v[1], y[2 * k + 1], 1e-15);
  }
}

// Deduction from std::vector (issue 19): each call below needed an explicit <double> before.
TEST(Vocabulary, DeductionFromVectorsOneRuleForAll) {
  const std::vector<double> x{0, 1, 2, 3, 4, 5}, y{0, 1, 0, 1, 0, 1};
  const std::vector<double> pts{0, 0, 1, 1, 2, 0, 3, 1, 4, 0};
  const auto i = sk::interpolate(x, y, 1);
  EXPECT_NEAR(i(2.0)[0], 0.0, 1e-14);
  const auto ic = sk::interpolate_curve(pts, 2);
  EXPECT_NEAR(ic(1.0)[0], 4.0, 1e-14);
  const auto fi = sk::fit(x, y, 1, std::size_t{4}, 3);
  EXPECT_EQ(fi.dim(), 1u);
  const auto fc = sk::fit_curve(pts, 2, 4, 3);
  EXPECT_EQ(fc.dim(), 2u);
  const auto ca = sk::cardinal(pts, 2, 0.5);
  EXPECT_EQ(ca(ca.domain().hi), (std::vector<double>{4, 0}));
  const auto cr = sk::catmull_rom(pts, 2);
  EXPECT_EQ(cr.dim(), 2u);
  const auto kb = sk::kochanek_bartels(pts, 2, 0.0, 0.0, 0.0);
  EXPECT_EQ(kb.dim(), 2u);
  const std::vector<double> t(5, 0.0);
  const auto kb2 = sk::kochanek_bartels(pts, 2, t, t, t);
  EXPECT_EQ(kb2.dim(), 2u);
  std::vector<double> out(x.size());
  sk::eval_batch(i, x, out);  // Real from the form, the vectors convert
  for (std::size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(out[k], y[k], 1e-14);
  sk::eval_batch(i, x, out, 1, sk::batch_options{.threads = 1});  // derivative before options
  EXPECT_NEAR(out[0], i.derivative(0.0)[0], 1e-13);
}

TEST(Vocabulary, OneParameterizationOneNormalization) {
  const std::vector<double> pts{0, 0, 3, 4, 3, 5, 3, 14};  // chords 5, 1, 9
  const auto chord =
      sk::curve_parameters(std::span<const double>(pts), 2, sk::parameterization::chord_length);
  EXPECT_EQ(chord, (std::vector<double>{0, 5.0 / 15, 6.0 / 15, 1}));
  const auto uni =
      sk::curve_parameters(std::span<const double>(pts), 2, sk::parameterization::uniform);
  EXPECT_EQ(uni, (std::vector<double>{0, 1.0 / 3, 2.0 / 3, 1}));
  // every curve constructor uses these parameters: the same domain [0, 1] and the same
  // parameter at each point
  const auto c = sk::cubic_spline_curve(pts, 2, sk::parameterization::chord_length);
  const auto b = sk::interpolate_curve(pts, 2, sk::parameterization::chord_length);
  EXPECT_EQ(c.domain().lo, 0.0);
  EXPECT_EQ(c.domain().hi, 1.0);
  EXPECT_EQ(b.domain().lo, 0.0);
  EXPECT_EQ(b.domain().hi, 1.0);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(c.breakpoints()[i], chord[i]);
    const auto pc = c(chord[i]), pb = b(chord[i]);
    EXPECT_NEAR(pc[0], pts[2 * i], 1e-14);
    EXPECT_NEAR(pb[1], pts[2 * i + 1], 1e-13);
  }
}

TEST(Vocabulary, CurveFormIsPublic) {
  static_assert(sk::curve_form<sk::bspline<double>>);
  static_assert(sk::curve_form<const sk::ppoly<float>&>);
  static_assert(!sk::curve_form<sk::bspline<sk::rational>>);
  static_assert(!sk::curve_form<sk::hermite_spline<double>>);
  static_assert(std::is_same_v<sk::curve_real_t<sk::nurbs<float>>, float>);
  const forms f;
  // the non-curve_form forms reach geometry through to_ppoly, the same curve: the arc length
  // of a straight Hermite segment from (0, 0) to (3, 4) is 5
  const sk::hermite_spline<double> line(std::vector<double>{0, 0, 3, 4},
                                        std::vector<double>{3, 4, 3, 4}, 2);
  EXPECT_NEAR(sk::arc_length(to_ppoly(line), 1e-12).length, 5.0, 1e-11);
  (void)f;
}

TEST(Vocabulary, PolynomialPieceEvaluatesItself) {
  using sk::rational;
  // B_{0,2} on knots 0..3 (degree 2): u^2/2 on [0,1], (-2u^2 + 6u - 3)/2 on [1,2], (3-u)^2/2
  const std::vector<rational> t{0, 1, 2, 3};
  const auto pieces = sk::basis_polynomial(std::span<const rational>(t), 2, 0);
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_EQ(pieces[0](rational(1, 2)), rational(1, 8));
  EXPECT_EQ(pieces[1](rational(3, 2)), rational(3, 4));
  EXPECT_EQ(pieces[2](rational(5, 2)), rational(1, 8));
  EXPECT_EQ(pieces[1].derivative(rational(3, 2)), rational(0));
  EXPECT_EQ(pieces[1].derivative(rational(3, 2), 2), rational(-2));
  EXPECT_EQ(pieces[1].derivative(rational(3, 2), 3), rational(0));
  EXPECT_THROW((void)pieces[0].derivative(rational(0), -1), sk::invalid_input);
}

TEST(Vocabulary, OneWordingPerRule) {
  // dim = 0 says the same thing on every form; the derivative-order check too.
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const sk::invalid_input& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const std::vector<std::string> dims{
      message([] {
        (void)sk::bezier<double>(std::vector<double>{1, 2}, 0);
      }),
      message([] {
        (void)sk::ppoly<double>({0, 1}, {1}, 1, 0);
      }),
      message([] {
        (void)sk::bspline<double>(sk::knot_vector<double>::clamped(2, 1), std::vector<double>{1, 2},
                                  0);
      }),
      message([] {
        (void)sk::hermite_spline<double>(std::span<const double>(), std::span<const double>(), 0);
      }),
  };
  for (const auto& m : dims) EXPECT_NE(m.find("dim = 0: "), std::string::npos) << m;
  for (const auto& m : dims)
    EXPECT_NE(m.find(" need at least one coordinate"), std::string::npos) << m;
  const forms f;
  for_each_form(f, [&](const auto& s, const std::string& name) {
    EXPECT_EQ(message([&] { (void)s.derivative(s.domain().lo, -2); }),
              "derivative order = -2 must be >= 0")
        << name;
  });
}

}  // namespace

// The conversions of hermite_spline and uniform_cubic_spline are reachable by qualified name
// (they were hidden friends, found by argument-dependent lookup only), on lvalues and on
// temporaries, and give the same curve as unqualified calls.
TEST(Vocabulary, ConversionsOfHermiteAndUniformByQualifiedName) {
  const auto he = sk::catmull_rom(std::vector<double>{0, 0, 1, 2, 3, 1, 5, 2}, 2);
  const sk::uniform_cubic_spline<double> un{0.0, 0.5, std::vector<double>{0, 1, 0, -1, 0, 2}};
  const sk::ppoly<double> hp = sk::to_ppoly(he);
  const sk::ppoly<double> hm =
      sk::to_ppoly(sk::catmull_rom(std::vector<double>{0, 0, 1, 2, 3, 1, 5, 2}, 2));
  const sk::ppoly<double> up = sk::to_ppoly(un);
  const sk::bspline<double> ub = sk::to_bspline(un);
  for (const double u : {0.0, 0.4, 1.0, 1.7, 3.0}) {
    EXPECT_EQ(hp(u), he(u)) << "u = " << u;
    EXPECT_EQ(hm(u), he(u)) << "u = " << u;
  }
  for (const double u : {0.0, 0.3, 1.1, 2.5}) {
    EXPECT_NEAR(up(u)[0], un.value(u), 1e-14) << "u = " << u;
    EXPECT_NEAR(ub(u)[0], un.value(u), 1e-14) << "u = " << u;
  }
}
