// SPDX-License-Identifier: MIT
#pragma once
// The benchmark workloads W1-W5 of ../shared/bench/WORKLOADS.md (same generator, same
// inputs bit for bit, same checksums, same JSON lines), a round-robin runner, and the
// splinekit cases. Included by bench/splinekit_workloads.cpp, bench/peers_compare.cpp and
// apps/cli/cmd_bench.cpp (`splinekit bench`). Header-only; standard library + splinekit.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <map>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <memory>
#include <span>
#include <splinekit/batch.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/knots.hpp>
#include <string>
#include <vector>
#if __has_include(<splinekit/cubic_spline.hpp>)
#include <splinekit/cubic_spline.hpp>
#define SPLINEKIT_BENCH_HAVE_CUBIC 1
#endif
#if __has_include(<splinekit/uniform_cubic_spline.hpp>)
#include <splinekit/uniform_cubic_spline.hpp>
#define SPLINEKIT_BENCH_HAVE_UNIFORM_CUBIC 1
#endif
#if __has_include(<splinekit/catmull_rom.hpp>)
#include <splinekit/catmull_rom.hpp>
#define SPLINEKIT_BENCH_HAVE_CATMULL_ROM 1
#endif
#if __has_include(<splinekit/interpolate.hpp>)
#include <splinekit/interpolate.hpp>
#define SPLINEKIT_BENCH_HAVE_INTERPOLATE 1
#endif

namespace splinekit_bench {

// ---------------------------------------------------------------- generator (WORKLOADS §1)
inline constexpr std::uint64_t golden = 0x9E3779B97F4A7C15ULL;
[[nodiscard]] inline std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
/// Output i of the splitmix64 stream with state `seed` (counter form).
[[nodiscard]] inline double unit(std::uint64_t seed, std::uint64_t i) {
  return static_cast<double>(mix(seed + (i + 1) * golden) >> 11) * 0x1.0p-53;
}
[[nodiscard]] inline std::vector<double> stream_unit(std::uint64_t seed, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = unit(seed, i);
  return v;
}
[[nodiscard]] inline std::vector<double> stream_pm1(std::uint64_t seed, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = 2.0 * unit(seed, i) - 1.0;
  return v;
}
/// a * (i / (m - 1)), i = 0..m-1: one division, one multiplication, in that order.
[[nodiscard]] inline std::vector<double> equally_spaced(double a, std::size_t m) {
  std::vector<double> v(m);
  for (std::size_t i = 0; i < m; ++i)
    v[i] = a * (static_cast<double>(i) / static_cast<double>(m - 1));
  return v;
}

inline constexpr std::size_t w1_n = 1000, w1_m = 1000000;
inline constexpr std::size_t w3_n = 1000000, w3_m_sorted = 10000000, w3_m_random = 1000000;
inline constexpr std::size_t w4_n = 1000, w4_m = 1000000, w5_k = 10000;
inline constexpr double w3u_step = 1.0e-3;

struct w1_inputs {
  std::vector<double> control, knots, sorted, random;
};
/// W1/W2: 1000 3-D control points (seed 1), clamped uniform cubic knots, parameters.
[[nodiscard]] inline const w1_inputs& w1() {
  static const w1_inputs d = [] {
    w1_inputs r;
    r.control = stream_pm1(1, 3 * w1_n);
    const std::size_t spans = w1_n - 3;
    r.knots.assign(w1_n + 4, 0.0);
    for (std::size_t j = 0; j <= spans; ++j)
      r.knots[3 + j] = static_cast<double>(j) / static_cast<double>(spans);
    r.knots[w1_n + 1] = r.knots[w1_n + 2] = r.knots[w1_n + 3] = 1.0;
    r.sorted = equally_spaced(1.0, w1_m);
    r.random = stream_unit(2, w1_m);
    return r;
  }();
  return d;
}

struct w3_inputs {
  std::vector<double> x, y, sorted, random;
};
/// W3 (non-uniform: increments 0.5 + u(3, k) summed sequentially) or W3u (x_k = k * 1e-3).
[[nodiscard]] inline w3_inputs make_w3(bool uniform) {
  w3_inputs r;
  r.x.resize(w3_n);
  r.x[0] = 0.0;
  for (std::size_t k = 0; k + 1 < w3_n; ++k)
    r.x[k + 1] = uniform ? static_cast<double>(k + 1) * w3u_step : r.x[k] + (0.5 + unit(3, k));
  r.y = stream_unit(4, w3_n);
  const double xmax = r.x.back();
  r.sorted = equally_spaced(xmax, w3_m_sorted);
  r.random = stream_unit(5, w3_m_random);
  for (double& q : r.random) q *= xmax;
  return r;
}
[[nodiscard]] inline const w3_inputs& w3(bool uniform) {
  static const w3_inputs a = make_w3(false);
  static const w3_inputs b = make_w3(true);
  return uniform ? b : a;
}
[[nodiscard]] inline const std::vector<double>& w4_points() {
  static const auto v = stream_pm1(7, 3 * w4_n);
  return v;
}
/// The first n points of the seed-8 stream (n = 2000 is a prefix of n = 100000).
[[nodiscard]] inline std::vector<double> w5_points(std::size_t n) { return stream_pm1(8, 3 * n); }
[[nodiscard]] inline const std::vector<double>& w5_parameters() {
  static const auto v = equally_spaced(1.0, w5_k);
  return v;
}

// ---------------------------------------------------------------- checksums
struct checksum {
  double sum = 0, sum_abs = 0;
};
[[nodiscard]] inline checksum sums(std::span<const double> v) {
  checksum c;
  for (double x : v) {
    c.sum += x;
    c.sum_abs += std::fabs(x);
  }
  return c;
}
/// Digest of WORKLOADS §4 (xor and wrapping sum of mix(bits ^ (i+1)*golden)).
[[nodiscard]] inline std::pair<std::uint64_t, std::uint64_t> digest(std::span<const double> v) {
  std::uint64_t x = 0, s = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::uint64_t b = 0;
    std::memcpy(&b, &v[i], sizeof b);
    const std::uint64_t h = mix(b ^ (static_cast<std::uint64_t>(i + 1) * golden));
    x ^= h;
    s += h;
  }
  return {x, s};
}

