// SPDX-License-Identifier: MIT
// libFuzzer target: evaluation at arbitrary parameters. The fuzz bytes build one valid curve
// of moderate size (B-spline with repeated or 1-ulp-apart knots, NURBS, Bézier, ppoly, a
// natural cubic or Catmull-Rom spline) and then a stream of parameters — raw doubles (NaN,
// infinities, subnormals, huge), every knot and its ulp neighbours, the domain ends — each
// evaluated with every boundary policy, as values and derivatives, singly and in a batch.
// Contract: inside the domain (and under clamp) values are finite; outside, boundary::error
// throws out_of_domain; NaN always throws out_of_domain; clamp equals the value at the nearest
// end; a ppoly's batch values equal its single values bit for bit (up to the sign of zero);
// only splinekit's three exception types escape.

#include <optional>
#include <splinekit/batch.hpp>
#include <splinekit/bezier.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/catmull_rom.hpp>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/nurbs.hpp>
#include <splinekit/ppoly.hpp>
#include <variant>

#include "fuzz_input.hpp"

namespace sk = splinekit;
using vec = std::vector<double>;

namespace {

/// A moderate value in [-64, 64) with 10 fraction bits.
double small(fuzz::bytes& in) {
  return static_cast<double>(static_cast<int>(in.bits(2) % 131072) - 65536) / 1024.0;
}

/// Knots that never decrease: steps of 0, 1 ulp or a moderate amount.
vec knots(fuzz::bytes& in, std::size_t n, std::size_t max_mult) {
  vec t(n);
  double x = small(in);
  std::size_t run = 1;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) {
      const unsigned k = in.byte() % 4;
      if (k == 0 && run < max_mult) {
        ++run;
      } else {
        x = k == 1 ? std::nextafter(x, 1e300) : x + 1.0 / (1 + in.byte() % 16);
        run = 1;
      }
    }
    t[i] = x;
  }
  return t;
}

using curve = std::variant<sk::bspline<double>, sk::nurbs<double>, sk::bezier<double>,
                           sk::ppoly<double>, sk::hermite_spline<double>>;

curve make(fuzz::bytes& in) {
  const std::size_t dim = in.size(1, 3);
  switch (in.byte() % 6) {
    case 0:
    case 1: {
      const int p = static_cast<int>(in.size(0, 7));
      const std::size_t count =
          in.size(static_cast<std::size_t>(p) + 1, static_cast<std::size_t>(p) + 12);
      const auto t =
          knots(in, count + static_cast<std::size_t>(p) + 1, static_cast<std::size_t>(p) + 1);
      vec cp(count * dim);
      for (auto& c : cp) c = small(in);
      if (in.byte() % 2 == 0) return sk::bspline<double>(p, t, cp, dim);
      vec w(count);
      for (auto& x : w)
        x = std::ldexp(1.0 + in.byte() / 256.0, static_cast<int>(in.byte() % 21) - 10);
      return sk::nurbs<double>(p, t, cp, w, dim);
    }
    case 2: {
      vec cp(in.size(1, 12) * dim);
      for (auto& c : cp) c = small(in);
      return sk::bezier<double>(cp, dim);
    }
    case 3: {
      const std::size_t segs = in.size(1, 10), order = in.size(1, 6);
      vec x(segs + 1);
      x[0] = small(in);
      for (std::size_t i = 1; i <= segs; ++i)
        x[i] = in.byte() % 4 == 0 ? std::nextafter(x[i - 1], 1e300)
                                  : x[i - 1] + 1.0 / (1 + in.byte() % 16);
      vec c(segs * order * dim);
      for (auto& v : c) v = small(in);
      return sk::ppoly<double>(x, c, order, dim);
    }
    case 4: {
      const std::size_t n = in.size(2, 12);
      vec x(n), y(n * dim);
      x[0] = small(in);
      for (std::size_t i = 1; i < n; ++i) x[i] = x[i - 1] + 1.0 / (1 + in.byte() % 16);
      for (auto& v : y) v = small(in);
      return sk::cubic_spline<double>(x, y, dim, sk::cubic_end<double>::natural(),
                                      sk::cubic_end<double>::natural());
    }
    default: {
      const std::size_t n = in.size(2, 12);
      vec p(n * dim);
      for (auto& v : p) v = small(in);
      // Distinct consecutive points, so every alpha is accepted.
      for (std::size_t i = 1; i < n; ++i) p[i * dim] = p[(i - 1) * dim] + 1.0 / (1 + in.byte() % 8);
      sk::catmull_rom_options<double> o;
      o.alpha = (in.byte() % 3) / 2.0;
      o.closed = in.byte() % 2 == 0;
      return sk::catmull_rom<double>(p, dim, o);
    }
  }
}

