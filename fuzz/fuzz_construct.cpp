// SPDX-License-Identifier: MIT
// libFuzzer target: every constructor of splinekit fed with arbitrary numbers (knots, points,
// weights, tensions, biases, end conditions, degrees, keys), then the accepted curve evaluated
// at and around its domain with each boundary policy, and transformed (knot insertion, split,
// elevation, derivative curves, conversions). Contract checked:
// - a rejected input throws invalid_input, out_of_domain or numerical_error, nothing else;
// - an accepted input built from moderate numbers (see fuzz::bytes::real) gives finite values
//   everywhere in the domain and under boundary::clamp;
// - outside the domain boundary::error throws out_of_domain, and NaN always throws.

#include <cmath>
#include <limits>
#include <splinekit/batch.hpp>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/cardinal.hpp>
#include <splinekit/catmull_rom.hpp>
#include <splinekit/convert.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/fit.hpp>
#include <splinekit/hermite.hpp>
#include <splinekit/interpolate.hpp>
#include <splinekit/knots.hpp>
#include <splinekit/kochanek_bartels.hpp>
#include <splinekit/monotone.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>

#include "fuzz_input.hpp"

namespace sk = splinekit;
using vec = std::vector<double>;

namespace {

/// Whether a curve's values may exceed the double range inside its domain although its
/// numbers are finite: a piecewise polynomial whose bound sum_j |a_kj| w_k^j on some segment
/// (w_k its width) is not finite, e.g. a coefficient of 1e62 on a span of 1e62 at degree 5
/// (found by fuzz_construct): no finite value is right there. The forms with control points
/// stay in their convex hull and cannot.
template <class Curve>
bool values_may_overflow(const Curve&) {
  return false;
}
bool values_may_overflow(const sk::ppoly<double>& p) {
  const auto x = p.breakpoints();
  const std::size_t o = p.order(), d = p.dim();
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    const double w = x[k + 1] - x[k];
    for (std::size_t c = 0; c < d; ++c) {
      double bound = 0, power = 1;
      for (std::size_t j = 0; j < o; ++j, power *= w)
        bound += std::fabs(p.coefficient(k, j, c)) * power;
      if (!(bound <= std::numeric_limits<double>::max())) return true;
    }
  }
  return false;
}

/// Evaluates c at its ends, inside, one ulp around each end, outside, at NaN and at a fuzzed
/// parameter, with every policy; checks the contract above.
template <class Curve>
void probe(const Curve& c, fuzz::bytes& in, bool moderate_input) {
  // values that overflow the double range are no contract violation (values_may_overflow)
  const bool moderate = moderate_input && !values_may_overflow(c);
  const auto d = c.domain();
  if (!(d.lo < d.hi) && !(d.lo == d.hi)) fuzz::fail("domain is not an interval");
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> us = {d.lo,
                            d.hi,
                            d.lo + (d.hi - d.lo) / 2,
                            d.lo + (d.hi - d.lo) / 3,
                            std::nextafter(d.lo, inf),
                            std::nextafter(d.hi, -inf)};
  for (int k = 0; k < 3; ++k) {
    const double f = static_cast<double>(in.byte()) / 255.0;
    us.push_back(d.lo + f * (d.hi - d.lo));
  }
  for (const double u : us) {
    if (!d.contains(u)) continue;  // e.g. d.lo + (hi - lo) / 2 when hi - lo overflows
    for (const auto b : {sk::boundary::error, sk::boundary::clamp, sk::boundary::extrapolate}) {
      vec v;
      if (!fuzz::accepted([&] { v = c(u, b); }))
        if (moderate) fuzz::fail("evaluation inside the domain threw on moderate input");
      if (moderate) fuzz::require_finite(v, "non-finite value inside the domain");
    }
    if (moderate) {
      vec v1;
      fuzz::accepted([&] { v1 = c.derivative(u, 1); });
    }
  }
  const double outside[] = {std::nextafter(d.lo, -inf), std::nextafter(d.hi, inf),
                            d.lo - (d.hi - d.lo), in.real()};
  for (const double u : outside) {
    if (d.contains(u)) continue;
    bool threw_domain = false;
    try {
      (void)c(u, sk::boundary::error);
    } catch (const sk::out_of_domain&) {
      threw_domain = true;
    } catch (...) {
      fuzz::fail("outside the domain with boundary::error threw something else");
    }
    if (!threw_domain) fuzz::fail("outside the domain with boundary::error did not throw");
    vec v;
    if (fuzz::accepted([&] { v = c(u, sk::boundary::clamp); })) {
      if (moderate) fuzz::require_finite(v, "non-finite value under boundary::clamp");
    } else if (moderate && std::isfinite(u)) {
      fuzz::fail("boundary::clamp threw for a finite parameter");
    }
    fuzz::accepted([&] { v = c(u, sk::boundary::extrapolate); });
  }
  for (const auto b : {sk::boundary::error, sk::boundary::clamp, sk::boundary::extrapolate}) {
    bool threw = false;
    try {
      (void)c(std::numeric_limits<double>::quiet_NaN(), b);
    } catch (const sk::out_of_domain&) {
      threw = true;
    } catch (...) {
      fuzz::fail("NaN parameter threw something other than out_of_domain");
    }
    if (!threw) fuzz::fail("NaN parameter did not throw");
  }
}

