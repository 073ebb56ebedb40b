// SPDX-License-Identifier: MIT
// splinekit_scaling: how the cost grows. JSON lines:
//  - "eval-n": cubic 3-D B-spline batch (uniform knots), ns per point as the control point
//    count n goes 10..1e6 (M = 1e6, sorted and random parameters);
//  - "eval-m": the W1 curve (n = 1000), ns per point as M goes 1e2..1e7;
//  - "eval-nonuniform-n": natural cubic ppoly on W3-style non-uniform x, random queries;
//  - "build-n": natural_cubic_spline build time as N goes 1e2..1e7 (W3 x and y);
//  - "threads": W1 sorted/random and W3 eval-random/eval-sorted, 1 and 2 threads alternating.
// Median of REPS (default 5) repetitions; no cache sweep (steady state).
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "workloads.hpp"

using namespace splinekit_bench;

namespace {
int reps() {
  const char* e = std::getenv("REPS");
  return e ? std::max(1, std::atoi(e)) : 5;
}
template <class F>
double median_seconds(F&& f) {
  std::vector<double> t;
  f();  // warm-up
  for (int r = 0; r < reps(); ++r) {
    const auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
void line(const char* what, const char* variant, std::size_t n, std::size_t m, const char* unit,
          double v, unsigned threads = 1) {
  std::printf(
      "{\"workload\":\"scaling\",\"system\":\"splinekit\",\"what\":\"%s\",\"variant\":\"%s\","
      "\"n\":%zu,\"m\":%zu,\"threads\":%u,\"%s\":%.6g%s}\n",
      what, variant, n, m, threads, unit, v, machine_fields().c_str());
  std::fflush(stdout);
}
splinekit::bspline<double> curve(std::size_t n) {
  return splinekit::bspline<double>(splinekit::knot_vector<double>::clamped(n, 3),
                                    stream_pm1(1, 3 * n), 3);
}
std::vector<double> w3x(std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t k = 0; k + 1 < n; ++k) x[k + 1] = x[k] + (0.5 + unit(3, k));
  return x;
}
}  // namespace

int main() {
  const std::size_t m = 1000000;
  std::vector<double> out(3 * 10000000);
  for (std::size_t n : {10, 100, 1000, 10000, 100000, 1000000}) {
    const splinekit::batch_evaluator<double> ev(curve(n));
    const auto s = equally_spaced(1.0, m);
    const auto r = stream_unit(2, m);
    line("eval-n", "sorted", n, m, "ns_per_point", median_seconds([&] { ev(s, out); }) * 1e9 / m);
    line("eval-n", "random", n, m, "ns_per_point", median_seconds([&] { ev(r, out); }) * 1e9 / m);
  }
  {
    const splinekit::batch_evaluator<double> ev(w1_curve());
    for (std::size_t mm : {100, 1000, 10000, 100000, 1000000, 10000000}) {
      const auto s = equally_spaced(1.0, mm);
      const auto r = stream_unit(2, mm);
      line("eval-m", "sorted", 1000, mm, "ns_per_point",
           median_seconds([&] { ev(s, std::span<double>(out).first(3 * mm)); }) * 1e9 / double(mm));
      line("eval-m", "random", 1000, mm, "ns_per_point",
           median_seconds([&] { ev(r, std::span<double>(out).first(3 * mm)); }) * 1e9 / double(mm));
    }
  }
  for (std::size_t n : {100, 1000, 10000, 100000, 1000000, 10000000}) {
    const auto x = w3x(n);
    const auto y = stream_unit(4, n);
    std::unique_ptr<splinekit::ppoly<double>> p;
    const double t = median_seconds([&] {
      p.reset();
      p = std::make_unique<splinekit::ppoly<double>>(splinekit::natural_cubic_spline(x, y));
    });
    line("build-n", "natural-cubic-nonuniform", n, n, "build_ms", t * 1e3);
    const splinekit::batch_evaluator<double> ev(*p);
    auto q = stream_unit(5, m);
    for (double& v : q) v *= x.back();
    line("eval-nonuniform-n", "random", n, m, "ns_per_point",
         median_seconds([&] { ev(q, std::span<double>(out).first(m)); }) * 1e9 / m);
  }
  {
    // 1 and 2 threads alternate repetition by repetition, so that load from other work on
    // the machine hits both alike.
    const splinekit::batch_evaluator<double> ev(w1_curve());
    const auto p = splinekit::natural_cubic_spline(w3(false).x, w3(false).y);
    const splinekit::batch_evaluator<double> e3(p);
    auto both = [&](const char* variant, std::size_t n, std::size_t mm, auto&& run) {
      std::vector<double> t[2];
      run(1u);
      run(2u);  // warm-up
      for (int r = 0; r < reps(); ++r)
        for (unsigned th : {1u, 2u}) {
          const auto a = std::chrono::steady_clock::now();
          run(th);
          t[th - 1].push_back(
              std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
        }
      for (unsigned th : {1u, 2u}) {
        auto& v = t[th - 1];
        std::sort(v.begin(), v.end());
        line("threads", variant, n, mm, "ns_per_point", v[v.size() / 2] * 1e9 / double(mm), th);
      }
    };
    both("W1-sorted", 1000, m, [&](unsigned th) { ev(w1().sorted, out, {.threads = th}); });
    both("W1-random", 1000, m, [&](unsigned th) { ev(w1().random, out, {.threads = th}); });
    both("W3-eval-random", w3_n, w3_m_random, [&](unsigned th) {
      e3(w3(false).random, std::span<double>(out).first(w3_m_random), {.threads = th});
    });
    both("W3-eval-sorted", w3_n, w3_m_sorted, [&](unsigned th) {
      e3(w3(false).sorted, std::span<double>(out).first(w3_m_sorted), {.threads = th});
    });
  }
  return 0;
}
