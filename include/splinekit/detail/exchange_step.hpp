// SPDX-License-Identifier: MIT
#pragma once
// STEP (ISO 10303-21) curves: a Part 21 tokenizer and parser (entity instances, complex
// instances, strings with '' escapes, comments, lists, enumerations, $ and *, typed
// parameters, #references), the B-spline curve entities read from it, and the writer of an
// AP214 file with a minimal product chain around a GEOMETRIC_CURVE_SET.

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <map>
#include <splinekit/detail/exchange_common.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace splinekit {
namespace detail::step {

using detail::cat;

/// One parameter of an entity record.
struct value {
  enum kind_t { integer, real, string, enumeration, ref, list, omitted, derived, typed, binary };
  kind_t kind = omitted;
  double number = 0;  ///< integer and real
  long long id = 0;   ///< ref
  std::string text;   ///< string (unescaped), enumeration (without dots), typed (its keyword)
  std::vector<value> items;  ///< list, typed (one item)
  std::size_t line = 0, column = 0;
};

/// KEYWORD(params) — a simple instance has one, a complex instance several.
struct record {
  std::string name;
  std::vector<value> params;
};

struct instance {
  long long id = 0;
  std::vector<record> records;
  std::size_t line = 0;
  [[nodiscard]] const record* find(std::string_view name) const {
    for (const auto& r : records)
      if (r.name == name) return &r;
    return nullptr;
  }
};

inline const char* kind_name(value::kind_t k) {
  switch (k) {
    case value::integer:
      return "an integer";
    case value::real:
      return "a real";
    case value::string:
      return "a string";
    case value::enumeration:
      return "an enumeration";
    case value::ref:
      return "a reference";
    case value::list:
      return "a list";
    case value::omitted:
      return "$";
    case value::derived:
      return "*";
    case value::typed:
      return "a typed parameter";
    case value::binary:
      return "a binary";
  }
  return "?";
}

/// The Part 21 text as tokens, parsed on the fly by a recursive descent.
class parser {
 public:
  explicit parser(std::string_view text) : s_(text) {}

