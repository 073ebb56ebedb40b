// SPDX-License-Identifier: MIT
#pragma once
// The options of batch evaluation (batch.hpp, uniform_cubic_spline::eval), on their own so
// that a form with a batch eval of its own need not include the batch engine.

#include <cstddef>
#include <splinekit/interval.hpp>

namespace splinekit {

/// How a batch writes its results (the values are the same either way).
enum class batch_stores {
  automatic,  ///< streaming for outputs of at least batch_stream_bytes, cached below
  cached,     ///< plain stores: the results stay in the caches (best when read back soon)
  /// Non-temporal stores on the paths where they were measured to pay (x86-64, float and
  /// double, 1..4 dimensions): unsorted blocks, and sorted runs of cubic 3-D pieces in
  /// AVX-512 builds; the other paths keep plain stores.
  streaming,
};

/// The output size from which batch_stores::automatic streams: well above a core's L2 (1–2
/// MB), so the results leave the caches before they are read anyway, and streaming stores
/// save the read of every output line before its write (W1 with 24 MB of output runs in
/// less than half the time: docs/benchmarks.md).
inline constexpr std::size_t batch_stream_bytes = std::size_t{4} << 20;

/// How a batch is evaluated.
///
/// `policy`: what a parameter outside the domain does (as in single evaluation; NaN always
/// throws). `threads`: how many threads share a large batch (1 = the caller's thread only,
/// the default; batches below ~16k points per thread stay on one thread). `stores`: how the
/// results reach memory (above).
struct batch_options {
  boundary policy = boundary::error;
  unsigned threads = 1;
  batch_stores stores = batch_stores::automatic;
};

}  // namespace splinekit
