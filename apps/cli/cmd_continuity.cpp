// SPDX-License-Identifier: MIT
// splinekit continuity: the C^k and G^k order reached at each interior knot of a curve.

#include <memory>

#include "cad_common.hpp"
#include "commands.hpp"

namespace splinekit::cli {

namespace {

struct continuity_options {
  std::string spline, output;
  double tolerance = 1e-9;
  output_format format = output_format::text;
};

void run(const continuity_options& o) {
  if (!(o.tolerance >= 0))
    throw usage_error(fmt::format("--tolerance {} must be >= 0", o.tolerance));
  const document doc = load_document(o.spline);
  const auto k =
      std::visit([&](const auto& s) { return continuity_at_knots(s, o.tolerance); }, doc.shape);
  std::string out;
  if (o.format == output_format::json) {
    json_t j;
    j["tolerance"] = json_number(o.tolerance);
    j["knots"] = json_t::array();
    for (const auto& q : k) {
      json_t e;
      e["u"] = json_number(q.u);
      e["c"] = q.c;
      e["g"] = q.g;
      j["knots"].push_back(e);
    }
    out = dump_json(j);
  } else if (o.format == output_format::csv) {
    out = "u,c,g\n";
    for (const auto& q : k) out += fmt::format("{},{},{}\n", format_number(q.u), q.c, q.g);
  } else {
    std::vector<std::vector<std::string>> rows{{"u", "C", "G"}};
    for (const auto& q : k)
      rows.push_back({format_number(q.u), q.c < 0 ? "gap" : fmt::format("C{}", q.c),
                      q.g < 0 ? "gap" : fmt::format("G{}", q.g)});
    out = k.empty() ? "no interior knots\n" : aligned_table(rows);
  }
  write_output(o.output, out);
}

}  // namespace

void register_continuity_command(CLI::App& app) {
  auto o = std::make_shared<continuity_options>();
  auto* sub = app.add_subcommand("continuity",
                                 "the C^k and G^k continuity at each interior knot of a curve");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  add_number_option(sub, "--tolerance,-t", o->tolerance,
                    "relative tolerance of the derivative comparison (default 1e-9)")
      ->type_name("T");
  add_format_option(sub, o->format);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
