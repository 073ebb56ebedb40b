// SPDX-License-Identifier: MIT
// The playground's only door into splinekit: every curve the page draws is built, evaluated,
// measured and explained here, by the library compiled to WebAssembly. JavaScript passes a
// small JSON description of what is on screen (family, points, parameters) and reads back
// JSON summaries and Float64Array views of preallocated buffers; it never computes a spline.
//
// Every entry point catches the library's exceptions and returns them as values
// ({"ok": false, "error": "..."}), so the page can show the message beside the control and
// keep the last valid curve.

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <splinekit/splinekit.hpp>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "io/document.hpp"
#include "io/errors.hpp"

namespace {

using splinekit::rational;
using json = splinekit::cli::json_t;
using curve = splinekit::cli::curve;

// ---------------------------------------------------------------- the current curve --------

struct state {
  std::optional<curve> shape;  // the last curve built without error
  json meta;                   // how it was made (the document's "meta")
  std::optional<splinekit::hermite_spline<double>> hermite;  // Hermite-type families
  std::size_t dim = 2;
  std::vector<double> u, pts;     // the last sample() result
  std::vector<double> basis_buf;  // the last basis_samples() result
  std::vector<double> comb_buf;   // the last curvature_comb() result
  // arc-length table of the current curve, built on first use
  std::shared_ptr<void> arc;
  std::function<double(double)> parameter_at;  // u at arc length s
  double length = 0, length_error = 0;
};

state& current() {
  static state s;
  return s;
}

json failure(const std::exception& e) {
  json r;
  r["ok"] = false;
  r["error"] = std::string(e.what());
  return r;
}

template <class F>
std::string guarded(F&& f) {
  try {
    json r = f();
    if (!r.contains("ok")) r["ok"] = true;
    return r.dump();
  } catch (const std::exception& e) {
    return failure(e).dump();
  }
}

template <class F>
decltype(auto) visit_shape(F&& f) {
  auto& s = current();
  if (!s.shape) throw splinekit::invalid_input("no curve has been built yet");
  return std::visit(std::forward<F>(f), *s.shape);
}

// ---------------------------------------------------------------- reading the request -------

std::vector<double> flat_points(const json& spec, const char* field, std::size_t dim) {
  std::vector<double> out;
  if (!spec.contains(field)) return out;
  for (const auto& p : spec.at(field)) {
    if (dim == 1 && p.is_number()) {
      out.push_back(p.get<double>());
      continue;
    }
    if (p.size() != dim)
      throw splinekit::invalid_input(std::string(field) + ": every point needs " +
                                     std::to_string(dim) + " coordinates");
    for (const auto& c : p) out.push_back(c.get<double>());
  }
  return out;
}

std::vector<double> numbers(const json& spec, const char* field) {
  std::vector<double> out;
  if (spec.contains(field))
    for (const auto& v : spec.at(field)) out.push_back(v.get<double>());
  return out;
}

double number(const json& spec, const char* field, double fallback) {
  return spec.contains(field) ? spec.at(field).get<double>() : fallback;
}

splinekit::cubic_end<double> cubic_condition(const std::string& name, std::vector<double> slope) {
  using E = splinekit::cubic_end<double>;
  if (name == "natural") return E::natural();
  if (name == "not-a-knot") return E::not_a_knot();
  if (name == "periodic") return E::periodic();
  if (name == "clamped") return E::first_derivative(std::move(slope));
  throw splinekit::invalid_input("unknown end condition '" + name + "'");
}

// The knot vector of a B-spline family: uniform (0, 1, 2, ...), clamped (p + 1 equal end
// knots) or the user's own list (passed unchanged: the library judges it).
std::vector<double> family_knots(const json& spec, std::size_t n, int p) {
  const std::string mode = spec.value("knotMode", std::string("clamped"));
  if (mode == "custom") return numbers(spec, "knots");
  const auto kv = mode == "uniform" ? splinekit::knot_vector<double>::uniform(n, p, 0.0, 1.0)
                                    : splinekit::knot_vector<double>::clamped(n, p, 0.0, 1.0);
  return {kv.values().begin(), kv.values().end()};
}

// The points: from the JSON description, or (when it has none) the flat array passed beside
// it, two numbers per point ((x, y) for function data too).
std::vector<double> points_of(const json& spec, std::vector<double> flat) {
  if (spec.contains("points")) return flat_points(spec, "points", 2);
  if (flat.size() % 2 != 0)
    throw splinekit::invalid_input("points: " + std::to_string(flat.size()) +
                                   " numbers given, not (x, y) pairs");
  return flat;
}

curve build_curve(const json& spec, std::vector<double> flat, state& s) {
  const std::string family = spec.at("family").get<std::string>();
  const bool closed = spec.value("closed", false);
  const bool function = family == "pchip" || family == "akima" || family == "makima";
  s.hermite.reset();
  s.meta = json::object();
  s.meta["method"] = family;
  if (closed) s.meta["closed"] = true;
  if (function) {
    // function data: points are (x, y); the curve is y(x), a 1-D piecewise polynomial
    const auto xy = points_of(spec, std::move(flat));
    std::vector<double> x, y;
    for (std::size_t i = 0; i + 1 < xy.size(); i += 2) {
      x.push_back(xy[i]);
      y.push_back(xy[i + 1]);
    }
    s.meta["function"] = true;
    const std::span<const double> xs(x), ys(y);
    if (family == "pchip") return splinekit::pchip<double>(xs, ys, 1);
    if (family == "akima") return splinekit::akima<double>(xs, ys, 1);
    return splinekit::makima<double>(xs, ys, 1);
  }
  const std::size_t dim = 2;
  const auto p = points_of(spec, std::move(flat));
  const std::span<const double> ps(p);
  const std::size_t n = p.size() / dim;
  if (family == "bspline" || family == "nurbs") {
    const int degree = spec.value("degree", 3);
    s.meta["degree"] = degree;
    if (family == "bspline" && closed) return splinekit::bspline<double>::closed(degree, p, dim);
    auto knots = family_knots(spec, n, degree);
    if (family == "bspline") return splinekit::bspline<double>(degree, std::move(knots), p, dim);
    return splinekit::nurbs<double>(degree, std::move(knots), p, numbers(spec, "weights"), dim);
  }
  if (family == "bezier") return splinekit::bezier<double>(p, dim);
  if (family == "cubic") {
    const std::string bc = closed ? "periodic" : spec.value("bc", std::string("natural"));
    s.meta["bc_start"] = bc;
    s.meta["bc_end"] = bc;
    std::vector<double> q = p;
    if (closed && n > 0) q.insert(q.end(), p.begin(), p.begin() + dim);
    const std::string k = spec.value("parameterization", std::string("chord_length"));
    s.meta["parameterization"] = k;
    const auto kind = k == "uniform"       ? splinekit::parameterization::uniform
                      : k == "centripetal" ? splinekit::parameterization::centripetal
                                           : splinekit::parameterization::chord_length;
    return splinekit::cubic_spline_curve<double>(std::span<const double>(q), dim, kind,
                                                 cubic_condition(bc, numbers(spec, "startSlope")),
                                                 cubic_condition(bc, numbers(spec, "endSlope")));
  }
  splinekit::point_spline_options<double> po;
  po.closed = closed;
  if (family == "hermite") {
    const auto tg = flat_points(spec, "tangents", dim);
    s.hermite.emplace(ps, std::span<const double>(tg), dim,
                      splinekit::hermite_options<double>{{}, closed});
  } else if (family == "cardinal") {
    const double t = number(spec, "tension", 0);
    s.meta["tension"] = t;
    s.hermite.emplace(splinekit::cardinal<double>(ps, dim, t, po));
  } else if (family == "catmull-rom") {
    splinekit::catmull_rom_options<double> co;
    co.alpha = number(spec, "alpha", 0);
    co.closed = closed;
    s.meta["alpha"] = co.alpha;
    s.hermite.emplace(splinekit::catmull_rom<double>(ps, dim, co));
  } else if (family == "kochanek-bartels") {
    const auto T = numbers(spec, "T"), C = numbers(spec, "C"), B = numbers(spec, "B");
    s.meta["tension"] = T;
    s.meta["continuity"] = C;
    s.meta["bias"] = B;
    s.hermite.emplace(splinekit::kochanek_bartels<double>(ps, dim, std::span<const double>(T),
                                                          std::span<const double>(C),
                                                          std::span<const double>(B), po));
  } else {
    throw splinekit::invalid_input("unknown family '" + family + "'");
  }
  return to_ppoly(*s.hermite);  // found by ADL (a friend of hermite_spline)
}

// ---------------------------------------------------------------- summaries -----------------

template <class C>
std::span<const double> knots_of(const C& c) {
  if constexpr (requires { c.knots(); })
    return c.knots().values();
  else
    return {};
}

// Parametric continuity at each interior knot / breakpoint: B-splines C^{p-m} from the
// multiplicity; piecewise polynomials by comparing the one-sided derivatives of the pieces.
template <class C>
json continuity_of(const C& c) {
  json out = json::array();
  if constexpr (std::is_same_v<C, splinekit::bspline<double>> ||
                std::is_same_v<C, splinekit::nurbs<double>>) {
    const auto& kv = c.knots();
    const auto t = kv.values();
    const auto d = c.domain();
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (!(t[i] > d.lo && t[i] < d.hi)) continue;
      if (i > 0 && t[i] == t[i - 1]) continue;
      const auto m = kv.multiplicity(t[i]);
      json e;
      e["u"] = t[i];
      e["multiplicity"] = m;
      e["continuity"] = c.degree() - static_cast<int>(m);
      out.push_back(e);
    }
  } else if constexpr (std::is_same_v<C, splinekit::ppoly<double>>) {
    const auto x = c.breakpoints();
    const std::size_t order = c.order(), dim = c.dim();
    for (std::size_t k = 1; k + 1 < x.size(); ++k) {
      const double h = x[k] - x[k - 1];
      int cont = -1;
      for (std::size_t m = 0; m < order; ++m) {
        // m-th derivative of piece k-1 at its right end and of piece k at its left end
        bool same = true;
        for (std::size_t q = 0; q < dim && same; ++q) {
          double left = 0, scale = 0, right = 0;
          for (std::size_t j = order; j-- > m;) {
            double f = 1;
            for (std::size_t r = 0; r < m; ++r) f *= static_cast<double>(j - r);
            left = left * h + f * c.coefficient(k - 1, j, q);
            scale = scale * std::abs(h) + std::abs(f * c.coefficient(k - 1, j, q));
          }
          double f = 1;
          for (std::size_t r = 0; r < m; ++r) f *= static_cast<double>(m - r);
          right = f * c.coefficient(k, m, q);
          same = std::abs(left - right) <= 1e-9 * (scale + std::abs(right) + 1e-300);
        }
        if (!same) break;
        cont = static_cast<int>(m);
      }
      json e;
      e["u"] = x[k];
      e["continuity"] = cont >= static_cast<int>(order) - 1 ? 99 : cont;
      out.push_back(e);
    }
  }
  return out;
}