  std::map<long long, instance> parse() {
    skip_space();
    if (s_.substr(i_, 13) != "ISO-10303-21;") fail("the file does not start with ISO-10303-21;");
    advance(13);
    expect_keyword("HEADER");
    expect(';');
    // Header entities: FILE_DESCRIPTION(...); ... ENDSEC;
    while (true) {
      const std::string kw = keyword();
      if (kw == "ENDSEC") break;
      record r;
      r.name = kw;
      parse_params(r.params);
      expect(';');
    }
    expect(';');
    std::map<long long, instance> out;
    bool any_data = false;
    while (true) {
      skip_space();
      if (s_.substr(i_, 17) == "END-ISO-10303-21;") break;
      const std::string kw = keyword();
      if (kw != "DATA") fail(cat("expected DATA or END-ISO-10303-21, got '", kw, "'"));
      any_data = true;
      skip_space();
      if (peek() == '(') {
        std::vector<value> ignored;
        parse_params(ignored);
      }
      expect(';');
      while (true) {
        skip_space();
        if (peek() != '#') {
          const std::string end = keyword();
          if (end != "ENDSEC")
            fail(cat("expected an instance #N = ... or ENDSEC, got '", end, "'"));
          expect(';');
          break;
        }
        instance inst = parse_instance();
        const long long id = inst.id;
        if (!out.emplace(id, std::move(inst)).second) fail(cat("#", id, " is defined twice"));
      }
    }
    if (!any_data) fail("the file has no DATA section");
    return out;
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0, line_ = 1, col_ = 1;

  [[noreturn]] void fail(const std::string& what) const {
    throw invalid_input(cat("STEP: line ", line_, ", column ", col_, ": ", what));
  }
  [[nodiscard]] char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void advance(std::size_t n = 1) {
    for (std::size_t k = 0; k < n && i_ < s_.size(); ++k, ++i_) {
      if (s_[i_] == '\n') {
        ++line_;
        col_ = 1;
      } else {
        ++col_;
      }
    }
  }
  void skip_space() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        advance();
      } else if (c == '/' && i_ + 1 < s_.size() && s_[i_ + 1] == '*') {
        const std::size_t l = line_, co = col_;
        const std::size_t end = s_.find("*/", i_ + 2);
        if (end == std::string_view::npos) {
          line_ = l;
          col_ = co;
          fail("unterminated comment");
        }
        advance(end + 2 - i_);
      } else {
        break;
      }
    }
  }
  void expect(char c) {
    skip_space();
    if (peek() != c) {
      if (peek() == '\0') fail(cat("expected '", std::string(1, c), "', got the end of the file"));
      fail(cat("expected '", std::string(1, c), "', got '", std::string(1, peek()), "'"));
    }
    advance();
  }
  static bool keyword_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
  }
  std::string keyword() {
    skip_space();
    const std::size_t b = i_;
    if (peek() == '!') advance();
    if (!std::isalpha(static_cast<unsigned char>(peek()))) {
      if (peek() == '\0') fail("expected a keyword, got the end of the file");
      fail(cat("expected a keyword, got '", std::string(1, peek()), "'"));
    }
    while (keyword_char(peek())) advance();
    return std::string(s_.substr(b, i_ - b));
  }
  void expect_keyword(std::string_view kw) {
    const std::string got = keyword();
    if (got != kw) fail(cat("expected ", kw, ", got '", got, "'"));
  }

  long long parse_id() {
    // at '#'
    advance();
    const std::size_t b = i_;
    while (std::isdigit(static_cast<unsigned char>(peek()))) advance();
    const auto v = exchange::parse_integer(s_.substr(b, i_ - b));
    if (!v || *v < 0) fail("expected an instance number after '#'");
    return *v;
  }

  instance parse_instance() {
    instance inst;
    inst.line = line_;
    inst.id = parse_id();
    expect('=');
    skip_space();
    if (peek() == '(') {  // complex instance: (A(...) B(...) ...)
      advance();
      while (true) {
        skip_space();
        if (peek() == ')') {
          advance();
          break;
        }
        record r;
        r.name = keyword();
        parse_params(r.params);
        inst.records.push_back(std::move(r));
      }
      if (inst.records.empty()) fail(cat("#", inst.id, ": empty complex instance"));
    } else {
      record r;
      r.name = keyword();
      parse_params(r.params);
      inst.records.push_back(std::move(r));
    }
    expect(';');
    return inst;
  }

  /// '(' [value {',' value}] ')'
  void parse_params(std::vector<value>& out) {
    expect('(');
    skip_space();
    if (peek() == ')') {
      advance();
      return;
    }
    while (true) {
      out.push_back(parse_value());
      skip_space();
      if (peek() == ',') {
        advance();
        continue;
      }
      if (peek() == ')') {
        advance();
        return;
      }
      if (peek() == '\0') fail("expected ',' or ')', got the end of the file");
      fail(cat("expected ',' or ')', got '", std::string(1, peek()), "'"));
    }
  }

  value parse_value() {
    skip_space();
    value v;
    v.line = line_;
    v.column = col_;
    const char c = peek();
    if (c == '$') {
      advance();
      v.kind = value::omitted;
    } else if (c == '*') {
      advance();
      v.kind = value::derived;
    } else if (c == '#') {
      v.kind = value::ref;
      v.id = parse_id();
    } else if (c == '\'') {
      v.kind = value::string;
      advance();
      while (true) {
        if (i_ >= s_.size()) {
          line_ = v.line;
          col_ = v.column;
          fail("unterminated string");
        }
        const char d = s_[i_];
        if (d == '\'') {
          if (i_ + 1 < s_.size() && s_[i_ + 1] == '\'') {
            v.text += '\'';
            advance(2);
            continue;
          }
          advance();
          break;
        }
        if (d == '\\' && i_ + 1 < s_.size() && s_[i_ + 1] == '\\') {
          v.text += '\\';
          advance(2);
          continue;
        }
        if (d == '\n' || d == '\r') {  // line breaks inside strings are not part of it
          advance();
          continue;
        }
        v.text += d;
        advance();
      }
    } else if (c == '"') {
      v.kind = value::binary;
      advance();
      const std::size_t b = i_;
      while (std::isxdigit(static_cast<unsigned char>(peek()))) advance();
      v.text = std::string(s_.substr(b, i_ - b));
      if (peek() != '"') fail("unterminated binary");
      advance();
    } else if (c == '.') {
      // an enumeration .NAME. or a real like .5 (not Part 21, but be precise in the message)
      advance();
      const std::size_t b = i_;
      while (std::isalnum(static_cast<unsigned char>(peek())) || peek() == '_') advance();
      if (peek() != '.' || i_ == b) fail("malformed enumeration (expected .NAME.)");
      v.kind = value::enumeration;
      v.text = std::string(s_.substr(b, i_ - b));
      advance();
    } else if (c == '(') {
      v.kind = value::list;
      parse_params(v.items);
    } else if (c == '+' || c == '-' || std::isdigit(static_cast<unsigned char>(c))) {
      const std::size_t b = i_;
      advance();
      bool is_real = false;
      while (true) {
        const char d = peek();
        if (std::isdigit(static_cast<unsigned char>(d))) {
          advance();
        } else if (d == '.') {
          is_real = true;
          advance();
        } else if (d == 'E' || d == 'e') {
          is_real = true;
          advance();
          if (peek() == '+' || peek() == '-') advance();
        } else {
          break;
        }
      }
      const std::string_view tok = s_.substr(b, i_ - b);
      if (is_real) {
        std::string t(tok);
        // "1." and "1.E5": from_chars wants a digit after the point.
        const auto dot = t.find('.');
        if (dot != std::string::npos &&
            (dot + 1 == t.size() || !std::isdigit(static_cast<unsigned char>(t[dot + 1]))))
          t.insert(dot + 1, "0");
        const auto r = exchange::parse_real(t);
        if (!r) {
          line_ = v.line;
          col_ = v.column;
          fail(cat("malformed or non-finite real '", tok, "'"));
        }
        v.kind = value::real;
        v.number = *r;
      } else {
        const auto r = exchange::parse_integer(tok);
        if (!r) {
          line_ = v.line;
          col_ = v.column;
          fail(cat("malformed integer '", tok, "'"));
        }
        v.kind = value::integer;
        v.number = static_cast<double>(*r);
      }
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '!') {
      v.kind = value::typed;
      v.text = keyword();
      expect('(');
      v.items.push_back(parse_value());
      expect(')');
    } else if (c == '\0') {
      fail("expected a parameter, got the end of the file");
    } else {
      fail(cat("expected a parameter, got '", std::string(1, c), "'"));
    }
    return v;
  }
};

