// SPDX-License-Identifier: MIT
// Cubic smoothing splines on seeded random data: optimality (the objective grows in every
// direction), the limits lambda -> 0 (natural interpolant) and lambda -> infinity (weighted
// least-squares line), the trace of the influence matrix against a dense computation,
// invariance under affine maps of x and y (offsets 1e6, scales 1e-8..1e8), weights, curves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/smoothing.hpp>
#include <vector>

namespace {

using vec = std::vector<double>;

struct data {
  vec x, y, w;
};

data random_data(unsigned seed, std::size_t n, double offset = 0, double xscale = 1,
                 double yscale = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> gap(0.1, 1.5), wd(0.2, 3.0);
  std::normal_distribution<double> noise(0, 0.3);
  data d;
  double t = 0;
  for (std::size_t i = 0; i < n; ++i) {
    t += gap(rng);
    d.x.push_back(t);
  }
  for (double& v : d.x) v = (v - d.x.front()) / (t - d.x.front()) * 10;  // over [0, 10]
  for (double v : d.x) d.y.push_back((std::sin(0.3 * M_PI * v) + noise(rng)) * yscale);
  for (double& v : d.x) v = v * xscale + offset;
  for (std::size_t i = 0; i < n; ++i) d.w.push_back(wd(rng));
  return d;
}

double max_abs(const vec& v) {
  double m = 0;
  for (double e : v) m = std::max(m, std::abs(e));
  return m;
}

// sum w (y - s(x))^2 + lambda * integral s''^2, the integral exact per piece (s'' is linear:
// h (a^2 + a b + b^2) / 3 for end values a, b).
double objective(const splinekit::bspline<double>& s, const data& d, double lam) {
  double f = 0;
  for (std::size_t i = 0; i < d.x.size(); ++i) {
    const double r = d.y[i] - s(d.x[i])[0];
    f += d.w[i] * r * r;
  }
  for (std::size_t i = 0; i + 1 < d.x.size(); ++i) {
    const double a = s.derivative(d.x[i], 2)[0];
    // the left limit at the piece's right end: s'' is continuous, so the value there
    const double b = s.derivative(d.x[i + 1], 2)[0];
    f += lam * (d.x[i + 1] - d.x[i]) * (a * a + a * b + b * b) / 3;
  }
  return f;
}

TEST(smoothing_property, objective_grows_in_every_direction) {
  // The smoothing spline minimises the objective over all C2 functions, so over every cubic
  // spline on its knots: perturbing any control point by +-delta raises it by ~delta^2 q
  // (q > 0), and the first-order change, (f(+) - f(-)) / 2, is zero up to rounding of f
  // (relative 1e-9: f sums n terms each rounded to ~1e-15 of f, and delta^2 q >> that).
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const auto d = random_data(seed, 8 + seed % 23);
    const double lam = std::pow(10.0, -3.0 + seed % 6);
    const auto r = splinekit::smoothing_spline<double>(d.x, d.y, 1, lam, d.w);
    const double f0 = objective(r.spline, d, lam);
    const auto& c = r.spline.control_points();
    for (std::size_t j = 0; j < c.size(); ++j) {
      const double delta = 1e-3 * (1 + max_abs(d.y));
      auto moved = [&](double by) {
        vec cp(c.begin(), c.end());
        cp[j] += by;
        return objective(splinekit::bspline<double>(r.spline.knots(), cp, 1), d, lam);
      };
      const double fp = moved(delta), fm = moved(-delta);
      EXPECT_GT(fp, f0) << "seed " << seed << " coefficient " << j;
      EXPECT_GT(fm, f0) << "seed " << seed << " coefficient " << j;
      EXPECT_LT(std::abs(fp - fm) / 2, 1e-9 * f0 + 1e-3 * (fp + fm - 2 * f0))
          << "seed " << seed << " coefficient " << j;
    }
  }
}

TEST(smoothing_property, lambda_zero_is_the_natural_interpolant) {
  // lambda = 0: the system is R gamma = Q^T y, the natural spline's; compared with
  // natural_cubic_spline (another solver) to 1e-12 of max |y|, on 20 seeds.
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto d = random_data(seed, 5 + 7 * seed);
    const auto r = splinekit::smoothing_spline<double>(d.x, d.y, 1, 0.0, d.w);
    const auto nat = splinekit::natural_cubic_spline<double>(d.x, d.y);
    for (double u = d.x.front(); u <= d.x.back(); u += 0.0371)
      ASSERT_NEAR(r.spline(u)[0], nat(u)[0], 1e-12 * max_abs(d.y)) << "seed " << seed;
    EXPECT_NEAR(r.residual, 0.0, 1e-24 * max_abs(d.y));
    // and a tiny lambda is close to it: the change is O(lambda / h^3) (h >= 0.007 here)
    const auto tiny = splinekit::smoothing_spline<double>(d.x, d.y, 1, 1e-14, d.w);
    for (double u = d.x.front(); u <= d.x.back(); u += 0.0371)
      ASSERT_NEAR(tiny.spline(u)[0], nat(u)[0], 1e-6 * max_abs(d.y)) << "seed " << seed;
  }
}