json summary(state& s) {
  return visit_shape([&](const auto& c) {
    json r;
    r["form"] = splinekit::cli::form_name(*s.shape);
    r["dim"] = c.dim();
    r["degree"] = c.degree();
    r["domain"] = {c.domain().lo, c.domain().hi};
    const auto t = knots_of(c);
    r["knots"] = std::vector<double>(t.begin(), t.end());
    if constexpr (requires { c.breakpoints(); }) {
      const auto x = c.breakpoints();
      r["breakpoints"] = std::vector<double>(x.begin(), x.end());
    }
    // the page lists the continuity of curves with few knots; large ones skip the work
    if (t.size() <= 256 && (!r.contains("breakpoints") || r["breakpoints"].size() <= 256))
      r["continuity"] = continuity_of(c);
    else
      r["continuity"] = json::array();
    if (s.hermite) r["segments"] = s.hermite->segments();
    return r;
  });
}

// ---------------------------------------------------------------- entry points --------------

/// Builds the curve described by `spec_text`; on error the previous curve stays current.
std::string build_from(const std::string& spec_text, std::vector<double> flat) {
  return guarded([&] {
    auto& s = current();
    state next;
    const json spec = json::parse(spec_text);
    curve c = build_curve(spec, std::move(flat), next);
    s.meta = std::move(next.meta);
    s.hermite = std::move(next.hermite);
    s.dim = std::visit([](const auto& x) { return x.dim(); }, c);
    s.shape = std::move(c);
    s.arc.reset();
    return summary(s);
  });
}

