// SPDX-License-Identifier: MIT
// splinekit surface split: two surfaces that together are the given one, split at u = T or
// v = T → {"left": surface document, "right": surface document}.

#include <memory>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_split_options {
  std::string document;
  char direction = 'u';
  double at = 0;
  std::string output;
};

void run(const surface_split_options& o) {
  const surface_document doc = load_surface_document(o.document);
  const auto [l, r] = std::visit(
      [&](const auto& s) -> std::pair<surface, surface> {
        auto parts = o.direction == 'u' ? s.split_u(o.at) : s.split_v(o.at);
        return {std::move(parts.first), std::move(parts.second)};
      },
      doc.shape);
  json_t both;
  both["left"] = surface_document_json(l, doc.meta);
  both["right"] = surface_document_json(r, doc.meta);
  write_output(o.output, dump_json(both));
}

}  // namespace

void register_surface_split_command(CLI::App& group) {
  auto o = std::make_shared<surface_split_options>();
  auto* sub = group.add_subcommand("split", "split a surface at u = T or v = T into two documents");
  sub->add_option("surface", o->document, "surface document (JSON; - for stdin)")
      ->required()
      ->type_name("SURFACE.json");
  add_direction_option(sub, o->direction);
  add_number_option(sub, "--at", o->at, "split parameter, strictly inside the domain")
      ->required()
      ->type_name("T");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
