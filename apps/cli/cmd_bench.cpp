// SPDX-License-Identifier: MIT
// splinekit bench: the benchmark workloads of docs/benchmarks.md (W1-W5 of WORKLOADS.md),
// one JSON line per measurement with "system":"splinekit" — the same runner as
// bench/splinekit_workloads, so its lines can be held against the peers' lines.

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "../../bench/workloads.hpp"
#include "common.hpp"

namespace {
struct bench_options {
  std::vector<std::string> workloads;
  std::vector<std::string> only;
  int reps = 7;
  unsigned threads = 1;
  bool json_t = false;
  bool no_flush = false;
  bool list = false;
  std::string output;
};

void run(const bench_options& o) {
  using namespace splinekit_bench;
  static const std::vector<std::string> known{"W1", "W2", "W3", "W3u", "W4", "W5"};
  for (const auto& w : o.workloads)
    if (std::find(known.begin(), known.end(), w) == known.end())
      throw splinekit::cli::usage_error(
          fmt::format("--workload '{}' is not one of W1, W2, W3, W3u, W4, W5", w));
  if (o.threads < 1) throw splinekit::cli::usage_error("--threads must be >= 1");
  std::vector<bench_case> cases;
  add_splinekit_cases(cases, {.threads = o.threads});
  // With -o the lines are collected and the file written at the end (atomically); on stdout
  // each line appears as soon as it is measured.
  char* buf = nullptr;
  std::size_t len = 0;
  std::FILE* out = o.output.empty() || o.output == "-" ? stdout : open_memstream(&buf, &len);
  if (out == nullptr) throw splinekit::cli::data_error(o.output + ": cannot buffer the output");
  if (o.list) {
    for (const auto& c : cases) {
      const bool chosen = o.workloads.empty() || std::find(o.workloads.begin(), o.workloads.end(),
                                                           c.workload) != o.workloads.end();
      if (chosen) std::fprintf(out, "%s m=%zu\n", c.key().c_str(), c.m);
    }
  } else {
    run_options r;
    r.workloads = o.workloads;
    r.only = o.only;
    r.reps = o.reps;
    r.flush = !o.no_flush;
    r.out = out;
    run_cases(cases, r);
  }
  if (out == stdout) {
    std::fflush(stdout);
    return;
  }
  std::fclose(out);
  const std::string text(buf, len);
  std::free(buf);
  splinekit::cli::write_output(o.output, text);
}
}  // namespace

void register_bench_command(CLI::App& app) {
  auto o = std::make_shared<bench_options>();
  auto* sub = app.add_subcommand(
      "bench", "time the benchmark workloads W1-W5 (see docs/benchmarks.md); JSON lines");
  sub->add_option("--workload", o->workloads, "workload to run (W1 W2 W3 W3u W4 W5); default all")
      ->type_name("W");
  sub->add_option("--only", o->only, "run only cases whose 'W system variant n=N' contains this");
  sub->add_option("--reps", o->reps, "timed repetitions per case (median reported)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--threads", o->threads, "threads per batch evaluation (default 1)");
  sub->add_flag("--json", o->json_t, "print one JSON object per line (the only format)");
  sub->add_flag("--no-flush", o->no_flush, "do not sweep the caches before each repetition");
  sub->add_flag("--list", o->list, "list the cases instead of running them");
  splinekit::cli::add_document_format_option(sub);
  splinekit::cli::add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}
