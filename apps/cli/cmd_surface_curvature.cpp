// SPDX-License-Identifier: MIT
// splinekit surface curvature: Gaussian, mean and principal curvatures and directions of a
// 3-D surface document at (u, v) pairs (signs follow the normal Su x Sv; docs/surfaces.md).

#include <memory>

#include "common.hpp"
#include "surface_commands.hpp"

namespace splinekit::cli {

namespace {

json_t vec_json(const std::array<double, 3>& a) {
  return json_numbers(std::vector<double>(a.begin(), a.end()));
}

void run(const pairs_command_options& o) {
  const auto [uv, doc] = read_pairs_input(o);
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
    std::vector<std::vector<double>> rows;
    for (const auto& c : cs) rows.push_back({c.gaussian, c.mean, c.k1, c.k2});
    out = pairs_table(uv, rows, o.format, "u,v,gaussian,mean,k1,k2");
  }
  write_output(o.output, out);
}

}  // namespace

void register_surface_curvature_command(CLI::App& group) {
  auto o = std::make_shared<pairs_command_options>();
  auto* sub = add_pairs_command(
      group, "curvature",
      "Gaussian, mean and principal curvatures of a 3-D surface at (u, v) pairs", *o);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