template <class C>
std::span<const double> knots_of(const C& c) {
  if constexpr (requires { c.knots(); }) {
    return c.knots().values();
  } else if constexpr (requires {
                         { c.breakpoints() } -> std::same_as<std::span<const double>>;
                       }) {
    return c.breakpoints();  // stored (ppoly, hermite_spline); computed ones would dangle
  } else {
    return {};
  }
}

template <class C>
void check(const C& c, fuzz::bytes& in) {
  const auto d = c.domain();
  const double inf = std::numeric_limits<double>::infinity();
  vec us;
  for (const double k : knots_of(c)) {
    us.push_back(k);
    us.push_back(std::nextafter(k, -inf));
    us.push_back(std::nextafter(k, inf));
  }
  us.push_back(d.lo);
  us.push_back(d.hi);
  while (!in.empty()) us.push_back(in.real());
  // Batch evaluation of the forms that have one: every in-domain parameter at once.
  if constexpr (requires { sk::batch_evaluator<double>(c); }) {
    vec inside;
    for (const double u : us)
      if (d.contains(u)) inside.push_back(u);
    const sk::batch_evaluator<double> ev(c);
    vec out(inside.size() * c.dim());
    ev(std::span<const double>(inside), std::span<double>(out));
    fuzz::require_finite(out, "non-finite batch value inside the domain");
    if constexpr (std::is_same_v<C, sk::ppoly<double>>) {
      for (std::size_t i = 0; i < inside.size(); ++i) {
        const vec v = c(inside[i]);
        for (std::size_t k = 0; k < v.size(); ++k)
          if (!(out[i * c.dim() + k] == v[k]))
            fuzz::fail("ppoly batch value differs from the single value");
      }
    }
  }
  for (const double u : us) {
    for (const auto b : {sk::boundary::error, sk::boundary::clamp, sk::boundary::extrapolate,
                         sk::boundary::periodic}) {
      vec v;
      bool threw_domain = false;
      try {
        v = c(u, b);
      } catch (const sk::out_of_domain&) {
        threw_domain = true;
      } catch (const sk::numerical_error&) {
        if (d.contains(u) || b == sk::boundary::clamp || b == sk::boundary::periodic)
          fuzz::fail("numerical_error inside the domain");
        continue;  // extrapolation of a NURBS whose weight sum vanishes
      } catch (...) {
        fuzz::fail("evaluation threw an unexpected type");
      }
      if (std::isnan(u)) {
        if (!threw_domain) fuzz::fail("NaN parameter accepted");
        continue;
      }
      if (d.contains(u)) {
        if (threw_domain) fuzz::fail("out_of_domain inside the domain");
        fuzz::require_finite(v, "non-finite value inside the domain");
        continue;
      }
      if (b == sk::boundary::error && !threw_domain) fuzz::fail("outside the domain accepted");
      if (b == sk::boundary::clamp) {
        // A non-finite parameter always throws (resolve() checks finiteness before the policy).
        if (std::isinf(u)) {
          if (!threw_domain) fuzz::fail("boundary::clamp accepted an infinite parameter");
          continue;
        }
        if (threw_domain) fuzz::fail("boundary::clamp threw for a finite parameter");
        const vec end = c(u < d.lo ? d.lo : d.hi);
        for (std::size_t i = 0; i < v.size(); ++i)
          if (!(v[i] == end[i])) fuzz::fail("boundary::clamp differs from the value at the end");
      }
      if (b == sk::boundary::periodic) {
        // wrapped into [lo, hi): finite values, as inside; infinities throw
        if (std::isinf(u) != threw_domain)
          fuzz::fail("boundary::periodic threw for a finite parameter or accepted an infinite one");
        if (!threw_domain) fuzz::require_finite(v, "non-finite value under boundary::periodic");
      }
      if (b == sk::boundary::extrapolate && std::isinf(u) && !threw_domain) {
        // Extrapolating to infinity: any value (even inf) is allowed; only no crash.
      }
    }
    // Derivatives inside the domain: finite for moderate curves of non-vanishing spans is
    // not guaranteed (1-ulp spans), so only the exception types are checked.
    if (d.contains(u))
      fuzz::accepted([&] { (void)c.derivative(u, 1 + static_cast<int>(in.byte() % 4)); });
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::bytes in(data, size);
  std::optional<curve> c;
  if (!fuzz::accepted([&] { c.emplace(make(in)); })) return 0;  // e.g. too few distinct knots
  std::visit([&](const auto& x) { check(x, in); }, *c);
  return 0;
}
