// SPDX-License-Identifier: MIT
#pragma once
// What the exchange readers and writers share: the record <-> form conversions, the record's
// validation, round-trip number text and strict number parsing.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>
#include <splinekit/nurbs.hpp>
#include <string>
#include <string_view>
#include <system_error>
#include <variant>
#include <vector>

namespace splinekit {

inline exchange_curve to_exchange(const bspline<double>& c) {
  exchange_curve r;
  r.degree = c.degree();
  r.knots.assign(c.knots().values().begin(), c.knots().values().end());
  r.control_points.assign(c.control_points().begin(), c.control_points().end());
  r.dim = c.dim();
  return r;
}

inline exchange_curve to_exchange(const nurbs<double>& c) {
  exchange_curve r;
  r.degree = c.degree();
  r.knots.assign(c.knots().values().begin(), c.knots().values().end());
  r.control_points.assign(c.control_points().begin(), c.control_points().end());
  r.weights.assign(c.weights().begin(), c.weights().end());
  r.dim = c.dim();
  return r;
}

inline void validate_exchange_curve(const exchange_curve& c, std::string_view where) {
  using detail::cat;
  if (c.dim < 1 || c.dim > 3)
    throw invalid_input(cat(where, ": dimension ", c.dim, " is not 1, 2 or 3"));
  if (c.degree < 1) throw invalid_input(cat(where, ": degree ", c.degree, " must be at least 1"));
  if (c.control_points.size() % c.dim != 0)
    throw invalid_input(cat(where, ": ", c.control_points.size(),
                            " coordinates are not a whole number of ", c.dim, "-D points"));
  const std::size_t n = c.size();
  const auto p = static_cast<std::size_t>(c.degree);
  if (n < p + 1)
    throw invalid_input(cat(where, ": ", n, " control points are too few for degree ", c.degree));
  if (c.knots.size() != n + p + 1)
    throw invalid_input(cat(where, ": ", c.knots.size(), " knots, but ", n,
                            " control points of degree ", c.degree, " need ", n + p + 1));
  if (c.rational() && c.weights.size() != n)
    throw invalid_input(cat(where, ": ", c.weights.size(), " weights for ", n, " control points"));
  for (std::size_t i = 0; i < c.knots.size(); ++i)
    if (!std::isfinite(c.knots[i]))
      throw invalid_input(cat(where, ": knots[", i, "] = ", c.knots[i], " is not finite"));
  for (std::size_t i = 0; i < c.control_points.size(); ++i)
    if (!std::isfinite(c.control_points[i]))
      throw invalid_input(cat(where, ": control point ", i / c.dim, " coordinate ", i % c.dim,
                              " = ", c.control_points[i], " is not finite"));
  for (std::size_t i = 0; i < c.weights.size(); ++i)
    if (!(c.weights[i] > 0) || !std::isfinite(c.weights[i]))
      throw invalid_input(
          cat(where, ": weights[", i, "] = ", c.weights[i], " must be positive and finite"));
  try {
    (void)knot_vector<double>(c.knots, c.degree);
  } catch (const invalid_input& e) {
    throw invalid_input(cat(where, ": ", e.what()));
  }
}

inline std::variant<bspline<double>, nurbs<double>> to_form(const exchange_curve& c) {
  validate_exchange_curve(c, "curve");
  if (c.rational()) return nurbs<double>(c.degree, c.knots, c.control_points, c.weights, c.dim);
  return bspline<double>(c.degree, c.knots, c.control_points, c.dim);
}

namespace detail::exchange {

/// The shortest text that reads back to `v`, with a decimal point in the mantissa (STEP and
/// IGES reals need one) and `exp` as the exponent letter ('E' for STEP, 'D' for IGES).
inline std::string real_text(double v, char exp = 'E') {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  const auto e = s.find('e');
  std::string mant = s.substr(0, e), tail = e == std::string::npos ? "" : s.substr(e + 1);
  if (mant.find('.') == std::string::npos) mant += '.';
  if (tail.empty()) return mant;
  return mant + exp + tail;
}

/// Parses a whole number token (decimal, optional sign, optional exponent written with E, e, D
/// or d); nullopt when the text is not exactly one finite number.
inline std::optional<double> parse_real(std::string_view s) {
  std::string t(s);
  for (char& c : t)
    if (c == 'D' || c == 'd') c = 'e';
  if (!t.empty() && t.front() == '+') t.erase(0, 1);
  if (t.empty()) return std::nullopt;
  // A trailing '.' before the exponent or at the end ("1.", "1.E3") is legal in STEP and IGES.
  double v = 0;
  const char* b = t.data();
  const char* end = t.data() + t.size();
  const auto res = std::from_chars(b, end, v);
  if (res.ec != std::errc{} || res.ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// Integer token; nullopt unless exactly an integer that fits an int.
inline std::optional<long long> parse_integer(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  long long v = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || res.ec != std::errc{} || res.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

/// A parsed 3-D curve whose z are all 0 becomes 2-D when the file marks it planar.
inline void drop_zero_z(exchange_curve& c) {
  if (c.dim != 3) return;
  for (std::size_t i = 2; i < c.control_points.size(); i += 3)
    if (c.control_points[i] != 0) return;
  std::vector<double> xy;
  xy.reserve(c.control_points.size() / 3 * 2);
  for (std::size_t i = 0; i + 2 < c.control_points.size(); i += 3) {
    xy.push_back(c.control_points[i]);
    xy.push_back(c.control_points[i + 1]);
  }
  c.control_points = std::move(xy);
  c.dim = 2;
}

/// Coordinate c of point i, 0 beyond the record's dimension (2-D points written as 3-D).
inline double coord(const exchange_curve& r, std::size_t i, std::size_t c) {
  return c < r.dim ? r.control_points[i * r.dim + c] : 0.0;
}

/// Distinct knots and their multiplicities (STEP's form of the knot vector).
inline void knot_multiplicities(std::span<const double> t, std::vector<double>& values,
                                std::vector<int>& mult) {
  values.clear();
  mult.clear();
  for (const double k : t) {
    if (!values.empty() && values.back() == k) {
      ++mult.back();
    } else {
      values.push_back(k);
      mult.push_back(1);
    }
  }
}

/// What every writer checks first: a valid record of 2 or 3 dimensions.
inline void validate_for_writing(const exchange_curve& c, std::string_view writer,
                                 std::size_t index) {
  const std::string where = cat(writer, ": curves[", index, "]");
  validate_exchange_curve(c, where);
  if (c.dim < 2) throw invalid_input(cat(where, ": a 1-D curve has no place in a CAD file"));
}

/// Sorted, unique list "A, B, C" of names.
inline std::string name_list(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

}  // namespace detail::exchange
}  // namespace splinekit