std::string build(const std::string& spec_text) { return build_from(spec_text, {}); }

/// build() with the points as a Float64Array (x0, y0, x1, y1, ...) beside a description
/// without "points": no JSON for the bulk of the data while dragging.
std::string build_points(const std::string& spec_text, const emscripten::val& points) {
  return build_from(spec_text, emscripten::convertJSArrayToNumberVector<double>(points));
}

/// Samples the current curve at n + 1 equally spaced parameters of its domain into a
/// buffer; returns {"ok", "count", "dim"}; the values are read with sample_points().
std::string sample(int n) {
  return guarded([&] {
    auto& s = current();
    if (n < 1) throw splinekit::invalid_input("sample count must be at least 1");
    return visit_shape([&](const auto& c) {
      const auto d = c.domain();
      const auto count = static_cast<std::size_t>(n) + 1;
      s.u.resize(count);
      s.pts.resize(count * c.dim());
      for (std::size_t i = 0; i < count; ++i) {
        const double u = i + 1 == count ? d.hi : d.lo + (d.hi - d.lo) * static_cast<double>(i) / n;
        s.u[i] = u;
        const auto p = c(u);
        for (std::size_t q = 0; q < c.dim(); ++q) {
          if (!std::isfinite(p[q]))
            throw splinekit::numerical_error("the curve is not finite at u = " +
                                             splinekit::cli::format_number(u));
          s.pts[i * c.dim() + q] = p[q];
        }
      }
      json r;
      r["count"] = count;
      r["dim"] = c.dim();
      return r;
    });
  });
}

