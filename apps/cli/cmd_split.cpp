// SPDX-License-Identifier: MIT
// splinekit split: two curves that together are the given one, split at a parameter.

#include <memory>

#include "commands.hpp"
#include "common.hpp"

namespace splinekit::cli {

namespace {

struct split_options {
  std::string spline;
  double at = 0;
  std::string output, left, right;
};

void run(const split_options& o) {
  const document doc = load_document(o.spline);
  std::pair<curve, curve> parts{doc.shape, doc.shape};
  if (const auto* z = std::get_if<bezier<double>>(&doc.shape)) {
    auto [l, r] = z->split(o.at);
    parts = {std::move(l), std::move(r)};
  } else {
    const auto form = bspline_form(doc.shape, "split");
    parts = std::visit(
        [&](const auto& s) -> std::pair<curve, curve> {
          auto [l, r] = s.split(o.at);
          return {std::move(l), std::move(r)};
        },
        form);
  }
  const json_t l = document_json(parts.first), r = document_json(parts.second);
  if (!o.left.empty() || !o.right.empty()) {
    if (o.left.empty() || o.right.empty())
      throw usage_error("split: give both --left FILE and --right FILE, or neither");
    std::vector<std::pair<std::string, std::string>> files{{o.left, dump_json(l)},
                                                           {o.right, dump_json(r)}};
    if (!o.output.empty()) {
      json_t both;
      both["left"] = l;
      both["right"] = r;
      files.emplace_back(o.output, dump_json(both));
    }
    write_outputs(files);
    return;
  }
  json_t both;
  both["left"] = l;
  both["right"] = r;
  write_output(o.output, dump_json(both));
}

}  // namespace

void register_split_command(CLI::App& app) {
  auto o = std::make_shared<split_options>();
  auto* sub = app.add_subcommand("split", "split a curve at a parameter into two documents");
  sub->add_option("spline", o->spline, "spline document (JSON; - for stdin)")
      ->required()
      ->type_name("SPLINE.json");
  add_number_option(sub, "--at,-u", o->at, "split parameter, strictly inside the domain")
      ->required()
      ->type_name("U");
  add_document_format_option(sub);
  add_output_option(sub, o->output);
  sub->add_option("--left", o->left, "write the left part's document here")->type_name("FILE");
  sub->add_option("--right", o->right, "write the right part's document here")->type_name("FILE");
  sub->callback([o] { run(*o); });
}

}  // namespace splinekit::cli
