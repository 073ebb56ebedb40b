// SPDX-License-Identifier: MIT
// splinekit_bench_check REFERENCE OUTPUT: every line of OUTPUT must be a flat JSON object
// with the fields of WORKLOADS.md §3 and "system":"splinekit"; every (workload, variant) of
// REFERENCE must appear, its checksum within 1e-12 * checksum_abs of the reference
// (WORKLOADS: agreement to 1e-12 relative), and every line must name the machine (cpu_name,
// cpu_family, cpu_model; isa: the level the kernels ran at; dispatch: chosen at run time;
// fma: the kernels fused multiply-adds). Exit status 0 on success.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace {
// A value of a flat JSON object: string or number (null, true and false are kept as their
// names).
struct value {
  bool is_string = false;
  std::string text;
  double number = 0;
};

bool parse_object(const std::string& s, std::map<std::string, value>& out) {
  std::size_t i = 0;
  auto ws = [&] {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
  };
  auto str = [&](std::string& r) {
    if (i >= s.size() || s[i] != '"') return false;
    for (++i; i < s.size() && s[i] != '"'; ++i) {
      if (s[i] == '\\') ++i;
      if (i < s.size()) r += s[i];
    }
    if (i >= s.size()) return false;
    ++i;
    return true;
  };
  ws();
  if (i >= s.size() || s[i++] != '{') return false;
  for (;;) {
    ws();
    std::string key;
    if (!str(key)) return false;
    ws();
    if (i >= s.size() || s[i++] != ':') return false;
    ws();
    value v;
    if (i < s.size() && s[i] == '"') {
      v.is_string = true;
      if (!str(v.text)) return false;
    } else if (s.compare(i, 4, "null") == 0 || s.compare(i, 4, "true") == 0) {
      v.text = s.substr(i, 4);  // null, true: kept as their names
      i += 4;
    } else if (s.compare(i, 5, "false") == 0) {
      v.text = "false";
      i += 5;
    } else {
      std::size_t used = 0;
      try {
        v.number = std::stod(s.substr(i), &used);
      } catch (...) {
        return false;
      }
      i += used;
    }
    out[key] = v;
    ws();
    if (i < s.size() && s[i] == ',') {
      ++i;
      continue;
    }
    if (i < s.size() && s[i] == '}') {
      ++i;
      ws();
      return i == s.size();
    }
    return false;
  }
}

std::vector<std::map<std::string, value>> read_lines(const char* path, bool& ok) {
  std::vector<std::map<std::string, value>> rows;
  std::ifstream f(path);
  if (!f) {
    std::fprintf(stderr, "cannot read %s\n", path);
    ok = false;
  }
  std::string line;
  for (int no = 1; std::getline(f, line); ++no) {
    if (line.empty()) continue;
    std::map<std::string, value> row;
    if (!parse_object(line, row)) {
      std::fprintf(stderr, "%s:%d: not a JSON object: %s\n", path, no, line.c_str());
      ok = false;
      continue;
    }
    rows.push_back(row);
  }
  return rows;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s REFERENCE OUTPUT\n", argv[0]);
    return 2;
  }
  bool ok = true;
  const auto ref = read_lines(argv[1], ok);
  const auto got = read_lines(argv[2], ok);
  for (const auto& r : got)
    for (const char* k : {"workload", "system", "variant", "n", "m", "min", "max", "reps",
                          "checksum", "checksum_abs",
                          // the machine (workloads.hpp, machine_fields)
                          "cpu_name", "cpu_family", "cpu_model", "isa", "dispatch", "fma"})
      if (!r.count(k)) {
        std::fprintf(stderr, "a line lacks \"%s\"\n", k);
        ok = false;
      }
  for (const auto& r : got)
    if (r.count("system") && r.at("system").text != "splinekit") {
      std::fprintf(stderr, "system is \"%s\", not splinekit\n", r.at("system").text.c_str());
      ok = false;
    }
  for (const auto& want : ref) {
    const std::string& w = want.at("workload").text;
    const std::string& v = want.at("variant").text;
    bool found = false;
    for (const auto& r : got) {
      if (!r.count("workload") || r.at("workload").text != w || r.at("variant").text != v) continue;
      found = true;
      const double a = r.at("checksum").number, b = want.at("checksum").number;
      const double scale = want.at("checksum_abs").number;
      const double rel = std::fabs(a - b) / scale;
      const bool good =
          rel <= 1e-12 && std::fabs(r.at("checksum_abs").number - scale) <= 1e-12 * scale;
      std::printf("%s %s: checksum %.17g vs reference %.17g (rel %.2e) %s\n", w.c_str(), v.c_str(),
                  a, b, rel, good ? "ok" : "MISMATCH");
      ok = ok && good;
    }
    if (!found) {
      std::fprintf(stderr, "no line for %s %s\n", w.c_str(), v.c_str());
      ok = false;
    }
  }
  return ok ? 0 : 1;
}
