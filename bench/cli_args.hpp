// SPDX-License-Identifier: MIT
#pragma once
// Command-line parsing shared by the benchmark programs (not by the CLI, which uses CLI11).

#include <cstdio>
#include <cstdlib>
#include <string>

#include "workloads.hpp"

namespace splinekit_bench {

struct program_args {
  run_options run;
  splinekit_case_options cases;
  bool gencheck = false;
  bool list = false;
};

/// --workload W (repeatable) --only SUBSTR (repeatable) --reps R --threads T --stores S --gencheck
/// --list; FLUSH=0 in the environment turns the cache sweep off, STEADY_HEAP=0 glibc's heap
/// pinning (run_options::steady_heap). Exits on a bad argument.
[[nodiscard]] inline program_args parse_args(int argc, char** argv) {
  program_args a;
  if (const char* e = std::getenv("REPS")) a.run.reps = std::atoi(e);
  if (const char* e = std::getenv("FLUSH")) a.run.flush = std::string(e) != "0";
  if (const char* e = std::getenv("STEADY_HEAP")) a.run.steady_heap = std::string(e) != "0";
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", s.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (s == "--workload")
      a.run.workloads.push_back(value());
    else if (s == "--only")
      a.run.only.push_back(value());
    else if (s == "--reps")
      a.run.reps = std::atoi(value().c_str());
    else if (s == "--threads")
      a.cases.threads = static_cast<unsigned>(std::atoi(value().c_str()));
    else if (s == "--stores") {
      const std::string v = value();
      if (v == "automatic")
        a.cases.stores = splinekit::batch_stores::automatic;
      else if (v == "cached")
        a.cases.stores = splinekit::batch_stores::cached;
      else if (v == "streaming")
        a.cases.stores = splinekit::batch_stores::streaming;
      else {
        std::fprintf(stderr, "--stores: '%s' is not automatic, cached or streaming\n", v.c_str());
        std::exit(2);
      }
    } else if (s == "--gencheck")
      a.gencheck = true;
    else if (s == "--list")
      a.list = true;
    else if (s == "--json") {
    }  // JSON lines are the only output; accepted for symmetry with `splinekit bench`
    else {
      std::fprintf(stderr,
                   "usage: %s [--workload W]... [--only SUBSTR]... [--reps R] [--threads T] "
                   "[--stores automatic|cached|streaming] [--gencheck] [--list]\n",
                   argv[0]);
      std::exit(2);
    }
  }
  if (a.run.reps < 1) a.run.reps = 1;
  return a;
}

}  // namespace splinekit_bench
