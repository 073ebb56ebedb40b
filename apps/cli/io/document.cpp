// SPDX-License-Identifier: MIT
#include "document.hpp"

#include <fmt/format.h>

#include <cmath>
#include <exception>
#include <set>

#include "errors.hpp"
#include "json_reader.hpp"

namespace splinekit::cli {

namespace {

curve read_bezier_segments(const reader& r, const json_t& segs, std::size_t& dim) {
  if (!segs.is_array() || segs.empty())
    r.fail("segments", "expected a non-empty array of {\"interval\", \"control_points\"}");
  // Rational segments are joined in homogeneous coordinates (w x, w).
  const bool rational_form = segs[0].is_object() && segs[0].contains("weights");
  std::vector<double> knots, cp;
  int degree = -1;
  double prev_hi = 0;
  for (std::size_t s = 0; s < segs.size(); ++s) {
    const std::string f = fmt::format("segments[{}]", s);
    const json_t& seg = segs[s];
    if (!seg.is_object()) r.fail(f, fmt::format("expected an object, got {}", seg.type_name()));
    r.check_fields(seg, {"interval", "control_points", "weights"}, " in " + f);
    if (!seg.contains("interval")) r.fail(f, "missing field 'interval'");
    if (!seg.contains("control_points")) r.fail(f, "missing field 'control_points'");
    if (seg.contains("weights") != rational_form)
      r.fail(f, "either every segment has 'weights' or none has");
    const auto iv = r.numbers(seg["interval"], f + ".interval");
    if (iv.size() != 2) r.fail(f + ".interval", "expected [lo, hi]");
    if (!(iv[0] < iv[1])) r.fail(f + ".interval", "expected lo < hi");
    if (s > 0 && iv[0] != prev_hi)
      r.fail(f + ".interval", fmt::format("starts at {}, but the previous segment ends at {}",
                                          format_number(iv[0]), format_number(prev_hi)));
    auto pts = r.points(seg["control_points"], f + ".control_points", dim);
    const std::size_t count = pts.size() / dim;
    const int p = static_cast<int>(count) - 1;
    if (degree < 0) degree = p;
    if (p != degree)
      r.fail(f + ".control_points", fmt::format("has {} points, but segment 0 has {} (all "
                                                "segments need the same degree)",
                                                p + 1, degree + 1));
    std::size_t d = dim;
    if (rational_form) {
      const auto w = r.numbers(seg["weights"], f + ".weights");
      if (w.size() != count)
        r.fail(f + ".weights",
               fmt::format("has {} weights for {} control points", w.size(), count));
      std::vector<double> h;
      for (std::size_t i = 0; i < count; ++i) {
        if (!(w[i] > 0)) r.fail(fmt::format("{}.weights[{}]", f, i), "must be positive");
        for (std::size_t c = 0; c < dim; ++c) h.push_back(w[i] * pts[i * dim + c]);
        h.push_back(w[i]);
      }
      pts = std::move(h);
      d = dim + 1;
    }
    const auto reps = static_cast<std::size_t>(degree);
    if (s == 0) {
      knots.insert(knots.end(), reps + 1, iv[0]);
      cp.insert(cp.end(), pts.begin(), pts.end());
    } else {
      // The joint: the previous segment's last point must equal this one's first (C0).
      if (!std::equal(cp.end() - static_cast<std::ptrdiff_t>(d), cp.end(), pts.begin()))
        r.fail(f + ".control_points[0]",
               "differs from the previous segment's last point "
               "(segments must join)");
      knots.insert(knots.end(), reps, iv[0]);
      cp.insert(cp.end(), pts.begin() + static_cast<std::ptrdiff_t>(d), pts.end());
    }
    prev_hi = iv[1];
  }
  if (degree == 0) r.fail("segments", "piecewise Bézier segments need degree >= 1");
  knots.insert(knots.end(), static_cast<std::size_t>(degree) + 1, prev_hi);
  if (rational_form)
    return nurbs<double>(bspline<double>(degree, std::move(knots), std::move(cp), dim + 1));
  return bspline<double>(degree, std::move(knots), std::move(cp), dim);
}

void dump_value(std::string& out, const json_t& v, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  const std::string pad2(static_cast<std::size_t>(indent + 2), ' ');
  if (v.is_object() && !v.empty()) {
    out += "{\n";
    std::size_t i = 0;
    for (const auto& [key, value] : v.items()) {
      out += pad2 + json_t(key).dump() + ":";
      dump_value(out, value, indent + 2);
      out += ++i < v.size() ? ",\n" : "\n";
    }
    out += pad + "}";
    return;
  }
  bool nested = v.is_array() && !v.empty();
  if (nested)
    for (const auto& e : v) nested = nested && (e.is_array() || e.is_object()) && !e.empty();
  if (nested) {
    out += "[\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
      out += pad2;
      if (v[i].is_object())
        dump_value(out, v[i], indent + 2);
      else
        out += v[i].dump();
      out += i + 1 < v.size() ? ",\n" : "\n";
    }
    out += pad + "]";
    return;
  }
  out += v.dump();
}

}  // namespace