// ---------------------------------------------------------------- cases and runner
/// One (workload, system, variant) measurement; run() is the timed body.
struct bench_case {
  std::string workload, system, variant;
  std::size_t n = 0, m = 0;
  bool build = false;  // metric build_ms instead of ns_per_point
  int reps = 0;        // 0: the runner's default
  bool warmup = true;
  std::string note;
  std::function<void()> setup, run, teardown;
  std::function<checksum()> check;
  std::function<std::string()> skip;
  /// Cases of one group run round-robin (a "-natural-slopes" cross-check variant joins the
  /// group of its plain variant).
  [[nodiscard]] std::string group() const {
    std::string v = variant;
    const std::string suffix = "-natural-slopes";
    if (v.size() > suffix.size() && v.ends_with(suffix)) v.resize(v.size() - suffix.size());
    return workload + "|" + v + "|" + std::to_string(n) + "|" + std::to_string(m);
  }
  [[nodiscard]] std::string key() const {
    return workload + " " + system + " " + variant + " n=" + std::to_string(n);
  }
};

struct run_options {
  std::vector<std::string> workloads;  // exact workload names (W1, W3u, ...); empty: all
  std::vector<std::string> only;       // substrings of "W system variant n=N"; empty: all
  int reps = 7;
  bool flush = true;  // sweep 96 MiB before every timed repetition
  // Keep freed memory in the heap (glibc: fixed mmap threshold at its 32 MiB maximum, no
  // trimming), so that after the warm-up no system's repetition pays first-touch page faults
  // for its temporaries and results (~10 us per 4 KB page on this VM). Otherwise glibc's
  // dynamic threshold decides by the history of the process: GSL's W3 build measured 0.05 s
  // or 0.7 s depending on which systems ran before it in the group. STEADY_HEAP=0: off.
  bool steady_heap = true;
  std::FILE* out = stdout;
};

