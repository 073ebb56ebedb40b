// SPDX-License-Identifier: MIT
// splinekit fit: the least-squares B-spline (the library's fit.hpp) of data points, printed as
// a spline document; with --smoothing S or --tolerance T the knots are chosen automatically
// (fit_auto.hpp) and the document's "meta" holds the residual or the max error reached.

#include <fmt/format.h>

#include <memory>
#include <optional>
#include <splinekit/fit.hpp>
#include <splinekit/fit_auto.hpp>
#include <splinekit/interpolate.hpp>
#include <splinekit/periodic.hpp>

#include "commands.hpp"
#include "common.hpp"
#include "data_input.hpp"
#include "io/points.hpp"

namespace splinekit::cli {

namespace {

struct fit_options {
  std::string data;
  int degree = 3;
  std::string knots;
  int control_points = 0;
  long weights_column = -1;
  bool function = false;
  bool closed = false;
  std::string parameterization = "chord";
  bool parameterization_given = false;
  std::string output;
  std::optional<double> smoothing, tolerance;
  bool pinned = false;                           // fit_pinned: the end points are the data's
  std::string start_derivative, end_derivative;  // --pinned: end first derivatives (dim values)
  std::size_t max_knots = 0, max_control_points = 0;  // budgets (0: none but the data's)
};

const char* status_name(smoothing_status s) {
  switch (s) {
    case smoothing_status::converged:
      return "converged";
    case smoothing_status::interpolating:
      return "interpolating";
    case smoothing_status::polynomial:
      return "polynomial";
    case smoothing_status::knot_budget:
      return "knot budget exhausted";
    case smoothing_status::iteration_failed:
      return "iteration on p failed";
    default:
      return "iteration limit reached";
  }
}

parameterization parameterization_of(const fit_options& o) {
  return o.parameterization == "uniform" ? parameterization::uniform
         : o.parameterization == "chord" ? parameterization::chord_length
                                         : parameterization::centripetal;
}

void run(const fit_options& o) {
  const int ways = (o.knots.empty() ? 0 : 1) + (o.control_points == 0 ? 0 : 1) +
                   (o.smoothing ? 1 : 0) + (o.tolerance ? 1 : 0);
  if (ways != 1)
    throw usage_error(
        "fit: give exactly one of --knots LIST, --control-points N, --smoothing S and "
        "--tolerance T");
  if (o.pinned && (o.smoothing || o.tolerance || o.closed))
    throw usage_error("--pinned goes with --knots or --control-points, not --closed");
  if (!o.pinned && (!o.start_derivative.empty() || !o.end_derivative.empty()))
    throw usage_error("--start-derivative and --end-derivative go with --pinned");
  if ((o.max_knots != 0 && !o.smoothing) || (o.max_control_points != 0 && !o.tolerance))
    throw usage_error("--max-knots goes with --smoothing, --max-control-points with --tolerance");
  if (o.tolerance && o.weights_column >= 0)
    throw usage_error("--weights-column weights residuals; --tolerance bounds every distance");
  if (o.control_points < 0) throw usage_error("--control-points must be positive");
  if (o.closed && (!o.knots.empty() || o.smoothing || o.tolerance))
    throw usage_error("fit --closed takes --control-points N (N equal spans over one period)");
  if (o.function && o.parameterization_given)
    throw usage_error(
        "--parameterization sets curve parameters; with --function the parameters are x");
  const input in = read_input(o.data);
  const auto table = read_points(in);
  const long wc = o.weights_column;
  const std::vector<double> weights =
      weights_column(table, in.name, wc, o.function, /*positive=*/false);
  json_t meta;
  meta["method"] = "least-squares";
  meta["degree"] = o.degree;
  std::vector<double> x, y;
  std::size_t dim = 0;
  if (o.function) {
    auto f = split_function(table, in.name, wc);
    x = std::move(f.x);
    y = std::move(f.y);
    dim = f.dim;
    meta["function"] = true;
  } else {
    y = curve_coordinates(table, in.name, wc, dim);
    x = curve_parameters(std::span<const double>(y), dim, parameterization_of(o));
    meta["parameterization"] = o.parameterization;
  }
  const std::span<const double> xs(x), ys(y), ws(weights);
  if (o.smoothing) {
    smoothing_fit_options so;
    so.max_knots = o.max_knots;
    const auto r = smoothing_fit<double>(xs, ys, dim, *o.smoothing, o.degree, ws, so);
    if (!r.reached())
      throw data_error(fmt::format(
          "the smoothing fit stopped with residual {} for --smoothing {} ({}, {} knots)",
          format_number(r.residual), format_number(*o.smoothing), status_name(r.status),
          r.spline.knots().size()));
    meta["method"] = "smoothing";
    meta["smoothing"] = *o.smoothing;
    meta["residual"] = r.residual;
    meta["status"] = status_name(r.status);
    meta["knots"] = r.spline.knots().size();
    write_output(o.output, dump_json(document_json(r.spline, meta)));
    return;
  }
  if (o.tolerance) {
    tolerance_fit_options to;
    to.max_control_points = o.max_control_points;
    const auto r = tolerance_fit<double>(xs, ys, dim, *o.tolerance, o.degree, to);
    meta["method"] = "tolerance";
    meta["tolerance"] = *o.tolerance;
    meta["max_error"] = r.max_error;
    meta["control_points"] = r.control_points();
    write_output(o.output, dump_json(document_json(r.spline, meta)));
    return;
  }
  if (o.pinned) {  // fit_pinned: ends through the first and last data, optional end slopes
    end_constraints<double> ends;
    const std::size_t m = xs.size();
    ends.start.emplace_back(ys.begin(), ys.begin() + static_cast<std::ptrdiff_t>(dim));
    ends.end.emplace_back(ys.end() - static_cast<std::ptrdiff_t>(dim), ys.end());
    auto derivative = [&](const std::string& text, const char* opt) {
      auto v = parse_option_list<double>(text, opt);
      if (v.size() != dim)
        throw usage_error(
            fmt::format("{} has {} values; the data have {} coordinates", opt, v.size(), dim));
      return v;
    };
    if (!o.start_derivative.empty())
      ends.start.push_back(derivative(o.start_derivative, "--start-derivative"));
    if (!o.end_derivative.empty())
      ends.end.push_back(derivative(o.end_derivative, "--end-derivative"));
    if (m == 0) throw data_error(in.name + ": no data");
    knot_vector<double> kv =
        o.knots.empty()
            ? fitting_knots<double>(xs, static_cast<std::size_t>(o.control_points), o.degree)
            : knot_vector<double>(parse_option_list<double>(o.knots, "--knots"), o.degree);
    const bspline<double> s = fit_pinned<double>(xs, ys, dim, std::move(kv), ends, ws);
    meta["pinned"] = true;
    write_output(o.output, dump_json(document_json(s, meta)));
    return;
  }
  if (o.closed) {  // periodic: N free coefficients, C^{degree-1} across the seam
    meta["periodic"] = true;
    const auto n = static_cast<std::size_t>(o.control_points);
    const bspline<double> s =
        o.function ? fit_periodic<double>(xs, ys, dim, n, o.degree, ws)
                   : fit_closed_curve<double>(ys, dim, n, o.degree, parameterization_of(o), ws);
    write_output(o.output, dump_json(document_json(s, meta)));
    return;
  }
  bspline<double> s =
      o.knots.empty()
          ? fit<double>(xs, ys, dim, static_cast<std::size_t>(o.control_points), o.degree, ws)
          : fit<double>(
                xs, ys, dim,
                knot_vector<double>(parse_option_list<double>(o.knots, "--knots"), o.degree), ws);
  write_output(o.output, dump_json(document_json(s, meta)));
}

}  // namespace

void register_fit_command(CLI::App& app) {
  auto o = std::make_shared<fit_options>();
  auto* sub = app.add_subcommand("fit", "least-squares B-spline of data points, as a document");
  sub->add_option("data", o->data, "points: CSV or JSON file (default stdin)")->type_name("DATA");
  sub->add_option("--degree,-p", o->degree, "degree (default 3)")->check(CLI::NonNegativeNumber);
  sub->add_option("--knots", o->knots, "the full knot vector (ends repeated)")->type_name("LIST");
  sub->add_option("--control-points,-n", o->control_points,
                  "number of control points (knots placed by The NURBS Book eq. 9.69)")
      ->type_name("N");
  sub->add_option("--weights-column", o->weights_column,
                  "0-based column of residual weights (as SciPy: they multiply the residuals)")
      ->type_name("K");
  sub->add_flag("--function", o->function, "first column is x, the others y(x)");
  sub->add_flag("--closed", o->closed,
                "periodic (functions: period [x_0, x_last]; curves: closed, points not repeated)");
  sub->add_option("--parameterization", o->parameterization,
                  "curve parameters: uniform|chord|centripetal (default chord)")
      ->check(CLI::IsMember({"uniform", "chord", "centripetal"}));
  sub->add_flag("--pinned", o->pinned,
                "with --knots or --control-points: the ends pinned to the first and last data "
                "point exactly (constrained least squares, fit_pinned)");
  sub->add_option("--start-derivative", o->start_derivative,
                  "--pinned: the first derivative at the start too (one value per coordinate)")
      ->type_name("LIST");
  sub->add_option("--end-derivative", o->end_derivative,
                  "--pinned: the first derivative at the end too (one value per coordinate)")
      ->type_name("LIST");
  add_number_option(sub, "--smoothing", o->smoothing,
                    "knots chosen as SciPy's splrep/splprep with s = S: residual sum of "
                    "(w (y - s(x)))^2 = S");
  add_number_option(sub, "--tolerance", o->tolerance,
                    "knots chosen so that every point is within distance T (fewest control "
                    "points found)");
  sub->add_option("--max-knots", o->max_knots,
                  "with --smoothing: at most N knots (an error names the residual reached)")
      ->type_name("N");
  sub->add_option("--max-control-points", o->max_control_points,
                  "with --tolerance: at most N control points (an error names the error reached)")
      ->type_name("N");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o, sub] {
    o->parameterization_given = sub->count("--parameterization") > 0;
    run(*o);
  });
}

}  // namespace splinekit::cli
