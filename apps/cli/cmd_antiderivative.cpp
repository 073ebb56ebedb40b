// SPDX-License-Identifier: MIT
// splinekit antiderivative: the antiderivative F (F' = s, F = 0 at the start of the domain) of
// a spline document, as a document of the same form (calculus.hpp); NURBS have none.

#include <memory>
#include <splinekit/calculus.hpp>

#include "calculus_common.hpp"
#include "commands.hpp"
#include "common.hpp"

namespace splinekit::cli {

namespace {

struct antiderivative_options {
  std::string spline;
  int times = 1;
  std::string output;
};

void run(const antiderivative_options& o) {
  if (o.times < 1) throw usage_error(fmt::format("--times {} must be >= 1", o.times));
  const document doc = load_document(o.spline);
  if (std::holds_alternative<nurbs<double>>(doc.shape))
    throw data_error(fmt::format(
        "{}: a NURBS curve has no antiderivative form (a rational function integrates to "
        "logarithms and arctangents); use splinekit integrate, which integrates it numerically",
        o.spline == "-" ? "<stdin>" : o.spline));
  const curve result = std::visit(
      [&](const auto& s) -> curve {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, nurbs<double>>)
          return s;  // refused above
        else
          return antiderivative(s, o.times);
      },
      doc.shape);
  write_output(o.output, dump_json(document_json(result)));
}

}  // namespace

void register_antiderivative_command(CLI::App& app) {
  auto o = std::make_shared<antiderivative_options>();
  auto* sub = app.add_subcommand(
      "antiderivative",
      "antiderivative of a spline document as a document of the same form (degree + 1)");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  sub->add_option("--times,-r", o->times, "integrate R times (default 1)")->type_name("R");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