TEST(smoothing_property, lambda_infinity_is_the_weighted_least_squares_line) {
  // The weighted least-squares line in closed form (weighted means); at lambda = 1e10 the
  // spline differs from it by O(1 / lambda) relative (the next term of the expansion):
  // bound 1e-6 of max |y| on x in [0, 10].
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto d = random_data(seed, 6 + 11 * seed);
    double sw = 0, sx = 0, sy = 0;
    for (std::size_t i = 0; i < d.x.size(); ++i) {
      sw += d.w[i];
      sx += d.w[i] * d.x[i];
      sy += d.w[i] * d.y[i];
    }
    const double mx = sx / sw, my = sy / sw;
    double sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < d.x.size(); ++i) {
      sxx += d.w[i] * (d.x[i] - mx) * (d.x[i] - mx);
      sxy += d.w[i] * (d.x[i] - mx) * (d.y[i] - my);
    }
    const double slope = sxy / sxx;
    const auto r = splinekit::smoothing_spline<double>(d.x, d.y, 1, 1e10, d.w);
    for (double u = d.x.front(); u <= d.x.back(); u += 0.0371)
      ASSERT_NEAR(r.spline(u)[0], my + slope * (u - mx), 1e-6 * max_abs(d.y)) << "seed " << seed;
    EXPECT_NEAR(r.dof, 2.0, 1e-5);
  }
}

TEST(smoothing_property, trace_matches_the_dense_influence_matrix) {
  // tr(A) by Hutchinson & de Hoog against A built column by column: column k is the
  // smoothing of the unit vector e_k (the smoother is linear), so tr(A) = sum_k s_k(x_k).
  // Agreement 1e-10 relative (both are O(n) sums of well-rounded terms).
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const auto d = random_data(seed, 5 + 3 * seed);
    const double lam = std::pow(10.0, -2.0 + seed % 5);
    const auto r = splinekit::smoothing_spline<double>(d.x, d.y, 1, lam, d.w);
    double tr = 0;
    for (std::size_t k = 0; k < d.x.size(); ++k) {
      vec e(d.x.size(), 0.0);
      e[k] = 1;
      tr += splinekit::smoothing_spline<double>(d.x, e, 1, lam, d.w).spline(d.x[k])[0];
    }
    EXPECT_NEAR(r.dof, tr, 1e-10 * tr) << "seed " << seed;
    // and the GCV value from its definition with that trace
    double rss = 0;
    for (std::size_t i = 0; i < d.x.size(); ++i) {
      const double res = d.y[i] - r.spline(d.x[i])[0];
      rss += res * res;
    }
    const double n = static_cast<double>(d.x.size());
    EXPECT_NEAR(r.gcv, rss / n / ((1 - tr / n) * (1 - tr / n)), 1e-9 * r.gcv) << "seed " << seed;
  }
}

TEST(smoothing_property, affine_maps_of_x_and_y) {
  // x -> a x + b scales the penalty by a^-3, y -> c y both terms by c^2: the spline for
  // (a x + b, c y, lambda a^3) is c s((u - b) / a). Offsets 1e6, a in 1e-8..1e8, c in
  // 1e-8..1e8, 1e-9 of max |y| (the offset 1e6 on x costs ~1e6 eps in the differences h).
  // The scale-free GCV (log_scan) finds the same minimum: GCV / c^2 to 1e-8 relative (flat
  // minimum; the two problems round differently) and, where the minimum is not GCV's
  // degenerate one at interpolation (dof close to n, where GCV tends to a limit and its
  // argmin is ill-determined), lambda a^3 to 1e-4 relative (10 xatol on ln lambda).
  const double scales[] = {1e-8, 1e-3, 1.0, 1e3, 1e8};
  unsigned seed = 40;
  for (double a : scales)
    for (double c : scales) {
      for (double b : {0.0, 1e6 * a}) {
        const auto d = random_data(++seed, 40);
        const double lam = 0.3;
        const auto ref = splinekit::smoothing_spline<double>(d.x, d.y, 1, lam, d.w);
        data m = d;
        for (double& v : m.x) v = a * v + b;
        for (double& v : m.y) v *= c;
        const auto s = splinekit::smoothing_spline<double>(m.x, m.y, 1, lam * a * a * a, m.w);
        for (std::size_t i = 0; i < d.x.size(); ++i)
          ASSERT_NEAR(s.spline(m.x[i])[0] / c, ref.spline(d.x[i])[0], 1e-9 * max_abs(d.y))
              << "a " << a << " b " << b << " c " << c << " i " << i;
        splinekit::smoothing_options o;
        o.search = splinekit::gcv_search::log_scan;
        const auto g0 = splinekit::smoothing_spline_gcv<double>(d.x, d.y, 1, d.w, o);
        const auto g1 = splinekit::smoothing_spline_gcv<double>(m.x, m.y, 1, m.w, o);
        EXPECT_NEAR(g1.gcv / (c * c), g0.gcv, 1e-8 * g0.gcv)
            << "a " << a << " b " << b << " c " << c;
        if (g0.dof < 39) {
          EXPECT_NEAR(g1.lambda / (a * a * a), g0.lambda, 1e-4 * g0.lambda)
              << "a " << a << " b " << b << " c " << c;
        }
      }
    }
}

