// SPDX-License-Identifier: MIT
// splinekit surface tessellate DOC --tolerance T -o mesh.obj|.stl|.ply: a triangle mesh of a
// 3-D surface document within the chord tolerance (surface_mesh.hpp).

#include <fmt/format.h>

#include <memory>
#include <splinekit/surface_mesh.hpp>
#include <sstream>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_tessellate_options {
  std::string document;
  double tolerance = 0;
  std::string mesh_format;
  bool no_normals = false;
  std::string output;
};

// obj, stl or ply: --mesh-format, else the output's extension.
std::string mesh_format_of(const surface_tessellate_options& o) {
  if (!o.mesh_format.empty()) return o.mesh_format;
  const auto dot = o.output.rfind('.');
  std::string ext = dot == std::string::npos ? "" : o.output.substr(dot + 1);
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "obj" || ext == "stl" || ext == "ply") return ext;
  throw usage_error(fmt::format(
      "-o '{}': cannot tell the mesh format from the name (.obj, .stl, .ply) — give --mesh-format",
      o.output));
}

void run(const surface_tessellate_options& o) {
  if (!(o.tolerance > 0))
    throw usage_error(fmt::format("--tolerance {}: must be positive", o.tolerance));
  const std::string format = mesh_format_of(o);
  const surface_document doc = load_surface_document(o.document);
  const auto mesh = std::visit(
      [&](const auto& s) {
        return tessellate(s, o.tolerance, {.normals = !o.no_normals && format != "stl"});
      },
      doc.shape);
  std::ostringstream out;
  if (format == "obj") {
    write_obj(out, mesh);
  } else if (format == "ply") {
    write_ply(out, mesh);
  } else {
    write_stl(out, mesh);
  }
  write_output(o.output, out.str());
}

}  // namespace

void register_surface_tessellate_command(CLI::App& group) {
  auto o = std::make_shared<surface_tessellate_options>();
  auto* sub = group.add_subcommand(
      "tessellate", "a triangle mesh (OBJ, binary STL, ASCII PLY) within a chord tolerance");
  sub->add_option("surface", o->document, "surface document (JSON; - for stdin)")
      ->required()
      ->type_name("SURFACE.json");
  add_number_option(sub, "--tolerance,-t", o->tolerance,
                    "the largest distance of the triangles from the surface")
      ->required();
  sub->add_option("--mesh-format", o->mesh_format, "obj|stl|ply (default: from -o's extension)")
      ->check(CLI::IsMember({"obj", "stl", "ply"}));
  sub->add_flag("--no-normals", o->no_normals, "leave out the vertex normals (OBJ, PLY)");
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
