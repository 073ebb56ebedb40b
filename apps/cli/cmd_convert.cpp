// SPDX-License-Identifier: MIT
// splinekit convert: the same curve in another form — B-spline, Bézier segments, piecewise
// polynomial (all exact conversions of the library's convert.hpp) — or an SVG path.

#include <memory>
#include <splinekit/convert.hpp>

#include "commands.hpp"
#include "common.hpp"

namespace splinekit::cli {

namespace {

struct convert_options {
  std::string spline;
  std::string to;
  int samples = 32;
  output_format format = output_format::text;
  std::string output;
};

/// Bézier segments of any form (with weights for NURBS).
std::vector<bezier_piece<double>> bezier_pieces(const curve& c) {
  return std::visit([](const auto& s) { return s.bezier_segments(); }, c);
}

std::string svg_path(const curve& c, int samples) {
  const std::size_t dim = curve_dim(c);
  const bool graph = dim == 1;
  const auto xy = [&](double u, std::span<const double> p) {
    return graph ? format_number(u) + " " + format_number(p[0])
                 : format_number(p[0]) + " " + format_number(p[1]);
  };
  std::string d;
  const auto pieces = bezier_pieces(c);
  const bool polynomial = !std::holds_alternative<nurbs<double>>(c) && !graph;
  for (std::size_t s = 0; s < pieces.size(); ++s) {
    const auto& piece = pieces[s];
    const std::size_t n = piece.control_points.size() / dim;
    const auto cp = [&](std::size_t i) {
      return std::span<const double>(piece.control_points).subspan(i * dim, dim);
    };
    if (s == 0) d += "M " + xy(piece.range.lo, cp(0));
    if (polynomial && n >= 2 && n <= 4) {  // exact: SVG has linear, quadratic and cubic Béziers
      d += n == 2 ? " L" : (n == 3 ? " Q" : " C");
      for (std::size_t i = 1; i < n; ++i) d += " " + xy(0, cp(i));
    } else {  // rational, higher degree or a graph x(u): a polyline through sampled points
      for (int k = 1; k <= samples; ++k) {
        const double u = piece.range.lo + (piece.range.hi - piece.range.lo) * k / samples;
        const auto p = curve_eval(c, k == samples ? piece.range.hi : u);
        d += " L " + xy(u, p);
      }
    }
  }
  return d;
}

void run(const convert_options& o) {
  if (o.samples < 1 || o.samples > 100000) throw usage_error("--samples must lie in 1..100000");
  const document doc = load_document(o.spline);
  const curve& c = doc.shape;
  std::string out;
  if (o.to == "bspline") {
    if (const auto* p = std::get_if<ppoly<double>>(&c))
      out = dump_json(document_json(to_bspline(*p)));
    else
      out = std::visit([](const auto& s) { return dump_json(document_json(curve(s))); },
                       bspline_form(c, "convert --to bspline"));
  } else if (o.to == "bezier") {
    out = dump_json(bezier_segments_json(bezier_pieces(c), curve_dim(c)));
  } else if (o.to == "ppoly") {
    if (const auto* b = std::get_if<bspline<double>>(&c))
      out = dump_json(document_json(to_ppoly(*b)));
    else if (const auto* z = std::get_if<bezier<double>>(&c))
      out = dump_json(document_json(to_ppoly(*z)));
    else if (std::holds_alternative<ppoly<double>>(c))
      out = dump_json(document_json(c));
    else
      throw data_error(
          "convert --to ppoly: a NURBS curve is rational and has no piecewise-"
          "polynomial form (use --to bezier for rational Bézier segments)");
  } else {
    if (curve_dim(c) > 2)
      throw data_error(
          fmt::format("convert --to svg-path: the curve has {} dimensions; an SVG "
                      "path needs 1 (a graph) or 2",
                      curve_dim(c)));
    const std::string d = svg_path(c, o.samples);
    if (o.format == output_format::json) {
      json_t j;
      j["d"] = d;
      out = dump_json(j);
    } else {
      out = d + "\n";
    }
  }
  write_output(o.output, out);
}

}  // namespace

void register_convert_command(CLI::App& app) {
  auto o = std::make_shared<convert_options>();
  auto* sub = app.add_subcommand("convert", "convert a spline document to another form");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  sub->add_option("--to", o->to, "target: bspline|bezier|ppoly|svg-path")
      ->required()
      ->check(CLI::IsMember({"bspline", "bezier", "ppoly", "svg-path"}));
  sub->add_option("--samples", o->samples,
                  "svg-path: line segments per span where no exact SVG curve exists (default 32)");
  add_format_option(sub, o->format, {"text", "json"});
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
