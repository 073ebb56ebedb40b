// SPDX-License-Identifier: MIT
// splinekit surface elevate: the same surface with its degree along u or v raised → a
// surface document.

#include <fmt/format.h>

#include <memory>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_elevate_options {
  std::string document;
  char direction = 'u';
  int times = 1;
  std::string output;
};

void run(const surface_elevate_options& o) {
  if (o.times < 1) throw usage_error(fmt::format("--times {} must be >= 1", o.times));
  const surface_document doc = load_surface_document(o.document);
  const auto t = static_cast<std::size_t>(o.times);
  const surface r = std::visit(
      [&](const auto& s) -> surface {
        return o.direction == 'u' ? s.elevate_u(t) : s.elevate_v(t);
      },
      doc.shape);
  write_output(o.output, dump_json(surface_document_json(r, doc.meta)));
}

}  // namespace

void register_surface_elevate_command(CLI::App& group) {
  auto o = std::make_shared<surface_elevate_options>();
  auto* sub = group.add_subcommand("elevate", "raise the degree along u or v (same surface)");
  sub->add_option("surface", o->document, "surface document (JSON; - for stdin)")
      ->required()
      ->type_name("SURFACE.json");
  add_direction_option(sub, o->direction);
  sub->add_option("--times,-r", o->times, "raise the degree by R (default 1)")->type_name("R");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