inline void use_steady_heap() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

[[nodiscard]] inline std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

[[nodiscard]] inline double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size();
  return k == 0 ? 0.0 : k % 2 ? v[k / 2] : 0.5 * (v[k / 2 - 1] + v[k / 2]);
}

/// The calling thread's CPU time in seconds (0 where there is no such clock): the "cpu" field,
/// which on a machine shared with other work says what a repetition cost when it ran.
[[nodiscard]] inline double thread_cpu_seconds() {
#if defined(CLOCK_THREAD_CPUTIME_ID)
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
#else
  return 0.0;
#endif
}

/// The machine in every JSON line: the CPU's model name, family and model (/proc/cpuinfo;
/// "unknown" and -1 elsewhere) and the level the kernels ran at (isa.hpp: the dispatcher's
/// choice, SPLINEKIT_ISA, or the build's flags), as
/// ,"cpu_name":"...","cpu_family":N,"cpu_model":N,"isa":"v4","dispatch":true,"fma":false.
[[nodiscard]] inline std::string machine_fields() {
  static const std::string cpu = [] {
    std::string name = "unknown";
    long family = -1, model = -1;
    if (std::FILE* f = std::fopen("/proc/cpuinfo", "r")) {
      char line[512];
      bool have_name = false, have_family = false, have_model = false;
      while (std::fgets(line, sizeof line, f) && !(have_name && have_family && have_model)) {
        const char* colon = std::strchr(line, ':');
        if (!colon) continue;
        std::string key(line, static_cast<std::size_t>(colon - line)), val(colon + 1);
        while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.pop_back();
        while (!val.empty() && (val.front() == ' ')) val.erase(val.begin());
        while (!val.empty() && (val.back() == '\n' || val.back() == ' ')) val.pop_back();
        if (key == "model name" && !have_name) {
          name.clear();
          for (const char ch : val)
            if (ch != '"' && ch != '\\') name += ch;
          have_name = true;
        } else if (key == "cpu family" && !have_family) {
          family = std::strtol(val.c_str(), nullptr, 10);
          have_family = true;
        } else if (key == "model" && !have_model) {
          model = std::strtol(val.c_str(), nullptr, 10);
          have_model = true;
        }
      }
      std::fclose(f);
    }
    return ",\"cpu_name\":\"" + name + "\",\"cpu_family\":" + std::to_string(family) +
           ",\"cpu_model\":" + std::to_string(model);
  }();
  // "dispatch": the level was chosen at run time (a default x86-64 build) rather than fixed
  // by the flags; "fma": the kernels that ran fuse multiply-adds (a native v3/v4 build
  // contracts, the dispatched v3/v4 kernels only with SPLINEKIT_DISPATCH_FMA)
  const splinekit::isa level = splinekit::active_isa();
#if defined(SPLINEKIT_DISPATCH)
  const bool dispatch = true, fma = splinekit::dispatch_fma() && level != splinekit::isa::baseline;
#else
  const bool dispatch = false, fma = level != splinekit::isa::baseline;
#endif
  return cpu + ",\"isa\":\"" + std::string(splinekit::isa_name(level)) +
         "\",\"dispatch\":" + (dispatch ? "true" : "false") +
         ",\"fma\":" + (fma ? "true" : "false");
}

