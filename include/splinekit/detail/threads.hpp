// SPDX-License-Identifier: MIT
#pragma once
// The one home of the library's threads: batch evaluation splits a large batch into
// contiguous chunks, one a thread (batch.hpp, uniform_cubic_spline.hpp). Not API.

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace splinekit::detail {

/// Runs f(begin, end) over [0, n) on `threads` threads (the caller's thread included), in
/// contiguous chunks; the first exception thrown by any chunk is rethrown.
template <class F>
void parallel_chunks(std::size_t n, unsigned threads, F&& f) {
  constexpr std::size_t min_chunk = 16384;  // below this a thread costs more than it saves
  std::size_t use = threads == 0 ? 1 : threads;
  use = std::min<std::size_t>(use, std::max<std::size_t>(1, n / min_chunk));
  if (use <= 1) {
    f(std::size_t{0}, n);
    return;
  }
  std::vector<std::exception_ptr> errors(use);
  const std::size_t chunk = (n + use - 1) / use;
  {
    std::vector<std::jthread> pool;
    pool.reserve(use - 1);
    for (std::size_t w = 1; w < use; ++w)
      pool.emplace_back([&, w] {
        try {
          f(std::min(n, w * chunk), std::min(n, (w + 1) * chunk));
        } catch (...) {
          errors[w] = std::current_exception();
        }
      });
    try {
      f(std::size_t{0}, std::min(n, chunk));
    } catch (...) {
      errors[0] = std::current_exception();
    }
  }  // joins
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace splinekit::detail