json_t points_json(std::span<const double> flat, std::size_t dim) {
  json_t a = json_t::array();
  for (std::size_t i = 0; i < flat.size() / dim; ++i) {
    if (dim == 1) {
      a.push_back(json_number(flat[i]));
      continue;
    }
    json_t p = json_t::array();
    for (std::size_t c = 0; c < dim; ++c) p.push_back(json_number(flat[i * dim + c]));
    a.push_back(std::move(p));
  }
  return a;
}

std::string reader::document_type(const json_t& j, const char* what, int version) const {
  if (!j.is_object()) fail(fmt::format("expected {} (a JSON object), got {}", what, j.type_name()));
  if (j.contains("version")) {
    const json_t& v = j["version"];
    if (!v.is_number_integer() || v.get<long long>() != version)
      fail("version",
           fmt::format("unsupported version {} (this tool reads version {})", v.dump(), version));
  }
  const json_t& type = field(j, "type");
  if (!type.is_string()) fail("type", fmt::format("expected a string, got {}", type.type_name()));
  return type.get<std::string>();
}

json_t parse_json(const reader& r, const input& in) {
  try {
    return json_t::parse(in.text);
  } catch (const json_t::exception& e) {
    const std::string what = e.what();
    const auto p = what.find("] ");
    r.fail("invalid JSON: " + (p == std::string::npos ? what : what.substr(p + 2)));
  }
}

document read_document(const input& in) {
  const reader r(in);
  const json_t j = parse_json(r, in);
  const auto t = r.document_type(j, "a spline document", document_version);
  document doc{bezier<double>({0.0}, 1), nullptr};
  if (j.contains("meta")) {
    if (!j["meta"].is_object())
      r.fail("meta", fmt::format("expected an object, got {}", j["meta"].type_name()));
    doc.meta = j["meta"];
  }
  try {
    std::size_t dim = 0;
    if (t == "bspline" || t == "nurbs") {
      r.check_fields(
          j, {"version", "type", "degree", "knots", "control_points", "weights", "closed", "meta"},
          "");
      const int degree = r.integer(r.field(j, "degree"), "degree");
      auto knots = r.numbers(r.field(j, "knots"), "knots");
      auto cp = r.points(r.field(j, "control_points"), "control_points", dim);
      if (j.contains("closed") && !j["closed"].is_boolean())
        r.fail("closed", fmt::format("expected true or false, got {}", j["closed"].type_name()));
      if (t == "nurbs" && !j.contains("weights"))
        r.fail("missing field 'weights' (type \"nurbs\" needs one weight per control point)");
      if (j.contains("weights")) {
        auto w = r.numbers(j["weights"], "weights");
        doc.shape = nurbs<double>(degree, std::move(knots), std::move(cp), std::move(w), dim);
      } else {
        doc.shape = bspline<double>(degree, std::move(knots), std::move(cp), dim);
      }
    } else if (t == "bezier") {
      r.check_fields(j, {"version", "type", "control_points", "segments", "weights", "meta"}, "");
      if (j.contains("segments")) {
        if (j.contains("control_points") || j.contains("weights"))
          r.fail("give either 'segments' or 'control_points' (and 'weights'), not both");
        doc.shape = read_bezier_segments(r, j["segments"], dim);
      } else {
        auto cp = r.points(r.field(j, "control_points"), "control_points", dim);
        if (j.contains("weights")) {  // a rational Bézier curve is a NURBS curve on [0, 1]
          auto w = r.numbers(j["weights"], "weights");
          const std::size_t n = cp.size() / dim;
          std::vector<double> knots(n, 0.0);
          knots.insert(knots.end(), n, 1.0);
          doc.shape = nurbs<double>(static_cast<int>(n) - 1, std::move(knots), std::move(cp),
                                    std::move(w), dim);
        } else {
          doc.shape = bezier<double>(std::move(cp), dim);
        }
      }
    } else if (t == "ppoly") {
      r.check_fields(j, {"version", "type", "breakpoints", "coefficients", "meta"}, "");
      auto x = r.numbers(r.field(j, "breakpoints"), "breakpoints");
      const json_t& cs = r.field(j, "coefficients");
      if (!cs.is_array())
        r.fail("coefficients", fmt::format("expected an array with one list of coefficients "
                                           "per segment, got {}",
                                           cs.type_name()));
      if (x.size() < 2) r.fail("breakpoints", "needs at least 2 breakpoints");
      if (cs.size() != x.size() - 1)
        r.fail("coefficients", fmt::format("has {} segments, but {} breakpoints make {}", cs.size(),
                                           x.size(), x.size() - 1));
      std::vector<double> c;
      std::size_t order = 0;
      for (std::size_t k = 0; k < cs.size(); ++k) {
        const std::string f = fmt::format("coefficients[{}]", k);
        auto seg = r.points(cs[k], f, dim);
        const std::size_t o = seg.size() / dim;
        if (order == 0) order = o;
        if (o != order)
          r.fail(f, fmt::format("has {} coefficients, but segment 0 has {}", o, order));
        c.insert(c.end(), seg.begin(), seg.end());
      }
      doc.shape = ppoly<double>(std::move(x), std::move(c), order, dim);
    } else {
      r.fail("type",
             fmt::format("unknown type '{}' (expected bspline, nurbs, bezier or ppoly)", t));
    }
  } catch (const data_error&) {
    throw;
  } catch (const std::exception& e) {
    r.fail(e.what());
  }
  return doc;
}