/// Prints a curve's defining numbers (for reproducing a finding by hand).
template <class Curve>
void describe(const Curve& c) {
  std::fprintf(stderr, "degree %d, dim %zu\n", c.degree(), c.dim());
  if constexpr (requires { c.knots(); }) {
    std::fprintf(stderr, "knots:");
    for (double k : c.knots().values()) std::fprintf(stderr, " %.17g", k);
    std::fprintf(stderr, "\n");
  }
  if constexpr (requires { c.breakpoints(); }) {
    std::fprintf(stderr, "breakpoints:");
    for (double k : c.breakpoints()) std::fprintf(stderr, " %.17g", k);
    std::fprintf(stderr, "\n");
  }
  if constexpr (requires { c.coefficients(); }) {
    std::fprintf(stderr, "coefficients:");
    for (double k : c.coefficients()) std::fprintf(stderr, " %.17g", k);
    std::fprintf(stderr, "\n");
  }
  if constexpr (requires { c.control_points(); }) {
    std::fprintf(stderr, "control points:");
    for (double k : c.control_points()) std::fprintf(stderr, " %.17g", k);
    std::fprintf(stderr, "\n");
  }
  if constexpr (requires { c.weights(); }) {
    std::fprintf(stderr, "weights:");
    for (double k : c.weights()) std::fprintf(stderr, " %.17g", k);
    std::fprintf(stderr, "\n");
  }
}

/// Batch evaluation of a form agrees in finiteness with the plain one.
template <class Curve>
void probe_batch(const Curve& c, fuzz::bytes& in, bool moderate_input) {
  if constexpr (!requires { sk::batch_evaluator<double>(c, 0); })
    return;
  else {
    const bool moderate = moderate_input && !values_may_overflow(c);
    const auto d = c.domain();
    vec u(8);
    for (auto& x : u) x = d.lo + (static_cast<double>(in.byte()) / 255.0) * (d.hi - d.lo);
    u.back() = d.hi;
    for (auto& x : u)
      if (!d.contains(x)) x = d.lo;
    vec out(u.size() * c.dim());
    const int m = in.byte() % 3;
    fuzz::accepted([&] {
      const sk::batch_evaluator<double> ev(c, m);
      ev(std::span<const double>(u), std::span<double>(out));
      if (moderate && m == 0) {
        for (double v : out)
          if (!std::isfinite(v)) {
            describe(c);
            for (std::size_t i = 0; i < u.size(); ++i)
              std::fprintf(stderr, "u = %.17g -> batch %.17g, plain %.17g\n", u[i],
                           out[i * c.dim()], c(u[i])[0]);
            fuzz::fail("non-finite batch value inside the domain");
          }
      }
    });
  }
}

