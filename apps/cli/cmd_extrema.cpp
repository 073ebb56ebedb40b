// SPDX-License-Identifier: MIT
// splinekit extrema: the parameters of the local minima and maxima of a 1-D spline document
// (a curve: coordinate --component), interior only unless --ends (calculus.hpp's extrema).

#include <algorithm>
#include <memory>
#include <optional>
#include <splinekit/calculus.hpp>

#include "calculus_common.hpp"
#include "commands.hpp"
#include "common.hpp"

namespace splinekit::cli {

namespace {

struct extrema_cli_options {
  std::string spline;
  std::optional<double> from, to;
  std::optional<int> component;
  bool ends = false;
  output_format format = output_format::text;
  std::string output;
};

void run(const extrema_cli_options& o) {
  const document doc = load_document(o.spline);
  const auto range = calculus_range(doc, o.spline == "-" ? "<stdin>" : o.spline, o.from, o.to);
  // not a structured binding: the lambdas below capture a and b (Clang 14 cannot)
  const double a = range.first, b = range.second;
  extrema_options eo;
  eo.component = component_of(doc, o.component, "extrema");
  eo.ends = o.ends;
  const auto r = std::visit([&](const auto& s) { return extrema(s, a, b, eo); }, doc.shape);
  std::string out;
  if (o.format == output_format::json) {
    json_t j;
    j["minima"] = json_numbers(r.minima);
    j["maxima"] = json_numbers(r.maxima);
    out = dump_json(j);
  } else if (o.format == output_format::csv) {
    // one row per extremum, in parameter order: kind,u
    std::vector<std::pair<double, const char*>> rows;
    for (double x : r.minima) rows.emplace_back(x, "minimum");
    for (double x : r.maxima) rows.emplace_back(x, "maximum");
    std::sort(rows.begin(), rows.end());
    out = "kind,u\n";
    for (const auto& [u, k] : rows) out += std::string(k) + "," + format_number(u) + "\n";
  } else {
    out = "minima: " + number_list(r.minima, ", ") + "\nmaxima: " + number_list(r.maxima, ", ") +
          "\n";
  }
  write_output(o.output, out);
}

}  // namespace

void register_extrema_command(CLI::App& app) {
  auto o = std::make_shared<extrema_cli_options>();
  auto* sub = app.add_subcommand(
      "extrema", "parameters of the local minima and maxima of a 1-D spline document");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  add_range_options(sub, o->from, o->to);
  sub->add_option("--component", o->component,
                  "for a curve: the coordinate (0, 1, ...) whose extrema are wanted")
      ->type_name("J");
  sub->add_flag("--ends", o->ends,
                "count the ends of the range too (a minimum where the function rises away "
                "from an end, a maximum where it falls away)");
  add_format_option(sub, o->format);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
