// SPDX-License-Identifier: MIT
// Numerical robustness (issue 7): scale invariance at 1e-150 and 1e150, near-coincident and
// full-multiplicity knots, degree 20, nearly duplicate and nearly collinear points for every
// interpolating family, ill-conditioned fits, parameters one ulp inside and outside each end
// of the domain for every form and boundary policy, and a 10^7-point spline (Release only).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/cardinal.hpp>
#include <splinekit/catmull_rom.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/fit.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/interpolate.hpp>
#include <splinekit/kochanek_bartels.hpp>
#include <splinekit/monotone.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>
#include <string>
#include <vector>

#include "test_build.hpp"

namespace sk = splinekit;
using vec = std::vector<double>;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double inf = std::numeric_limits<double>::infinity();

/// A built curve seen through one interface: its domain and its value at u (all coordinates).
struct curve_view {
  sk::interval<double> domain;
  std::function<vec(double, sk::boundary)> at;
};

template <class C>
curve_view view(C c) {
  auto shared = std::make_shared<C>(std::move(c));
  return {shared->domain(), [shared](double u, sk::boundary b) { return (*shared)(u, b); }};
}

double max_abs(const vec& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

// ---- families -----------------------------------------------------------------------------

/// A function family: built from abscissas x and ordinates y (one column).
struct function_family {
  std::string name;
  std::function<curve_view(const vec&, const vec&)> build;
};

vec central_slopes(const vec& x, const vec& y) {
  vec m(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == x.size() ? i : i + 1;
    m[i] = (y[b] - y[a]) / (x[b] - x[a]);
  }
  return m;
}

std::vector<function_family> function_families() {
  using E = sk::cubic_end<double>;
  return {
      {"natural cubic",
       [](const vec& x, const vec& y) { return view(sk::natural_cubic_spline(x, y)); }},
      {"not-a-knot cubic", [](const vec& x, const vec& y) { return view(sk::cubic_spline(x, y)); }},
      {"clamped cubic (zero slopes)",
       [](const vec& x, const vec& y) {
         return view(sk::cubic_spline(x, y, 1, E::first_derivative(), E::first_derivative()));
       }},
      {"pchip", [](const vec& x, const vec& y) { return view(sk::pchip(x, y)); }},
      {"akima", [](const vec& x, const vec& y) { return view(sk::akima(x, y)); }},
      {"makima", [](const vec& x, const vec& y) { return view(sk::makima(x, y)); }},
      {"hermite (central slopes)",
       [](const vec& x, const vec& y) {
         const vec m = central_slopes(x, y);
         sk::hermite_options<double> o;
         o.keys = x;
         return view(sk::hermite_spline<double>(y, m, 1, o));
       }},
      {"interpolate p=3 averaging",
       [](const vec& x, const vec& y) { return view(sk::interpolate<double>(x, y, 1)); }},
      {"interpolate p=5 scipy",
       [](const vec& x, const vec& y) {
         sk::interpolation_options<double> o;
         o.degree = 5;
         o.placement = sk::knot_placement::scipy;
         return view(sk::interpolate<double>(x, y, 1, o));
       }},
      {"fit p=3, n/2 control points",
       [](const vec& x, const vec& y) { return view(sk::fit<double>(x, y, 1, x.size() / 2, 3)); }},
  };
}

/// A curve family: built from flat 2-D points.
struct curve_family {
  std::string name;
  std::function<curve_view(const vec&)> build;
};

std::vector<curve_family> curve_families() {
  using P = sk::parameterization;
  return {
      {"cardinal t=0.3", [](const vec& p) { return view(sk::cardinal<double>(p, 2, 0.3)); }},
      {"catmull-rom uniform", [](const vec& p) { return view(sk::catmull_rom<double>(p, 2)); }},
      {"catmull-rom centripetal",
       [](const vec& p) {
         sk::catmull_rom_options<double> o;
         o.alpha = 0.5;
         return view(sk::catmull_rom<double>(p, 2, o));
       }},
      {"catmull-rom chordal",
       [](const vec& p) {
         sk::catmull_rom_options<double> o;
         o.alpha = 1;
         return view(sk::catmull_rom<double>(p, 2, o));
       }},
      {"kochanek-bartels",
       [](const vec& p) { return view(sk::kochanek_bartels<double>(p, 2, 0.2, -0.3, 0.4)); }},
      {"cubic curve uniform",
       [](const vec& p) { return view(sk::cubic_spline_curve<double>(p, 2, P::uniform)); }},
      {"cubic curve chord",
       [](const vec& p) { return view(sk::cubic_spline_curve<double>(p, 2, P::chord_length)); }},
      {"cubic curve centripetal",
       [](const vec& p) { return view(sk::cubic_spline_curve<double>(p, 2, P::centripetal)); }},
      {"interpolate_curve chord",
       [](const vec& p) { return view(sk::interpolate_curve<double>(p, 2)); }},
      {"interpolate_curve centripetal",
       [](const vec& p) {
         return view(sk::interpolate_curve<double>(p, 2, sk::parameterization::centripetal));
       }},
      {"fit_curve p=3",
       [](const vec& p) { return view(sk::fit_curve<double>(p, 2, p.size() / 4, 3)); }},
      {"bspline (points as control points)",
       [](const vec& p) {
         return view(sk::bspline<double>(sk::knot_vector<double>::clamped(p.size() / 2, 3), p, 2));
       }},
      {"nurbs",
       [](const vec& p) {
         vec w(p.size() / 2);
         for (std::size_t i = 0; i < w.size(); ++i) w[i] = 1 + 0.5 * static_cast<double>(i % 3);
         return view(sk::nurbs<double>(sk::knot_vector<double>::clamped(w.size(), 3), p, w, 2));
       }},
      {"bezier", [](const vec& p) { return view(sk::bezier<double>(p, 2)); }},
  };
}

// Smooth, well-conditioned data: 12 non-uniform abscissas, a wiggly function.
vec sample_x() {
  vec x;
  for (int i = 0; i < 12; ++i) x.push_back(i + 0.3 * std::sin(1.7 * i));
  return x;
}
vec sample_y(const vec& x) {
  vec y;
  for (double t : x) y.push_back(std::sin(t) + 0.1 * t * t);
  return y;
}
vec sample_points() {
  vec p;
  for (int i = 0; i < 12; ++i) {
    const double a = 0.5 * i;
    p.push_back((1 + 0.2 * i) * std::cos(a));
    p.push_back((1 + 0.2 * i) * std::sin(a));
  }
  return p;
}

const double fractions[] = {0, 0.01, 0.17, 0.5, 0.61, 0.93, 1};

double at_fraction(const sk::interval<double>& d, double f) {
  return f == 1 ? d.hi : d.lo + f * (d.hi - d.lo);
}

// ---- scale invariance ------------------------------------------------------------------------

// The tolerance of every scale test: scaling by 1e±150 (not a power of two) rounds each
// input by half an ulp; construction and evaluation are a few dozen well-conditioned
// operations on this data, so results agree to 256 ulps of the data's magnitude. No
// absolute epsilon in the library may make a scaled case differ by more.
constexpr double scale_ulps = 256;

TEST(robust_scale, function_families_scale_uniformly_in_x_and_y) {
  const vec x = sample_x(), y = sample_y(x);
  for (const auto& fam : function_families()) {
    const auto ref = fam.build(x, y);
    for (const double s : {1e-150, 1e150}) {
      SCOPED_TRACE(fam.name + ", scale " + std::to_string(std::log10(s)));
      vec xs = x, ys = y;
      for (auto& v : xs) v *= s;
      for (auto& v : ys) v *= s;
      curve_view c;
      ASSERT_NO_THROW(c = fam.build(xs, ys));
      for (const double f : fractions) {
        const vec a = ref.at(at_fraction(ref.domain, f), sk::boundary::error);
        const vec b = c.at(at_fraction(c.domain, f), sk::boundary::error);
        ASSERT_TRUE(std::isfinite(b[0]));
        EXPECT_NEAR(b[0] / s, a[0], scale_ulps * eps * max_abs(y)) << "at fraction " << f;
      }
    }
  }
}

TEST(robust_scale, function_families_scale_in_y_alone) {
  const vec x = sample_x(), y = sample_y(x);
  for (const auto& fam : function_families()) {
    const auto ref = fam.build(x, y);
    for (const double s : {1e-150, 1e150}) {
      SCOPED_TRACE(fam.name + ", y scale " + std::to_string(std::log10(s)));
      vec ys = y;
      for (auto& v : ys) v *= s;
      curve_view c;
      ASSERT_NO_THROW(c = fam.build(x, ys));
      for (const double f : fractions) {
        const double u = at_fraction(ref.domain, f);
        const vec a = ref.at(u, sk::boundary::error), b = c.at(u, sk::boundary::error);
        ASSERT_TRUE(std::isfinite(b[0]));
        EXPECT_NEAR(b[0] / s, a[0], scale_ulps * eps * max_abs(y)) << "at fraction " << f;
      }
    }
  }
}

// K8 (docs/robustness.md): scaling x alone by 1e±150 takes a cubic's power-form coefficients
// (~ y / h^3) out of the double range although every value is representable. Expected: the
// same curve in the scaled variable, to the tolerance above, or numerical_error.
TEST(robust_scale, K8_function_families_scale_in_x_alone) {
  const vec x = sample_x(), y = sample_y(x);
  for (const auto& fam : function_families()) {
    const auto ref = fam.build(x, y);
    for (const double s : {1e-150, 1e150}) {
      SCOPED_TRACE(fam.name + ", x scale " + std::to_string(std::log10(s)));
      vec xs = x;
      for (auto& v : xs) v *= s;
      curve_view c;
      try {
        c = fam.build(xs, y);
      } catch (const sk::numerical_error&) {
        continue;  // reported: allowed
      }
      for (const double f : fractions) {
        const vec a = ref.at(at_fraction(ref.domain, f), sk::boundary::error);
        const vec b = c.at(at_fraction(c.domain, f), sk::boundary::error);
        EXPECT_NEAR(b[0], a[0], scale_ulps * eps * max_abs(y)) << "at fraction " << f;
      }
    }
  }
}

TEST(robust_scale, curve_families_scale_with_their_points) {
  const vec p = sample_points();
  for (const auto& fam : curve_families()) {
    const auto ref = fam.build(p);
    for (const double s : {1e-150, 1e150}) {
      SCOPED_TRACE(fam.name + ", scale " + std::to_string(std::log10(s)));
      vec ps = p;
      for (auto& v : ps) v *= s;
      curve_view c;
      ASSERT_NO_THROW(c = fam.build(ps));
      // Parameters follow the points (chord: times s, centripetal: times sqrt(s), uniform:
      // unchanged), so the same fraction of the domain is the same curve point.
      for (const double f : fractions) {
        const vec a = ref.at(at_fraction(ref.domain, f), sk::boundary::error);
        const vec b = c.at(at_fraction(c.domain, f), sk::boundary::error);
        for (std::size_t k = 0; k < 2; ++k) {
          ASSERT_TRUE(std::isfinite(b[k]));
          EXPECT_NEAR(b[k] / s, a[k], scale_ulps * eps * max_abs(p)) << "at fraction " << f;
        }
      }
    }
  }
}

// ---- nearly duplicate and nearly collinear input ----------------------------------------------

/// Accepted input must give finite values at every node and in between, and pass through
/// the nodes (families that interpolate); rejection must be one of the library's types.
template <class Build>
void expect_finite_or_rejected(const std::string& what, Build build, const vec& nodes_u,
                               const vec& nodes_v, std::size_t dim, bool interpolates) {
  SCOPED_TRACE(what);
  curve_view c;
  try {
    c = build();
  } catch (const sk::invalid_input&) {
    return;
  } catch (const sk::numerical_error&) {
    return;
  }
  for (int k = 0; k <= 400; ++k) {
    const double u = at_fraction(c.domain, k / 400.0);
    const vec v = c.at(u, sk::boundary::error);
    for (double q : v) ASSERT_TRUE(std::isfinite(q)) << "u = " << u;
  }
  if (!interpolates) return;
  double scale = max_abs(nodes_v);
  for (std::size_t i = 0; i < nodes_u.size(); ++i) {
    const vec v = c.at(nodes_u[i], sk::boundary::error);
    for (std::size_t d = 0; d < dim; ++d)
      // Nodes are reproduced to rounding: the piecewise forms store y_i as a coefficient,
      // the B-spline forms solve a system whose conditioning these tests bound by 1e6.
      EXPECT_NEAR(v[d], nodes_v[i * dim + d], 1e6 * eps * scale) << "node " << i;
  }
}

TEST(robust_degenerate, function_families_with_abscissas_one_ulp_apart) {
  vec x = sample_x(), y = sample_y(x);
  x[5] = std::nextafter(x[4], inf);  // x[4] and x[5] one ulp apart
  y[5] = y[4];                       // consistent data: no huge slope
  for (const auto& fam : function_families()) {
    const bool interp = fam.name.rfind("fit", 0) != 0;
    expect_finite_or_rejected(
        fam.name + " (consistent)", [&] { return fam.build(x, y); }, x, y, 1, interp);
    vec y2 = y;
    y2[5] = y[4] + 1;  // a jump of 1 over one ulp: slopes ~ 1e15
    expect_finite_or_rejected(
        fam.name + " (jump)", [&] { return fam.build(x, y2); }, x, y2, 1, false);
  }
}

TEST(robust_degenerate, curve_families_with_nearly_duplicate_points) {
  vec p = sample_points();
  p[10] = std::nextafter(p[8], inf);  // point 5 one ulp from point 4 in x, equal in y
  p[11] = p[9];
  for (const auto& fam : curve_families())
    expect_finite_or_rejected(
        fam.name, [&] { return fam.build(p); }, {}, {}, 2, false);
}

TEST(robust_degenerate, curve_families_with_nearly_collinear_points) {
  vec p;
  for (int i = 0; i < 12; ++i) {
    p.push_back(i);
    p.push_back(i % 2 == 0 ? 0.0 : 1e-14);  // within a few ulps of the line y = 0
  }
  for (const auto& fam : curve_families())
    expect_finite_or_rejected(
        fam.name, [&] { return fam.build(p); }, {}, {}, 2, false);
}

TEST(robust_degenerate, function_families_with_nearly_collinear_data) {
  const vec x = sample_x();
  vec y;
  for (std::size_t i = 0; i < x.size(); ++i) y.push_back(2 * x[i] + 1 + (i % 2 ? 4 * eps : 0.0));
  for (const auto& fam : function_families()) {
    // Zero end slopes contradict a line: that family does not reproduce linear data.
    if (fam.name.find("zero slopes") != std::string::npos) continue;
    SCOPED_TRACE(fam.name);
    const auto c = fam.build(x, y);
    for (const double f : fractions) {
      const double u = at_fraction(c.domain, f);
      // Data within 4 ulps (at |y| <= 30) of a line: every family stays within the data's
      // deviation amplified by its (bounded) overshoot; 1e3 ulps of 30 is generous.
      EXPECT_NEAR(c.at(u, sk::boundary::error)[0], 2 * u + 1, 1e3 * eps * 30) << "u = " << u;
    }
  }
}

// ---- knots ------------------------------------------------------------------------------------

TEST(robust_knots, interior_knots_one_ulp_apart) {
  const double k = 0.5, k1 = std::nextafter(k, inf);
  const sk::bspline<double> c(3, {0, 0, 0, 0, 0.25, k, k1, 0.75, 1, 1, 1, 1},
                              {0, 1, 3, 2, 5, 4, 6, 7}, 1);
  // The 1-ulp span is a real (non-empty) span: the curve is continuous across it (C1 at the
  // two simple knots), so values at k, k1 and their neighbours agree to rounding.
  const double u[] = {std::nextafter(k, -inf), k, k1, std::nextafter(k1, inf)};
  const double v0 = c(u[0])[0];
  for (double t : u) {
    const double v = c(t)[0];
    ASSERT_TRUE(std::isfinite(v));
    EXPECT_NEAR(v, v0, 64 * eps * 7) << "u = " << t;  // 64 ulp at |P| <= 7
  }
  // A derivative across the 1-ulp span stays finite (the span's weights are bounded).
  for (double t : u) EXPECT_TRUE(std::isfinite(c.derivative(t, 1)[0]));
}

TEST(robust_knots, interior_knot_of_full_multiplicity_is_a_jump) {
  // Two cubic Bézier pieces: [0, 1] with P0..P3 and [1, 2] with P4..P7.
  const vec cp{0, 1, 2, 3, 10, 11, 12, 13};
  const sk::bspline<double> c(3, {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2}, cp, 1);
  // Half-open spans: the knot belongs to the right piece; one ulp left is the left piece's
  // end, P3, to within its slope (3 per unit) times an ulp.
  EXPECT_EQ(c(1.0)[0], 10);
  EXPECT_NEAR(c(std::nextafter(1.0, -inf))[0], 3, 16 * eps * 3);
  EXPECT_EQ(c(2.0)[0], 13);
  EXPECT_EQ(c(0.0)[0], 0);
}

TEST(robust_knots, degree_up_to_20_partition_of_unity_and_linear_precision) {
  for (int p = 1; p <= 20; ++p) {
    SCOPED_TRACE("degree " + std::to_string(p));
    const std::size_t n = static_cast<std::size_t>(p) + 4;
    auto kv = sk::knot_vector<double>::clamped(n, p, 0, 1);
    vec ones(n, 1.0), greville(n);
    for (std::size_t i = 0; i < n; ++i) {
      double s = 0;
      for (int j = 1; j <= p; ++j) s += kv[i + static_cast<std::size_t>(j)];
      greville[i] = s / p;
    }
    const sk::bspline<double> one(kv, ones, 1), line(kv, greville, 1);
    for (int k = 0; k <= 64; ++k) {
      const double u = k / 64.0;
      // Convex combinations of 1 and of the Greville abscissae: de Boor's p(p+1)/2 affine
      // steps each round once; 4 p^2 ulps bounds the accumulation.
      EXPECT_NEAR(one(u)[0], 1, 4.0 * p * p * eps);
      EXPECT_NEAR(line(u)[0], u, 4.0 * p * p * eps);
    }
  }
  // Degree 20 Bézier: Bernstein partition of unity at the ends exactly.
  const sk::bezier<double> b(vec(21, 2.5), 1);
  EXPECT_EQ(b(0.0)[0], 2.5);
  EXPECT_EQ(b(1.0)[0], 2.5);
  EXPECT_NEAR(b(0.37)[0], 2.5, 64 * eps * 2.5);
}

TEST(robust_knots, interpolation_of_degree_15_reproduces_a_polynomial) {
  vec x, y;
  for (int i = 0; i < 20; ++i) {
    x.push_back(i / 19.0);
    y.push_back(std::pow(x.back(), 7) - x.back());
  }
  sk::interpolation_options<double> o;
  o.degree = 15;
  try {
    const auto s = sk::interpolate<double>(x, y, 1, o);
    // A degree-7 polynomial is in the space: reproduced to the system's rounding (bounded
    // here by 1e-9: a degree-15 collocation matrix on uniform data has condition ~1e5).
    for (double t : {0.0, 0.1, 0.33, 0.5, 0.77, 1.0})
      EXPECT_NEAR(s(t)[0], std::pow(t, 7) - t, 1e-9);
  } catch (const sk::numerical_error&) {
    // Reported as ill-conditioned: allowed.
  }
}

// ---- one ulp inside and outside each end, every form and policy ------------------------------

struct form_case {
  std::string name;
  curve_view c;
};

std::vector<form_case> forms() {
  const vec x = sample_x(), y = sample_y(x), p = sample_points();
  return {
      {"bspline", view(sk::bspline<double>(3, {0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5}, {1, 2, 0, 3}, 1))},
      {"clamped bspline",
       view(sk::bspline<double>(sk::knot_vector<double>::clamped(12, 3, -1, 2), p, 2))},
      {"nurbs", view(sk::nurbs<double>::circle({0, 0}, 1))},
      {"bezier", view(sk::bezier<double>({0, 1, 3, 2}, 1))},
      {"ppoly (natural cubic)", view(sk::natural_cubic_spline(x, y))},
      {"pchip", view(sk::pchip(x, y))},
      {"hermite (catmull-rom)", view(sk::catmull_rom<double>(p, 2))},
      {"closed catmull-rom", view(sk::catmull_rom<double>(p, 2, {.closed = true}))},
      {"interpolate", view(sk::interpolate<double>(x, y, 1))},
  };
}

TEST(robust_domain, one_ulp_inside_and_outside_each_end) {
  for (const auto& [name, c] : forms()) {
    SCOPED_TRACE(name);
    const auto d = c.domain;
    const vec lo = c.at(d.lo, sk::boundary::error), hi = c.at(d.hi, sk::boundary::error);
    const double scale = std::max(max_abs(lo), max_abs(hi)) + 1;
    // A slope of at most ~100 per unit over one ulp of |u| <= 12: 1e3 ulps of the value scale.
    const double tol = 1e3 * eps * scale;
    for (const auto b : {sk::boundary::error, sk::boundary::clamp, sk::boundary::extrapolate}) {
      SCOPED_TRACE(static_cast<int>(b));
      const vec in_lo = c.at(std::nextafter(d.lo, inf), b),
                in_hi = c.at(std::nextafter(d.hi, -inf), b);
      for (std::size_t k = 0; k < lo.size(); ++k) {
        EXPECT_NEAR(in_lo[k], lo[k], tol);
        EXPECT_NEAR(in_hi[k], hi[k], tol);
      }
      EXPECT_EQ(c.at(d.lo, b), lo);
      EXPECT_EQ(c.at(d.hi, b), hi);
      const double out_lo = std::nextafter(d.lo, -inf), out_hi = std::nextafter(d.hi, inf);
      if (b == sk::boundary::error) {
        EXPECT_THROW((void)c.at(out_lo, b), sk::out_of_domain);
        EXPECT_THROW((void)c.at(out_hi, b), sk::out_of_domain);
        try {
          (void)c.at(out_hi, b);
        } catch (const sk::out_of_domain& e) {
          EXPECT_THAT(e.what(), ::testing::HasSubstr("outside the domain"));
        }
      } else if (b == sk::boundary::clamp) {
        EXPECT_EQ(c.at(out_lo, b), lo);
        EXPECT_EQ(c.at(out_hi, b), hi);
      } else {
        const vec e_lo = c.at(out_lo, b), e_hi = c.at(out_hi, b);
        for (std::size_t k = 0; k < lo.size(); ++k) {
          EXPECT_NEAR(e_lo[k], lo[k], tol);
          EXPECT_NEAR(e_hi[k], hi[k], tol);
        }
      }
      // Not finite: out_of_domain under every policy, clamp included (interval.hpp).
      for (const double bad : {std::numeric_limits<double>::quiet_NaN(), inf, -inf}) {
        EXPECT_THROW((void)c.at(bad, b), sk::out_of_domain) << bad;
        try {
          (void)c.at(bad, b);
        } catch (const sk::out_of_domain& e) {
          EXPECT_THAT(e.what(), ::testing::HasSubstr("is not finite")) << bad;
        }
      }
    }
  }
}

// ---- ill-conditioned fits -----------------------------------------------------------------------

TEST(robust_fit, ill_conditioned_fit_is_reported_or_bounded) {
  // 40 data on [0, 1], but the basis function around 0.5 sees data only within 1e-12 of a
  // knot, where it is ~1e-36: the normal equations are numerically singular.
  vec x, y;
  for (int i = 0; i < 20; ++i) x.push_back(0.02 * i);
  x.push_back(0.5 + 1e-12);
  for (int i = 0; i < 19; ++i) x.push_back(0.62 + 0.02 * i);
  for (double t : x) y.push_back(std::cos(3 * t));
  const auto kv = sk::knot_vector<double>(vec{0, 0, 0, 0, 0.2, 0.4, 0.5, 0.6, 0.8, 1, 1, 1, 1}, 3);
  try {
    const auto s = sk::fit<double>(x, y, 1, kv);
    // Accepted: then the solution must not be garbage (a huge control point is an
    // ill-conditioned fit that was not reported).
    EXPECT_LE(max_abs(vec(s.control_points().begin(), s.control_points().end())), 1e6)
        << "ill-conditioned fit accepted without a report";
  } catch (const sk::numerical_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("pivot"));
  } catch (const sk::invalid_input& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("Schoenberg"));
  }
}