/// The curve entity names this reader does not read (it reports them instead of skipping).
inline bool unsupported_curve(std::string_view n) {
  static constexpr std::string_view names[] = {"LINE",
                                               "CIRCLE",
                                               "ELLIPSE",
                                               "PARABOLA",
                                               "HYPERBOLA",
                                               "POLYLINE",
                                               "TRIMMED_CURVE",
                                               "COMPOSITE_CURVE",
                                               "OFFSET_CURVE_2D",
                                               "OFFSET_CURVE_3D",
                                               "BEZIER_CURVE",
                                               "UNIFORM_CURVE",
                                               "QUASI_UNIFORM_CURVE",
                                               "CURVE_REPLICA",
                                               "CLOTHOID",
                                               "POLYNOMIAL_CURVE"};
  return std::find(std::begin(names), std::end(names), n) != std::end(names);
}

class curve_reader {
 public:
  explicit curve_reader(const std::map<long long, instance>& data) : data_(data) {}

  std::vector<exchange_curve> read() {
    std::vector<exchange_curve> out;
    std::vector<std::string> unsupported;
    for (const auto& [id, inst] : data_) {
      for (const auto& r : inst.records) {
        if (r.name == "TRIMMED_CURVE") {
          if (!full_trim(id, r)) unsupported.push_back(cat("#", id, " TRIMMED_CURVE"));
        } else if (unsupported_curve(r.name)) {
          unsupported.push_back(cat("#", id, " ", r.name));
        }
      }
      if (inst.find("B_SPLINE_CURVE_WITH_KNOTS") != nullptr) out.push_back(curve(inst));
    }
    if (!unsupported.empty())
      throw invalid_input(
          cat("STEP: unsupported curve entities (only B_SPLINE_CURVE_WITH_KNOTS, its rational "
              "form and a TRIMMED_CURVE of its whole domain are read): ",
              exchange::name_list(unsupported)));
    if (out.empty()) throw invalid_input("STEP: the file has no B_SPLINE_CURVE_WITH_KNOTS");
    return out;
  }

 private:
  const std::map<long long, instance>& data_;