inline void emit(const bench_case& c, std::vector<double> secs, const checksum& cs, std::FILE* f,
                 const std::vector<double>& cpu = {}) {
  const double scale = c.build ? 1e3 : 1e9 / static_cast<double>(c.m);
  std::sort(secs.begin(), secs.end());
  const std::size_t k = secs.size();
  const double med = median_of(secs) * scale;
  // "cpu": median CPU time of the calling thread per repetition, same unit (an addition to
  // WORKLOADS.md §3; threads > 1 count the caller's share only)
  char cpu_field[48] = "";
  if (!cpu.empty())
    std::snprintf(cpu_field, sizeof cpu_field, ",\"cpu\":%.6g", median_of(cpu) * scale);
  std::fprintf(f,
               "{\"workload\":\"%s\",\"system\":\"%s\",\"variant\":\"%s\",\"n\":%zu,\"m\":%zu,"
               "\"%s\":%.6g,\"min\":%.6g,\"max\":%.6g%s,\"reps\":%zu,\"checksum\":%s,"
               "\"checksum_abs\":%s%s%s%s%s}\n",
               c.workload.c_str(), c.system.c_str(), c.variant.c_str(), c.n, c.m,
               c.build ? "build_ms" : "ns_per_point", med, secs.front() * scale,
               secs.back() * scale, cpu_field, k, json_number(cs.sum).c_str(),
               json_number(cs.sum_abs).c_str(), c.note.empty() ? "" : ",\"note\":\"",
               c.note.c_str(), c.note.empty() ? "" : "\"", machine_fields().c_str());
  std::fflush(f);
}

/// Runs the cases group by group (same workload, variant, n, m), the systems of a group
/// round-robin, and prints one JSON line per case.
inline void run_cases(std::vector<bench_case>& all, const run_options& o) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<bench_case*>> groups;
  for (bench_case& c : all) {
    if (!o.workloads.empty() &&
        std::find(o.workloads.begin(), o.workloads.end(), c.workload) == o.workloads.end())
      continue;
    if (!o.only.empty() && std::none_of(o.only.begin(), o.only.end(), [&](const std::string& s) {
          return c.key().find(s) != std::string::npos;
        }))
      continue;
    if (!groups.count(c.group())) order.push_back(c.group());
    groups[c.group()].push_back(&c);
  }
  if (o.steady_heap) use_steady_heap();
  std::vector<double> junk(o.flush ? (std::size_t{96} << 17) : 0);
  for (const std::string& g : order) {
    std::vector<bench_case*> cs;
    for (bench_case* c : groups[g]) {
      const std::string why = c->skip ? c->skip() : std::string();
      if (why.empty()) {
        cs.push_back(c);
        continue;
      }
      std::fprintf(o.out,
                   "{\"workload\":\"%s\",\"system\":\"%s\",\"variant\":\"%s\",\"n\":%zu,"
                   "\"m\":%zu,\"skipped\":\"%s\"}\n",
                   c->workload.c_str(), c->system.c_str(), c->variant.c_str(), c->n, c->m,
                   why.c_str());
    }
    int reps = 0;
    for (bench_case* c : cs) reps = std::max(reps, c->reps ? std::min(c->reps, o.reps) : o.reps);
    for (bench_case* c : cs)
      if (c->setup) c->setup();
    for (bench_case* c : cs)
      if (c->warmup) c->run();
    std::vector<std::vector<double>> secs(cs.size()), cpu(cs.size());
    for (int r = 0; r < reps; ++r)
      for (std::size_t k = 0; k < cs.size(); ++k) {
        if (o.flush) {
          for (std::size_t i = 0; i < junk.size(); i += 8) junk[i] += 1.0;
          asm volatile("" ::"r"(junk.data()) : "memory");
        }
        const double c0 = thread_cpu_seconds();
        const auto t0 = std::chrono::steady_clock::now();
        cs[k]->run();
        const auto t1 = std::chrono::steady_clock::now();
        cpu[k].push_back(thread_cpu_seconds() - c0);
        secs[k].push_back(std::chrono::duration<double>(t1 - t0).count());
      }
    for (std::size_t k = 0; k < cs.size(); ++k) {
      const checksum ck = cs[k]->check ? cs[k]->check() : checksum{};
      emit(*cs[k], secs[k], ck, o.out, cpu[k]);
      if (cs[k]->teardown) cs[k]->teardown();
    }
  }
}

