// SPDX-License-Identifier: MIT
// splinekit extend: a curve extended by one span to a point, with C0, C1 or C2 continuity.

#include <memory>

#include "cad_common.hpp"
#include "commands.hpp"

namespace splinekit::cli {

namespace {

struct extend_options {
  std::string spline, point, output, continuity = "c1", at = "end";
};

void run(const extend_options& o) {
  const document doc = load_document(o.spline);
  const auto s = polynomial_bspline(doc.shape, "extend");
  const auto q = parse_point(o.point, "--to", s.dim());
  const curve r = extend(s, std::span<const double>(q), parse_continuity(o.continuity),
                         o.at == "start" ? curve_end::start : curve_end::end);
  write_output(o.output, dump_json(document_json(r)));
}

}  // namespace

void register_extend_command(CLI::App& app) {
  auto o = std::make_shared<extend_options>();
  auto* sub = app.add_subcommand("extend", "extend a curve by one span to a point");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  sub->add_option("--to", o->point, "the new end point X,Y,...")->required()->type_name("P");
  add_continuity_option(sub, o->continuity, {"c0", "c1", "c2"},
                        "continuity at the old end: c0, c1 (default), c2");
  sub->add_option("--at", o->at, "which end: end (default) or start")
      ->check(CLI::IsMember({"start", "end"}))
      ->type_name("END");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
