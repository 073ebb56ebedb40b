// SPDX-License-Identifier: MIT
// splinekit surface primitive sphere|cylinder|cone|torus|plane: the exact NURBS primitive
// (surface_primitives.hpp) as a surface document.

#include <fmt/format.h>

#include <array>
#include <memory>
#include <numbers>
#include <optional>
#include <splinekit/surface_primitives.hpp>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_primitive_options {
  std::string kind;
  std::optional<double> radius, height, minor_radius, top_radius, angle;
  std::string center, axis, reference, u_edge, v_edge;
  std::string output;
};

void run(const surface_primitive_options& o) {
  const std::string& k = o.kind;
  // Options a primitive does not take are usage errors, so a typo cannot go unnoticed.
  auto reject = [&](bool given, const char* name) {
    if (given) throw usage_error(fmt::format("{} does not apply to the {}", name, k));
  };
  const bool axisymmetric = k != "plane";
  reject(!axisymmetric && (o.radius || o.angle), "--radius/--angle");
  reject(!axisymmetric && (!o.axis.empty() || !o.reference.empty()), "--axis/--reference");
  reject(axisymmetric && (!o.u_edge.empty() || !o.v_edge.empty()), "--u-edge/--v-edge");
  reject(k != "cylinder" && k != "cone" && o.height.has_value(), "--height");
  reject(k != "torus" && o.minor_radius.has_value(), "--minor-radius");
  reject(k != "cone" && o.top_radius.has_value(), "--top-radius");
  const auto center = parse_vec3(o.center, "--center", {0, 0, 0});
  const surface_frame<double> f{center, parse_vec3(o.axis, "--axis", {0, 0, 1}),
                                parse_vec3(o.reference, "--reference", {0, 0, 0})};
  const double angle = o.angle.value_or(360.0) * std::numbers::pi / 180.0;
  if (o.angle && !(*o.angle > 0 && *o.angle <= 360))
    throw usage_error(fmt::format("--angle {}: must lie in (0, 360] degrees", *o.angle));
  const double r = o.radius.value_or(1.0);
  std::optional<surface> s;
  if (k == "sphere") {
    s = sphere_surface(r, f, angle);
  } else if (k == "cylinder") {
    s = cylinder_surface(r, o.height.value_or(1.0), f, angle);
  } else if (k == "cone") {
    s = cone_surface(r, o.height.value_or(1.0), f, angle, o.top_radius.value_or(0.0));
  } else if (k == "torus") {
    s = torus_surface(r, o.minor_radius.value_or(0.25), f, angle);
  } else {
    s = plane_surface(center, parse_vec3(o.u_edge, "--u-edge", {1, 0, 0}),
                      parse_vec3(o.v_edge, "--v-edge", {0, 1, 0}));
  }
  json_t meta;
  meta["primitive"] = k;
  write_output(o.output, dump_json(surface_document_json(*s, meta)));
}

}  // namespace

void register_surface_primitive_command(CLI::App& group) {
  auto o = std::make_shared<surface_primitive_options>();
  auto* sub = group.add_subcommand(
      "primitive", "an exact NURBS sphere, cylinder, cone, torus or plane as a surface document");
  sub->add_option("kind", o->kind, "sphere|cylinder|cone|torus|plane")
      ->required()
      ->check(CLI::IsMember({"sphere", "cylinder", "cone", "torus", "plane"}));
  add_number_option(sub, "--radius", o->radius,
                    "radius (torus: of the tube's centre circle); default 1");
  add_number_option(sub, "--height", o->height, "cylinder, cone: height along the axis; default 1");
  add_number_option(sub, "--minor-radius", o->minor_radius, "torus: tube radius; default 0.25");
  add_number_option(sub, "--top-radius", o->top_radius,
                    "cone: radius at the top (frustum); default 0");
  add_number_option(sub, "--angle", o->angle,
                    "sweep about the axis in degrees, (0, 360]; default 360");
  sub->add_option("--center", o->center,
                  "base centre (sphere, torus: centre; plane: corner); default 0,0,0")
      ->type_name("X,Y,Z");
  sub->add_option("--axis", o->axis, "axis direction; default 0,0,1")->type_name("X,Y,Z");
  sub->add_option("--reference", o->reference,
                  "direction of angle 0 (made perpendicular to the axis); default: x, or the "
                  "coordinate axis least aligned with the axis")
      ->type_name("X,Y,Z");
  sub->add_option("--u-edge", o->u_edge, "plane: the edge along u; default 1,0,0")
      ->type_name("X,Y,Z");
  sub->add_option("--v-edge", o->v_edge, "plane: the edge along v; default 0,1,0")
      ->type_name("X,Y,Z");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
