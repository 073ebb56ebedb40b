// SPDX-License-Identifier: MIT
// splinekit arc: an exact circular arc as a NURBS document.

#include <memory>
#include <splinekit/conics.hpp>

#include "cad_common.hpp"
#include "commands.hpp"

namespace splinekit::cli {

namespace {

struct arc_options {
  std::string center, output;
  double radius = 0, from = 0, to = 360;
};

}  // namespace

void register_arc_command(CLI::App& app) {
  auto o = std::make_shared<arc_options>();
  auto* sub = app.add_subcommand("arc", "an exact circular arc as a NURBS document");
  sub->add_option("--center", o->center, "center X,Y")->required()->type_name("X,Y");
  add_number_option(sub, "--radius,-r", o->radius, "radius")->required()->type_name("R");
  add_angles(sub, o->from, o->to, true);
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] {
    const auto c = parse_point(o->center, "--center", 2);
    const curve arc =
        circular_arc<double>({c[0], c[1]}, o->radius, o->from, o->to, angle_unit::degrees);
    write_output(o->output, dump_json(document_json(arc)));
  });
}

}  // namespace splinekit::cli
