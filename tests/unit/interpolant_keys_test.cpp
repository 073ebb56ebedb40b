// SPDX-License-Identifier: MIT
// Issue 19, "interpolants end off their last point by rounding": every interpolating form
// returns its data exactly at its keys, the last one included, through every evaluation path
// (s(u), s.eval(u, out), the span evaluation s(us, out), eval_batch and batch_evaluator).
// The comparisons are ==, no tolerance: the data are the promise. Random data sets with fixed
// seeds, far from the origin (offsets 1e6) and badly scaled (1e-8 .. 1e8).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <span>
#include <splinekit/splinekit.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

using splinekit::batch_evaluator;
using splinekit::cubic_end;

struct data_set {
  std::vector<double> x, y;  // x: n keys; y: n points of dim values
  std::size_t dim = 1;
  std::string name;
};

// n keys on [x0, x0 + scale * ~n] with random gaps, values y0 + yscale * U(-1, 1).
data_set make_data(std::mt19937_64& g, std::size_t n, std::size_t dim, double x0, double xs,
                   double y0, double ys) {
  std::uniform_real_distribution<double> gap(0.05, 1.0), val(-1.0, 1.0);
  data_set d;
  d.dim = dim;
  double t = 0;
  for (std::size_t i = 0; i < n; ++i) {
    d.x.push_back(x0 + xs * t);
    t += gap(g);
  }
  for (std::size_t i = 0; i < n * dim; ++i) d.y.push_back(y0 + ys * val(g));
  std::ostringstream os;
  os.precision(17);
  os << "n = " << n << ", dim = " << dim << ", x0 = " << x0 << ", x scale " << xs << ", y0 = " << y0
     << ", y scale " << ys;
  d.name = os.str();
  return d;
}

// The data sets of one seed: offsets 0 and 1e6 in x and y, scales 1e-8, 1, 1e8 in each; a
// few keys or many (the long inputs take the cubic spline's lane path).
std::vector<data_set> data_sets(unsigned seed, std::size_t dim, std::size_t min_n = 2) {
  std::mt19937_64 g(seed);
  std::vector<data_set> out;
  const double offsets[] = {0.0, 1e6}, scales[] = {1e-8, 1.0, 1e8};
  std::uniform_int_distribution<std::size_t> small(min_n, 12);
  for (double x0 : offsets)
    for (double xs : scales)
      for (double y0 : offsets)
        for (double ys : scales) {
          out.push_back(make_data(g, small(g), dim, x0, xs, y0 * ys, ys));
        }
  out.push_back(make_data(g, 700, dim, 1e6, 1.0, 0.0, 1.0));  // the lanes (cubic_lanes_apply)
  return out;
}

