// SPDX-License-Identifier: MIT
// splinekit surface extrude CURVE --direction "dx,dy,dz": the extrusion S(u, v) = C(u) + v d,
// v in [0, 1] (surface_primitives.hpp extrude), as a surface document.

#include <memory>
#include <splinekit/surface_primitives.hpp>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_extrude_options {
  std::string curve;
  std::string direction;
  std::string output;
};

void run(const surface_extrude_options& o) {
  const auto d = parse_vec3(o.direction, "--direction");
  write_surface_output(o.output, extrude<double>(load_nurbs_curve(o.curve), d), "extrude");
}

}  // namespace

void register_surface_extrude_command(CLI::App& group) {
  auto o = std::make_shared<surface_extrude_options>();
  auto* sub = group.add_subcommand(
      "extrude", "the extrusion of a curve along a vector (v in [0, 1]) as a surface document");
  sub->add_option("curve", o->curve, "a curve document (JSON; - for stdin)")
      ->required()
      ->type_name("CURVE.json");
  sub->add_option("--direction", o->direction, "the extrusion vector (its length is the depth)")
      ->required()
      ->type_name("DX,DY,DZ");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
