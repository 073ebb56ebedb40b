// SPDX-License-Identifier: MIT
// splinekit smooth: the cubic smoothing spline (the library's smoothing.hpp) of data points,
// with lambda given (--lambda) or chosen by generalized cross-validation (--gcv), printed as
// a spline document whose "meta" holds the lambda used and the GCV numbers.

#include <fmt/format.h>

#include <memory>
#include <optional>
#include <splinekit/parameterization.hpp>
#include <splinekit/smoothing.hpp>

#include "commands.hpp"
#include "common.hpp"
#include "data_input.hpp"
#include "io/points.hpp"

namespace splinekit::cli {

namespace {

struct smooth_options {
  std::string data;
  std::optional<double> lambda;
  bool gcv = false;
  std::string search = "scipy";
  long weights_column = -1;
  bool function = false;
  bool closed = false;           // periodic smoothing: a closed curve, or --function with --period
  std::optional<double> period;  // --function --closed: the period T
  std::string parameterization = "chord";
  bool parameterization_given = false, search_given = false;
  std::string output;
};

void run(const smooth_options& o) {
  if (o.lambda.has_value() == o.gcv)
    throw usage_error("smooth: give exactly one of --lambda L and --gcv");
  if (o.lambda && !(*o.lambda >= 0))
    throw usage_error(fmt::format("--lambda {} must be >= 0", format_number(*o.lambda)));
  if (o.search_given && !o.gcv) throw usage_error("--gcv-search needs --gcv");
  if (o.function && o.parameterization_given)
    throw usage_error(
        "--parameterization sets curve parameters; with --function the parameters are x");
  if (o.period && !o.closed) throw usage_error("--period needs --closed");
  if (o.closed && o.function && !o.period)
    throw usage_error("--closed --function needs --period T (the sites lie in [x_0, x_0 + T))");
  if (o.period && !(*o.period > 0))
    throw usage_error(fmt::format("--period {} must be > 0", format_number(*o.period)));
  const input in = read_input(o.data);
  const auto table = read_points(in);
  const long wc = o.weights_column;
  const std::vector<double> weights =
      weights_column(table, in.name, wc, o.function, /*positive=*/true);
  json_t meta;
  meta["method"] = "smoothing";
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
    const auto kind = o.parameterization == "uniform" ? parameterization::uniform
                      : o.parameterization == "chord" ? parameterization::chord_length
                                                      : parameterization::centripetal;
    // a closed curve's parameters: over the closed polygon, in [0, 1) (period 1)
    x = o.closed ? detail::closed_curve_sites(std::span<const double>(y), dim, kind)
                 : curve_parameters(std::span<const double>(y), dim, kind);
    meta["parameterization"] = o.parameterization;
  }
  const std::span<const double> xs(x), ys(y), ws(weights);
  smoothing_options so;
  so.search = o.search == "log" ? gcv_search::log_scan : gcv_search::scipy;
  const double period = o.function ? o.period.value_or(0.0) : 1.0;
  if (o.closed) {
    meta["closed"] = true;
    meta["period"] = period;
  }
  const auto r =
      o.closed ? (o.gcv ? smoothing_spline_periodic_gcv<double>(xs, ys, dim, period, ws, so)
                        : smoothing_spline_periodic<double>(xs, ys, dim, *o.lambda, period, ws))
      : o.gcv  ? smoothing_spline_gcv<double>(xs, ys, dim, ws, so)
               : smoothing_spline<double>(xs, ys, dim, *o.lambda, ws);
  meta["lambda"] = r.lambda;
  if (o.gcv) meta["gcv_search"] = o.search;
  meta["gcv"] = r.gcv;
  meta["dof"] = r.dof;
  meta["residual"] = r.residual;
  meta["condition"] = r.condition;
  write_output(o.output, dump_json(document_json(r.spline, meta)));
}

}  // namespace

void register_smooth_command(CLI::App& app) {
  auto o = std::make_shared<smooth_options>();
  auto* sub = app.add_subcommand(
      "smooth", "cubic smoothing spline of data points (lambda given or by GCV), as a document");
  sub->add_option("data", o->data, "points: CSV or JSON file (default stdin)")->type_name("DATA");
  add_number_option(sub, "--lambda", o->lambda,
                    "the smoothing parameter (>= 0; SciPy's make_smoothing_spline lam)");
  sub->add_flag("--gcv", o->gcv, "choose lambda by generalized cross-validation");
  sub->add_option("--gcv-search", o->search,
                  "scipy: SciPy 1.10's bounded search on (0, n) (default); log: scale-free")
      ->check(CLI::IsMember({"scipy", "log"}));
  sub->add_option("--weights-column", o->weights_column,
                  "0-based column of positive weights (not squared, as SciPy)")
      ->type_name("K");
  sub->add_flag("--function", o->function, "first column is x, the others y(x)");
  sub->add_flag("--closed", o->closed,
                "periodic smoothing: a closed curve (points not repeated), or with --function "
                "a periodic function (with --period); evaluate with --boundary periodic");
  add_number_option(sub, "--period", o->period,
                    "--closed --function: the period T (sites in [x_0, x_0 + T), not repeated)");
  sub->add_option("--parameterization", o->parameterization,
                  "curve parameters: uniform|chord|centripetal (default chord)")
      ->check(CLI::IsMember({"uniform", "chord", "centripetal"}));
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o, sub] {
    o->parameterization_given = sub->count("--parameterization") > 0;
    o->search_given = sub->count("--gcv-search") > 0;
    run(*o);
  });
}

}  // namespace splinekit::cli