  /// The PARAMETER_VALUE of a trimming select list, if it has one.
  static const value* parameter_value(const value& list) {
    if (list.kind != value::list) return nullptr;
    for (const auto& v : list.items)
      if (v.kind == value::typed && v.text == "PARAMETER_VALUE" && v.items.size() == 1 &&
          (v.items[0].kind == value::real || v.items[0].kind == value::integer))
        return &v.items[0];
    return nullptr;
  }

  /// A TRIMMED_CURVE (name, basis, trim_1, trim_2, sense, master) that keeps the whole domain
  /// of a B-spline basis curve in its own sense (what OpenCASCADE writes around every edge):
  /// the basis curve is read, the trim adds nothing. Any other trim is unsupported.
  bool full_trim(long long id, const record& r) const {
    if (r.params.size() != 6 || r.params[1].kind != value::ref) return false;
    const auto it = data_.find(r.params[1].id);
    if (it == data_.end() || it->second.find("B_SPLINE_CURVE_WITH_KNOTS") == nullptr) return false;
    if (r.params[4].kind != value::enumeration || r.params[4].text != "T") return false;
    const value* a = parameter_value(r.params[2]);
    const value* b = parameter_value(r.params[3]);
    if (a == nullptr || b == nullptr) return false;
    const exchange_curve basis = curve(it->second);
    const double lo = basis.knots[static_cast<std::size_t>(basis.degree)];
    const double hi = basis.knots[basis.size()];
    // The trim parameters are printed from the same doubles; allow their last digits.
    const double tol = 1e-12 * std::max({std::abs(lo), std::abs(hi), hi - lo});
    (void)id;
    return std::abs(a->number - lo) <= tol && std::abs(b->number - hi) <= tol;
  }

  [[noreturn]] static void fail(long long id, const std::string& what) {
    throw invalid_input(cat("STEP: #", id, ": ", what));
  }

  static const value& param(long long id, const record& r, std::size_t k, value::kind_t kind,
                            std::string_view what) {
    if (k >= r.params.size())
      fail(id, cat(r.name, " has ", r.params.size(), " parameters, expected ", what,
                   " as parameter ", k + 1));
    const value& v = r.params[k];
    const bool ok = v.kind == kind || (kind == value::real && v.kind == value::integer);
    if (!ok)
      fail(id, cat(r.name, " parameter ", k + 1, " (", what, ", line ", v.line, ", column ",
                   v.column, "): expected ", kind_name(kind), ", got ", kind_name(v.kind)));
    return v;
  }

  static std::vector<double> reals(long long id, const record& r, std::size_t k,
                                   std::string_view what, bool integers) {
    const value& l = param(id, r, k, value::list, what);
    std::vector<double> out;
    for (std::size_t j = 0; j < l.items.size(); ++j) {
      const value& v = l.items[j];
      if (v.kind != value::integer && (integers || v.kind != value::real))
        fail(id, cat(r.name, " ", what, "[", j, "] (line ", v.line, ", column ", v.column,
                     "): expected ", integers ? "an integer" : "a number", ", got ",
                     kind_name(v.kind)));
      out.push_back(v.number);
    }
    return out;
  }

  /// The Cartesian coordinates of the CARTESIAN_POINT #ref.
  std::vector<double> point(long long from, const value& ref, std::size_t j) const {
    const auto it = data_.find(ref.id);
    if (it == data_.end())
      fail(from, cat("control point ", j, " refers to #", ref.id, ", which is not defined"));
    const record* r = it->second.find("CARTESIAN_POINT");
    if (r == nullptr)
      fail(from, cat("control point ", j, " refers to #", ref.id, ", a ",
                     it->second.records.front().name, ", not a CARTESIAN_POINT"));
    auto c = reals(ref.id, *r, 1, "coordinates", false);
    if (c.empty() || c.size() > 3)
      fail(ref.id, cat("CARTESIAN_POINT has ", c.size(), " coordinates (expected 1 to 3)"));
    return c;
  }

