// SPDX-License-Identifier: MIT
// splinekit surface loft C1 C2 ... [--degree Q]: the skinned surface through section curves
// (surface_primitives.hpp loft; u along the sections, v across them), as a surface document.

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <splinekit/surface_primitives.hpp>
#include <vector>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_loft_options {
  std::vector<std::string> sections;
  std::optional<int> degree;  // default: 3, or sections - 1 when fewer than 4
  std::string output;
};

void run(const surface_loft_options& o) {
  std::vector<nurbs<double>> sections;
  for (const auto& path : o.sections) sections.push_back(load_nurbs_curve(path));
  const int k = static_cast<int>(sections.size());
  if (o.degree && k >= 2 && (*o.degree < 1 || *o.degree >= k))
    throw usage_error(fmt::format(
        "--degree {}: must lie in 1..{} for {} sections (1..sections - 1)", *o.degree, k - 1, k));
  write_surface_output(
      o.output, loft<double>(sections, o.degree.value_or(std::max(1, std::min(3, k - 1)))), "loft");
}

}  // namespace

void register_surface_loft_command(CLI::App& group) {
  auto o = std::make_shared<surface_loft_options>();
  auto* sub = group.add_subcommand(
      "loft", "the skinned (lofted) surface through section curves, as a surface document");
  sub->add_option("sections", o->sections, "the section curves in order (curve documents)")
      ->required()
      ->type_name("C1.json C2.json ...");
  sub->add_option("--degree,-q", o->degree,
                  "degree across the sections (v), 1 to sections - 1; default 3, lowered to "
                  "sections - 1 when fewer are given")
      ->type_name("Q");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
