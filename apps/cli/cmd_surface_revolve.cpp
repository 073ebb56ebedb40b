// SPDX-License-Identifier: MIT
// splinekit surface revolve CURVE --axis "p;d" [--angle A]: the surface of revolution of a
// profile curve (surface_primitives.hpp revolve) as a surface document.

#include <fmt/format.h>

#include <memory>
#include <numbers>
#include <splinekit/surface_primitives.hpp>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_revolve_options {
  std::string curve;
  std::string axis;
  double angle = 360;
  std::string output;
};

void run(const surface_revolve_options& o) {
  const auto [point, direction] = parse_point_direction(o.axis, "--axis");
  if (!(o.angle > 0 && o.angle <= 360))
    throw usage_error(fmt::format("--angle {}: must lie in (0, 360] degrees", o.angle));
  const auto profile = load_nurbs_curve(o.curve);
  write_surface_output(o.output,
                       revolve<double>(profile, point, direction, o.angle * std::numbers::pi / 180),
                       "revolve");
}

}  // namespace

void register_surface_revolve_command(CLI::App& group) {
  auto o = std::make_shared<surface_revolve_options>();
  auto* sub = group.add_subcommand(
      "revolve", "the surface swept by rotating a curve about an axis, as a surface document");
  sub->add_option("curve", o->curve, "the profile: a curve document (JSON; - for stdin)")
      ->required()
      ->type_name("CURVE.json");
  sub->add_option("--axis", o->axis, "the axis: a point on it and its direction")
      ->required()
      ->type_name("PX,PY,PZ;DX,DY,DZ");
  add_number_option(sub, "--angle", o->angle,
                    "sweep in degrees, (0, 360], counter-clockwise about the axis; default 360");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
