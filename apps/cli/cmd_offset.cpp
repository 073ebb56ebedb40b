// SPDX-License-Identifier: MIT
// splinekit offset: a cubic B-spline within --tolerance of the planar offset at --distance.

#include <memory>
#include <splinekit/offset.hpp>

#include "cad_common.hpp"
#include "commands.hpp"

namespace splinekit::cli {

namespace {

struct offset_options {
  std::string spline, output;
  double distance = 0, tolerance = 0;
};

void run(const offset_options& o) {
  const document doc = load_document(o.spline);
  const auto r =
      std::visit([&](const auto& s) { return offset(s, o.distance, o.tolerance); }, doc.shape);
  json_t meta;
  meta["offset"]["distance"] = json_number(o.distance);
  meta["offset"]["tolerance"] = json_number(o.tolerance);
  meta["offset"]["error"] = json_number(r.error);
  meta["offset"]["spans"] = r.spans;
  write_output(o.output, dump_json(document_json(r.curve, meta)));
}

}  // namespace

void register_offset_command(CLI::App& app) {
  auto o = std::make_shared<offset_options>();
  auto* sub = app.add_subcommand(
      "offset", "offset a planar curve by a distance (left of its direction), within a tolerance");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin), 2-D")
      ->required()
      ->type_name("SPLINE.json");
  add_number_option(sub, "--distance,-d", o->distance,
                    "signed distance, > 0 to the left of the direction of travel")
      ->required()
      ->type_name("D");
  add_number_option(sub, "--tolerance,-t", o->tolerance,
                    "largest distance of the result to the exact offset")
      ->required()
      ->type_name("T");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
