// SPDX-License-Identifier: MIT
// splinekit surface normal: unit normals of a 3-D surface document at (u, v) pairs (the limit
// normal at a pole or collapsed edge; docs/surfaces.md).

#include <memory>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_normal_options {
  std::string document;
  std::string at;
  boundary policy = boundary::error;
  output_format format = output_format::text;
  std::string output;
};

void run(const surface_normal_options& o) {
  const auto uv = parse_parameter_pairs(o.at, "--at");
  const surface_document doc = load_surface_document(o.document);
  std::vector<std::vector<double>> normals;
  for_each_pair(doc.shape, uv, [&](const auto& s, double u, double v) {
    const auto n = s.normal(u, v, o.policy);
    normals.emplace_back(n.begin(), n.end());
  });
  std::string out;
  if (o.format == output_format::json) {
    json_t a = json_t::array();
    for (const auto& n : normals) a.push_back(json_numbers(n));
    json_t j;
    j["normals"] = std::move(a);
    out = dump_json(j);
  } else {
    const char* sep = o.format == output_format::csv ? "," : " ";
    if (o.format == output_format::csv) out += "u,v,nx,ny,nz\n";
    for (std::size_t i = 0; i < normals.size(); ++i) {
      out += format_number(uv[i][0]) + sep + format_number(uv[i][1]);
      for (const double x : normals[i]) out += sep + format_number(x);
      out += "\n";
    }
  }
  write_output(o.output, out);
}

}  // namespace

void register_surface_normal_command(CLI::App& group) {
  auto o = std::make_shared<surface_normal_options>();
  auto* sub = group.add_subcommand("normal", "unit normals of a 3-D surface at (u, v) pairs");
  sub->add_option("surface", o->document, "surface document (JSON; - for stdin)")
      ->required()
      ->type_name("SURFACE.json");
  sub->add_option("--at", o->at, "parameter pairs \"u,v;u,v;...\" or @FILE")
      ->required()
      ->type_name("U,V;...|@FILE");
  add_boundary_option(sub, o->policy);
  add_format_option(sub, o->format);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
