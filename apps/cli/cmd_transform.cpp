// SPDX-License-Identifier: MIT
// splinekit transform: the curve mapped by an affine (or, for NURBS, projective) matrix.

#include <memory>

#include "cad_common.hpp"
#include "commands.hpp"

namespace splinekit::cli {

namespace {

struct transform_options {
  std::string spline, matrix, output;
};

void run(const transform_options& o) {
  const auto m = parse_matrix(o.matrix);
  const document doc = load_document(o.spline);
  const curve result =
      std::visit([&](const auto& s) -> curve { return transform(s, m); }, doc.shape);
  write_output(o.output, dump_json(document_json(result)));
}

}  // namespace

void register_transform_command(CLI::App& app) {
  auto o = std::make_shared<transform_options>();
  auto* sub = app.add_subcommand(
      "transform", "map a curve by x -> A x + t (d rows of d + 1), or projectively (NURBS)");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  sub->add_option("--matrix,-m", o->matrix,
                  "rows separated by ';', entries by ',': \"a,b,tx;c,d,ty\" in 2-D")
      ->required()
      ->type_name("M");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
