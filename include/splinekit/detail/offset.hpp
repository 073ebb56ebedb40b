// SPDX-License-Identifier: MIT
#pragma once
// The algorithm behind offset.hpp: the exact offset O(u) = C(u) + d N(u) of a planar curve,
// checked against the radius of curvature at dense samples, fitted by cubic Hermite spans that
// are halved until the error measured at dense samples is within the tolerance.

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <numbers>
#include <splinekit/bspline.hpp>
#include <splinekit/curve_edit.hpp>  // piece_curve
#include <splinekit/detail/format.hpp>
#include <splinekit/error.hpp>
#include <splinekit/nurbs.hpp>
#include <utility>
#include <vector>

namespace splinekit::detail {

/// The offset point and derivative of one base piece at u: O = C + d N, O' = C' (1 - d kappa).
template <std::floating_point Real>
struct offset_sampler {
  const nurbs<Real>& base;
  Real d;

  struct sample {
    std::array<Real, 2> o, o1;
    Real bend;  ///< 1 - d kappa: <= 0 where |d| reaches the radius of curvature (a cusp)
    Real kappa;
  };

  [[nodiscard]] sample at(Real u) const {
    std::array<Real, 6> c{};
    base.derivatives(u, 2, c);
    const Real sp2 = c[2] * c[2] + c[3] * c[3], sp = std::sqrt(sp2);
    if (!(sp > 0))
      throw invalid_input(cat("offset: the curve has zero speed at u = ", u,
                              " (no normal: the offset is undefined there)"));
    const Real kappa = (c[2] * c[5] - c[3] * c[4]) / (sp2 * sp);
    const Real bend = 1 - d * kappa;
    return {{c[0] - d * c[3] / sp, c[1] + d * c[2] / sp}, {c[2] * bend, c[3] * bend}, bend, kappa};
  }

  void check(const sample& s, Real u) const {
    if (!(s.bend > 0))
      throw invalid_input(cat("offset: distance = ", d, " exceeds the radius of curvature ",
                              1 / std::fabs(s.kappa), " at u = ", u,
                              " (the offset folds back there: a cusp or a loop)"));
  }
};

/// Samples per span for the error and the curvature check (the error of a cubic Hermite span
/// is smooth in t: 32 samples see its maximum within a few percent).
inline constexpr int offset_samples = 32;

template <std::floating_point Real>
[[nodiscard]] Real hermite_error(const offset_sampler<Real>& f, Real lo, Real hi,
                                 const std::array<Real, 8>& b) {
  Real err = 0;
  for (int i = 1; i < offset_samples; ++i) {
    const Real t = static_cast<Real>(i) / offset_samples, u = lo + (hi - lo) * t;
    const auto s = f.at(u);
    f.check(s, u);
    const Real m = 1 - t;
    for (std::size_t c = 0; c < 2; ++c) {
      const Real v = m * m * m * b[c] + 3 * m * m * t * b[2 + c] + 3 * m * t * t * b[4 + c] +
                     t * t * t * b[6 + c];
      err = std::max(err, std::fabs(v - s.o[c]));
    }
  }
  return err;
}

template <std::floating_point Real, class Pieces>
[[nodiscard]] std::pair<bspline<Real>, std::size_t> offset_fit(const Pieces& pieces, Real d,
                                                               Real tolerance) {
  // max-norm error per coordinate <= tolerance / sqrt(2): the Euclidean error <= tolerance
  const Real tol = tolerance / std::numbers::sqrt2_v<Real>;
  std::vector<Real> knots(4, pieces.front().range.lo), cp;
  std::size_t spans = 0;
  for (const auto& piece : pieces) {
    const nurbs<Real> base = piece_curve(piece);
    const offset_sampler<Real> f{base, d};
    const Real lo = piece.range.lo, hi = piece.range.hi;
    for (int i = 0; i <= 4 * offset_samples; ++i) {  // the curvature check, dense
      const Real u = i == 4 * offset_samples ? hi : lo + (hi - lo) * i / (4 * offset_samples);
      f.check(f.at(u), u);
    }
    std::vector<std::pair<Real, int>> todo{{hi, 0}};  // right ends, depth; processed left first
    Real left = lo;
    auto sl = f.at(lo);
    while (!todo.empty()) {
      const auto [right, depth] = todo.back();
      const auto sr = f.at(right);
      const Real h = right - left;
      const std::array<Real, 8> b{sl.o[0],
                                  sl.o[1],
                                  sl.o[0] + h / 3 * sl.o1[0],
                                  sl.o[1] + h / 3 * sl.o1[1],
                                  sr.o[0] - h / 3 * sr.o1[0],
                                  sr.o[1] - h / 3 * sr.o1[1],
                                  sr.o[0],
                                  sr.o[1]};
      const Real err = hermite_error(f, left, right, b);
      if (err > tol) {
        if (depth >= 40)
          throw numerical_error(cat("offset: the error ", err, " on [", left, ", ", right,
                                    "] is still above the tolerance after 40 halvings"));
        todo.push_back({left + h / 2, depth + 1});
        continue;
      }
      todo.pop_back();
      if (cp.empty()) cp.insert(cp.end(), b.begin(), b.begin() + 2);
      cp.insert(cp.end(), b.begin() + 2, b.end());
      for (int i = 0; i < 3; ++i) knots.push_back(right);
      ++spans;
      left = right;
      sl = sr;
    }
  }
  knots.push_back(knots.back());
  return {bspline<Real>(3, std::move(knots), std::move(cp), 2), spans};
}

/// The largest distance |F(u) - O(u)| at the dense samples of each span of the fit.
template <std::floating_point Real, class Pieces>
[[nodiscard]] Real offset_error(const Pieces& pieces, const bspline<Real>& fit, Real d) {
  Real err = 0;
  const auto bp = fit.breakpoints();
  std::size_t k = 0;
  for (const auto& piece : pieces) {
    const nurbs<Real> base = piece_curve(piece);
    const offset_sampler<Real> f{base, d};
    while (k + 1 < bp.size() && bp[k + 1] <= piece.range.hi) {
      for (int i = 0; i <= offset_samples; ++i) {
        const Real u =
            i == offset_samples ? bp[k + 1] : bp[k] + (bp[k + 1] - bp[k]) * i / offset_samples;
        const auto o = f.at(u).o;
        const auto q = fit(u);
        err = std::max(err, std::hypot(q[0] - o[0], q[1] - o[1]));
      }
      ++k;
    }
  }
  return err;
}

}  // namespace splinekit::detail