TEST(robust_fit, exactly_singular_fit_is_an_error) {
  // Two basis functions without data of their own: Schoenberg-Whitney fails.
  const vec x{0, 0.01, 0.02, 0.98, 0.99, 1}, y{1, 2, 3, 4, 5, 6};
  EXPECT_THROW((void)sk::fit<double>(x, y, 1, sk::knot_vector<double>::clamped(8, 3, 0, 1)),
               sk::invalid_input);
}

// ---- 64-bit sizes: 10^7 points ------------------------------------------------------------------

using splinekit::test::sanitized;

#ifdef NDEBUG
constexpr bool optimized = true;
#else
constexpr bool optimized = false;
#endif

TEST(robust_large, ten_million_points) {
  if (!optimized || sanitized)
    GTEST_SKIP() << "10^7 points run in Release builds without sanitizers only (about 1 GB "
                    "and seconds there; minutes in Debug or under ASan)";
  const std::size_t n = 10'000'000;
  const auto start = std::chrono::steady_clock::now();
  vec x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = static_cast<double>(i);
    y[i] = std::sin(1e-3 * x[i]);
  }
  // Degree 1: a B-spline whose control points are the data (knots 0, 0, 1, ..., n-1, n-1).
  vec knots(n + 2);
  knots[0] = 0;
  for (std::size_t i = 0; i < n; ++i) knots[i + 1] = static_cast<double>(i);
  knots[n + 1] = static_cast<double>(n - 1);
  const sk::bspline<double> line(1, std::move(knots), y, 1);
  const double last = static_cast<double>(n - 1);
  EXPECT_EQ(line(last)[0], y[n - 1]);
  EXPECT_EQ(line(std::nextafter(last, -inf))[0], line(std::nextafter(last, -inf))[0]);
  EXPECT_NEAR(line(last - 0.5)[0], 0.5 * (y[n - 1] + y[n - 2]), 4 * eps);
  // The natural cubic spline through all 10^7 points: O(n) build, 64-bit indices.
  const auto s = sk::natural_cubic_spline(x, y);
  EXPECT_EQ(s.segments(), n - 1);
  for (const std::size_t i : {std::size_t{0}, n / 3, n - 2, n - 1}) {
    // At the nodes the piece's constant coefficient is y_i: reproduced to rounding.
    EXPECT_NEAR(s(x[i])[0], y[i], 4 * eps);
  }
  // Between interior nodes sin(1e-3 t) is resolved to the spline's h^4 |f''''| / 384 ~ 3e-15
  // (h = 1) plus rounding at |y| <= 1; near the natural ends the error is O(h^2 |f''|) instead.
  const double mid = static_cast<double>(n / 2) + 0.5;
  EXPECT_NEAR(s(mid)[0], std::sin(1e-3 * mid), 1e-13);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "10^7 points: degree-1 B-spline and natural cubic built and checked in " << seconds
            << " s\n";
  EXPECT_LT(seconds, 30.0);  // generous: ~2 s here; catches an accidental O(n^2)
}

}  // namespace
