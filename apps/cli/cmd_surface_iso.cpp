// SPDX-License-Identifier: MIT
// splinekit surface iso: the iso-parameter curve at u = T (a curve in v) or v = T (a curve
// in u), exact, → a curve document (bspline, or nurbs for a NURBS surface).

#include <memory>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_iso_options {
  std::string document;
  char direction = 'u';
  double at = 0;
  boundary policy = boundary::error;
  std::string output;
};

void run(const surface_iso_options& o) {
  const surface_document doc = load_surface_document(o.document);
  const curve c = std::visit(
      [&](const auto& s) -> curve {
        return o.direction == 'u' ? s.iso_u(o.at, o.policy) : s.iso_v(o.at, o.policy);
      },
      doc.shape);
  write_output(o.output, dump_json(document_json(c)));
}

}  // namespace

void register_surface_iso_command(CLI::App& group) {
  auto o = std::make_shared<surface_iso_options>();
  auto* sub = group.add_subcommand(
      "iso", "the iso-parameter curve u = T (--direction u) or v = T as a curve document");
  sub->add_option("surface", o->document, "surface document (JSON; - for stdin)")
      ->required()
      ->type_name("SURFACE.json");
  add_direction_option(sub, o->direction);
  add_number_option(sub, "--at", o->at, "the fixed parameter value")->required()->type_name("T");
  add_boundary_option(sub, o->policy);
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
