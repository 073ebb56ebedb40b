// SPDX-License-Identifier: MIT
#pragma once
// The batch evaluation behind surface_batch.hpp: tensor grids (the basis values along u and
// along v computed once each, then a contraction that reuses the partial sums of a whole
// column of the net; the grid's sums run in the point evaluation's order, so it has its bits)
// and scattered (u, v) pairs (for float and double a division-free basis in power form per
// span, span_poly: the point evaluation's value to a few ulps; exact Real by surface_point).
// Not API.

#include <algorithm>
#include <cstddef>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/batch_options.hpp>
#include <splinekit/bspline.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/stream_store.hpp>
#include <splinekit/detail/surface.hpp>
#include <splinekit/detail/threads.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/isa.hpp>
#include <splinekit/knots.hpp>
#include <type_traits>
#include <vector>

namespace splinekit::detail {
#if defined(SPLINEKIT_CLANG_NO_CONTRACT)  // no contraction where the kernels dispatch
#pragma float_control(push)
#pragma clang fp contract(off)
#endif

/// The span and the k-th derivative basis row (p + 1 values) at each resolved parameter.
template <class Real>
struct basis_table {
  std::vector<std::size_t> span;
  std::vector<Real> value;  // (p + 1) per parameter
  std::size_t width = 0;
};

/// Resolves every ts[i] (boundary b; a bad one is named "NAME[i]") and tabulates the basis
/// row of derivative order k (0: the basis functions, as surface_point computes them; k > 0
/// as surface_derivatives does, with n = k).
template <class Real>
basis_table<Real> tabulate_basis(const knot_vector<Real>& t, std::span<const Real> ts, int k,
                                 boundary b, const char* name) {
  basis_table<Real> out;
  const auto p = static_cast<std::size_t>(t.degree());
  out.width = p + 1;
  out.span.resize(ts.size());
  out.value.resize(ts.size() * (p + 1));
  std::vector<Real> ders(static_cast<std::size_t>(k + 1) * (p + 1));
  const interval<Real> d = t.domain();
  for (std::size_t i = 0; i < ts.size(); ++i) {
    Real x = ts[i];
    if (!(d.lo <= x && x <= d.hi) || b == boundary::periodic)
      x = resolve_parameter(x, d, b, cat(name, "[", i, "]"));
    const std::size_t s = t.find_span(x);
    out.span[i] = s;
    std::span<Real> row(out.value.data() + i * (p + 1), p + 1);
    if (k == 0) {
      basis_functions(t, s, x, row);
    } else {
      basis_derivatives(t, s, x, k, std::span<Real>(ders));
      std::copy(ders.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(k) * (p + 1)),
                ders.end(), row.begin());
    }
  }
  return out;
}

/// The unit of `units` where point x of n falls (parallel_chunks splits the grid's points;
/// a chunk [lo, hi) takes the units [share(lo), share(hi)): disjoint, together all of them).
inline std::size_t share(std::size_t x, std::size_t units, std::size_t n) {
  return n == 0 ? 0 : static_cast<std::size_t>(static_cast<unsigned long long>(x) * units / n);
}

/// grid_contract's partial sums for the v's j0..j1 of a block: R[(r - rlo) * len + (j - j0) *
/// dim + c] = sum_l N_l(v_j) P_{r, first_j + l, c} for the rows rlo..rhi (len = (j1 - j0) dim),
/// in surface_point's order. Q, D: the degree along v and the dimension when known at compile
/// time (0: the runtime values), so the bicubic's loops unroll.
template <std::size_t Q, std::size_t D, class Real>
void grid_partial_sums(surface_net<Real> net, const basis_table<Real>& bv, std::size_t rlo,
                       std::size_t rhi, std::size_t j0, std::size_t j1, Real* R) {
  const std::size_t q = Q ? Q : bv.width - 1, d = D ? D : net.dim, len = (j1 - j0) * d;
  for (std::size_t r = rlo; r <= rhi; ++r) {
    Real* rr = R + (r - rlo) * len;
    for (std::size_t j = j0; j < j1; ++j) {
      const Real* nv = bv.value.data() + j * (q + 1);
      const Real* pt = net.at(r, bv.span[j] - q);
      Real* x = rr + (j - j0) * d;
      for (std::size_t c = 0; c < d; ++c) x[c] = Real(0);
      for (std::size_t l = 0; l <= q; ++l)
        for (std::size_t c = 0; c < d; ++c) x[c] += nv[l] * pt[l * d + c];
    }
  }
}

