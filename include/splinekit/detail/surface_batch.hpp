// SPDX-License-Identifier: MIT
// The batch evaluation behind surface_batch.hpp: tensor grids (the basis values along u and
// along v computed once each, then a contraction that reuses the partial sums of a whole
// column of the net) and scattered (u, v) pairs (span, basis and contraction per pair, with
// the scratch reused). Every sum runs in the order of the point evaluation (detail/surface.hpp),
// so the results have its bits. Not API.

#include <algorithm>
#include <cstddef>
#include <span>
#include <splinekit/basis.hpp>
#include <splinekit/batch_options.hpp>
#include <splinekit/detail/format.hpp>
#include <splinekit/detail/surface.hpp>
#include <splinekit/detail/threads.hpp>
#include <splinekit/detail/validate.hpp>
#include <splinekit/knots.hpp>
#include <vector>

namespace splinekit::detail {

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

/// S^(ku, kv) on the tensor grid us x vs into out[(i * vs.size() + j) * dim + c], for
/// ku <= p, kv <= q (the caller zeroes higher orders). The point (ku = kv = 0) contracts v
/// first, as surface_point: for a block of v's the partial sums R_i = sum_l N_l(v) P_{i, .}
/// of every row i, then per u the p + 1 of them that are active. A derivative contracts u
/// first, as surface_derivatives. Threads share the grid by blocks of the outer direction.
template <class Real>
void surface_grid(const knot_vector<Real>& U, const knot_vector<Real>& V, surface_net<Real> net,
                  std::span<const Real> us, std::span<const Real> vs, int ku, int kv,
                  std::span<Real> out, batch_options o) {
  const auto bu = tabulate_basis(U, us, ku, o.policy, "us");
  const auto bv = tabulate_basis(V, vs, kv, o.policy, "vs");
  const std::size_t p = bu.width - 1, q = bv.width - 1, d = net.dim;
  const std::size_t nus = us.size(), nvs = vs.size();
  constexpr std::size_t block = 16;
  if (ku == 0 && kv == 0) {
    // v first: R[jj][i] for the v's of one block, every row i
    const std::size_t blocks = (nvs + block - 1) / block;
    parallel_chunks(nus * nvs, o.threads, [&](std::size_t lo, std::size_t hi) {
      const std::size_t b0 = share(lo, blocks, nus * nvs), b1 = share(hi, blocks, nus * nvs);
      std::vector<Real> R(block * net.nu * d);
      for (std::size_t bk = b0; bk < b1; ++bk) {
        const std::size_t j0 = bk * block, j1 = std::min(nvs, j0 + block);
        for (std::size_t j = j0; j < j1; ++j) {
          const Real* nv = bv.value.data() + j * (q + 1);
          const std::size_t sv = bv.span[j];
          Real* r = R.data() + (j - j0) * net.nu * d;
          for (std::size_t i = 0; i < net.nu; ++i) {
            Real* ri = r + i * d;
            for (std::size_t c = 0; c < d; ++c) ri[c] = Real(0);
            for (std::size_t l = 0; l <= q; ++l) {
              const Real* pt = net.at(i, sv - q + l);
              for (std::size_t c = 0; c < d; ++c) ri[c] += nv[l] * pt[c];
            }
          }
        }
        for (std::size_t i = 0; i < nus; ++i) {
          const Real* nu = bu.value.data() + i * (p + 1);
          const std::size_t first = bu.span[i] - p;
          for (std::size_t j = j0; j < j1; ++j) {
            Real* o2 = out.data() + (i * nvs + j) * d;
            const Real* r = R.data() + (j - j0) * net.nu * d + first * d;
            for (std::size_t c = 0; c < d; ++c) o2[c] = Real(0);
            for (std::size_t k = 0; k <= p; ++k)
              for (std::size_t c = 0; c < d; ++c) o2[c] += nu[k] * r[k * d + c];
          }
        }
      }
    });
    return;
  }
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

/// basis_functions (A2.2) for a degree known at compile time: the same operations in the same
/// order (so the same bits), with the loops unrolled.
template <std::size_t P, class Real>
void basis_fixed(const Real* t, std::size_t span, const Real& u, Real* out) {
  Real left[P + 1], right[P + 1];
  out[0] = Real(1);
  for (std::size_t j = 1; j <= P; ++j) {
    left[j] = u - t[span + 1 - j];
    right[j] = t[span + j] - u;
    Real saved(0);
    for (std::size_t r = 0; r < j; ++r) {
      const Real temp = out[r] / (right[r + 1] + left[j - r]);
      out[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    out[j] = saved;
  }
}

/// surface_point for degrees and dimension known at compile time (the bicubic 3-D surface):
/// the same sums in the same order as surface_point, unrolled.
template <std::size_t P, std::size_t Q, std::size_t D, class Real>
void surface_point_fixed(const knot_vector<Real>& U, const knot_vector<Real>& V,
                         surface_net<Real> net, const Real& u, const Real& v, Real* out) {
  const std::size_t su = U.find_span(u), sv = V.find_span(v);
  Real nu[P + 1], nv[Q + 1];
  basis_fixed<P>(U.values().data(), su, u, nu);
  basis_fixed<Q>(V.values().data(), sv, v, nv);
  Real acc[D] = {};
  for (std::size_t k = 0; k <= P; ++k) {
    Real row[D] = {};
    const Real* pt = net.at(su - P + k, sv - Q);
    for (std::size_t l = 0; l <= Q; ++l)
      for (std::size_t c = 0; c < D; ++c) row[c] += nv[l] * pt[l * D + c];
    for (std::size_t c = 0; c < D; ++c) acc[c] += nu[k] * row[c];
  }
  for (std::size_t c = 0; c < D; ++c) out[c] = acc[c];
}

/// The points at scattered pairs uv[2i], uv[2i + 1] into out[i * dim + c]: surface_point per
/// pair with its scratch reused (the bicubic 3-D surface by surface_point_fixed); threads
/// share the pairs in contiguous chunks.
template <class Real>
void surface_scattered(const knot_vector<Real>& U, const knot_vector<Real>& V,
                       surface_net<Real> net, std::span<const Real> uv, std::span<Real> out,
                       batch_options o) {
  const std::size_t n = uv.size() / 2, d = net.dim;
  const interval<Real> du = U.domain(), dv = V.domain();
  const bool bicubic3 = U.degree() == 3 && V.degree() == 3 && d == 3;
  parallel_chunks(n, o.threads, [&](std::size_t lo, std::size_t hi) {
    std::vector<Real> work;
    for (std::size_t i = lo; i < hi; ++i) {
      Real u = uv[2 * i], v = uv[2 * i + 1];
      if (!(du.lo <= u && u <= du.hi) || o.policy == boundary::periodic)
        u = resolve_parameter(u, du, o.policy, cat("uv[", i, "].u"));
      if (!(dv.lo <= v && v <= dv.hi) || o.policy == boundary::periodic)
        v = resolve_parameter(v, dv, o.policy, cat("uv[", i, "].v"));
      if (bicubic3)
        surface_point_fixed<3, 3, 3>(U, V, net, u, v, out.data() + i * d);
      else
        surface_point(U, V, net, u, v, out.subspan(i * d, d), work);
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

}  // namespace splinekit::detail