// ---------------------------------------------------------------- splinekit cases
struct splinekit_case_options {
  unsigned threads = 1;  // batch_options::threads for the evaluation cases
  splinekit::batch_stores stores = splinekit::batch_stores::automatic;  // batch_options::stores
  [[nodiscard]] splinekit::batch_options batch() const {
    return {.threads = threads, .stores = stores};
  }
  /// The note's suffix naming what differs from the defaults.
  [[nodiscard]] std::string note() const {
    std::string r;
    if (threads > 1) r += ", threads=" + std::to_string(threads);
    if (stores == splinekit::batch_stores::cached) r += ", stores=cached";
    if (stores == splinekit::batch_stores::streaming) r += ", stores=streaming";
    return r;
  }
};

/// The W1/W2 curve: degree 3, the exact WORKLOADS knots.
[[nodiscard]] inline splinekit::bspline<double> w1_curve() {
  const auto& d = w1();
  return splinekit::bspline<double>(3, d.knots, d.control, 3);
}

inline void add_w12(std::vector<bench_case>& r, bool derivative, bool sorted,
                    const splinekit_case_options& o) {
  struct state {
    std::unique_ptr<splinekit::batch_evaluator<double>> ev;
    std::vector<double> out;
  };
  auto st = std::make_shared<state>();
  bench_case c;
  c.workload = derivative ? "W2" : "W1";
  c.system = "splinekit";
  c.variant = sorted ? "sorted" : "random";
  c.n = w1_n;
  c.m = w1_m;
  c.note = "batch_evaluator: span polynomials, O(1) uniform span lookup, sorted-run walking";
  c.note += o.note();
  c.setup = [st, derivative] {
    st->ev = std::make_unique<splinekit::batch_evaluator<double>>(w1_curve(), derivative ? 1 : 0);
    st->out.assign(3 * w1_m, 0.0);
  };
  c.run = [st, sorted, bo = o.batch()] {
    (*st->ev)(sorted ? w1().sorted : w1().random, st->out, bo);
  };
  c.check = [st] { return sums(st->out); };
  c.teardown = [st] {
    st->ev.reset();
    st->out = {};
  };
  r.push_back(std::move(c));
}

#ifdef SPLINEKIT_BENCH_HAVE_CUBIC
/// W3u's build/eval-sorted/eval-random lines measure uniform_cubic_spline, the form for
/// equally spaced samples (as Boost's lines measure its cardinal B-spline); the ppoly path on
/// the same grid keeps its lines as build-ppoly, eval-sorted-ppoly and eval-random-ppoly.
[[nodiscard]] constexpr bool uniform_form(bool uniform) {
#ifdef SPLINEKIT_BENCH_HAVE_UNIFORM_CUBIC
  return uniform;
#else
  (void)uniform;
  return false;
#endif
}

#ifdef SPLINEKIT_BENCH_HAVE_UNIFORM_CUBIC
inline void add_w3u_uniform(std::vector<bench_case>& r, const splinekit_case_options& o) {
  using spline = splinekit::uniform_cubic_spline<double>;
  {
    auto sp = std::make_shared<std::unique_ptr<spline>>();
    bench_case c;
    c.workload = "W3u";
    c.system = "splinekit";
    c.variant = "build";
    c.n = c.m = w3_n;
    c.build = true;
    c.note =
        "uniform_cubic_spline from x and y (natural ends; the check that x is equally "
        "spaced included)";
    c.run = [sp] {
      sp->reset();
      *sp = std::make_unique<spline>(w3(true).x, w3(true).y);
    };
    c.check = [sp] {
      const auto& x = w3(true).x;
      std::vector<double> mid(w3_n - 1), val(w3_n - 1);
      for (std::size_t k = 0; k + 1 < w3_n; ++k) mid[k] = 0.5 * (x[k] + x[k + 1]);
      (*sp)->eval(std::span<const double>(mid), std::span<double>(val));
      return sums(val);
    };
    c.teardown = [sp] { sp->reset(); };
    r.push_back(std::move(c));
  }
  for (bool sorted : {true, false}) {
    struct state {
      std::unique_ptr<spline> s;
      std::vector<double> out;
    };
    auto st = std::make_shared<state>();
    bench_case c;
    c.workload = "W3u";
    c.system = "splinekit";
    c.variant = sorted ? "eval-sorted" : "eval-random";
    c.n = w3_n;
    c.m = sorted ? w3_m_sorted : w3_m_random;
    c.note = "uniform_cubic_spline::eval: O(1) span, four B-spline coefficients per point";
    c.note += o.note();
    c.setup = [st, m = c.m] {
      st->s = std::make_unique<spline>(w3(true).x, w3(true).y);
      st->out.assign(m, 0.0);
    };
    c.run = [st, sorted, bo = o.batch()] {
      splinekit::eval_batch(*st->s,
                            std::span<const double>(sorted ? w3(true).sorted : w3(true).random),
                            std::span<double>(st->out), 0, bo);
    };
    c.check = [st] { return sums(st->out); };
    c.teardown = [st] {
      st->s.reset();
      st->out = {};
    };
    r.push_back(std::move(c));
  }
}
#endif