// Checks that s returns y[i * dim + c] at keys[i] for every i in `which`, through every
// evaluation path the form has. Returns a description of the first mismatch ("" if none).
// (No coefficients of a last segment could promise this: Horner's last step there is
// y_{n-1} + t, which for about a fifth of random data rounds to y_n for no double t or
// product; detail/ppoly.hpp. So this test failed before the end expansions.)
template <class S>
std::string mismatch(const S& s, const std::vector<double>& keys, const std::vector<double>& y,
                     std::size_t dim, const std::vector<std::size_t>& which) {
  std::vector<double> u;
  for (std::size_t i : which) u.push_back(keys[i]);
  std::vector<double> want;
  for (std::size_t i : which)
    for (std::size_t c = 0; c < dim; ++c) want.push_back(y[i * dim + c]);
  std::vector<double> got(u.size() * dim);
  auto compare = [&](const char* path) -> std::string {
    for (std::size_t q = 0; q < want.size(); ++q)
      if (!(got[q] == want[q])) {
        std::ostringstream os;
        os.precision(17);
        os << path << ": key " << which[q / dim] << " (u = " << u[q / dim] << "), coordinate "
           << q % dim << ": " << got[q] << " instead of " << want[q];
        return os.str();
      }
    return "";
  };
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto v = s(u[i]);
    std::copy(v.begin(), v.end(), got.begin() + static_cast<std::ptrdiff_t>(i * dim));
  }
  if (auto m = compare("s(u)"); !m.empty()) return m;
  std::fill(got.begin(), got.end(), -1.0);
  for (std::size_t i = 0; i < u.size(); ++i)
    s.eval(u[i], std::span<double>(got).subspan(i * dim, dim));
  if (auto m = compare("s.eval(u, out)"); !m.empty()) return m;
  std::fill(got.begin(), got.end(), -1.0);
  s(std::span<const double>(u), std::span<double>(got));
  if (auto m = compare("s(us, out)"); !m.empty()) return m;
  std::fill(got.begin(), got.end(), -1.0);
  splinekit::eval_batch(s, std::span<const double>(u), std::span<double>(got));
  if (auto m = compare("eval_batch"); !m.empty()) return m;
  if constexpr (requires { batch_evaluator<double>(s); }) {
    std::fill(got.begin(), got.end(), -1.0);
    const batch_evaluator<double> ev(s);
    ev(std::span<const double>(u), std::span<double>(got));
    if (auto m = compare("batch_evaluator"); !m.empty()) return m;
    // sorted blocks walk the segments (another kernel): many parameters, the keys among them
    std::vector<double> dense;
    const double lo = keys.front(), hi = keys.back();
    for (int j = 0; j < 40; ++j) dense.push_back(lo + (hi - lo) * (j / 40.0));
    dense.insert(dense.end(), u.begin(), u.end());
    std::sort(dense.begin(), dense.end());
    std::vector<double> all(dense.size() * dim);
    ev(std::span<const double>(dense), std::span<double>(all));
    for (std::size_t i = 0; i < u.size(); ++i) {
      const auto at = static_cast<std::size_t>(std::lower_bound(dense.begin(), dense.end(), u[i]) -
                                               dense.begin());
      for (std::size_t c = 0; c < dim; ++c) got[i * dim + c] = all[at * dim + c];
    }
    if (auto m = compare("batch_evaluator (sorted walk)"); !m.empty()) return m;
  }
  return "";
}

std::vector<std::size_t> all_keys(std::size_t n) {
  std::vector<std::size_t> w(n);
  for (std::size_t i = 0; i < n; ++i) w[i] = i;
  return w;
}

// Runs `check` on the data sets of seeds 1..seeds and reports every data set that fails.
template <class Check>
void over_data(std::size_t dim, unsigned seeds, Check check, std::size_t min_n = 2) {
  std::size_t cases = 0;
  for (unsigned seed = 1; seed <= seeds; ++seed)
    for (auto& d : data_sets(seed, dim, min_n)) {
      ++cases;
      const std::string m = check(d);
      EXPECT_EQ(m, "") << d.name << " (seed " << seed << ")";
    }
  EXPECT_GT(cases, 100u);
}

TEST(InterpolantKeys, CubicSplineEveryEndCondition) {
  using E = cubic_end<double>;
  for (std::size_t cols : {1u, 3u})
    over_data(cols, 6, [&](const data_set& d) -> std::string {
      // end derivatives of the data's own scale (dy / dx, dy / dx^2): values of another
      // scale make the cubic's terms cancel, and the spline's own rounding is their size
      const auto [lo, hi] = std::minmax_element(d.y.begin(), d.y.end());
      const double dx = d.x.back() - d.x.front(), slope = (*hi - *lo) / dx;
      const std::vector<std::pair<E, E>> ends{
          {E::natural(), E::natural()},
          {E::not_a_knot(), E::not_a_knot()},
          {E::first_derivative(std::vector<double>(cols, 0.5 * slope)),
           E::second_derivative(std::vector<double>(cols, 2 * slope / dx))}};
      for (const auto& [l, r] : ends) {
        const auto s = splinekit::cubic_spline(d.x, d.y, cols, l, r);
        if (auto m = mismatch(s, d.x, d.y, cols, all_keys(d.x.size())); !m.empty()) return m;
      }
      return "";
    });
}

