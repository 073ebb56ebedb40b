// SPDX-License-Identifier: MIT
// The table of exchange formats: STEP, IGES and DXF through the library's exchange.hpp, SVG
// (export: the plot; import: path data), glTF (exchange/gltf.hpp: translation channels).

#include "exchange/formats.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <splinekit/convert.hpp>
#include <splinekit/exchange.hpp>

#include "common.hpp"
#include "exchange/gltf.hpp"
#include "plot.hpp"

namespace splinekit::cli {

namespace {

/// The exchange records of the curves (Bézier and piecewise-polynomial forms as their exact
/// B-spline form).
std::vector<exchange_curve> records(const std::vector<curve>& curves) {
  std::vector<exchange_curve> out;
  for (const auto& c : curves) {
    if (const auto* p = std::get_if<ppoly<double>>(&c)) {
      out.push_back(to_exchange(to_bspline(*p)));
    } else {
      out.push_back(
          std::visit([](const auto& s) { return to_exchange(s); }, bspline_form(c, "export")));
    }
  }
  return out;
}

std::vector<curve> forms(const std::vector<exchange_curve>& records) {
  std::vector<curve> out;
  for (const auto& r : records)
    out.push_back(std::visit([](auto&& f) { return curve(std::move(f)); }, to_form(r)));
  return out;
}

std::string base_name(const std::string& path) {
  return path.empty() || path == "-" ? std::string("splinekit")
                                     : std::filesystem::path(path).filename().string();
}

std::string svg_plot(const std::vector<curve>& curves) {
  std::vector<plot_layer> layers;
  for (const auto& c : curves) {
    if (curve_dim(c) < 2)
      throw data_error("export --to svg: a 1-D curve has no place in the plane; plot it instead");
    layers.push_back(plot_layer{c, "", true, false, true});
  }
  plot_options po;
  po.title = curves.size() == 1
                 ? fmt::format("{} of degree {}", form_name(curves[0]), curve_degree(curves[0]))
                 : fmt::format("{} curves", curves.size());
  return plot_svg(layers, po);
}

/// glTF: each curve (3-D) a translation channel of its own node "curve<i>"; binary when the
/// output path ends in ".glb".
std::string gltf_export(const std::vector<curve>& curves, const std::string& path) {
  std::vector<animation_channel> channels;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    animation_channel ch;
    ch.node = fmt::format("curve{}", i);
    ch.path = gltf_path::translation;
    ch.value = curves[i];
    channels.push_back(std::move(ch));
  }
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return gltf_bytes(channels, ext == ".glb");
}

/// glTF: the curves of the translation, scale and weights channels. A rotation channel has
/// no curve document: it is an error that points to `splinekit gltf import`.
std::vector<curve> gltf_import(const std::string& text, const std::string& name) {
  std::vector<curve> out;
  const auto channels = read_gltf(input{name, text});
  for (std::size_t i = 0; i < channels.size(); ++i) {
    if (const auto* c = std::get_if<curve>(&channels[i].value)) {
      out.push_back(*c);
      continue;
    }
    throw data_error(
        fmt::format("{}: channel {} (node '{}') animates a rotation, which a curve "
                    "document cannot hold; use `splinekit gltf import {}`",
                    name, i, channels[i].node, name));
  }
  if (out.empty()) throw data_error(name + ": no animation channels");
  return out;
}

}  // namespace

const std::vector<exchange_format>& exchange_formats() {
  static const std::vector<exchange_format> table = {
      {"step",
       {".stp", ".step", ".p21"},
       [](const auto& c, const auto& path) { return write_step(records(c), base_name(path)); },
       [](const auto& text, const auto&) { return forms(read_step(text)); }},
      {"iges",
       {".igs", ".iges"},
       [](const auto& c, const auto& path) { return write_iges(records(c), base_name(path)); },
       [](const auto& text, const auto&) { return forms(read_iges(text)); }},
      {"dxf",
       {".dxf"},
       [](const auto& c, const auto&) { return write_dxf(records(c)); },
       [](const auto& text, const auto&) { return forms(read_dxf(text)); }},
      {"gltf",
       {".gltf", ".glb"},
       [](const auto& c, const auto& path) { return gltf_export(c, path); },
       [](const auto& text, const auto& name) { return gltf_import(text, name); }},
      {"svg",
       {".svg"},
       [](const auto& c, const auto&) { return svg_plot(c); },
       [](const auto& text, const auto&) { return forms(read_svg(text)); }},
  };
  return table;
}

const exchange_format& exchange_format_named(const std::string& name) {
  std::vector<std::string> names;
  for (const auto& f : exchange_formats()) {
    if (f.name == name) return f;
    names.push_back(f.name);
  }
  throw usage_error(fmt::format("unknown format '{}' (expected {})", name, join(names, ", ")));
}

const exchange_format& exchange_format_of(const std::string& path, const std::string& option) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const auto& f : exchange_formats())
    if (std::find(f.extensions.begin(), f.extensions.end(), ext) != f.extensions.end()) return f;
  throw usage_error(fmt::format(
      "{}: no format for the extension '{}'; give {} step|iges|dxf|svg|gltf", path, ext, option));
}

}  // namespace splinekit::cli
