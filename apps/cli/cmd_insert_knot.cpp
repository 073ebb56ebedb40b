// SPDX-License-Identifier: MIT
// splinekit insert-knot: the same curve with a knot inserted (Boehm), as a new document.

#include <memory>

#include "commands.hpp"
#include "common.hpp"

namespace splinekit::cli {

namespace {

struct insert_options {
  std::string spline;
  double knot = 0;
  int times = 1;
  std::string output;
};

void run(const insert_options& o) {
  if (o.times < 1) throw usage_error(fmt::format("--times {} must be >= 1", o.times));
  const document doc = load_document(o.spline);
  const auto form = bspline_form(doc.shape, "insert-knot");
  const curve result = std::visit(
      [&](const auto& s) -> curve {
        return s.insert_knot(o.knot, static_cast<std::size_t>(o.times));
      },
      form);
  write_output(o.output, dump_json(document_json(result)));
}

}  // namespace

void register_insert_knot_command(CLI::App& app) {
  auto o = std::make_shared<insert_options>();
  auto* sub = app.add_subcommand("insert-knot", "insert a knot into a B-spline or NURBS curve");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  add_number_option(sub, "--knot,--at,-u", o->knot, "the knot value (inside the domain)")
      ->required()
      ->type_name("U");
  sub->add_option("--times,-r", o->times, "how many times (default 1)")->type_name("R");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
