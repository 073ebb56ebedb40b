// SPDX-License-Identifier: MIT
// splinekit elevate: the same curve with its degree raised, as a new document.

#include <memory>

#include "commands.hpp"
#include "common.hpp"

namespace splinekit::cli {

namespace {

struct elevate_options {
  std::string spline;
  int times = 1;
  std::string output;
};

void run(const elevate_options& o) {
  if (o.times < 1) throw usage_error(fmt::format("--times {} must be >= 1", o.times));
  const document doc = load_document(o.spline);
  const auto t = static_cast<std::size_t>(o.times);
  curve result = doc.shape;
  if (const auto* z = std::get_if<bezier<double>>(&doc.shape)) {
    result = z->elevate(t);
  } else {
    const auto form = bspline_form(doc.shape, "elevate");
    result = std::visit([&](const auto& s) -> curve { return s.elevate(t); }, form);
  }
  write_output(o.output, dump_json(document_json(result)));
}

}  // namespace

void register_elevate_command(CLI::App& app) {
  auto o = std::make_shared<elevate_options>();
  auto* sub =
      app.add_subcommand("elevate", "raise the degree of a B-spline, NURBS or Bézier curve");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  sub->add_option("--times,-r", o->times, "raise the degree by R (default 1)")->type_name("R");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