inline void add_w3(std::vector<bench_case>& r, bool uniform, const splinekit_case_options& o) {
  const char* name = uniform ? "W3u" : "W3";
  {
    auto sp = std::make_shared<std::unique_ptr<splinekit::ppoly<double>>>();
    bench_case c;
    c.workload = name;
    c.system = "splinekit";
    c.variant = uniform_form(uniform) ? "build-ppoly" : "build";
    c.n = c.m = w3_n;
    c.build = true;
    c.note = "natural_cubic_spline (validation included)";
    c.run = [sp, uniform] {
      sp->reset();
      *sp = std::make_unique<splinekit::ppoly<double>>(
          splinekit::natural_cubic_spline(w3(uniform).x, w3(uniform).y));
    };
    c.check = [sp, uniform] {
      const auto& x = w3(uniform).x;
      std::vector<double> mid(w3_n - 1), val(w3_n - 1);
      for (std::size_t k = 0; k + 1 < w3_n; ++k) mid[k] = 0.5 * (x[k] + x[k + 1]);
      splinekit::eval_batch(**sp, std::span<const double>(mid), std::span<double>(val));
      return sums(val);
    };
    c.teardown = [sp] { sp->reset(); };
    r.push_back(std::move(c));
  }
  for (bool sorted : {true, false}) {
    struct state {
      std::unique_ptr<splinekit::ppoly<double>> s;
      std::unique_ptr<splinekit::batch_evaluator<double>> ev;
      std::vector<double> out;
    };
    auto st = std::make_shared<state>();
    bench_case c;
    c.workload = name;
    c.system = "splinekit";
    c.variant = std::string(sorted ? "eval-sorted" : "eval-random") +
                (uniform_form(uniform) ? "-ppoly" : "");
    c.n = w3_n;
    c.m = sorted ? w3_m_sorted : w3_m_random;
    c.note = uniform ? "batch_evaluator: uniform breakpoints, two-compare locator"
                     : "batch_evaluator: bucket index over the domain, branch-free finish";
    c.note += o.note();
    c.setup = [st, uniform, m = c.m] {
      st->s = std::make_unique<splinekit::ppoly<double>>(
          splinekit::natural_cubic_spline(w3(uniform).x, w3(uniform).y));
      st->ev = std::make_unique<splinekit::batch_evaluator<double>>(*st->s);
      st->out.assign(m, 0.0);
    };
    c.run = [st, uniform, sorted, bo = o.batch()] {
      (*st->ev)(sorted ? w3(uniform).sorted : w3(uniform).random, st->out, bo);
    };
    c.check = [st] { return sums(st->out); };
    c.teardown = [st] {
      st->ev.reset();
      st->s.reset();
      st->out = {};
    };
    r.push_back(std::move(c));
  }
}
#endif

