// SPDX-License-Identifier: MIT
// splinekit reduce-degree: the curve one degree lower within --tolerance; "meta" gives the bound.

#include <memory>

#include "cad_common.hpp"
#include "commands.hpp"

namespace splinekit::cli {

namespace {

struct reduce_degree_options {
  std::string spline, output;
  double tolerance = 0;
};

void run(const reduce_degree_options& o) {
  const document doc = load_document(o.spline);
  json_t meta;
  const auto out = [&](const auto& r) {
    meta["reduce_degree"]["tolerance"] = json_number(o.tolerance);
    meta["reduce_degree"]["error_bound"] = json_number(r.error_bound);
    return document_json(r.curve, meta);
  };
  const auto* z = std::get_if<bezier<double>>(&doc.shape);
  const json_t j =
      z != nullptr
          ? out(reduce_degree(*z, o.tolerance))
          : out(reduce_degree(polynomial_bspline(doc.shape, "reduce-degree"), o.tolerance));
  write_output(o.output, dump_json(j));
}

}  // namespace

void register_reduce_degree_command(CLI::App& app) {
  auto o = std::make_shared<reduce_degree_options>();
  auto* sub = app.add_subcommand(
      "reduce-degree", "lower the degree by one within a tolerance (Bézier, B-spline, ppoly)");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  add_number_option(sub, "--tolerance,-t", o->tolerance,
                    "largest distance allowed between the curve and the result")
      ->required()
      ->type_name("T");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
