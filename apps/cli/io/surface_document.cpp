// SPDX-License-Identifier: MIT
#include "surface_document.hpp"

#include <fmt/format.h>

#include <exception>

#include "errors.hpp"
#include "json_reader.hpp"

namespace splinekit::cli {

namespace {

/// A net [[p, ...], ...]: nu rows of nv points of dim coordinates (1-D points as numbers).
std::vector<double> read_net(const reader& r, const json_t& v, const std::string& field,
                             std::size_t& nu, std::size_t& nv, std::size_t& dim) {
  if (!v.is_array() || v.empty())
    r.fail(field, fmt::format("expected a non-empty array of rows (lists of points), got {}",
                              v.is_array() ? "an empty array" : v.type_name()));
  std::vector<double> out;
  nu = v.size();
  nv = 0;
  for (std::size_t i = 0; i < nu; ++i) {
    const std::string f = fmt::format("{}[{}]", field, i);
    if (!v[i].is_array())
      r.fail(f, fmt::format("expected a row (a list of points), got {}", v[i].type_name()));
    auto row = r.points(v[i], f, dim);
    const std::size_t n = row.size() / dim;
    if (i == 0) nv = n;
    if (n != nv) r.fail(f, fmt::format("has {} points, but row 0 has {}", n, nv));
    out.insert(out.end(), row.begin(), row.end());
  }
  return out;
}

}  // namespace

bool is_surface_document(const input& in) {
  if (!looks_like_json(in.text)) return false;
  const json_t j = json_t::parse(in.text, nullptr, false);
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string()) return false;
  const auto t = j["type"].get<std::string>();
  return t == "bspline_surface" || t == "nurbs_surface";
}

surface_document read_surface_document(const input& in) {
  const reader r(in);
  const json_t j = parse_json(r, in);
  const auto t = r.document_type(j, "a surface document", surface_document_version);
  if (t != "bspline_surface" && t != "nurbs_surface")
    r.fail("type", fmt::format("unknown surface type '{}' (expected bspline_surface or "
                               "nurbs_surface)",
                               t));
  r.check_fields(j, {"version", "type", "degree", "knots", "control_points", "weights", "meta"},
                 "");
  json_t meta = nullptr;
  if (j.contains("meta")) {
    if (!j["meta"].is_object())
      r.fail("meta", fmt::format("expected an object, got {}", j["meta"].type_name()));
    meta = j["meta"];
  }
  const json_t& deg = r.field(j, "degree");
  if (!deg.is_array() || deg.size() != 2) r.fail("degree", "expected [p, q]");
  const int p = r.integer(deg[0], "degree[0]");
  const int q = r.integer(deg[1], "degree[1]");
  const json_t& kn = r.field(j, "knots");
  if (!kn.is_array() || kn.size() != 2) r.fail("knots", "expected [U, V] (two knot vectors)");
  auto U = r.numbers(kn[0], "knots[0]");
  auto V = r.numbers(kn[1], "knots[1]");
  std::size_t nu = 0, nv = 0, dim = 0;
  auto cp = read_net(r, r.field(j, "control_points"), "control_points", nu, nv, dim);
  if (t == "nurbs_surface" && !j.contains("weights"))
    r.fail("missing field 'weights' (type \"nurbs_surface\" needs one weight per control point)");
  std::vector<double> w;
  if (j.contains("weights")) {
    std::size_t wu = 0, wv = 0, one = 1;
    w = read_net(r, j["weights"], "weights", wu, wv, one);
    if (one != 1) r.fail("weights", "expected numbers, one weight per control point");
    if (wu != nu || wv != nv)
      r.fail("weights", fmt::format("is {} x {}, but the control net is {} x {}", wu, wv, nu, nv));
  }
  try {
    knot_vector<double> ku(std::move(U), p), kv(std::move(V), q);
    if (ku.count() != nu || kv.count() != nv)
      r.fail("knots", fmt::format("{} knots of degree {} along u and {} of degree {} along v fit "
                                  "a {} x {} net, but control_points is {} x {}",
                                  ku.size(), p, kv.size(), q, ku.count(), kv.count(), nu, nv));
    if (w.empty())
      return {bspline_surface<double>(std::move(ku), std::move(kv), std::move(cp), dim),
              std::move(meta)};
    return {nurbs_surface<double>(std::move(ku), std::move(kv), std::move(cp), std::move(w), dim),
            std::move(meta)};
  } catch (const data_error&) {
    throw;
  } catch (const std::exception& e) {
    r.fail(e.what());
  }
}

json_t surface_document_json(const surface& s, const json_t& meta) {
  json_t j;
  j["version"] = surface_document_version;
  j["type"] = "bspline_surface";
  std::visit(
      [&](const auto& f) {
        j["degree"] = json_t::array({f.degree_u(), f.degree_v()});
        j["knots"] =
            json_t::array({json_numbers(f.knots_u().vector()), json_numbers(f.knots_v().vector())});
        const std::size_t nu = f.size_u(), nv = f.size_v(), d = f.dim();
        json_t rows = json_t::array();
        for (std::size_t i = 0; i < nu; ++i)
          rows.push_back(points_json(f.control_points().subspan(i * nv * d, nv * d), d));
        j["control_points"] = std::move(rows);
        if constexpr (std::is_same_v<std::decay_t<decltype(f)>, nurbs_surface<double>>) {
          json_t wr = json_t::array();
          for (std::size_t i = 0; i < nu; ++i)
            wr.push_back(points_json(f.weights().subspan(i * nv, nv), 1));
          j["weights"] = std::move(wr);
        }
      },
      s);
  if (!meta.is_null()) j["meta"] = meta;
  return j;
}

std::size_t surface_dim(const surface& s) {
  return std::visit([](const auto& f) { return f.dim(); }, s);
}

}  // namespace splinekit::cli