emscripten::val view(const std::vector<double>& v) {
  return emscripten::val(emscripten::typed_memory_view(v.size(), v.data()));
}
emscripten::val sample_points() { return view(current().pts); }
emscripten::val sample_parameters() { return view(current().u); }

/// Point and first two derivatives at u (boundary: clamp to the domain).
std::string evaluate(double u) {
  return guarded([&] {
    return visit_shape([&](const auto& c) {
      json r;
      r["u"] = u;
      r["point"] = c(u);
      r["d1"] = c.derivative(u, 1);
      r["d2"] = c.derivative(u, 2);
      return r;
    });
  });
}

/// The document of the current curve (docs/format.md), as `splinekit` writes it.
std::string export_document() {
  return guarded([&] {
    auto& s = current();
    if (!s.shape) throw splinekit::invalid_input("no curve has been built yet");
    json r;
    r["document"] = splinekit::cli::dump_json(splinekit::cli::document_json(*s.shape, s.meta));
    return r;
  });
}

/// Reads a document with the CLI's reader and returns what the page needs to edit it:
/// the family, degree, knots, control points and weights (a ppoly is shown, not edited).
std::string import_document(const std::string& text) {
  return guarded([&] {
    const auto doc = splinekit::cli::read_document({"document", text});
    json spec;
    const auto points = [](std::span<const double> flat, std::size_t dim) {
      json a = json::array();
      for (std::size_t i = 0; i + dim <= flat.size(); i += dim)
        a.push_back(std::vector<double>(flat.begin() + i, flat.begin() + i + dim));
      return a;
    };
    std::visit(
        [&](const auto& c) {
          using C = std::decay_t<decltype(c)>;
          if (c.dim() != 2 && !std::is_same_v<C, splinekit::ppoly<double>>)
            throw splinekit::invalid_input("the playground edits 2-D curves; this one has " +
                                           std::to_string(c.dim()) + " coordinates");
          if constexpr (std::is_same_v<C, splinekit::bspline<double>>) {
            spec["family"] = "bspline";
            spec["degree"] = c.degree();
            spec["knotMode"] = "custom";
            const auto t = c.knots().values();
            spec["knots"] = std::vector<double>(t.begin(), t.end());
            spec["points"] = points(c.control_points(), 2);
          } else if constexpr (std::is_same_v<C, splinekit::nurbs<double>>) {
            spec["family"] = "nurbs";
            spec["degree"] = c.degree();
            spec["knotMode"] = "custom";
            const auto t = c.knots().values();
            spec["knots"] = std::vector<double>(t.begin(), t.end());
            spec["points"] = points(c.control_points(), 2);
            const auto w = c.weights();
            spec["weights"] = std::vector<double>(w.begin(), w.end());
          } else if constexpr (std::is_same_v<C, splinekit::bezier<double>>) {
            spec["family"] = "bezier";
            spec["points"] = points(c.control_points(), 2);
          } else {
            spec["family"] = "document";
          }
        },
        doc.shape);
    if (spec["family"] == "document") {
      // not editable: keep the curve itself current
      auto& s = current();
      s.shape = doc.shape;
      s.meta = doc.meta.is_null() ? json::object() : doc.meta;
      s.hermite.reset();
      s.arc.reset();
      s.dim = std::visit([](const auto& x) { return x.dim(); }, doc.shape);
      json r = summary(s);
      r["spec"] = spec;
      return r;
    }
    json r;
    r["spec"] = spec;
    return r;
  });
}