TEST(InterpolantKeys, PeriodicCubicSpline) {
  // the case: the periodic spline gave 0.99999999999999956 at y_n = y_0 = 1
  for (std::size_t cols : {1u, 2u})
    over_data(cols, 6, [&](const data_set& d) -> std::string {
      std::vector<double> y = d.y;
      for (std::size_t c = 0; c < cols; ++c) y[(d.x.size() - 1) * cols + c] = y[c];
      const auto s = splinekit::cubic_spline(d.x, y, cols, cubic_end<double>::periodic(),
                                             cubic_end<double>::periodic());
      return mismatch(s, d.x, y, cols, all_keys(d.x.size()));
    });
}

TEST(InterpolantKeys, MonotoneInterpolants) {
  for (std::size_t cols : {1u, 2u})
    over_data(cols, 6, [&](const data_set& d) -> std::string {
      const auto w = all_keys(d.x.size());
      if (auto m = mismatch(splinekit::pchip(d.x, d.y, cols), d.x, d.y, cols, w); !m.empty())
        return "pchip " + m;
      if (auto m = mismatch(splinekit::akima(d.x, d.y, cols), d.x, d.y, cols, w); !m.empty())
        return "akima " + m;
      if (auto m = mismatch(splinekit::makima(d.x, d.y, cols), d.x, d.y, cols, w); !m.empty())
        return "makima " + m;
      return "";
    });
}

TEST(InterpolantKeys, HermiteFamily) {
  for (std::size_t dim : {1u, 2u, 3u})
    over_data(
        dim, 4,
        [&](const data_set& d) -> std::string {
          const std::size_t n = d.x.size();
          const auto w = all_keys(n);
          std::mt19937_64 g(n * 7 + dim);
          std::uniform_real_distribution<double> v(-1, 1);
          std::vector<double> m(d.y.size());
          for (auto& t : m) t = v(g) * (d.y.back() - d.y.front() + 1) / (d.x.back() - d.x.front());
          const splinekit::hermite_spline<double> h(d.y, m, dim, {d.x});
          if (auto e = mismatch(h, d.x, d.y, dim, w); !e.empty()) return "hermite " + e;
          if (auto e =
                  mismatch(splinekit::cardinal(d.y, dim, 0.3, {.keys = d.x}), d.x, d.y, dim, w);
              !e.empty())
            return "cardinal " + e;
          const std::vector<double> t{0.2}, c{-0.5}, b{0.3};
          const auto kb = splinekit::kochanek_bartels(d.y, dim, std::span<const double>(t),
                                                      std::span<const double>(c),
                                                      std::span<const double>(b), {.keys = d.x});
          if (auto e = mismatch(kb, d.x, d.y, dim, w); !e.empty()) return "kochanek_bartels " + e;
          for (double alpha : {0.0, 0.5, 1.0}) {
            const auto cr = splinekit::catmull_rom(d.y, dim, {.alpha = alpha});
            const std::vector<double> keys(cr.breakpoints().begin(), cr.breakpoints().end());
            if (auto e = mismatch(cr, keys, d.y, dim, w); !e.empty()) return "catmull_rom " + e;
            // closed: the last key returns to P_0
            const auto cl = splinekit::catmull_rom(d.y, dim, {.alpha = alpha, .closed = true});
            std::vector<double> yc = d.y;
            yc.insert(yc.end(), d.y.begin(), d.y.begin() + static_cast<std::ptrdiff_t>(dim));
            const std::vector<double> kc(cl.breakpoints().begin(), cl.breakpoints().end());
            if (auto e = mismatch(cl, kc, yc, dim, all_keys(n + 1)); !e.empty())
              return "closed catmull_rom " + e;
          }
          return "";
        },
        3);  // closed curves need 3 distinct points
}