template <class Curve>
void probe_bspline_ops(const Curve& c, fuzz::bytes& in, bool moderate) {
  const auto d = c.domain();
  const double u = d.lo + (static_cast<double>(in.byte()) / 255.0) * (d.hi - d.lo);
  switch (in.byte() % 8) {
    case 0:
      fuzz::accepted([&] { probe(c.insert_knot(u, in.size(1, 4)), in, moderate); });
      break;
    case 1:
      fuzz::accepted([&] {
        auto [a, b] = c.split(u);
        probe(a, in, moderate);
        probe(b, in, moderate);
      });
      break;
    case 2:
      fuzz::accepted([&] { probe(c.elevate(in.size(1, 3)), in, moderate); });
      break;
    case 3:
      if constexpr (requires { c.derivative_curve(1); })
        fuzz::accepted(
            [&] { probe(c.derivative_curve(static_cast<int>(in.size(1, 4))), in, false); });
      break;
    case 4:
      fuzz::accepted([&] {
        // times may exceed multiplicity(u): invalid_input since K1 was fixed.
        const std::size_t times = in.size(1, 3);
        auto r = c.remove_knot(u, times, std::fabs(in.real()));
        probe(r.curve, in, moderate);
      });
      break;
    case 5:
      if constexpr (requires { sk::to_ppoly(c); })
        fuzz::accepted([&] { probe(sk::to_ppoly(c), in, moderate); });
      break;
    case 6:
      fuzz::accepted([&] { (void)c.bezier_segments(); });
      break;
    default:
      probe_batch(c, in, moderate);
      break;
  }
}

sk::cubic_end<double> end_condition(fuzz::bytes& in, std::size_t cols) {
  switch (in.byte() % 5) {
    case 0:
      return sk::cubic_end<double>::not_a_knot();
    case 1:
      return sk::cubic_end<double>::natural();
    case 2:
      return sk::cubic_end<double>::periodic();
    case 3:
      return sk::cubic_end<double>::first_derivative(in.reals(in.flag() ? cols : in.size(0, 3)));
    default:
      return sk::cubic_end<double>::second_derivative(in.reals(in.flag() ? cols : in.size(0, 3)));
  }
}

sk::point_spline_options<double> point_options(fuzz::bytes& in, std::size_t n, std::size_t dim) {
  sk::point_spline_options<double> o;
  o.closed = in.flag();
  if (in.flag()) o.keys = in.sorted(in.flag() ? n + (o.closed ? 1 : 0) : in.size(0, 8));
  o.ends = static_cast<sk::end_rule>(in.byte() % 3);
  if (o.ends == sk::end_rule::tangent) {
    o.start_tangent = in.reals(in.flag() ? dim : in.size(0, 4));
    o.end_tangent = in.reals(in.flag() ? dim : in.size(0, 4));
  }
  return o;
}