  exchange_curve curve(const instance& inst) const {
    const long long id = inst.id;
    const record& k = *inst.find("B_SPLINE_CURVE_WITH_KNOTS");
    const bool simple = inst.records.size() == 1;
    // simple: (name, degree, points, form, closed, self_intersect, mults, knots, spec)
    // complex: B_SPLINE_CURVE(degree, points, form, closed, self) + WITH_KNOTS(mults, knots, spec)
    const record* b = simple ? &k : inst.find("B_SPLINE_CURVE");
    if (b == nullptr) fail(id, "a complex B_SPLINE_CURVE_WITH_KNOTS without B_SPLINE_CURVE");
    for (const auto& r : inst.records)
      if (r.name == "BEZIER_CURVE" || r.name == "UNIFORM_CURVE" || r.name == "QUASI_UNIFORM_CURVE")
        fail(id, cat("unsupported curve entity ", r.name));
    const std::size_t o = simple ? 1 : 0;
    exchange_curve c;
    if (simple) {
      const value& n = param(id, k, 0, value::string, "name");
      c.name = n.text;
    } else if (const record* ri = inst.find("REPRESENTATION_ITEM");
               ri != nullptr && !ri->params.empty() && ri->params[0].kind == value::string) {
      c.name = ri->params[0].text;
    }
    const value& deg = param(id, *b, o, value::integer, "degree");
    if (!(deg.number >= 1 && deg.number <= 64))
      fail(id, cat("degree ", deg.number, " is not in 1..64"));
    c.degree = static_cast<int>(deg.number);
    const value& pts = param(id, *b, o + 1, value::list, "control_points_list");
    for (std::size_t j = 0; j < pts.items.size(); ++j) {
      const value& r = pts.items[j];
      if (r.kind != value::ref)
        fail(id,
             cat("control_points_list[", j, "]: expected a reference, got ", kind_name(r.kind)));
      const auto p = point(id, r, j);
      if (j == 0) c.dim = p.size();
      if (p.size() != c.dim)
        fail(id, cat("control point ", j, " (#", r.id, ") has ", p.size(),
                     " coordinates, the first has ", c.dim));
      c.control_points.insert(c.control_points.end(), p.begin(), p.end());
    }
    if (pts.items.empty()) fail(id, "control_points_list is empty");
    const value& closed = param(id, *b, o + 3, value::enumeration, "closed_curve");
    c.closed = closed.text == "T";
    const std::size_t ko = simple ? 6 : 0;
    const auto mult = reals(id, k, ko, "knot_multiplicities", true);
    const auto kv = reals(id, k, ko + 1, "knots", false);
    if (mult.size() != kv.size())
      fail(id, cat(mult.size(), " knot multiplicities for ", kv.size(), " knots"));
    for (std::size_t j = 0; j < mult.size(); ++j) {
      if (!(mult[j] >= 1 && mult[j] <= 65))
        fail(id, cat("knot_multiplicities[", j, "] = ", mult[j], " is not in 1..65"));
      c.knots.insert(c.knots.end(), static_cast<std::size_t>(mult[j]), kv[j]);
      if (c.knots.size() > c.control_points.size() + 200)
        fail(id, "the knot multiplicities add up to more knots than the points allow");
    }
    if (const record* rr = inst.find("RATIONAL_B_SPLINE_CURVE")) {
      c.weights = reals(id, *rr, simple ? 1 : 0, "weights_data", false);
    }
    validate_exchange_curve(c, cat("STEP: #", id));
    return c;
  }
};

/// A STEP string literal: quotes doubled, backslashes doubled, only printable ASCII.
inline std::string quote(std::string_view s) {
  std::string out = "'";
  for (const char c : s) {
    if (c == '\'') {
      out += "''";
    } else if (c == '\\') {
      out += "\\\\";
    } else if (c >= 0x20 && c < 0x7F) {
      out += c;
    } else {
      out += '_';
    }
  }
  return out + "'";
}

template <class T>
std::string join_list(const std::vector<T>& v) {
  std::string out = "(";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ',';
    out += v[i];
  }
  return out + ")";
}

}  // namespace detail::step

inline std::vector<exchange_curve> read_step(std::string_view text) {
  detail::step::parser p(text);
  const auto data = p.parse();
  return detail::step::curve_reader(data).read();
}

