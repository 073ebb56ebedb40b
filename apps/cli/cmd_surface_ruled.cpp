// SPDX-License-Identifier: MIT
// splinekit surface ruled C1 C2: the ruled surface (1 - v) C1(u) + v C2(u) between two curves
// made compatible (surface_primitives.hpp ruled_surface), as a surface document.

#include <memory>
#include <splinekit/surface_primitives.hpp>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_ruled_options {
  std::string first, second;
  std::string output;
};

void run(const surface_ruled_options& o) {
  const auto a = load_nurbs_curve(o.first);
  const auto b = load_nurbs_curve(o.second);
  write_surface_output(o.output, ruled_surface<double>(a, b), "ruled");
}

}  // namespace

void register_surface_ruled_command(CLI::App& group) {
  auto o = std::make_shared<surface_ruled_options>();
  auto* sub = group.add_subcommand(
      "ruled", "the ruled surface between two curves (v = 0: C1, v = 1: C2) as a surface document");
  sub->add_option("c1", o->first, "the curve at v = 0 (a curve document)")
      ->required()
      ->type_name("C1.json");
  sub->add_option("c2", o->second, "the curve at v = 1 (a curve document)")
      ->required()
      ->type_name("C2.json");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
