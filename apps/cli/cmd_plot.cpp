// SPDX-License-Identifier: MIT
// splinekit plot: an SVG picture of a spline document (a PNG through rsvg-convert).

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <variant>

#include "commands.hpp"
#include "common.hpp"
#include "plot.hpp"

namespace splinekit::cli {

namespace {

struct plot_cmd_options {
  std::string spline;
  std::string output;
  bool basis = false, no_hull = false, no_polygon = false, no_knots = false;
  std::string title;
  int width = 720, height = 540;
};

void run(const plot_cmd_options& o) {
  if (o.width < 100 || o.height < 100 || o.width > 10000 || o.height > 10000)
    throw usage_error("--width and --height must lie in 100..10000");
  const bool png = png_output(o.output);
  const document doc = load_document(o.spline);
  if (o.basis && std::holds_alternative<ppoly<double>>(doc.shape))
    throw usage_error(
        "--basis: a piecewise-polynomial document has no basis functions to draw; convert it "
        "first (splinekit convert SPLINE.json --to bspline)");
  plot_options po;
  po.title = o.title.empty()
                 ? fmt::format("{} of degree {}", form_name(doc.shape), curve_degree(doc.shape))
                 : o.title;
  const auto d = curve_domain(doc.shape);
  po.subtitle = fmt::format("{}-D, domain [{}, {}]", curve_dim(doc.shape), format_number(d.lo),
                            format_number(d.hi));
  po.width = o.width;
  po.height = o.height + (o.basis ? 200 : 0);
  po.basis = o.basis;
  plot_layer layer{doc.shape, "", !o.no_polygon, !o.no_hull, !o.no_knots};
  write_picture(o.output, plot_svg({layer}, po), png);
}

}  // namespace

void register_plot_command(CLI::App& app) {
  auto o = std::make_shared<plot_cmd_options>();
  auto* sub = app.add_subcommand(
      "plot", "SVG of a curve: control polygon, convex hulls, knots, optional basis panel");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  sub->add_option("-o,--output", o->output, "SVG file (or .png with rsvg-convert); default stdout")
      ->type_name("FILE");
  sub->add_flag("--basis", o->basis, "add a panel with the basis functions");
  sub->add_flag("--no-hull", o->no_hull, "do not draw the convex hulls");
  sub->add_flag("--no-polygon", o->no_polygon, "do not draw the control polygon");
  sub->add_flag("--no-knots", o->no_knots, "do not mark the knots on the curve");
  sub->add_option("--title", o->title, "title text");
  sub->add_option("--width", o->width, "width in pixels (default 720)");
  sub->add_option("--height", o->height, "height of the curve panel in pixels (default 540)");
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