/// The points of a tensor grid from per-axis basis tables (spans and basis rows, of any
/// derivative order: the 2-D grid_spline uses it with dim 1): out[(i * nvs + j) * dim + c] =
/// sum_k bu_i[k] R_{first_i + k}(v_j), R_r(v_j) = sum_l bv_j[l] P_{r, first_j + l}, v first as
/// surface_point (so the same operations in the same order: the point evaluation's bits).
/// For a block of v's, R of every row that a u needs is laid out row by row (block x dim
/// contiguous values a row), so each output row segment is p + 1 axpys over contiguous
/// memory, which the compiler vectorizes (dispatched by isa_invoke: AVX2 / AVX-512 in a
/// default build, without contraction). Threads share the grid by blocks of v's.
template <class Real>
void grid_contract(surface_net<Real> net, const basis_table<Real>& bu, const basis_table<Real>& bv,
                   std::span<Real> out, unsigned threads,
                   batch_stores stores = batch_stores::automatic) {
  const std::size_t p = bu.width - 1, q = bv.width - 1, d = net.dim;
  const std::size_t nus = bu.span.size(), nvs = bv.span.size(), n = nus * nvs;
  if (n == 0) return;
  const std::size_t rlo = *std::min_element(bu.span.begin(), bu.span.end()) - p;
  const std::size_t rhi = *std::max_element(bu.span.begin(), bu.span.end());
  const std::size_t rows = rhi + 1 - rlo;
  // R of a block within ~256 kB (L2), at least 8 and at most 256 v's
  const std::size_t block = std::clamp<std::size_t>((std::size_t{32768}) / (rows * d), 8, 256);
  const std::size_t blocks = (nvs + block - 1) / block;
  // large outputs: each row segment is summed in a buffer (L1) and streamed to memory (no
  // read for ownership of the output's lines)
  bool stream = false;
  if constexpr (std::is_floating_point_v<Real>)
    stream = can_stream<Real>() &&
             (stores == batch_stores::streaming ||
              (stores == batch_stores::automatic && n * d * sizeof(Real) >= batch_stream_bytes));
  parallel_chunks(n, threads, [&](std::size_t lo, std::size_t hi) {
    const std::size_t b0 = share(lo, blocks, n), b1 = share(hi, blocks, n);
    std::vector<Real> R(rows * block * d), buf(stream ? block * d : 0);
    isa_invoke([&] {
      for (std::size_t bk = b0; bk < b1; ++bk) {
        const std::size_t j0 = bk * block, j1 = std::min(nvs, j0 + block);
        const std::size_t len = (j1 - j0) * d;  // values of one row of R (and of out)
        if (q == 3 && d == 3)
          grid_partial_sums<3, 3>(net, bv, rlo, rhi, j0, j1, R.data());
        else if (q == 3 && d == 1)
          grid_partial_sums<3, 1>(net, bv, rlo, rhi, j0, j1, R.data());
        else if (q == 3 && d == 4)
          grid_partial_sums<3, 4>(net, bv, rlo, rhi, j0, j1, R.data());
        else
          grid_partial_sums<0, 0>(net, bv, rlo, rhi, j0, j1, R.data());
        for (std::size_t i = 0; i < nus; ++i) {
          const Real* nu = bu.value.data() + i * (p + 1);
          const Real* src = R.data() + (bu.span[i] - p - rlo) * len;
          Real* dst = out.data() + (i * nvs + j0) * d;
          Real* o = stream ? buf.data() : dst;
          for (std::size_t x = 0; x < len; ++x) o[x] = Real(0) + nu[0] * src[x];
          for (std::size_t k = 1; k <= p; ++k) {
            const Real* sk = src + k * len;
            for (std::size_t x = 0; x < len; ++x) o[x] += nu[k] * sk[x];
          }
          if constexpr (std::is_floating_point_v<Real>)
            if (stream) stream_copy(dst, o, len);
        }
      }
    });
    if (stream) stream_fence();
  });
}

