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

struct solve_cli_options {
  std::string spline;
  double y = 0;
  std::optional<double> from, to;
  std::optional<int> component;
  std::string boundary = "error";
  output_format format = output_format::text;
  std::string output;
};

void run(const solve_cli_options& o) {
  const document doc = load_document(o.spline);
  const bool periodic = o.boundary == "periodic";
  const auto range =
      calculus_range(doc, o.spline == "-" ? "<stdin>" : o.spline, o.from, o.to, periodic);
  // not a structured binding: the lambdas below capture a and b (Clang 14 cannot)
  const double a = range.first, b = range.second;
  solve_options so;
  so.component = component_of(doc, o.component, "solve");
  if (periodic) so.bounds = boundary::periodic;
  const auto r = std::visit([&](const auto& s) { return solve(s, o.y, a, b, so); }, doc.shape);
  std::string out;
  if (o.format == output_format::json) {
    json_t j;
    j["roots"] = json_numbers(r.roots);
    json_t iv = json_t::array();
    for (const auto& i : r.intervals) iv.push_back(json_numbers(std::vector<double>{i.lo, i.hi}));
    j["intervals"] = std::move(iv);
    out = dump_json(j);
  } else if (o.format == output_format::csv) {
    // one row per result: kind,lo,hi (a root has lo = hi)
    out = "kind,lo,hi\n";
    for (double x : r.roots) out += "root," + format_number(x) + "," + format_number(x) + "\n";
    for (const auto& i : r.intervals)
      out += "interval," + format_number(i.lo) + "," + format_number(i.hi) + "\n";
  } else {
    out = "roots: " + number_list(r.roots, ", ") + "\n";
    std::vector<std::string> iv;
    for (const auto& i : r.intervals)
      iv.push_back("[" + format_number(i.lo) + ", " + format_number(i.hi) + "]");
    out += "intervals: " + join(iv, ", ") + "\n";
  }
  write_output(o.output, out);
}

}  // namespace

void register_solve_command(CLI::App& app) {
  auto o = std::make_shared<solve_cli_options>();
  auto* sub = app.add_subcommand(
      "solve", "parameters where a 1-D spline document takes a value (roots of s - y)");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  add_number_option(sub, "--y", o->y, "the value to solve for")->required()->type_name("V");
  add_range_options(sub, o->from, o->to);
  sub->add_option("--component", o->component,
                  "for a curve: the coordinate (0, 1, ...) that takes the value")
      ->type_name("J");
  add_calculus_boundary_option(sub, o->boundary);
  add_format_option(sub, o->format);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