inline std::string write_step(std::span<const exchange_curve> curves, std::string_view file_name) {
  using detail::cat;
  using detail::exchange::real_text;
  using detail::step::join_list;
  using detail::step::quote;
  if (curves.empty()) throw invalid_input("write_step: no curves to write");
  for (std::size_t i = 0; i < curves.size(); ++i)
    detail::exchange::validate_for_writing(curves[i], "write_step", i);
  std::string data;
  long long next = 20;
  std::vector<std::string> curve_ids;
  for (const auto& c : curves) {
    std::vector<std::string> pts;
    for (std::size_t i = 0; i < c.size(); ++i) {
      std::vector<std::string> xyz;
      for (std::size_t d = 0; d < 3; ++d)
        xyz.push_back(real_text(detail::exchange::coord(c, i, d)));
      data += cat("#", next, "=CARTESIAN_POINT('',", join_list(xyz), ");\n");
      pts.push_back(cat("#", next++));
    }
    std::vector<double> kv;
    std::vector<int> mult;
    detail::exchange::knot_multiplicities(c.knots, kv, mult);
    std::vector<std::string> ks, ms;
    for (const double k : kv) ks.push_back(real_text(k));
    for (const int m : mult) ms.push_back(cat(m));
    const std::string closed = c.closed ? ".T." : ".F.";
    const long long id = next++;
    curve_ids.push_back(cat("#", id));
    if (!c.rational()) {
      data += cat("#", id, "=B_SPLINE_CURVE_WITH_KNOTS(", quote(c.name), ",", c.degree, ",",
                  join_list(pts), ",.UNSPECIFIED.,", closed, ",.F.,", join_list(ms), ",",
                  join_list(ks), ",.UNSPECIFIED.);\n");
    } else {
      std::vector<std::string> ws;
      for (const double w : c.weights) ws.push_back(real_text(w));
      data += cat("#", id, "=(BOUNDED_CURVE()B_SPLINE_CURVE(", c.degree, ",", join_list(pts),
                  ",.UNSPECIFIED.,", closed, ",.F.)B_SPLINE_CURVE_WITH_KNOTS(", join_list(ms), ",",
                  join_list(ks),
                  ",.UNSPECIFIED.)CURVE()GEOMETRIC_REPRESENTATION_ITEM()"
                  "RATIONAL_B_SPLINE_CURVE(",
                  join_list(ws), ")REPRESENTATION_ITEM(", quote(c.name), "));\n");
    }
  }
  std::string out;
  out += "ISO-10303-21;\nHEADER;\n";
  out += "FILE_DESCRIPTION(('splinekit curves'),'2;1');\n";
  out += cat("FILE_NAME(", quote(file_name),
             ",'2000-01-01T00:00:00',(''),(''),'splinekit','splinekit','');\n");
  out += "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n";
  out += "#1=APPLICATION_CONTEXT('automotive design');\n";
  out +=
      "#2=APPLICATION_PROTOCOL_DEFINITION('international standard','automotive_design',2000,"
      "#1);\n";
  out += "#3=PRODUCT_CONTEXT('',#1,'mechanical');\n";
  out += "#4=PRODUCT('splinekit','splinekit','',(#3));\n";
  out += "#5=PRODUCT_DEFINITION_FORMATION('','',#4);\n";
  out += "#6=PRODUCT_DEFINITION_CONTEXT('part definition',#1,'design');\n";
  out += "#7=PRODUCT_DEFINITION('design','',#5,#6);\n";
  out += "#8=PRODUCT_DEFINITION_SHAPE('','',#7);\n";
  out += "#9=(LENGTH_UNIT()NAMED_UNIT(*)SI_UNIT(.MILLI.,.METRE.));\n";
  out += "#10=(NAMED_UNIT(*)PLANE_ANGLE_UNIT()SI_UNIT($,.RADIAN.));\n";
  out += "#11=(NAMED_UNIT(*)SI_UNIT($,.STERADIAN.)SOLID_ANGLE_UNIT());\n";
  out +=
      "#12=UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(1.E-07),#9,'distance_accuracy_value',"
      "'confusion accuracy');\n";
  out +=
      cat("#13=(GEOMETRIC_REPRESENTATION_CONTEXT(3)GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((#12))"
          "GLOBAL_UNIT_ASSIGNED_CONTEXT((#9,#10,"
          "#11))REPRESENTATION_CONTEXT('',''));\n");
  out += "#14=SHAPE_DEFINITION_REPRESENTATION(#8,#15);\n";
  out += "#15=GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION('',(#16),#13);\n";
  out += cat("#16=GEOMETRIC_CURVE_SET('',", join_list(curve_ids), ");\n");
  out += "#17=PRODUCT_RELATED_PRODUCT_CATEGORY('part',$,(#4));\n";
  out += data;
  out += "ENDSEC;\nEND-ISO-10303-21;\n";
  return out;
}

}  // namespace splinekit
