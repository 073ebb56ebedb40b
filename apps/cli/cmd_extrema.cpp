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

struct extrema_cli_options : parameter_command_options {
  bool ends = false;
};

void run(const extrema_cli_options& o) {
  // a named struct, not a structured binding: the lambda below captures it (Clang 14 cannot)
  const parameter_command_input in = read_parameter_input(o, "extrema");
  extrema_options eo;
  eo.component = in.component;
  eo.ends = o.ends;
  const auto r =
      std::visit([&](const auto& s) { return extrema(s, in.a, in.b, eo); }, in.doc.shape);
  json_t j;
  j["minima"] = json_numbers(r.minima);
  j["maxima"] = json_numbers(r.maxima);
  // csv: one row per extremum, in parameter order: kind,u
  std::vector<std::pair<double, const char*>> rows;
  for (double x : r.minima) rows.emplace_back(x, "minimum");
  for (double x : r.maxima) rows.emplace_back(x, "maximum");
  std::sort(rows.begin(), rows.end());
  std::string csv = "kind,u\n";
  for (const auto& [u, k] : rows) csv += std::string(k) + "," + format_number(u) + "\n";
  write_parameter_result(
      o, j, csv,
      "minima: " + number_list(r.minima, ", ") + "\nmaxima: " + number_list(r.maxima, ", ") + "\n");
}

}  // namespace

void register_extrema_command(CLI::App& app) {
  auto o = std::make_shared<extrema_cli_options>();
  auto* sub = add_parameter_command(
      app, "extrema", "parameters of the local minima and maxima of a 1-D spline document", *o,
      "for a curve: the coordinate (0, 1, ...) whose extrema are wanted");
  sub->add_flag("--ends", o->ends,
                "count the ends of the range too (a minimum where the function rises away "
                "from an end, a maximum where it falls away)");
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
