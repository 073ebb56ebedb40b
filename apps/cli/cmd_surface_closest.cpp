// SPDX-License-Identifier: MIT
// splinekit surface closest DOC --point X,Y,Z: the global closest point of a surface
// (surface_geometry.hpp) as json {"u", "v", "point", "distance"}.

#include <fmt/format.h>

#include <memory>
#include <splinekit/surface_geometry.hpp>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_closest_options {
  std::string document;
  std::string point;
  std::string output;
};

void run(const surface_closest_options& o) {
  const auto p = parse_option_list<double>(o.point, "--point");
  const surface_document doc = load_surface_document(o.document);
  if (p.size() != surface_dim(doc.shape))
    throw usage_error(fmt::format("--point '{}': has {} coordinates, the surface has dim {}",
                                  o.point, p.size(), surface_dim(doc.shape)));
  const auto h = std::visit(
      [&](const auto& s) { return closest_point(s, std::span<const double>(p)); }, doc.shape);
  json_t j;
  j["u"] = h.u;
  j["v"] = h.v;
  j["point"] = json_numbers(h.point);
  j["distance"] = h.distance;
  write_output(o.output, dump_json(j));
}

}  // namespace

void register_surface_closest_command(CLI::App& group) {
  auto o = std::make_shared<surface_closest_options>();
  auto* sub = group.add_subcommand("closest", "the point of a surface nearest to a point");
  sub->add_option("surface", o->document, "surface document (JSON; - for stdin)")
      ->required()
      ->type_name("SURFACE.json");
  sub->add_option("--point", o->point, "the point")->required()->type_name("X,Y,Z");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