TEST(InterpolantKeys, CatmullRomDocsExample) {
  // docs/catmull_rom.md promises {2, 0} at the last key; it gave {2, 3.3e-16}
  const std::vector<double> p{0, 0, 1, 1, 2, 0};
  const auto s = splinekit::catmull_rom(p, 2, {.alpha = 0.5});
  const std::vector<double> keys(s.breakpoints().begin(), s.breakpoints().end());
  EXPECT_EQ(mismatch(s, keys, p, 2, all_keys(3)), "");
}

TEST(InterpolantKeys, CubicSplineCurve) {
  for (std::size_t dim : {2u, 3u})
    over_data(dim, 4, [&](const data_set& d) -> std::string {
      for (auto kind :
           {splinekit::parameterization::uniform, splinekit::parameterization::centripetal,
            splinekit::parameterization::chord_length}) {
        const auto s = splinekit::cubic_spline_curve(d.y, dim, kind);
        const std::vector<double> keys(s.breakpoints().begin(), s.breakpoints().end());
        if (auto m = mismatch(s, keys, d.y, dim, all_keys(d.x.size())); !m.empty()) return m;
      }
      return "";
    });
}

// A B-spline interpolant's control points come from a linear solve, so between its ends its
// value at a data site is sum_j B_j(x_i) P_j, exact only to rounding (the sites are not
// knots in general). Its ends are P_0 and P_n of a clamped knot vector: those are exact.
TEST(InterpolantKeys, BsplineInterpolateEnds) {
  for (std::size_t dim : {1u, 2u})
    over_data(
        dim, 4,
        [&](const data_set& d) -> std::string {
          const std::size_t n = d.x.size();
          const std::vector<std::size_t> ends{0, n - 1};
          for (int p = 1; p <= 5 && static_cast<std::size_t>(p) < n; ++p) {
            for (auto place :
                 {splinekit::knot_placement::averaging, splinekit::knot_placement::scipy}) {
              if (place == splinekit::knot_placement::scipy && p % 2 == 0 && p != 2) continue;
              const auto s = splinekit::interpolate(d.x, std::span<const double>(d.y), dim,
                                                    {.degree = p, .placement = place});
              if (auto m = mismatch(s, d.x, d.y, dim, ends); !m.empty())
                return "degree " + std::to_string(p) + " " + m;
            }
            const auto c = splinekit::interpolate_curve(
                d.y, dim, splinekit::parameterization::centripetal, {.degree = p});
            const auto u = splinekit::curve_parameters(std::span<const double>(d.y), dim,
                                                       splinekit::parameterization::centripetal);
            if (auto m = mismatch(c, u, d.y, dim, ends); !m.empty())
              return "curve of degree " + std::to_string(p) + " " + m;
          }
          return "";
        },
        3);
}