#ifdef SPLINEKIT_BENCH_HAVE_CATMULL_ROM
/// Boost's open Catmull-Rom curve: Q_999 before Q_0 and Q_0 after Q_999 as phantom
/// neighbours. splinekit's end_rule::tangent takes the end tangents, computed here from
/// those neighbours with the same Barry-Goldman formula the constructor uses inside.
[[nodiscard]] inline splinekit::hermite_spline<double> w4_curve(double alpha) {
  const auto& p = w4_points();
  const std::size_t n = w4_n;
  auto step = [&](std::size_t a, std::size_t b) {
    double s = 0;
    for (std::size_t c = 0; c < 3; ++c)
      s += (p[3 * b + c] - p[3 * a + c]) * (p[3 * b + c] - p[3 * a + c]);
    return alpha == 0.0 ? 1.0 : std::pow(std::sqrt(s), alpha);
  };
  auto tangent = [&](std::size_t km, std::size_t k, std::size_t kp) {
    const double hm = step(km, k), hp = step(k, kp);
    std::vector<double> m(3);
    for (std::size_t c = 0; c < 3; ++c) {
      const double pk = p[3 * k + c], pm = p[3 * km + c], pp = p[3 * kp + c];
      m[c] = (pk - pm) / hm - (pp - pm) / (hm + hp) + (pp - pk) / hp;
    }
    return m;
  };
  splinekit::catmull_rom_options<double> o;
  o.alpha = alpha;
  o.ends = splinekit::end_rule::tangent;
  o.start_tangent = tangent(n - 1, 0, 1);
  o.end_tangent = tangent(n - 2, n - 1, 0);
  return splinekit::catmull_rom<double>(std::span<const double>(p), 3, o);
}

inline void add_w4(std::vector<bench_case>& r, double alpha, const char* variant,
                   const splinekit_case_options& o) {
  struct state {
    std::unique_ptr<splinekit::hermite_spline<double>> s;
    std::unique_ptr<splinekit::batch_evaluator<double>> ev;
    std::vector<double> out;
  };
  auto st = std::make_shared<state>();
  bench_case c;
  c.workload = "W4";
  c.system = "splinekit";
  c.variant = variant;
  c.n = w4_n;
  c.m = w4_m;
  c.note =
      "catmull_rom (end_rule::tangent with Boost's wrap-around neighbours) + "
      "batch_evaluator::eval_grid; parameters generated inside the timed loop like the peers";
  c.note += o.note();
  c.setup = [st, alpha] {
    st->s = std::make_unique<splinekit::hermite_spline<double>>(w4_curve(alpha));
    st->ev = std::make_unique<splinekit::batch_evaluator<double>>(to_ppoly(*st->s));
    st->out.assign(3 * w4_m, 0.0);
  };
  c.run = [st, bo = o.batch()] {
    // the peers compute u_i = max * (i / (M-1)) in their timed loop: so does eval_grid (the
    // same values bit for bit, block by block, without a parameter array)
    const double hi = st->ev->domain().hi;
    st->ev->eval_grid({0.0, hi}, w4_m, st->out, bo);
  };
  c.check = [st] { return sums(st->out); };
  c.teardown = [st] {
    st->ev.reset();
    st->s.reset();
    st->out = {};
  };
  r.push_back(std::move(c));
}
#endif