/// Basis functions sampled at n + 1 parameters of the domain: per sample, the span k and
/// the p + 1 values B_{k-p+j,p}(u) (read with basis_values()).
std::string basis_samples(int n) {
  return guarded([&] {
    auto& s = current();
    return visit_shape([&](const auto& c) -> json {
      if constexpr (requires { c.knots(); }) {
        const auto& kv = c.knots();
        const auto p = static_cast<std::size_t>(c.degree());
        const auto d = c.domain();
        const auto count = static_cast<std::size_t>(std::max(n, 1)) + 1;
        s.basis_buf.assign(count * (p + 3), 0.0);
        std::vector<double> vals(p + 1);
        for (std::size_t i = 0; i < count; ++i) {
          const double u =
              i + 1 == count ? d.hi : d.lo + (d.hi - d.lo) * static_cast<double>(i) / (count - 1);
          const std::size_t k = kv.find_span(u);
          splinekit::basis_functions(kv, k, u, std::span<double>(vals));
          double* row = s.basis_buf.data() + i * (p + 3);
          row[0] = u;
          row[1] = static_cast<double>(k);
          for (std::size_t j = 0; j <= p; ++j) row[2 + j] = vals[j];
        }
        json r;
        r["count"] = count;
        r["stride"] = p + 3;
        r["basis"] = c.size();
        return r;
      } else {
        throw splinekit::invalid_input("basis functions belong to B-spline and NURBS curves");
      }
    });
  });
}
emscripten::val basis_values() { return view(current().basis_buf); }

std::vector<double> hull_of(std::vector<std::array<double, 2>> p) {
  // Andrew's monotone chain; returns the hull's corners flat, counter-clockwise.
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) {
    std::vector<double> out;
    for (const auto& q : p) out.insert(out.end(), q.begin(), q.end());
    return out;
  }
  const auto cross = [](const auto& o, const auto& a, const auto& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  std::vector<double> out;
  for (const auto& q : h) out.insert(out.end(), q.begin(), q.end());
  return out;
}

