// SPDX-License-Identifier: MIT
// splinekit ellipse: an exact ellipse or elliptic arc as a NURBS document.

#include <memory>
#include <splinekit/conics.hpp>

#include "cad_common.hpp"
#include "commands.hpp"

namespace splinekit::cli {

namespace {

struct ellipse_options {
  std::string center, output;
  double rx = 0, ry = 0, rotation = 0, from = 0, to = 360;
};

}  // namespace

void register_ellipse_command(CLI::App& app) {
  auto o = std::make_shared<ellipse_options>();
  auto* sub = app.add_subcommand("ellipse", "an exact ellipse or elliptic arc as a NURBS document");
  sub->add_option("--center", o->center, "center X,Y")->required()->type_name("X,Y");
  add_number_option(sub, "--rx", o->rx, "semi-axis along the rotated x axis")
      ->required()
      ->type_name("RX");
  add_number_option(sub, "--ry", o->ry, "the other semi-axis")->required()->type_name("RY");
  add_number_option(sub, "--rotation", o->rotation, "rotation of the rx axis in degrees")
      ->type_name("DEG");
  add_angles(sub, o->from, o->to, false);
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] {
    const auto c = parse_point(o->center, "--center", 2);
    const curve e = ellipse_arc<double>({c[0], c[1]}, o->rx, o->ry, o->rotation, o->from, o->to,
                                        angle_unit::degrees);
    write_output(o->output, dump_json(document_json(e)));
  });
}

}  // namespace splinekit::cli