// uniform_cubic_spline evaluates (c_{k-1} + 4 c_k + c_{k+1}) / 6 at a grid point, y_k only to
// rounding (71% of the keys were off by an ulp or so); it now returns the sample itself at
// every grid point x0 + k h (breakpoints(): the last one the domain's end) through every path,
// at every ISA level the CPU has (each level's kernel selects the sample alike), and its
// to_ppoly holds the samples as constant terms and its last one as the end expansion. Grids of
// every spacing and offset, every end condition, short (scalar paths) and long (the 4- and
// 8-wide kernels, sorted windows, one-span groups and gathers), 1 and 3 columns.
TEST(InterpolantKeys, UniformCubicSpline) {
  using E = cubic_end<double>;
  std::vector<splinekit::isa> levels;
  for (auto l : {splinekit::isa::baseline, splinekit::isa::v3, splinekit::isa::v4})
    if (splinekit::isa_supported(l)) levels.push_back(l);
  const splinekit::isa before = splinekit::active_isa();
  std::mt19937_64 g(19);
  std::uniform_real_distribution<double> val(-1.0, 1.0);
  std::size_t cases = 0;
  for (double x0 : {0.0, 1e6, -3.7e3, 1e12})
    for (double h : {1e-8, 1e-3, 0.1, 1.0, 7.3, 1e8})
      for (std::size_t n : {3u, 7u, 40u, 2000u})
        for (std::size_t cols : {1u, 3u})
          for (int end = 0; end < 4; ++end) {
            std::vector<double> y(n * cols);
            const double ys = end % 2 ? 1e8 : 1e-8, y0 = x0 == 0 ? 0.0 : 1e6 * ys;
            for (auto& v : y) v = y0 + ys * val(g);
            E l = E::natural(), r = E::natural();
            if (end == 1) l = r = E::not_a_knot();
            if (end == 2) {
              l = E::first_derivative(std::vector<double>(cols, ys / h));
              r = E::second_derivative(std::vector<double>(cols, -ys / (h * h)));
            }
            if (end == 3) {
              l = r = E::periodic();
              for (std::size_t c = 0; c < cols; ++c) y[(n - 1) * cols + c] = y[c];
            }
            if (end == 1 && n < 4) continue;
            if (h < 1e-15 * std::fabs(x0)) continue;  // h below a few ulps of x0: no grid
            const splinekit::uniform_cubic_spline<double> s(x0, h, y, cols, l, r);
            const auto keys = s.breakpoints();
            for (auto level : levels) {
              splinekit::set_isa(level);
              ++cases;
              const std::string what =
                  "x0 = " + std::to_string(x0) + ", h = " + std::to_string(h) +
                  ", n = " + std::to_string(n) + ", cols = " + std::to_string(cols) + ", ends " +
                  std::to_string(end) + ", level " + std::to_string(static_cast<int>(level));
              EXPECT_EQ(mismatch(s, keys, y, cols, all_keys(n)), "") << what;
              EXPECT_EQ(mismatch(to_ppoly(s), keys, y, cols, all_keys(n)), "")
                  << "to_ppoly: " << what;
              // the keys among many sorted parameters (the sorted windows and one-span groups)
              std::vector<double> dense;
              for (std::size_t k = 0; k + 1 < n; ++k)
                for (int j = 0; j < 5; ++j)
                  dense.push_back(keys[k] + (keys[k + 1] - keys[k]) * j / 5);
              dense.push_back(keys.back());
              std::vector<double> out(dense.size() * cols);
              s(std::span<const double>(dense), std::span<double>(out));
              for (std::size_t k = 0; k < n; ++k)
                for (std::size_t c = 0; c < cols; ++c) {
                  const std::size_t at = k + 1 < n ? 5 * k : dense.size() - 1;
                  ASSERT_EQ(out[at * cols + c], y[k * cols + c])
                      << "sorted, key " << k << " column " << c << ": " << what;
                }
            }
          }
  splinekit::set_isa(before);
  EXPECT_GT(cases, 300u);
}

// From abscissas: the grid points are x0 + k h with h = (x_{n-1} - x_0) / (n - 1) and the
// domain's end x_{n-1} exactly; at abscissas equal to them the samples come back exactly (the
// W3u grid of the benchmarks: x_k = k * step, every one on the grid).
TEST(InterpolantKeys, UniformCubicSplineFromAbscissas) {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> val(-1.0, 1.0);
  for (double step : {1e-3, 0.1, 3.0}) {
    const std::size_t n = 5000;
    std::vector<double> x(n), y(n);
    for (std::size_t k = 0; k < n; ++k) x[k] = static_cast<double>(k) * step, y[k] = val(g);
    const splinekit::uniform_cubic_spline<double> s(x, y);
    const auto keys = s.breakpoints();
    std::vector<std::size_t> on;
    for (std::size_t k = 0; k < n; ++k)
      if (keys[k] == x[k]) on.push_back(k);
    EXPECT_GT(on.size(), n / 2);
    EXPECT_EQ(on.back(), n - 1);
    EXPECT_EQ(mismatch(s, x, y, 1, on), "") << "step " << step;
  }
}

}  // namespace
