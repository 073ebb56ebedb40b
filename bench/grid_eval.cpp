// SPDX-License-Identifier: MIT
// Gridded bicubic evaluation (grid_spline.hpp) for bench/grid_scipy.py: a 100 x 100 grid of
// values z = sin(3x) cos(2y) + x y on x, y in [0, 1] interpolated (not-a-knot in both axes),
// then evaluated at the scattered points of a raw float64 file (x0 y0 x1 y1 ...) and on an
// n x n grid. Prints one JSON line per repetition with the CPU seconds of each part and
// checksums (sums of the values), which the script compares with SciPy's.
//
//   splinekit_grid_eval POINTS.f64 GRID_N REPS

#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <splinekit/grid_spline.hpp>
#include <string>
#include <vector>

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: splinekit_grid_eval POINTS.f64 GRID_N REPS\n");
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary | std::ios::ate);
  const auto bytes = static_cast<std::size_t>(in.tellg());
  std::vector<double> pts(bytes / sizeof(double));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(pts.data()), static_cast<std::streamsize>(bytes));
  const auto n = static_cast<std::size_t>(std::stoul(argv[2]));
  const int reps = std::stoi(argv[3]);
  const std::size_t m = 100;
  std::vector<double> x(m), y(m), z;
  for (std::size_t i = 0; i < m; ++i) x[i] = y[i] = static_cast<double>(i) / (m - 1);
  for (double a : x)
    for (double b : y) z.push_back(std::sin(3 * a) * std::cos(2 * b) + a * b);
  const double t0 = cpu_seconds();
  const auto s = splinekit::interpolate_grid<double>(x, y, z);
  const double build = cpu_seconds() - t0;
  std::vector<double> g(n);
  for (std::size_t i = 0; i < n; ++i) g[i] = static_cast<double>(i) / static_cast<double>(n - 1);
  std::vector<double> out(pts.size() / 2);
  for (int r = 0; r < reps; ++r) {
    const double a = cpu_seconds();
    s.eval(pts, out);
    const double b = cpu_seconds();
    const auto grid = s.grid({g, g});
    const double c = cpu_seconds();
    double sp = 0, sg = 0;
    for (double v : out) sp += v;
    for (double v : grid) sg += v;
    std::printf(
        "{\"build\": %.6e, \"points\": %.6e, \"grid\": %.6e, \"sum_points\": %.17g, "
        "\"sum_grid\": %.17g}\n",
        build, b - a, c - b, sp, sg);
  }
  return 0;
}
