// SPDX-License-Identifier: MIT
// construct_cpu CASE [REPS]: the median and best CPU time (CLOCK_PROCESS_CPUTIME_ID) of REPS
// constructions (after one warm-up) of
//   pchip   PCHIP through 10^6 points            (issue 13's PchipInterpolator case)
//   cubic   not-a-knot cubic spline, 10^6 points (issue 13's CubicSpline case)
//   kP      make_interp_spline-style interpolation of degree P, 10^5 points (k5: issue 13)
//   w5a/b/c W5 at 10^5 3-D points: chord + not-a-knot, chord + averaging knots (clamped),
//           uniform + natural ends (shared/bench/WORKLOADS.md; not its generator, the same
//           code paths)
// with malloc kept from returning memory to the system (as the workloads harness does), so
// that repetitions measure the construction, not the kernel's zeroing of fresh pages.
// The measurement behind docs/benchmarks.md, "Dispatched construction": build it twice,
// the default way and with -march=native (or against another checkout's include/), and
// alternate the binaries; SPLINEKIT_ISA=baseline|v3|v4 forces a level of the default build.
//   g++ -std=c++20 -O3 -DNDEBUG -Iinclude bench/construct_cpu.cpp -o construct_default
//   g++ -std=c++20 -O3 -DNDEBUG -march=native -Iinclude bench/construct_cpu.cpp -o construct_native
//   for i in 1 2 3; do for b in default native; do ./construct_$b w5a 15; done; done
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <span>
#include <splinekit/splinekit.hpp>
#include <vector>

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: construct_cpu pchip|cubic|kP|w5a|w5b|w5c [reps]\n");
    return 2;
  }
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  const std::string what = argv[1];
  const int reps = argc > 2 ? std::atoi(argv[2]) : 9;
  std::mt19937_64 g(12345);
  std::uniform_real_distribution<double> step(0.5, 1.5), noise(-0.01, 0.01), unit(-1.0, 1.0);
  const std::size_t n = what == "pchip" || what == "cubic" ? 1000000 : 100000;
  std::vector<double> x(n), y(n), p3(3 * 100000);
  double c = 0;
  for (std::size_t i = 0; i < n; ++i) {
    c += step(g);
    x[i] = c;
    y[i] = std::sin(c * 0.01) + noise(g);
  }
  for (auto& v : p3) v = unit(g);
  using namespace splinekit;
  const std::span<const double> xs(x), ys(y);
  double sink = 0;
  const auto run = [&] {
    if (what == "pchip") {
      sink += pchip(xs, ys).coefficients()[7];
    } else if (what == "cubic") {
      const auto e = cubic_end<double>::not_a_knot();
      sink += cubic_spline(xs, ys, 1, e, e).coefficients()[7];
    } else if (what[0] == 'k') {
      interpolation_options<double> o;
      o.degree = std::atoi(what.c_str() + 1);
      o.placement = knot_placement::scipy;
      sink += interpolate(xs, ys, 1, o).control_points()[7];
    } else {
      interpolation_options<double> o;
      auto kind = parameterization::chord_length;
      o.placement = what == "w5b" ? knot_placement::averaging : knot_placement::scipy;
      if (what == "w5c") {
        kind = parameterization::uniform;
        o.start = {{2, {0.0, 0.0, 0.0}}};
        o.end = {{2, {0.0, 0.0, 0.0}}};
      }
      sink += interpolate_curve(std::span<const double>(p3), 3, kind, o).control_points()[7];
    }
  };
  run();
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const double t0 = cpu_seconds();
    run();
    t.push_back(cpu_seconds() - t0);
  }
  std::sort(t.begin(), t.end());
  std::printf("%s isa %s median %.3f ms best %.3f ms (checksum %.17g)\n", what.c_str(),
              isa_name(active_isa()).data(), t[t.size() / 2] * 1e3, t[0] * 1e3, sink);
}
