// SPDX-License-Identifier: MIT
// splinekit eval: points (or derivatives) of a spline document at given parameters.

#include <memory>

#include "commands.hpp"
#include "common.hpp"
#include "io/rotation_document.hpp"
#include "point_output.hpp"
#include "rotation_output.hpp"

namespace splinekit::cli {

namespace {

struct eval_options {
  std::string spline;
  std::string at;
  int derivative = 0;
  boundary policy = boundary::error;
  output_format format = output_format::text;
  std::string output;
};

void run(const eval_options& o) {
  if (o.derivative < 0) throw usage_error("--derivative must be >= 0");
  const auto us = parse_parameter_list(o.at, "--at");
  const input in = read_input(o.spline);
  // a rotation document (splinekit rotation) before the curve reader
  if (is_rotation_document(in)) {
    const auto r = read_rotation_document(in).spline();
    write_output(o.output, rotation_eval_output(r, us, o.derivative, o.policy, o.format));
    return;
  }
  const document doc = read_document(in);
  std::vector<std::vector<double>> pts;
  for (const double u : us) pts.push_back(curve_eval(doc.shape, u, o.derivative, o.policy));
  write_output(o.output,
               format_point_rows(us, pts, o.format,
                                 o.derivative > 0 ? fmt::format("d{}", o.derivative) : ""));
}

}  // namespace

void add_boundary_option(CLI::App* sub, boundary& b) {
  const std::map<std::string, boundary> map{{"error", boundary::error},
                                            {"clamp", boundary::clamp},
                                            {"extrapolate", boundary::extrapolate},
                                            {"periodic", boundary::periodic}};
  sub->add_option("--boundary", b, "outside the domain: error|clamp|extrapolate|periodic")
      ->transform(CLI::CheckedTransformer(map))
      ->default_str("error");
}

void register_eval_command(CLI::App& app) {
  auto o = std::make_shared<eval_options>();
  auto* sub = app.add_subcommand("eval", "evaluate a spline document at parameters");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  sub->add_option("--at", o->at, "parameters: a comma list or @FILE")
      ->required()
      ->type_name("LIST|@FILE");
  sub->add_option("--derivative,-k", o->derivative, "the K-th derivative")->type_name("K");
  add_boundary_option(sub, o->policy);
  add_format_option(sub, o->format);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
