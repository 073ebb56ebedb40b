// SPDX-License-Identifier: MIT
// splinekit surface insert-knot: the same surface with a knot inserted along u or v (exact
// knot insertion on the rows or columns of the net) → a surface document.

#include <fmt/format.h>

#include <memory>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_insert_knot_options {
  std::string document;
  char direction = 'u';
  double at = 0;
  int times = 1;
  std::string output;
};

void run(const surface_insert_knot_options& o) {
  if (o.times < 1) throw usage_error(fmt::format("--times {} must be >= 1", o.times));
  const surface_document doc = load_surface_document(o.document);
  const auto t = static_cast<std::size_t>(o.times);
  const surface r = std::visit(
      [&](const auto& s) -> surface {
        return o.direction == 'u' ? s.insert_knot_u(o.at, t) : s.insert_knot_v(o.at, t);
      },
      doc.shape);
  write_output(o.output, dump_json(surface_document_json(r, doc.meta)));
}

}  // namespace

void register_surface_insert_knot_command(CLI::App& group) {
  auto o = std::make_shared<surface_insert_knot_options>();
  auto* sub = group.add_subcommand("insert-knot", "insert a knot along u or v (same surface)");
  sub->add_option("surface", o->document, "surface document (JSON; - for stdin)")
      ->required()
      ->type_name("SURFACE.json");
  add_direction_option(sub, o->direction);
  add_number_option(sub, "--at", o->at, "the knot to insert, inside the domain")
      ->required()
      ->type_name("T");
  sub->add_option("--times,-r", o->times, "insert it R times (default 1)")->type_name("R");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
