// SPDX-License-Identifier: MIT
// splinekit surface curvature: Gaussian, mean and principal curvatures and directions of a
// 3-D surface document at (u, v) pairs (signs follow the normal Su x Sv; docs/surfaces.md).

#include <memory>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

struct surface_curvature_options {
  std::string document;
  std::string at;
  boundary policy = boundary::error;
  output_format format = output_format::text;
  std::string output;
};

json_t vec_json(const std::array<double, 3>& a) {
  return json_numbers(std::vector<double>(a.begin(), a.end()));
}

void run(const surface_curvature_options& o) {
  const auto uv = parse_parameter_pairs(o.at, "--at");
  const surface_document doc = load_surface_document(o.document);
  std::vector<surface_curvature<double>> cs;
  for_each_pair(doc.shape, uv, [&](const auto& s, double u, double v) {
    cs.push_back(s.curvature(u, v, o.policy));
  });
  std::string out;
  if (o.format == output_format::json) {
    json_t a = json_t::array();
    for (const auto& c : cs) {
      json_t e;
      e["gaussian"] = json_number(c.gaussian);
      e["mean"] = json_number(c.mean);
      e["k1"] = json_number(c.k1);
      e["k2"] = json_number(c.k2);
      e["d1"] = vec_json(c.d1);
      e["d2"] = vec_json(c.d2);
      e["normal"] = vec_json(c.normal);
      a.push_back(std::move(e));
    }
    json_t j;
    j["curvatures"] = std::move(a);
    out = dump_json(j);
  } else {
    const char* sep = o.format == output_format::csv ? "," : " ";
    if (o.format == output_format::csv) out += "u,v,gaussian,mean,k1,k2\n";
    for (std::size_t i = 0; i < cs.size(); ++i) {
      out += format_number(uv[i][0]) + sep + format_number(uv[i][1]);
      for (const double x : {cs[i].gaussian, cs[i].mean, cs[i].k1, cs[i].k2})
        out += sep + format_number(x);
      out += "\n";
    }
  }
  write_output(o.output, out);
}

}  // namespace

void register_surface_curvature_command(CLI::App& group) {
  auto o = std::make_shared<surface_curvature_options>();
  auto* sub = group.add_subcommand(
      "curvature", "Gaussian, mean and principal curvatures of a 3-D surface at (u, v) pairs");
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
