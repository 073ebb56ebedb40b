// SPDX-License-Identifier: MIT
// splinekit surface eval: points (or partial derivatives) of a surface document at (u, v)
// pairs.

#include <fmt/format.h>

#include <memory>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_eval_options {
  std::string document;
  std::string at;
  std::string derivative = "0,0";
  boundary policy = boundary::error;
  output_format format = output_format::text;
  std::string output;
};

void run(const surface_eval_options& o) {
  const auto k = parse_option_list<double>(o.derivative, "--derivative");
  if (k.size() != 2 || k[0] < 0 || k[1] < 0 || k[0] != std::floor(k[0]) ||
      k[1] != std::floor(k[1]) || k[0] > 1000 || k[1] > 1000)
    throw usage_error(
        fmt::format("--derivative '{}': expected I,J (two orders >= 0)", o.derivative));
  const auto uv = parse_parameter_pairs(o.at, "--at");
  const surface_document doc = load_surface_document(o.document);
  const std::size_t d = surface_dim(doc.shape);
  std::vector<std::vector<double>> pts;
  for (std::size_t i = 0; i < uv.size(); ++i) {
    std::vector<double> p(d);
    try {
      std::visit(
          [&](const auto& s) {
            s.eval(uv[i][0], uv[i][1], p, static_cast<int>(k[0]), static_cast<int>(k[1]), o.policy);
          },
          doc.shape);
    } catch (const out_of_domain& e) {
      throw data_error(fmt::format("--at item {}: {}", i, e.what()));
    }
    pts.push_back(std::move(p));
  }
  std::string out;
  if (o.format == output_format::json) {
    json_t a = json_t::array();
    for (const auto& p : pts) a.push_back(json_numbers(p));
    json_t j;
    j["points"] = std::move(a);
    out = dump_json(j);
  } else {
    const char* sep = o.format == output_format::csv ? "," : " ";
    if (o.format == output_format::csv) {
      out += "u,v";
      for (std::size_t c = 0; c < d; ++c) out += fmt::format(",{}", "xyzw"[c < 4 ? c : 3]);
      out += "\n";
    }
    for (std::size_t i = 0; i < pts.size(); ++i) {
      out += format_number(uv[i][0]) + sep + format_number(uv[i][1]);
      for (const double x : pts[i]) out += sep + format_number(x);
      out += "\n";
    }
  }
  write_output(o.output, out);
}

}  // namespace

void register_surface_eval_command(CLI::App& group) {
  auto o = std::make_shared<surface_eval_options>();
  auto* sub = group.add_subcommand("eval", "evaluate a surface document at (u, v) pairs");
  sub->add_option("surface", o->document, "surface document (JSON; - for stdin)")
      ->required()
      ->type_name("SURFACE.json");
  sub->add_option("--at", o->at, "parameter pairs \"u,v;u,v;...\" or @FILE")
      ->required()
      ->type_name("U,V;...|@FILE");
  sub->add_option("--derivative,-k", o->derivative, "the partial derivative d^(I+J)/du^I dv^J")
      ->type_name("I,J");
  add_boundary_option(sub, o->policy);
  add_format_option(sub, o->format);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
