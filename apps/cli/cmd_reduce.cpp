// SPDX-License-Identifier: MIT
// splinekit reduce: global knot removal (fit_auto.hpp's reduce_knots): the same curve with as
// many interior knots removed as keep it within --tolerance T of the original everywhere.

#include <memory>
#include <optional>
#include <splinekit/fit_auto.hpp>

#include "commands.hpp"
#include "common.hpp"

namespace splinekit::cli {

namespace {

struct reduce_options {
  std::string spline;
  double tolerance = 0;
  std::string output;
};

void run(const reduce_options& o) {
  const document doc = load_document(o.spline);
  const auto form = bspline_form(doc.shape, "reduce");
  const auto* b = std::get_if<bspline<double>>(&form);
  if (b == nullptr)
    throw data_error(o.spline +
                     ": reduce works on non-rational curves (bspline, bezier); this is a NURBS");
  const auto r = reduce_knots(*b, o.tolerance);
  json_t meta;
  meta["method"] = "knot removal";
  meta["tolerance"] = o.tolerance;
  meta["max_error"] = r.max_error;
  meta["removed"] = r.removed;
  meta["control_points"] = r.curve.control_points().size() / r.curve.dim();
  write_output(o.output, dump_json(document_json(r.curve, meta)));
}

}  // namespace

void register_reduce_command(CLI::App& app) {
  auto o = std::make_shared<reduce_options>();
  auto* sub = app.add_subcommand(
      "reduce", "remove knots of a B-spline while it stays within a tolerance (data reduction)");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  add_number_option(sub, "--tolerance", o->tolerance,
                    "the largest distance the curve may move anywhere")
      ->required();
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