#ifdef SPLINEKIT_BENCH_HAVE_INTERPOLATE
/// W5: cubic interpolation through N 3-D points, parameterization included in the timing.
inline void add_w5(std::vector<bench_case>& r, std::size_t n, const char* variant) {
  struct state {
    std::vector<double> pts;
    std::unique_ptr<splinekit::bspline<double>> s;
  };
  auto st = std::make_shared<state>();
  const std::string v = variant;
  bench_case c;
  c.workload = "W5";
  c.system = "splinekit";
  c.variant = v;
  c.n = c.m = n;
  c.build = true;
  c.reps = n > 10000 ? 5 : 7;
  c.note = v == "chord-notaknot"
               ? "interpolate_curve(chord, knot_placement::scipy): tridiagonal collocation solve "
                 "from both ends, no pivoting"
           : v == "chord-knotavg-clamped"
               ? "interpolate_curve(chord, knot_placement::averaging): banded, no pivoting"
               : "interpolate_curve(uniform, scipy knots, natural ends: 2nd derivative 0)";
  c.setup = [st, n] { st->pts = w5_points(n); };
  c.run = [st, v] {
    using namespace splinekit;
    interpolation_options<double> o;
    parameterization kind = parameterization::chord_length;
    if (v == "chord-notaknot") {
      o.placement = knot_placement::scipy;
    } else if (v == "chord-knotavg-clamped") {
      o.placement = knot_placement::averaging;
    } else {
      kind = parameterization::uniform;
      o.placement = knot_placement::scipy;
      o.start = {{2, {0.0, 0.0, 0.0}}};
      o.end = {{2, {0.0, 0.0, 0.0}}};
    }
    st->s.reset();
    st->s = std::make_unique<bspline<double>>(
        interpolate_curve<double>(std::span<const double>(st->pts), 3, kind, o));
  };
  c.check = [st] {
    std::vector<double> o(3 * w5_k);
    splinekit::eval_batch(*st->s, std::span<const double>(w5_parameters()), std::span<double>(o));
    return sums(o);
  };
  c.teardown = [st] {
    st->s.reset();
    st->pts = {};
  };
  r.push_back(std::move(c));
}

inline void add_w5_cases(std::vector<bench_case>& r) {
  for (std::size_t n : {std::size_t{2000}, std::size_t{100000}})
    for (const char* v : {"chord-notaknot", "chord-knotavg-clamped", "uniform-natural"})
      add_w5(r, n, v);
}
#endif

/// Every splinekit case, in WORKLOADS order.
inline void add_splinekit_cases(std::vector<bench_case>& r, splinekit_case_options o = {}) {
  for (bool d : {false, true})
    for (bool sorted : {true, false}) add_w12(r, d, sorted, o);
#ifdef SPLINEKIT_BENCH_HAVE_CUBIC
  add_w3(r, false, o);
  add_w3(r, true, o);
#ifdef SPLINEKIT_BENCH_HAVE_UNIFORM_CUBIC
  add_w3u_uniform(r, o);
#endif
#endif
#ifdef SPLINEKIT_BENCH_HAVE_CATMULL_ROM
  add_w4(r, 0.5, "centripetal-alpha0.5", o);
  add_w4(r, 0.0, "uniform-alpha0", o);
#endif
#ifdef SPLINEKIT_BENCH_HAVE_INTERPOLATE
  add_w5_cases(r);
#endif
}

/// Generator cross-check lines, the same as the shared harness's `--gencheck`.
inline void print_gencheck(std::FILE* f) {
  auto pr = [f](const char* name, std::span<const double> v) {
    const auto [x, s] = digest(v);
    std::fprintf(f, "{\"gencheck\":\"%s\",\"len\":%zu,\"xor\":\"%016llx\",\"sum\":\"%016llx\"}\n",
                 name, v.size(), static_cast<unsigned long long>(x),
                 static_cast<unsigned long long>(s));
  };
  pr("w1_ctrl", w1().control);
  pr("w1_knots", w1().knots);
  pr("w1_par_sorted", w1().sorted);
  pr("w1_par_random", w1().random);
  pr("w3_x", w3(false).x);
  pr("w3_y", w3(false).y);
  pr("w3_q_sorted", w3(false).sorted);
  pr("w3_q_random", w3(false).random);
  pr("w3u_x", w3(true).x);
  pr("w3u_q_sorted", w3(true).sorted);
  pr("w3u_q_random", w3(true).random);
  pr("w4_pts", w4_points());
  pr("w5_pts_100000", w5_points(100000));
  pr("w5_eval_par", w5_parameters());
}

}  // namespace splinekit_bench