/// S^(ku, kv) on the tensor grid us x vs into out[(i * vs.size() + j) * dim + c], for
/// ku <= p, kv <= q (the caller zeroes higher orders). The point (ku = kv = 0) contracts v
/// first, as surface_point (grid_contract). A derivative contracts u first, as
/// surface_derivatives: per u the partial sums T_j = sum_r dN_r(u) P_{., j} of every column,
/// then per v. Threads share the grid by blocks of the outer direction.
template <class Real>
void surface_grid(const knot_vector<Real>& U, const knot_vector<Real>& V, surface_net<Real> net,
                  std::span<const Real> us, std::span<const Real> vs, int ku, int kv,
                  std::span<Real> out, batch_options o) {
  const auto bu = tabulate_basis(U, us, ku, o.policy, "us");
  const auto bv = tabulate_basis(V, vs, kv, o.policy, "vs");
  if (ku == 0 && kv == 0) {
    grid_contract(net, bu, bv, out, o.threads, o.stores);
    return;
  }
  const std::size_t p = bu.width - 1, q = bv.width - 1, d = net.dim;
  const std::size_t nus = us.size(), nvs = vs.size();
  // u first: T[i][j] = sum_r dN_r(u_i) P_{su - p + r, j} for every column j, then per v.
  parallel_chunks(nus * nvs, o.threads, [&](std::size_t lo, std::size_t hi) {
    const std::size_t i0 = share(lo, nus, nus * nvs), i1 = share(hi, nus, nus * nvs);
    std::vector<Real> T(net.nv * d);
    for (std::size_t i = i0; i < i1; ++i) {
      const Real* b = bu.value.data() + i * (p + 1);
      const std::size_t first = bu.span[i] - p;
      for (std::size_t j = 0; j < net.nv; ++j) {
        Real* t = T.data() + j * d;
        for (std::size_t c = 0; c < d; ++c) t[c] = Real(0);
        for (std::size_t r = 0; r <= p; ++r) {
          const Real* pt = net.at(first + r, j);
          for (std::size_t c = 0; c < d; ++c) t[c] += b[r] * pt[c];
        }
      }
      for (std::size_t j = 0; j < nvs; ++j) {
        const Real* bb = bv.value.data() + j * (q + 1);
        const Real* t = T.data() + (bv.span[j] - q) * d;
        Real* o2 = out.data() + (i * nvs + j) * d;
        for (std::size_t c = 0; c < d; ++c) o2[c] = Real(0);
        for (std::size_t s = 0; s <= q; ++s)
          for (std::size_t c = 0; c < d; ++c) o2[c] += bb[s] * t[s * d + c];
      }
    }
  });
}

/// The highest degree of the division-free scattered path (span_poly); above it the pairs
/// take surface_point (the basis work grows as p^2 in both, the gain shrinks).
inline constexpr int span_poly_max_degree = 5;

/// A knot vector's basis functions in Bernstein form, span by span, for the scattered pairs
/// of eval_batch (floating point only): on span s the p + 1 functions that can be non-zero
/// are N_{s-p+k}(u) = sum_j M_{s,j,k} x^j y^(p-j), x = (u - t_s) / h_s, y = (t_{s+1} - u) / h_s,
/// with M = C(p, j) times the Bézier coefficients of N_{s-p+k} on the span. Those come from
/// the Bézier extraction of one curve (bspline::bezier_segments: knot insertion, the one
/// rule), whose control point i is the unit vector e_{i mod (p + 1)} (the p + 1 functions
/// active on a span have distinct residues). Every M and every power is >= 0 inside the
/// domain, so a row is a sum of positive terms: a few ulps of each value, no cancellation,
/// and no division (two subtractions, two products, the powers, (p + 1)^2 multiply-adds on
/// a (p + 1)-vector). The span of u comes from a bucket table over the domain (4 buckets a
/// span: for near-uniform knots the first guess), corrected by comparisons with the knots,
/// so it is find_span's span exactly.
template <class Real>
struct span_poly {
  std::size_t p = 0, first = 0, last = 0;
  const Real* t = nullptr;
  Real lo{}, inv_width{};
  std::vector<std::size_t> bucket;  // a span near the bucket's first point
  std::vector<Real> inv_h;          // per span s - first
  std::vector<Real> coef;           // per span: (p + 1) x (p + 1), [j * (p + 1) + k]