void run(fuzz::bytes& in) {
  const unsigned family = in.byte();
  const std::size_t dim = in.size(1, 3);
  const std::size_t n = in.size(0, 24);
  switch (family % 16) {
    case 0: {  // B-spline from raw (maybe unsorted) or sorted knots
      const int p = static_cast<int>(in.size(0, 22)) - 1;  // -1 is invalid
      const vec knots = in.flag() ? in.sorted(n + in.size(0, 24)) : in.reals(in.size(0, 40));
      const vec cp =
          in.reals(in.flag() ? (knots.size() > static_cast<std::size_t>(p + 1)
                                    ? (knots.size() - static_cast<std::size_t>(p) - 1) * dim
                                    : 0)
                             : in.size(0, 40));
      sk::bspline<double>* none = nullptr;
      (void)none;
      fuzz::accepted([&] {
        const sk::bspline<double> c(p, knots, cp, dim);
        const bool moderate = !in.extreme();
        probe(c, in, moderate);
        probe_bspline_ops(c, in, moderate);
      });
      break;
    }
    case 1: {  // NURBS: clamped knots, fuzzed weights
      const int p = static_cast<int>(in.size(1, 8));
      const std::size_t count = in.size(1, 16);
      fuzz::accepted([&] {
        auto kv = in.flag() ? sk::knot_vector<double>::clamped(count, p, in.real(), in.real())
                            : sk::knot_vector<double>(
                                  in.sorted(count + static_cast<std::size_t>(p) + 1), p);
        const vec cp = in.reals(count * dim);
        const vec w = in.reals(in.flag() ? count : in.size(0, 20));
        const sk::nurbs<double> c(std::move(kv), cp, w, dim);
        const bool moderate = !in.extreme();
        probe(c, in, moderate);
        probe_bspline_ops(c, in, moderate);
      });
      break;
    }
    case 2: {  // Bezier
      fuzz::accepted([&] {
        const sk::bezier<double> c(in.reals(in.flag() ? n * dim : in.size(0, 30)), dim);
        const bool moderate = !in.extreme();
        probe(c, in, moderate);
        switch (in.byte() % 4) {
          case 0:
            fuzz::accepted([&] { probe(c.elevate(in.size(1, 3)), in, moderate); });
            break;
          case 1:
            fuzz::accepted([&] { probe(c.split(in.real()).first, in, moderate); });
            break;
          case 2:
            fuzz::accepted([&] { probe(to_bspline(c, in.real(), in.real()), in, moderate); });
            break;
          default:
            probe_batch(c, in, moderate);
            break;
        }
      });
      break;
    }
    case 3: {  // ppoly
      const std::size_t order = in.size(0, 8);
      fuzz::accepted([&] {
        const vec x = in.flag() ? in.sorted(n) : in.reals(n);
        const vec c = in.reals(in.flag() ? (n > 0 ? (n - 1) * order * dim : 0) : in.size(0, 40));
        const sk::ppoly<double> pp(x, c, order, dim);
        const bool moderate = !in.extreme();
        probe(pp, in, moderate);
        if (in.flag()) {
          fuzz::accepted([&] { probe(sk::to_bspline(pp), in, moderate); });
        } else {
          probe_batch(pp, in, moderate);
        }
      });
      break;
    }
    case 4: {  // cubic_spline with every end condition
      fuzz::accepted([&] {
        const vec x = in.flag() ? in.sorted(n) : in.reals(n);
        const vec y = in.reals(in.flag() ? n * dim : in.size(0, 40));
        const auto left = end_condition(in, dim), right = end_condition(in, dim);
        const auto s = sk::cubic_spline<double>(x, y, dim, left, right);
        probe(s, in, !in.extreme());
      });
      break;
    }
    case 5: {  // cubic_spline_curve
      fuzz::accepted([&] {
        const vec pts = in.reals(in.flag() ? n * dim : in.size(0, 40));
        const auto kind = static_cast<sk::parameterization>(in.byte() % 3);
        const auto left = end_condition(in, dim), right = end_condition(in, dim);
        const auto s = sk::cubic_spline_curve<double>(pts, dim, kind, left, right);
        probe(s, in, !in.extreme());
      });
      break;
    }
    case 6: {  // pchip, akima, makima
      fuzz::accepted([&] {
        const vec x = in.flag() ? in.sorted(n) : in.reals(n);
        const vec y = in.reals(in.flag() ? n * dim : in.size(0, 40));
        const unsigned which = in.byte() % 3;
        const auto s = which == 0   ? sk::pchip<double>(x, y, dim)
                       : which == 1 ? sk::akima<double>(x, y, dim)
                                    : sk::makima<double>(x, y, dim);
        probe(s, in, !in.extreme());
      });
      break;
    }
    case 7: {  // Hermite
      fuzz::accepted([&] {
        const vec p = in.reals(n * dim);
        const vec m = in.reals(in.flag() ? n * dim : in.size(0, 40));
        sk::hermite_options<double> o;
        o.closed = in.flag();
        if (in.flag()) o.keys = in.sorted(in.flag() ? n + (o.closed ? 1 : 0) : in.size(0, 8));
        if (in.flag()) {
          const vec m2 = in.reals(m.size());
          const sk::hermite_spline<double> h(p, m, m2, dim, o);
          probe(h, in, !in.extreme());
        } else {
          const sk::hermite_spline<double> h(p, m, dim, o);
          probe(h, in, !in.extreme());
        }
      });
      break;
    }
    case 8: {  // cardinal
      fuzz::accepted([&] {
        const vec p = in.reals(in.flag() ? n * dim : in.size(0, 40));
        const double t = in.real();
        const auto o = point_options(in, p.size() / dim, dim);
        const auto h = sk::cardinal<double>(p, dim, t, o);
        probe(h, in, !in.extreme());
      });
      break;
    }
    case 9: {  // Catmull-Rom
      fuzz::accepted([&] {
        const vec p = in.reals(in.flag() ? n * dim : in.size(0, 40));
        sk::catmull_rom_options<double> o;
        const unsigned a = in.byte() % 4;
        o.alpha = a == 0 ? 0.0 : a == 1 ? 0.5 : a == 2 ? 1.0 : in.real();
        o.closed = in.flag();
        o.ends = static_cast<sk::end_rule>(in.byte() % 3);
        if (o.ends == sk::end_rule::tangent) {
          o.start_tangent = in.reals(dim);
          o.end_tangent = in.reals(dim);
        }
        const auto h = sk::catmull_rom<double>(p, dim, o);
        probe(h, in, !in.extreme());
      });
      break;
    }
    case 10: {  // Kochanek-Bartels: scalar or per-key tension, continuity, bias
      fuzz::accepted([&] {
        const vec p = in.reals(in.flag() ? n * dim : in.size(0, 40));
        const std::size_t keys = in.flag() ? p.size() / dim : in.size(0, 4);
        const vec t = in.reals(keys), c = in.reals(keys), b = in.reals(keys);
        const auto o = point_options(in, p.size() / dim, dim);
        const auto h = sk::kochanek_bartels<double>(p, dim, t, c, b, o);
        probe(h, in, !in.extreme());
      });
      break;
    }
    case 11:
    case 12: {  // B-spline interpolation of functions and curves
      fuzz::accepted([&] {
        sk::interpolation_options<double> o;
        o.degree = static_cast<int>(in.size(0, 12));
        o.placement = static_cast<sk::knot_placement>(in.byte() % 3);
        for (std::size_t k = in.size(0, 2); k > 0; --k)
          o.start.push_back({static_cast<int>(in.size(0, 4)), in.reals(in.flag() ? dim : 1)});
        for (std::size_t k = in.size(0, 2); k > 0; --k)
          o.end.push_back({static_cast<int>(in.size(0, 4)), in.reals(in.flag() ? dim : 1)});
        if (o.placement == sk::knot_placement::given) o.knots = in.sorted(in.size(0, 40));
        if (family % 16 == 11) {
          const vec x = in.flag() ? in.sorted(n) : in.reals(n);
          const vec y = in.reals(in.flag() ? n * dim : in.size(0, 40));
          const auto s = sk::interpolate<double>(x, y, dim, o);
          probe(s, in, !in.extreme());
        } else {
          const vec pts = in.reals(in.flag() ? n * dim : in.size(0, 40));
          const auto s = sk::interpolate_curve<double>(
              pts, dim, static_cast<sk::parameterization>(in.byte() % 3), o);
          probe(s, in, !in.extreme());
        }
      });
      break;
    }
    case 13:
    case 14: {  // least-squares fits
      fuzz::accepted([&] {
        const std::size_t count = in.size(0, 16);
        const int p = static_cast<int>(in.size(0, 6));
        const vec w = in.flag() ? in.reals(in.flag() ? n : in.size(0, 4)) : vec{};
        if (family % 16 == 13) {
          const vec x = in.flag() ? in.sorted(n) : in.reals(n);
          const vec y = in.reals(in.flag() ? n * dim : in.size(0, 40));
          const auto s = sk::fit<double>(x, y, dim, count, p, w);
          probe(s, in, !in.extreme());
        } else {
          const vec pts = in.reals(in.flag() ? n * dim : in.size(0, 40));
          const auto s = sk::fit_curve<double>(pts, dim, count, p,
                                               static_cast<sk::parameterization>(in.byte() % 3), w);
          probe(s, in, !in.extreme());
        }
      });
      break;
    }
    default: {  // knot-vector factories and closed B-splines
      fuzz::accepted([&] {
        const int p = static_cast<int>(in.size(0, 10)) - 1;
        const std::size_t count = in.size(0, 20);
        sk::knot_vector<double> kv = [&] {
          switch (in.byte() % 4) {
            case 0:
              return sk::knot_vector<double>::uniform(count, p, in.real(), in.real());
            case 1:
              return sk::knot_vector<double>::clamped(count, p, in.real(), in.real());
            case 2:
              return sk::knot_vector<double>::periodic(count, p, in.real(), in.real());
            default: {
              const vec u = in.sorted(count);
              return sk::knot_vector<double>::averaging(std::span<const double>(u), p);
            }
          }
        }();
        if (in.flag()) {
          const auto c = sk::bspline<double>::closed(p, in.reals(count * dim), dim);
          probe(c, in, !in.extreme());
        } else {
          const vec cp = in.reals(kv.count() * dim);
          const sk::bspline<double> c(std::move(kv), cp, dim);
          probe(c, in, !in.extreme());
        }
      });
      break;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::bytes in(data, size);
  run(in);
  return 0;
}