TEST(smoothing_property, scaling_the_weights_scales_lambda) {
  // w -> k w is lambda -> lambda / k: the same spline (1e-12 of max |y|).
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const auto d = random_data(seed, 30);
    vec w2 = d.w;
    for (double& v : w2) v *= 7.5;
    const auto a = splinekit::smoothing_spline<double>(d.x, d.y, 1, 0.2, d.w);
    const auto b = splinekit::smoothing_spline<double>(d.x, d.y, 1, 0.2 * 7.5, w2);
    for (double u = 0; u <= 10; u += 0.05)
      ASSERT_NEAR(a.spline(u)[0], b.spline(u)[0], 1e-12 * max_abs(d.y));
    // a heavier weight pulls the spline towards its datum
    vec w3 = d.w;
    w3[10] *= 100;
    const auto c = splinekit::smoothing_spline<double>(d.x, d.y, 1, 0.2, w3);
    EXPECT_LT(std::abs(c.spline(d.x[10])[0] - d.y[10]), std::abs(a.spline(d.x[10])[0] - d.y[10]));
  }
}

TEST(smoothing_property, curves_share_lambda_and_sum_the_gcv) {
  // A curve in 3-D with given parameters is three function smooths with one lambda; GCV
  // sums the residuals: the curve's GCV at lambda is the sum of the coordinates' GCVs
  // (same trace). 1e-12 relative.
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const auto d1 = random_data(seed, 25), d2 = random_data(seed + 100, 25),
               d3 = random_data(seed + 200, 25);
    vec pts;
    for (std::size_t i = 0; i < 25; ++i) pts.insert(pts.end(), {d1.y[i], d2.y[i], d3.y[i]});
    const auto r = splinekit::smoothing_spline<double>(d1.x, pts, 3, 0.5);
    double gsum = 0;
    for (const auto* d : {&d1, &d2, &d3}) {
      const auto c = splinekit::smoothing_spline<double>(d1.x, d->y, 1, 0.5);
      gsum += c.gcv;
      EXPECT_NEAR(c.dof, r.dof, 1e-12 * r.dof);
    }
    EXPECT_NEAR(r.gcv, gsum, 1e-12 * gsum);
    const std::size_t k = d1.x.size() / 2;
    const auto p = r.spline(d1.x[k]);
    EXPECT_NEAR(p[1], splinekit::smoothing_spline<double>(d1.x, d2.y, 1, 0.5).spline(d1.x[k])[0],
                1e-12 * max_abs(d2.y));
    // by parameterization: the curve's parameters are curve_parameters'
    const auto cc = splinekit::smoothing_curve_gcv<double>(pts, 3);
    const auto u =
        splinekit::curve_parameters<double>(pts, 3, splinekit::parameterization::chord_length);
    const auto same = splinekit::smoothing_spline<double>(u, pts, 3, cc.lambda);
    EXPECT_NEAR(cc.spline(0.4)[2], same.spline(0.4)[2], 1e-14 * max_abs(pts));
    EXPECT_EQ(cc.spline.domain().lo, 0.0);
    EXPECT_EQ(cc.spline.domain().hi, 1.0);
  }
}

TEST(smoothing_property, log_scan_gcv_is_no_worse_than_scipys_search) {
  // The scale-free search scans 61 values of log lambda and refines the best: where SciPy's
  // (0, n) bound holds the minimum both find it; where it cuts it off (x scaled by 1e-3:
  // lambda* ~ 1e-9), log_scan's GCV is lower. 1e-8 relative slack (flat minimum).
  for (unsigned seed = 1; seed <= 12; ++seed)
    for (double xs : {1.0, 1e-3}) {
      const auto d = random_data(seed, 30 + 10 * seed, 0, xs);
      const auto s = splinekit::smoothing_spline_gcv<double>(d.x, d.y, 1, d.w);
      splinekit::smoothing_options o;
      o.search = splinekit::gcv_search::log_scan;
      const auto l = splinekit::smoothing_spline_gcv<double>(d.x, d.y, 1, d.w, o);
      EXPECT_LE(l.gcv, s.gcv * (1 + 1e-8)) << "seed " << seed << " xscale " << xs;
    }
}

}  // namespace
