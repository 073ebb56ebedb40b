// SPDX-License-Identifier: MIT
// splinekit gltf export DOC... -o FILE.gltf|FILE.glb, splinekit gltf import FILE: animation
// channels between splinekit documents (curves for translation/scale, rotation documents)
// and glTF 2.0 files (exchange/gltf.hpp; docs/gltf.md).

#include <fmt/format.h>

#include <memory>

#include "commands.hpp"
#include "common.hpp"
#include "exchange/gltf.hpp"
#include "io/rotation_document.hpp"

namespace splinekit::cli {

namespace {

struct gltf_options {
  std::vector<std::string> docs;
  std::string nodes, path = "translation", output, file;
  double tolerance = 1e-6;
};

void run_export(const gltf_options& o) {
  if (o.output.empty() || o.output == "-")
    throw usage_error("gltf export needs -o FILE.gltf or FILE.glb (the output is a file)");
  const auto names = split(o.nodes, ',');
  if (!names.empty() && names.size() != o.docs.size())
    throw usage_error(
        fmt::format("--node has {} names for {} documents", names.size(), o.docs.size()));
  gltf_path curve_path = gltf_path::translation;
  if (o.path == "scale")
    curve_path = gltf_path::scale;
  else if (o.path != "translation")
    throw usage_error(
        fmt::format("--path {}: expected translation or scale (rotation documents "
                    "are rotation channels by themselves)",
                    o.path));
  std::vector<animation_channel> channels;
  for (std::size_t i = 0; i < o.docs.size(); ++i) {
    const input in = read_input(o.docs[i]);
    animation_channel c;
    c.node = names.empty() ? "node" + std::to_string(i) : std::string(names[i]);
    c.tolerance = o.tolerance;
    if (is_rotation_document(in)) {
      c.path = gltf_path::rotation;
      c.value = read_rotation_document(in).spline();
    } else {
      c.path = curve_path;
      c.value = read_document(in).shape;
    }
    channels.push_back(std::move(c));
  }
  write_gltf(channels, o.output);
}

void run_import(const gltf_options& o) {
  const auto channels = read_gltf(read_input(o.file));
  json_t out = json_t::array();
  for (const auto& c : channels) {
    json_t j;
    j["node"] = c.node;
    j["path"] = to_string(c.path);
    j["interpolation"] = to_string(c.sampler.interpolation);
    if (const auto* r = std::get_if<rotation_spline<double>>(&c.value))
      j["document"] = rotation_document_json(rotation_document_of(*r));
    else
      j["document"] = document_json(std::get<curve>(c.value));
    out.push_back(std::move(j));
  }
  json_t doc;
  doc["channels"] = std::move(out);
  write_output(o.output, dump_json(doc));
}

}  // namespace

void register_gltf_command(CLI::App& app) {
  auto o = std::make_shared<gltf_options>();
  auto* sub = app.add_subcommand("gltf", "glTF 2.0 animation files (docs/gltf.md)");
  sub->require_subcommand(1);
  auto* ex = sub->add_subcommand("export", "documents as animation channels of a .gltf/.glb");
  ex->add_option("docs", o->docs, "curve documents (3-D) and rotation documents")
      ->required()
      ->type_name("DOC...");
  ex->add_option("--node", o->nodes, "node names, one per document (default node0, node1, ...)")
      ->type_name("A,B,...");
  ex->add_option("--path", o->path, "what the curve documents animate: translation|scale")
      ->default_str("translation");
  add_number_option(ex, "--tolerance", o->tolerance,
                    "max error where a form is sampled (distance; radians for rotations)");
  add_output_option(ex, o->output);
  ex->callback([o] { run_export(*o); });
  auto* im = sub->add_subcommand("import", "the animation channels of a .gltf/.glb as documents");
  im->add_option("file", o->file, "a .gltf (embedded buffers) or .glb file")
      ->required()
      ->type_name("FILE");
  add_output_option(im, o->output);
  im->callback([o] { run_import(*o); });
}

}  // namespace splinekit::cli