/// What happens at u: the active basis functions and their values, the de Boor (B-spline,
/// NURBS in homogeneous form) or de Casteljau (Bézier) construction, the convex hull of the
/// active control points, the point, its derivative and curvature.
std::string inspect(double u) {
  return guarded([&] {
    auto& s = current();
    return visit_shape([&](const auto& c) {
      using C = std::decay_t<decltype(c)>;
      json r;
      const auto d = c.domain();
      u = std::clamp(u, d.lo, d.hi);
      r["u"] = u;
      const auto pt = c(u);
      r["point"] = pt;
      const auto d1 = c.derivative(u, 1);
      const auto d2 = c.derivative(u, 2);
      r["d1"] = d1;
      if (c.dim() == 2) {
        const double sp = std::hypot(d1[0], d1[1]);
        r["curvature"] = sp > 0 ? (d1[0] * d2[1] - d1[1] * d2[0]) / (sp * sp * sp) : 0.0;
      }
      json levels = json::array();
      std::vector<std::array<double, 2>> active;
      if constexpr (std::is_same_v<C, splinekit::bspline<double>> ||
                    std::is_same_v<C, splinekit::nurbs<double>>) {
        const auto& kv = c.knots();
        const auto p = static_cast<std::size_t>(c.degree());
        const std::size_t k = kv.find_span(u);
        std::vector<double> vals(p + 1);
        splinekit::basis_functions(kv, k, u, std::span<double>(vals));
        json act = json::array();
        for (std::size_t j = 0; j <= p; ++j)
          act.push_back({{"index", k - p + j}, {"value", vals[j]}});
        r["active"] = act;
        r["span"] = k;
        // de Boor's pyramid on the homogeneous points (w P, w), shown projected
        const bool rational = std::is_same_v<C, splinekit::nurbs<double>>;
        const auto t = kv.values();
        std::vector<std::array<double, 3>> work(p + 1);
        for (std::size_t j = 0; j <= p; ++j) {
          const auto q = c.control_points().subspan((k - p + j) * 2, 2);
          double w = 1;
          if constexpr (std::is_same_v<C, splinekit::nurbs<double>>) w = c.weights()[k - p + j];
          work[j] = {q[0] * w, q[1] * w, w};
          active.push_back({q[0], q[1]});
        }
        (void)rational;
        for (std::size_t lvl = 1; lvl <= p; ++lvl) {
          for (std::size_t j = p; j >= lvl; --j) {
            const std::size_t i = k - p + j;
            const double den = t[i + p + 1 - lvl] - t[i];
            const double a = den == 0 ? 0 : (u - t[i]) / den;
            for (int q = 0; q < 3; ++q) work[j][q] = (1 - a) * work[j - 1][q] + a * work[j][q];
          }
          json level = json::array();
          for (std::size_t j = lvl; j <= p; ++j)
            level.push_back({work[j][0] / work[j][2], work[j][1] / work[j][2]});
          levels.push_back(level);
        }
      } else if constexpr (std::is_same_v<C, splinekit::bezier<double>>) {
        const std::size_t m = c.size();
        std::vector<std::array<double, 2>> work(m);
        const auto cp = c.control_points();
        for (std::size_t j = 0; j < m; ++j) work[j] = {cp[2 * j], cp[2 * j + 1]};
        active = work;
        for (std::size_t lvl = 1; lvl < m; ++lvl) {
          json level = json::array();
          for (std::size_t j = 0; j + lvl < m; ++j) {
            for (int q = 0; q < 2; ++q) work[j][q] = (1 - u) * work[j][q] + u * work[j + 1][q];
            level.push_back({work[j][0], work[j][1]});
          }
          levels.push_back(level);
        }
      } else if (s.hermite) {
        const auto keys = s.hermite->breakpoints();
        std::size_t k =
            static_cast<std::size_t>(std::upper_bound(keys.begin(), keys.end(), u) - keys.begin());
        k = std::clamp<std::size_t>(k, 1, keys.size() - 1) - 1;
        r["segment"] = k;
      }
      r["construction"] = levels;
      if (c.dim() == 2 && !active.empty()) r["hull"] = hull_of(active);
      return r;
    });
  });
}

/// For segment k of a Hermite-type spline: Q(v) = a v^3 + b v^2 + c v + d on v in [0, 1],
/// its end points and tangents, and the Hermite basis matrix solved exactly from the four
/// boundary conditions.
std::string hermite_segment(int k) {
  return guarded([&] {
    auto& s = current();
    if (!s.hermite)
      throw splinekit::invalid_input(
          "a, b, c, d belong to Hermite-type splines (Hermite, "
          "cardinal, Catmull-Rom, Kochanek-Bartels)");
    const auto& h = *s.hermite;
    if (k < 0 || static_cast<std::size_t>(k) >= h.segments())
      throw splinekit::invalid_input("segment " + std::to_string(k) +
                                     " does not exist; there are " + std::to_string(h.segments()));
    const auto seg = h.segment(static_cast<std::size_t>(k));
    json r;
    r["k"] = k;
    r["a"] = seg.a;
    r["b"] = seg.b;
    r["c"] = seg.c;
    r["d"] = seg.d;
    const auto keys = h.breakpoints();
    r["interval"] = {keys[k], keys[k + 1]};
    using condition = splinekit::segment_condition<rational>;
    json m = json::array();
    std::vector<std::vector<std::string>> cols(4);
    for (int j = 0; j < 4; ++j) {
      const auto e = [j](int i) { return std::vector<rational>{rational(i == j ? 1 : 0)}; };
      const std::vector<condition> cs{{0, 0, e(0)}, {1, 0, e(1)}, {0, 1, e(2)}, {1, 1, e(3)}};
      const auto q = splinekit::segment_from_conditions(std::span<const condition>(cs));
      for (int row = 0; row < 4; ++row)
        cols[j].push_back(q.coefficient(0, static_cast<std::size_t>(3 - row), 0).to_string());
    }
    for (int row = 0; row < 4; ++row)
      m.push_back({cols[0][row], cols[1][row], cols[2][row], cols[3][row]});
    r["matrix"] = m;
    return r;
  });
}