  explicit span_poly(const knot_vector<Real>& K) : p(static_cast<std::size_t>(K.degree())) {
    const interval<Real> dom = K.domain();
    t = K.values().data();
    first = K.find_span(dom.lo);
    last = K.find_span(dom.hi);
    const std::size_t spans = last + 1 - first, w = p + 1;
    inv_h.assign(spans, Real(0));
    coef.assign(spans * w * w, Real(0));
    std::vector<Real> unit(K.count() * w, Real(0));
    for (std::size_t i = 0; i < K.count(); ++i) unit[i * w + i % w] = Real(1);
    const auto pieces = bspline<Real>(K, std::move(unit), w).bezier_segments();
    std::vector<Real> binom(w, Real(1));  // C(p, j)
    for (std::size_t j = 1; j < w; ++j)
      binom[j] = binom[j - 1] * static_cast<Real>(p + 1 - j) / static_cast<Real>(j);
    std::size_t s = first;
    for (const auto& piece : pieces) {
      while (s <= last && !(t[s] == piece.range.lo && t[s] < t[s + 1])) ++s;
      if (s > last) break;
      inv_h[s - first] = Real(1) / (t[s + 1] - t[s]);
      for (std::size_t j = 0; j < w; ++j)
        for (std::size_t k = 0; k < w; ++k)  // N_{s-p+k} is component (s - p + k) mod w
          coef[((s - first) * w + j) * w + k] =
              binom[j] * piece.control_points[j * w + (s - p + k) % w];
      ++s;
    }
    const std::size_t nb = 4 * spans;
    lo = dom.lo;
    inv_width = static_cast<Real>(nb) / (dom.hi - dom.lo);
    bucket.resize(nb);
    const Real width = (dom.hi - dom.lo) / static_cast<Real>(nb);
    for (std::size_t k = 0; k < nb; ++k)
      bucket[k] = K.find_span(std::min(dom.hi, dom.lo + static_cast<Real>(k) * width));
  }

  /// find_span(u) for a resolved (finite) u.
  [[nodiscard]] std::size_t find(const Real& u) const {
    const Real x = (u - lo) * inv_width;
    const std::size_t nb = bucket.size();
    std::size_t s =
        bucket[x >= Real(0) ? (x < static_cast<Real>(nb) ? static_cast<std::size_t>(x) : nb - 1)
                            : 0];
    while (s > first && u < t[s]) --s;
    while (s < last && !(u < t[s + 1])) ++s;
    return s;
  }

  /// The row N_{s-p}(u) .. N_s(u) into out (p + 1 values); P: the degree when known at compile
  /// time (0: use p).
  template <std::size_t P = 0>
  void row(std::size_t s, const Real& u, Real* out) const {
    constexpr std::size_t cap = span_poly_max_degree + 1;
    const std::size_t w = P ? P + 1 : p + 1, deg = w - 1;
    const Real ih = inv_h[s - first];
    const Real x = (u - t[s]) * ih, y = (t[s + 1] - u) * ih;
    Real xp[cap], yp[cap];  // x^j, y^j
    xp[0] = yp[0] = Real(1);
    for (std::size_t j = 1; j < w; ++j) {
      xp[j] = xp[j - 1] * x;
      yp[j] = yp[j - 1] * y;
    }
    const Real* c = coef.data() + (s - first) * w * w;
    for (std::size_t k = 0; k < w; ++k) out[k] = Real(0);
    for (std::size_t j = 0; j < w; ++j) {
      const Real b = xp[j] * yp[deg - j];
      for (std::size_t k = 0; k < w; ++k) out[k] += c[j * w + k] * b;
    }
  }
};

