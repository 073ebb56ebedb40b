// SPDX-License-Identifier: MIT
// Surface evaluation against OpenCASCADE (issue 16): a bicubic 100 x 100 net (3-D, uniform
// clamped knots on [0, 1], fixed seed) at 10^6 random (u, v) pairs and on a 1000 x 1000
// grid, splinekit's eval_batch / eval_grid against Geom_BSplineSurface::D0 in a loop (OCCT
// has no batch call), repetitions interleaved; the best thread CPU time of each is reported
// (two threads: wall time), with the largest difference between the two libraries' points. --dump
// FILE writes the surface (knots and the three coordinate nets) for bench/surface_scipy.py, the
// SciPy side.
//   splinekit_surface_compare [--reps N] [--dump FILE]
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <random>
#include <splinekit/splinekit.hpp>
#include <string>
#include <vector>

namespace sk = splinekit;
using clk = std::chrono::steady_clock;

namespace {

double seconds(clk::time_point a) { return std::chrono::duration<double>(clk::now() - a).count(); }

// CPU time of the calling thread: under a loaded machine (other processes on the cores) it
// counts only this program's work; the single-threaded cases are timed by it.
double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 5;
  std::string dump;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--reps")) reps = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--dump")) dump = argv[i + 1];
  }
  const int p = 3;
  const std::size_t n = 100, m = 1000000, g = 1000;
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> X(-1, 1), T(0, 1);
  std::vector<double> cp(n * n * 3);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      double* q = cp.data() + (i * n + j) * 3;
      q[0] = static_cast<double>(i) + 0.3 * X(rng);
      q[1] = static_cast<double>(j) + 0.3 * X(rng);
      q[2] = X(rng);
    }
  const auto K = sk::knot_vector<double>::clamped(n, p);
  const sk::bspline_surface<double> s(K, K, cp, 3);

  TColgp_Array2OfPnt poles(1, static_cast<int>(n), 1, static_cast<int>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const double* q = cp.data() + (i * n + j) * 3;
      poles.SetValue(static_cast<int>(i) + 1, static_cast<int>(j) + 1, gp_Pnt(q[0], q[1], q[2]));
    }
  const int nk = static_cast<int>(n) - p + 1;  // distinct knots
  TColStd_Array1OfReal kv(1, nk);
  TColStd_Array1OfInteger mult(1, nk);
  for (int i = 0; i < nk; ++i) {
    kv.SetValue(i + 1, K[static_cast<std::size_t>(p + i)]);
    mult.SetValue(i + 1, i == 0 || i == nk - 1 ? p + 1 : 1);
  }
  Handle(Geom_BSplineSurface) o = new Geom_BSplineSurface(poles, kv, kv, mult, mult, p, p);

  std::vector<double> uv(2 * m);
  for (auto& x : uv) x = T(rng);
  std::vector<double> grid(g);
  for (std::size_t i = 0; i < g; ++i) grid[i] = static_cast<double>(i) / static_cast<double>(g - 1);

  std::vector<double> a(m * 3), a1(m * 3), b(m * 3), ga(g * g * 3), gb(g * g * 3);
  double best[6];
  std::fill(best, best + 6, 1e300);
  for (int r = 0; r < reps; ++r) {
    double c0 = cpu_now();
    sk::eval_batch(s, uv, a);
    best[0] = std::min(best[0], cpu_now() - c0);
    c0 = cpu_now();
    for (std::size_t i = 0; i < m; ++i) {
      gp_Pnt P;
      o->D0(uv[2 * i], uv[2 * i + 1], P);
      b[3 * i] = P.X();
      b[3 * i + 1] = P.Y();
      b[3 * i + 2] = P.Z();
    }
    best[1] = std::min(best[1], cpu_now() - c0);
    c0 = cpu_now();
    for (std::size_t i = 0; i < m; ++i)
      s.eval(uv[2 * i], uv[2 * i + 1], std::span<double>(a1.data() + 3 * i, 3));
    best[2] = std::min(best[2], cpu_now() - c0);
    c0 = cpu_now();
    sk::eval_grid(s, grid, grid, ga);
    best[3] = std::min(best[3], cpu_now() - c0);
    c0 = cpu_now();
    for (std::size_t i = 0; i < g; ++i)
      for (std::size_t j = 0; j < g; ++j) {
        gp_Pnt P;
        o->D0(grid[i], grid[j], P);
        double* q = gb.data() + (i * g + j) * 3;
        q[0] = P.X();
        q[1] = P.Y();
        q[2] = P.Z();
      }
    best[4] = std::min(best[4], cpu_now() - c0);
    const auto t0 = clk::now();  // two threads: wall time
    sk::eval_grid(s, grid, grid, ga, 0, 0, {sk::boundary::error, 2});
    best[5] = std::min(best[5], seconds(t0));
  }
  double da = 0, dg = 0, dp = 0;  // eval_batch and the point loop against OCCT
  for (std::size_t i = 0; i < a.size(); ++i) da = std::max(da, std::abs(a[i] - b[i]));
  for (std::size_t i = 0; i < a.size(); ++i) dp = std::max(dp, std::abs(a1[i] - b[i]));
  for (std::size_t i = 0; i < ga.size(); ++i) dg = std::max(dg, std::abs(ga[i] - gb[i]));
  std::printf(
      "{\"case\": \"scattered 1e6\", \"splinekit_eval_batch_s\": %.4f, "
      "\"splinekit_point_loop_s\": %.4f, \"occt_D0_s\": %.4f, \"ratio\": %.2f, "
      "\"max_diff\": %.3g, \"max_diff_point_loop\": %.3g, \"isa\": \"%s\"}\n",
      best[0], best[2], best[1], best[1] / best[0], da, dp, sk::isa_name(sk::active_isa()).data());
  std::printf(
      "{\"case\": \"grid 1000x1000\", \"splinekit_eval_grid_s\": %.4f, "
      "\"splinekit_eval_grid_2_threads_s\": %.4f, \"occt_D0_s\": %.4f, \"ratio\": %.2f, "
      "\"max_diff\": %.3g}\n",
      best[3], best[5], best[4], best[4] / best[3], dg);
  if (!dump.empty()) {
    FILE* f = std::fopen(dump.c_str(), "w");
    if (!f) return 1;
    std::fprintf(f, "{\"degree\": %d, \"knots\": [", p);
    for (std::size_t i = 0; i < K.size(); ++i) std::fprintf(f, "%s%.17g", i ? ", " : "", K[i]);
    std::fprintf(f, "], \"n\": %zu, \"control_points\": [", n);
    for (std::size_t i = 0; i < cp.size(); ++i) std::fprintf(f, "%s%.17g", i ? ", " : "", cp[i]);
    std::fprintf(f, "], \"check\": [%.17g, %.17g, %.17g, %.17g, %.17g]}\n", uv[0], uv[1], a[0],
                 a[1], a[2]);
    std::fclose(f);
  }
  return 0;
}
