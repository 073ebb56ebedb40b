// SPDX-License-Identifier: MIT
// splinekit solve: every parameter in the domain or [--from, --to] where a 1-D spline
// document takes the value --y (a curve: coordinate --component), and the flat pieces at
// that level as intervals (calculus.hpp's solve).

#include <memory>
#include <optional>
#include <splinekit/calculus.hpp>

#include "calculus_common.hpp"
#include "commands.hpp"
#include "common.hpp"

namespace splinekit::cli {

namespace {

struct solve_cli_options : parameter_command_options {
  double y = 0;
  std::string boundary = "error";
};

void run(const solve_cli_options& o) {
  const bool periodic = o.boundary == "periodic";
  // a named struct, not a structured binding: the lambda below captures it (Clang 14 cannot)
  const parameter_command_input in = read_parameter_input(o, "solve", periodic);
  solve_options so;
  so.component = in.component;
  if (periodic) so.bounds = boundary::periodic;
  const auto r =
      std::visit([&](const auto& s) { return solve(s, o.y, in.a, in.b, so); }, in.doc.shape);
  json_t j;
  j["roots"] = json_numbers(r.roots);
  json_t iv = json_t::array();
  for (const auto& i : r.intervals) iv.push_back(json_numbers(std::vector<double>{i.lo, i.hi}));
  j["intervals"] = std::move(iv);
  // csv: one row per result, kind,lo,hi (a root has lo = hi)
  std::string csv = "kind,lo,hi\n";
  for (double x : r.roots) csv += "root," + format_number(x) + "," + format_number(x) + "\n";
  for (const auto& i : r.intervals)
    csv += "interval," + format_number(i.lo) + "," + format_number(i.hi) + "\n";
  std::vector<std::string> ivs;
  for (const auto& i : r.intervals)
    ivs.push_back("[" + format_number(i.lo) + ", " + format_number(i.hi) + "]");
  write_parameter_result(
      o, j, csv, "roots: " + number_list(r.roots, ", ") + "\nintervals: " + join(ivs, ", ") + "\n");
}

}  // namespace

void register_solve_command(CLI::App& app) {
  auto o = std::make_shared<solve_cli_options>();
  auto* sub = add_parameter_command(
      app, "solve", "parameters where a 1-D spline document takes a value (roots of s - y)", *o,
      "for a curve: the coordinate (0, 1, ...) that takes the value");
  add_number_option(sub, "--y", o->y, "the value to solve for")->required()->type_name("V");
  add_calculus_boundary_option(sub, o->boundary);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
