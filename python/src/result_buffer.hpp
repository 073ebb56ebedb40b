// SPDX-License-Identifier: MIT
#pragma once
// The result arrays of batch evaluation. A fresh 80 MB np.empty result costs its fill more
// than the evaluation: numpy already asks for transparent huge pages (madvise) from 4 MB, but
// the kernel zeroes every fresh page (clear_page, 38% of a W3 sorted-evaluation loop's
// profile). So large results (at least result_huge_bytes, 32 MB) are mapped by the module itself,
// 2 MB aligned with MADV_HUGEPAGE (Linux), and when one is freed its mapping is kept (one
// buffer, at most result_keep_bytes, marked MADV_FREE so that the kernel may reclaim it under
// memory pressure) and handed to the next large result of up to twice its size: pages already
// mapped, no faults, no zeroing. Elsewhere, and below the threshold, numpy allocates.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <new>
#include <utility>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace splinekit_py {

namespace py = pybind11;

// From glibc's largest dynamic mmap threshold (32 MB on 64-bit): below it, after the first
// free, malloc serves such blocks from its heap and reuses their pages by itself (a fresh
// mapping measured slower there: 24 MB results, 2.9 against 2.4 ms).
inline constexpr std::size_t result_huge_bytes = std::size_t{32} << 20;
inline constexpr std::size_t result_keep_bytes = std::size_t{256} << 20;

// How the next large result is allocated (set by the benchmarks' hidden knob; 2 by default):
// 0 numpy, 1 mapped with MADV_HUGEPAGE, 2 mapped and the freed buffer kept for reuse.
inline int& result_alloc_mode() {
  static int mode = 2;
  return mode;
}

#if defined(__linux__)
namespace detail_rb {
inline constexpr std::size_t huge_page = std::size_t{2} << 20;
struct mapping {
  void* base = nullptr;
  std::size_t bytes = 0;  // a multiple of huge_page
};
struct kept {
  std::mutex mutex;
  mapping m;
};
inline kept& keeper() {
  static kept* k = new kept;  // never destroyed: capsules may run at interpreter exit
  return *k;
}
inline void unmap(mapping m) {
  if (m.base != nullptr) munmap(m.base, m.bytes);
}
// A mapping of at least `bytes`, 2 MB aligned, hinted for transparent huge pages.
inline mapping map_fresh(std::size_t bytes) {
  const std::size_t want = (bytes + huge_page - 1) / huge_page * huge_page;
  void* raw =
      mmap(nullptr, want + huge_page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  auto addr = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (addr + huge_page - 1) / huge_page * huge_page;
  if (aligned > addr) munmap(raw, aligned - addr);  // trim to the 2 MB boundaries
  const std::uintptr_t end = addr + want + huge_page;
  if (end > aligned + want) munmap(reinterpret_cast<void*>(aligned + want), end - aligned - want);
  void* p = reinterpret_cast<void*>(aligned);
  madvise(p, want, MADV_HUGEPAGE);  // only a hint: ignored where THP is off
  return {p, want};
}
inline mapping take(std::size_t bytes, bool reuse) {
  if (reuse) {
    kept& k = keeper();
    std::lock_guard<std::mutex> lock(k.mutex);
    // Reused only when it is at most twice the need: a small result does not pin a big buffer.
    if (k.m.base != nullptr && k.m.bytes >= bytes && k.m.bytes <= 2 * bytes + huge_page) {
      const mapping m = k.m;
      k.m = {};
      return m;
    }
  }
  return map_fresh(bytes);
}
inline void give_back(mapping m, bool reuse) {
  if (reuse && m.bytes <= result_keep_bytes) {
    kept& k = keeper();
#if defined(MADV_FREE)
    // The kernel may take the kept pages back under memory pressure (a later write then
    // faults a fresh page in); untouched, the next result reuses them without a fault.
    madvise(m.base, m.bytes, MADV_FREE);
#endif
    std::lock_guard<std::mutex> lock(k.mutex);
    std::swap(k.m, m);  // keep the newest; unmap the one it replaces
  }
  unmap(m);
}
inline void release_reused(void* q) {
  auto* m = static_cast<mapping*>(q);
  give_back(*m, true);
  delete m;
}
inline void release_fresh(void* q) {
  auto* m = static_cast<mapping*>(q);
  give_back(*m, false);
  delete m;
}
}  // namespace detail_rb
#endif

// Unmaps the kept buffer, if any (splinekit.release_buffers()); returns the bytes released.
inline std::size_t release_kept_result() {
#if defined(__linux__)
  detail_rb::mapping m;
  {
    detail_rb::kept& k = detail_rb::keeper();
    std::lock_guard<std::mutex> lock(k.mutex);
    std::swap(m, k.m);
  }
  detail_rb::unmap(m);
  return m.bytes;
#else
  return 0;
#endif
}

// A new C-contiguous (rows, cols) float64 array, uninitialised as np.empty.
[[nodiscard]] inline py::array_t<double> new_result(std::size_t rows, std::size_t cols) {
  const std::size_t bytes = rows * cols * sizeof(double);
#if defined(__linux__)
  const int mode = result_alloc_mode();
  if (mode != 0 && bytes >= result_huge_bytes) {
    const bool reuse = mode == 2;
    auto* m = new detail_rb::mapping(detail_rb::take(bytes, reuse));
    // The capsule owns the mapping from here on; if making it fails, the mapping goes back.
    py::capsule owner;
    try {
      owner = py::capsule(m, reuse ? &detail_rb::release_reused : &detail_rb::release_fresh);
    } catch (...) {
      detail_rb::give_back(*m, false);
      delete m;
      throw;
    }
    return py::array_t<double>({rows, cols}, static_cast<double*>(m->base), owner);
  }
#endif
  return py::array_t<double>({rows, cols});
}

}  // namespace splinekit_py
