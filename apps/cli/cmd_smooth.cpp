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
  const input in = read_input(o.data);
  const auto table = read_points(in);
  const long wc = o.weights_column;
  if (wc >= static_cast<long>(table.dim))
    throw usage_error(
        fmt::format("--weights-column {} does not exist: the rows of {} have {} "
                    "columns (0-based)",
                    wc, in.name, table.dim));
  if (o.function && wc == 0)
    throw usage_error("--weights-column 0 is the x column of --function data");
  std::vector<double> weights;
  if (wc >= 0)
    for (std::size_t i = 0; i < table.size(); ++i) {
      const double w = table.at(i, static_cast<std::size_t>(wc));
      // W^-1 enters the smoothing system: a zero weight is as invalid as a negative one.
      if (!(w > 0))
        throw data_error(fmt::format("{}:{}: weight {} in column {} must be positive", in.name,
                                     table.lines[i], format_number(w), wc));
      weights.push_back(w);
    }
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
    dim = table.dim - (wc >= 0 ? 1 : 0);
    if (dim == 0) throw data_error(in.name + ": no coordinates left besides the weights column");
    for (std::size_t i = 0; i < table.size(); ++i)
      for (std::size_t c = 0; c < table.dim; ++c)
        if (static_cast<long>(c) != wc) y.push_back(table.at(i, c));
    const auto kind = o.parameterization == "uniform" ? parameterization::uniform
                      : o.parameterization == "chord" ? parameterization::chord_length
                                                      : parameterization::centripetal;
    x = curve_parameters(std::span<const double>(y), dim, kind);
    meta["parameterization"] = o.parameterization;
  }
  const std::span<const double> xs(x), ys(y), ws(weights);
  smoothing_options so;
  so.search = o.search == "log" ? gcv_search::log_scan : gcv_search::scipy;
  const auto r = o.gcv ? smoothing_spline_gcv<double>(xs, ys, dim, ws, so)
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