/// The scattered points by span_poly rows, u first: Q = sum_k N_k(u) P_{su-p+k, sv-q..sv}
/// ((q + 1) dim contiguous values a row of the net), then out[c] = sum_l N_l(v) Q_l[c].
/// P, Q, D known at compile time (0: the runtime values of at most span_poly_max_degree).
template <std::size_t P, std::size_t Q, std::size_t D, class Real>
void span_poly_points(const span_poly<Real>& bu, const span_poly<Real>& bv, surface_net<Real> net,
                      const Real* uv, std::size_t lo, std::size_t hi, Real* out) {
  constexpr std::size_t cap = span_poly_max_degree + 1;
  const std::size_t wu = P ? P + 1 : bu.p + 1, wv = Q ? Q + 1 : bv.p + 1, d = D ? D : net.dim;
  const std::size_t len = wv * d;
  Real nu[cap], nv[cap];
  std::vector<Real> acc_heap(D ? 0 : len);
  Real acc_fixed[D ? (Q ? Q + 1 : cap) * D : 1];
  Real* acc = D ? acc_fixed : acc_heap.data();
  for (std::size_t i = lo; i < hi; ++i) {
    const Real u = uv[2 * i], v = uv[2 * i + 1];
    const std::size_t su = bu.find(u), sv = bv.find(v);
    bu.template row<P>(su, u, nu);
    bv.template row<Q>(sv, v, nv);
    const Real* r0 = net.at(su + 1 - wu, sv + 1 - wv);
    const std::size_t stride = net.nv * d;
    for (std::size_t x = 0; x < len; ++x) acc[x] = nu[0] * r0[x];
    for (std::size_t k = 1; k < wu; ++k) {
      const Real* rk = r0 + k * stride;
      for (std::size_t x = 0; x < len; ++x) acc[x] += nu[k] * rk[x];
    }
    Real* o = out + i * d;
    for (std::size_t c = 0; c < d; ++c) o[c] = nv[0] * acc[c];
    for (std::size_t l = 1; l < wv; ++l)
      for (std::size_t c = 0; c < d; ++c) o[c] += nv[l] * acc[l * d + c];
  }
}

/// The pairs uv[2i], uv[2i + 1] resolved (a bad one named "uv[i].u" / "uv[i].v"): uv itself
/// when every pair is inside the domain under a non-periodic policy, else a resolved copy in
/// `copy`. `res(x, axis, i)` resolves one coordinate.
template <class Real, class Resolve>
const Real* resolved_pairs(std::span<const Real> uv, interval<Real> du, interval<Real> dv,
                           bool wrap_u, bool wrap_v, std::vector<Real>& copy, Resolve&& res) {
  const std::size_t n = uv.size() / 2;
  std::size_t i = 0;
  if (!wrap_u && !wrap_v)
    while (i < n && du.lo <= uv[2 * i] && uv[2 * i] <= du.hi && dv.lo <= uv[2 * i + 1] &&
           uv[2 * i + 1] <= dv.hi)
      ++i;
  if (i == n) return uv.data();
  copy.assign(uv.begin(), uv.end());
  for (; i < n; ++i) {
    copy[2 * i] = res(uv[2 * i], 0, i);
    copy[2 * i + 1] = res(uv[2 * i + 1], 1, i);
  }
  return copy.data();
}

/// The points at scattered pairs (already resolved, uv[2i], uv[2i + 1]) into out[i * dim + c]
/// by span_poly (float and double, degrees <= span_poly_max_degree; the bicubic in 1, 3 and 4
/// dimensions with the loops unrolled), dispatched by isa_invoke; threads share the pairs in
/// contiguous chunks.
template <class Real>
void span_poly_scattered(const knot_vector<Real>& U, const knot_vector<Real>& V,
                         surface_net<Real> net, const Real* uv, std::size_t n, Real* out,
                         unsigned threads) {
  const span_poly<Real> bu(U), bv(V);
  const bool bicubic = bu.p == 3 && bv.p == 3;
  parallel_chunks(n, threads, [&](std::size_t lo, std::size_t hi) {
    isa_invoke([&] {
      if (bicubic && net.dim == 3)
        span_poly_points<3, 3, 3>(bu, bv, net, uv, lo, hi, out);
      else if (bicubic && net.dim == 4)
        span_poly_points<3, 3, 4>(bu, bv, net, uv, lo, hi, out);
      else if (bicubic && net.dim == 1)
        span_poly_points<3, 3, 1>(bu, bv, net, uv, lo, hi, out);
      else
        span_poly_points<0, 0, 0>(bu, bv, net, uv, lo, hi, out);
    });
  });
}