json_t bezier_segments_json(const std::vector<bezier_piece<double>>& segments, std::size_t dim) {
  json_t j;
  j["version"] = document_version;
  j["type"] = "bezier";
  if (segments.size() == 1 && segments[0].range.lo == 0 && segments[0].range.hi == 1) {
    j["control_points"] = points_json(segments[0].control_points, dim);
    if (!segments[0].weights.empty()) j["weights"] = points_json(segments[0].weights, 1);
    return j;
  }
  json_t a = json_t::array();
  for (const auto& s : segments) {
    json_t e;
    e["interval"] = json_numbers(std::vector<double>{s.range.lo, s.range.hi});
    e["control_points"] = points_json(s.control_points, dim);
    if (!s.weights.empty()) e["weights"] = points_json(s.weights, 1);
    a.push_back(std::move(e));
  }
  j["segments"] = std::move(a);
  return j;
}

json_t document_json(const curve& c, const json_t& meta) {
  json_t j;
  j["version"] = document_version;
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, bspline<double>>) {
          j["type"] = "bspline";
          j["degree"] = s.degree();
          j["knots"] = json_numbers(s.knots().vector());
          j["control_points"] = points_json(s.control_points(), s.dim());
        } else if constexpr (std::is_same_v<T, nurbs<double>>) {
          j["type"] = "nurbs";
          j["degree"] = s.degree();
          j["knots"] = json_numbers(s.knots().vector());
          j["control_points"] = points_json(s.control_points(), s.dim());
          j["weights"] = points_json(s.weights(), 1);
        } else if constexpr (std::is_same_v<T, bezier<double>>) {
          j["type"] = "bezier";
          j["control_points"] = points_json(s.control_points(), s.dim());
        } else {
          j["type"] = "ppoly";
          j["breakpoints"] = points_json(s.breakpoints(), 1);
          json_t cs = json_t::array();
          const std::size_t o = s.order(), d = s.dim();
          for (std::size_t k = 0; k < s.segments(); ++k)
            cs.push_back(points_json(s.coefficients().subspan(k * o * d, o * d), d));
          j["coefficients"] = std::move(cs);
        }
      },
      c);
  if (!meta.is_null()) j["meta"] = meta;
  return j;
}

std::string dump_json(const json_t& j) {
  std::string out;
  dump_value(out, j, 0);
  out += '\n';
  return out;
}

std::string form_name(const curve& c) {
  static const char* names[] = {"bspline", "nurbs", "bezier", "ppoly"};
  return names[c.index()];
}

}  // namespace splinekit::cli