/// The curvature comb: at n + 1 parameters, the point and the point moved by
/// -scale * curvature along the normal (read with comb_values(), 4 numbers per sample).
std::string curvature_comb(int n, double scale) {
  return guarded([&] {
    auto& s = current();
    return visit_shape([&](const auto& c) {
      if (c.dim() != 2) throw splinekit::invalid_input("the comb is drawn for 2-D curves");
      const auto d = c.domain();
      const auto count = static_cast<std::size_t>(std::max(n, 1)) + 1;
      s.comb_buf.resize(count * 4);
      for (std::size_t i = 0; i < count; ++i) {
        const double u = d.lo + (d.hi - d.lo) * static_cast<double>(i) / (count - 1);
        const auto p = c(u);
        const auto d1 = c.derivative(u, 1);
        const auto d2 = c.derivative(u, 2);
        const double sp = std::hypot(d1[0], d1[1]);
        double kappa = 0, nx = 0, ny = 0;
        if (sp > 0) {
          kappa = (d1[0] * d2[1] - d1[1] * d2[0]) / (sp * sp * sp);
          nx = -d1[1] / sp;
          ny = d1[0] / sp;
        }
        if (!std::isfinite(kappa)) kappa = 0;
        double* row = s.comb_buf.data() + 4 * i;
        row[0] = p[0];
        row[1] = p[1];
        row[2] = p[0] - scale * kappa * nx;
        row[3] = p[1] - scale * kappa * ny;
      }
      json r;
      r["count"] = count;
      return r;
    });
  });
}
emscripten::val comb_values() { return view(current().comb_buf); }

state& arc_table() {
  auto& s = current();
  if (s.arc) return s;
  visit_shape([&](const auto& c) {
    using C = std::decay_t<decltype(c)>;
    auto t = std::make_shared<splinekit::arc_length_table<C>>(c, 1e-9);
    s.length = t->length();
    s.length_error = t->error();
    s.parameter_at = [raw = t.get()](double len) { return raw->parameter_at(len); };
    s.arc = t;
  });
  return s;
}

/// Length of the curve and the parameters at the given fractions of it (constant speed).
std::string arc_length(const std::string& fractions_text) {
  return guarded([&] {
    auto& t = arc_table();
    const json f = json::parse(fractions_text);
    json us = json::array();
    for (const auto& x : f) us.push_back(t.parameter_at(x.get<double>() * t.length));
    json r;
    r["length"] = t.length;
    r["error"] = t.length_error;
    r["u"] = us;
    return r;
  });
}

/// The nearest point of the curve to (x, y).
std::string closest(double x, double y) {
  return guarded([&] {
    return visit_shape([&](const auto& c) {
      if (c.dim() != 2) throw splinekit::invalid_input("closest point is for 2-D curves");
      const double q[2] = {x, y};
      const auto res = splinekit::closest_point(c, std::span<const double>(q, 2));
      json r;
      r["u"] = res.u;
      r["point"] = res.point;
      r["distance"] = res.distance;
      return r;
    });
  });
}

// ---------------------------------------------------------------- exercises (exact) ---------