/// Whether `pairs` scattered pairs of a net with these knots take span_poly: floating point,
/// both degrees <= span_poly_max_degree, and enough pairs to pay for the tables (O(spans)
/// to build: at least a quarter as many pairs as control points along u and v together).
template <class Real>
[[nodiscard]] bool use_span_poly(const knot_vector<Real>& U, const knot_vector<Real>& V,
                                 std::size_t pairs) {
  return std::is_floating_point_v<Real> && U.degree() <= span_poly_max_degree &&
         V.degree() <= span_poly_max_degree && 4 * pairs >= U.count() + V.count();
}

/// The points at scattered pairs uv[2i], uv[2i + 1] into out[i * dim + c]: span_poly_scattered
/// for float and double of degree <= span_poly_max_degree, else surface_point per pair (exact
/// for exact Real); threads share the pairs in contiguous chunks.
template <class Real>
void surface_scattered(const knot_vector<Real>& U, const knot_vector<Real>& V,
                       surface_net<Real> net, std::span<const Real> uv, std::span<Real> out,
                       batch_options o) {
  const std::size_t n = uv.size() / 2, d = net.dim;
  const interval<Real> du = U.domain(), dv = V.domain();
  const bool wrap = o.policy == boundary::periodic;
  std::vector<Real> copy;
  const Real* pairs =
      resolved_pairs(uv, du, dv, wrap, wrap, copy, [&](const Real& x, int axis, std::size_t i) {
        return resolve_parameter(x, axis == 0 ? du : dv, o.policy,
                                 cat("uv[", i, "].", axis == 0 ? "u" : "v"));
      });
  if constexpr (std::is_floating_point_v<Real>) {
    if (use_span_poly(U, V, n)) {
      span_poly_scattered(U, V, net, pairs, n, out.data(), o.threads);
      return;
    }
  }
  parallel_chunks(n, o.threads, [&](std::size_t lo, std::size_t hi) {
    std::vector<Real> work;
    for (std::size_t i = lo; i < hi; ++i)
      surface_point(U, V, net, pairs[2 * i], pairs[2 * i + 1], out.subspan(i * d, d), work);
  });
}

/// out[k * dim + c] = hom[k * (dim + 1) + c] / w_k for n homogeneous points (w_k their last
/// value); a w_k <= 0 throws numerical_error(message(k)).
template <class Real, class Message>
void divide_by_weight(std::span<const Real> hom, std::size_t n, std::size_t dim,
                      std::span<Real> out, unsigned threads, Message&& message) {
  parallel_chunks(n, threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t k = lo; k < hi; ++k) {
      const Real w = hom[k * (dim + 1) + dim];
      if (!(w > Real(0))) throw numerical_error(message(k));
      for (std::size_t c = 0; c < dim; ++c) out[k * dim + c] = hom[k * (dim + 1) + c] / w;
    }
  });
}

/// Validates scattered pairs: an even count, room for uv.size() / 2 points.
template <class Real>
void require_pairs(std::span<const Real> uv, std::span<Real> out, std::size_t dim) {
  if (uv.size() % 2 != 0)
    throw invalid_input(cat("uv has ", uv.size(), " values: expected (u, v) pairs"));
  require_output(out, uv.size() / 2, dim);
}

/// s.eval(u, v, ., ku, kv) per pair, threads sharing the pairs; a bad pair is named.
template <class Surface, class Real>
void pointwise_batch(const Surface& s, std::span<const Real> uv, std::span<Real> out, int ku,
                     int kv, batch_options o) {
  (void)derivative_order(ku);
  (void)derivative_order(kv);
  require_pairs(uv, out, s.dim());
  const std::size_t d = s.dim();
  parallel_chunks(uv.size() / 2, o.threads, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      try {
        s.eval(uv[2 * i], uv[2 * i + 1], out.subspan(i * d, d), ku, kv, o.policy);
      } catch (const out_of_domain& e) {
        throw out_of_domain(cat("uv[", i, "]: ", e.what()));
      }
    }
  });
}

#if defined(SPLINEKIT_CLANG_NO_CONTRACT)
#pragma float_control(pop)
#endif
}  // namespace splinekit::detail