std::string polynomial_text(const std::vector<rational>& c, bool descending) {
  std::string s;
  for (std::size_t step = 0; step < c.size(); ++step) {
    const std::size_t j = descending ? c.size() - 1 - step : step;
    rational a = c[j];
    if (a == 0) continue;
    const bool negative = a < 0;
    if (negative) a = -a;
    if (s.empty())
      s += negative ? "-" : "";
    else
      s += negative ? " - " : " + ";
    if (!(a == 1) || j == 0) s += a.to_string();
    if (j == 1) s += "u";
    if (j > 1) s += "u^" + std::to_string(j);
  }
  return s.empty() ? "0" : s;
}

json rational_point(std::span<const rational> v) {
  json a = json::array();
  for (const auto& x : v) a.push_back(x.to_string());
  return a;
}

/// The scope text's exercises, computed with splinekit::rational.
std::string exercises() {
  return guarded([&] {
    json r;
    json basis = json::array();
    const std::vector<std::vector<int>> sets{{0, 1, 2, 3, 4}, {0, 0, 1, 2, 3}, {0, 0, 0, 1, 2}};
    for (const auto& ints : sets) {
      std::vector<rational> t(ints.begin(), ints.end());
      json e;
      e["knots"] = ints;
      json pieces = json::array();
      for (const auto& piece : splinekit::basis_polynomial(std::span<const rational>(t), 1, 0))
        pieces.push_back({{"polynomial", polynomial_text(piece.coefficients, false)},
                          {"interval", {piece.lo.to_string(), piece.hi.to_string()}}});
      e["pieces"] = pieces;
      e["multiplicity0"] = std::count(t.begin(), t.end(), t[0]);
      try {  // the valid u-range of a degree-1 curve on these knots, or the library's objection
        const splinekit::knot_vector<rational> kv(t, 1);
        e["domain"] = {kv.domain().lo.to_string(), kv.domain().hi.to_string()};
      } catch (const splinekit::invalid_input& err) {
        e["domain_error"] = std::string(err.what());
      }
      basis.push_back(e);
    }
    r["basis"] = basis;

    using condition = splinekit::segment_condition<rational>;
    const std::vector<condition> cs{{0, 0, {0, 0}}, {0, 1, {1, -1}}, {1, 0, {1, 0}}};
    const auto q = splinekit::segment_from_conditions(std::span<const condition>(cs));
    json seg = json::array();
    for (std::size_t c = 0; c < 2; ++c) {
      std::vector<rational> coef;
      for (std::size_t j = 0; j < q.order(); ++j) coef.push_back(q.coefficient(0, j, c));
      seg.push_back(polynomial_text(coef, true));
    }
    r["segment"] = seg;

    const std::vector<rational> pts{0, 0, 0, 2, 1, 3, 3, 4};
    const auto card = splinekit::cardinal<rational>(std::span<const rational>(pts), 2, rational(3));
    const auto cs1 = card.segment(1);
    r["cardinal"] = {{"tension", "3"},
                     {"tangent1", rational_point(card.outgoing_tangent(1))},
                     {"tangent2", rational_point(card.incoming_tangent(2))},
                     {"a", rational_point(cs1.a)},
                     {"b", rational_point(cs1.b)},
                     {"c", rational_point(cs1.c)},
                     {"d", rational_point(cs1.d)}};
    return r;
  });
}

std::string version() { return splinekit::version_string; }

}  // namespace

EMSCRIPTEN_BINDINGS(splinekit_playground) {
  emscripten::function("build", &build);
  emscripten::function("buildPoints", &build_points);
  emscripten::function("sample", &sample);
  emscripten::function("samplePoints", &sample_points);
  emscripten::function("sampleParameters", &sample_parameters);
  emscripten::function("evaluate", &evaluate);
  emscripten::function("exportDocument", &export_document);
  emscripten::function("importDocument", &import_document);
  emscripten::function("basisSamples", &basis_samples);
  emscripten::function("basisValues", &basis_values);
  emscripten::function("inspect", &inspect);
  emscripten::function("hermiteSegment", &hermite_segment);
  emscripten::function("curvatureComb", &curvature_comb);
  emscripten::function("combValues", &comb_values);
  emscripten::function("arcLength", &arc_length);
  emscripten::function("closestPoint", &closest);
  emscripten::function("exercises", &exercises);
  emscripten::function("version", &version);
}
