// SPDX-License-Identifier: MIT
#pragma once
// The one home of the library's memory policy: aligned allocation, and which buffers go on
// transparent huge pages, and which freed ones are kept for reuse (huge_keep). Every
// huge-page-aware buffer (uninit_vector's allocator in storage.hpp, the batch evaluator's
// records, the interpolation scratch) asks wants_huge_pages(), so that all of them switch at
// the same size. Not API (splinekit/memory.hpp: release_buffers).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <new>
#include <utility>
#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__unix__) || defined(__APPLE__)
#include <pthread.h>
#endif
#if defined(_MSC_VER)
#include <malloc.h>
#endif

namespace splinekit::detail {

/// The size of a transparent huge page on x86-64 and AArch64 Linux (4 KB base pages).
inline constexpr std::size_t huge_page_bytes = std::size_t{2} << 20;

/// Buffers of at least this many bytes are aligned to huge_page_bytes and, on Linux, advised
/// to use transparent huge pages. One huge page: a fresh buffer pays one fault per 4 KB page
/// on first touch, and at 2 MB that already costs several times the huge page's one fault
/// (measured from 1 to 32 MB: docs/benchmarks.md, "One huge-page threshold"). Below one
/// page the rounding up to a whole page would waste more than it saves.
inline constexpr std::size_t huge_page_threshold = huge_page_bytes;

[[nodiscard]] constexpr bool wants_huge_pages(std::size_t bytes) noexcept {
  return bytes >= huge_page_threshold;
}

/// Advises the kernel to back [p, p + bytes) with huge pages (Linux; elsewhere nothing). p and
/// bytes are multiples of huge_page_bytes. Advice only: no effect on results.
inline void advise_huge_pages(void* p, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  (void)madvise(p, bytes, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

/// bytes rounded up to a multiple of align (a power of two).
[[nodiscard]] constexpr std::size_t round_up(std::size_t bytes, std::size_t align) noexcept {
  return (bytes + align - 1) / align * align;
}

/// Uninitialized storage of `bytes` bytes (rounded up to `align`, a power of two no less
/// than alignof(std::max_align_t)), aligned to `align`; freed by free_aligned.
/// @throws std::bad_alloc
[[nodiscard]] inline void* allocate_aligned(std::size_t bytes, std::size_t align) {
  const std::size_t rounded = round_up(bytes, align);
#if defined(_MSC_VER)
  void* p = _aligned_malloc(rounded, align);
#else
  void* p = std::aligned_alloc(align, rounded);
#endif
  if (!p) throw std::bad_alloc();
  return p;
}
inline void free_aligned(void* p) noexcept {
#if defined(_MSC_VER)
  _aligned_free(p);
#else
  std::free(p);
#endif
}

/// Freed huge buffers kept for the next large allocations, as malloc keeps freed heap blocks
/// below its mmap threshold: glibc maps every block of 32 MiB and more afresh (a 10^6-point
/// cubic spline's coefficients: 32 MB, which the 2 MB alignment takes past the threshold), and
/// the kernel zeroes each fresh page, which cost a fifth of the construction's time (about
/// 1 ms per 32 MB on the benchmark VM). At most `slots` buffers and `max_bytes` in all, the
/// oldest given back first; release() (splinekit::release_buffers) gives all back.
class huge_keep {
 public:
  static constexpr std::size_t slots = 4;
  static constexpr std::size_t max_bytes = std::size_t{128} << 20;
  static constexpr std::size_t advise_free_bytes = std::size_t{32} << 20;

  /// A kept buffer of exactly `bytes` (a multiple of huge_page_bytes: requests within the
  /// same 2 MB match), the newest, or nullptr. Exactly: its owner frees it with the size it
  /// asked for, so a larger buffer handed out would come back as a smaller one.
  [[nodiscard]] void* take(std::size_t bytes) noexcept {
    const std::lock_guard<std::mutex> lock(m_);
    std::size_t best = slots;
    for (std::size_t i = 0; i < slots; ++i)
      if (kept_[i].p && kept_[i].bytes == bytes &&
          (best == slots || kept_[i].age > kept_[best].age))
        best = i;
    if (best == slots) return nullptr;
    total_ -= kept_[best].bytes;
    return std::exchange(kept_[best], block{}).p;
  }
  /// Keeps p (`bytes`, a multiple of huge_page_bytes, from allocate_aligned); frees what no
  /// longer fits, oldest first (p itself when it alone exceeds max_bytes).
  void give(void* p, std::size_t bytes) noexcept {
    block out[slots];  // p itself, or at most every kept buffer
    std::size_t nout = 0;
    if (bytes > max_bytes) {
      out[nout++] = {p, bytes, 0};
    } else {
      const std::lock_guard<std::mutex> lock(m_);
      for (;;) {
        std::size_t empty = slots, oldest = slots;
        for (std::size_t i = 0; i < slots; ++i) {
          if (!kept_[i].p)
            empty = i;
          else if (oldest == slots || kept_[i].age < kept_[oldest].age)
            oldest = i;
        }
        if (empty != slots && total_ + bytes <= max_bytes) {
#if defined(__linux__) && defined(MADV_FREE)
          // The kernel may take the pages back under memory pressure (they then read as
          // zero: the next owner writes before it reads); otherwise they stay mapped. Only
          // for buffers of advise_free_bytes and more: glibc maps those afresh (its largest
          // mmap threshold), so they are huge pages, where the advice costs a little per
          // 2 MB. Smaller ones may lie in the heap on 4 KB pages, and there the next owner's
          // first write to each advised page cost about 3 us on the benchmark VM (an
          // interpolation's 2.4 MB scratch: 2.7 -> 4.8 ms); they stay resident, as freed
          // heap memory does.
          if (bytes >= advise_free_bytes) (void)madvise(p, bytes, MADV_FREE);
#endif
          kept_[empty] = {p, bytes, ++clock_};
          total_ += bytes;
          break;
        }
        total_ -= kept_[oldest].bytes;
        out[nout++] = std::exchange(kept_[oldest], block{});
      }
    }
    for (std::size_t i = 0; i < nout; ++i) free_aligned(out[i].p);
  }
  /// Frees every kept buffer; returns their bytes.
  std::size_t release() noexcept {
    block out[slots];
    std::size_t bytes = 0;
    {
      const std::lock_guard<std::mutex> lock(m_);
      for (std::size_t i = 0; i < slots; ++i) out[i] = std::exchange(kept_[i], block{});
      bytes = std::exchange(total_, 0);
    }
    for (const block& b : out)
      if (b.p) free_aligned(b.p);
    return bytes;
  }
  /// The process's one instance (never destroyed: buffers may be freed during static
  /// destruction; what it keeps at exit is reachable, not leaked).
  [[nodiscard]] static huge_keep& instance() {
    static huge_keep* const k = [] {
      auto* keep = new huge_keep;
#if defined(__unix__) || defined(__APPLE__)
      // A fork while another thread is inside take/give/release would leave the child's
      // keep locked for ever: hold the lock across fork, as malloc does for its arenas.
      // (The handlers read `forking_`, constant-initialized: no guard of this static.)
      forking_ = keep;
      (void)pthread_atfork([] { forking_->m_.lock(); }, [] { forking_->m_.unlock(); },
                           [] { forking_->m_.unlock(); });
#endif
      return keep;
    }();
    return *k;
  }

 private:
  struct block {
    void* p = nullptr;
    std::size_t bytes = 0;
    std::size_t age = 0;
  };
  static inline huge_keep* forking_ = nullptr;  // the instance, for the fork handlers
  std::mutex m_;
  block kept_[slots];
  std::size_t total_ = 0, clock_ = 0;
};

/// allocate_aligned for a buffer that wants_huge_pages(bytes): aligned to a huge page and
/// advised to use huge pages; a kept buffer when one fits (huge_keep). Freed by free_huge
/// with the same `bytes`.
[[nodiscard]] inline void* allocate_huge(std::size_t bytes) {
  const std::size_t rounded = round_up(bytes, huge_page_bytes);
  if (void* k = huge_keep::instance().take(rounded)) return k;
  void* p = allocate_aligned(rounded, huge_page_bytes);
  advise_huge_pages(p, rounded);
  return p;
}
/// Frees (or keeps for reuse) a buffer of allocate_huge(bytes).
inline void free_huge(void* p, std::size_t bytes) noexcept {
  if (p) huge_keep::instance().give(p, round_up(bytes, huge_page_bytes));
}

/// Uninitialized scratch of n trivially copyable values, freed on destruction. Large ones
/// (wants_huge_pages), and any with `keep`, come from allocate_huge: huge-page aligned and
/// advised, and kept for the next scratch of the same size (huge_keep) instead of fresh
/// pages each time. A fresh 4 KB page costs a fault each (about 6 us on the benchmark VM):
/// the cubic lanes' 0.6 MB of scratch, fresh from malloc at every construction (glibc maps
/// blocks above 128 KB afresh), cost a fifth of a 10^6-point construction; 3 MB of fresh
/// 4 KB pages cost more than the whole solve of interpolate().
template <class T>
class scratch_buffer {
 public:
  explicit scratch_buffer(std::size_t n, bool keep = false) : bytes_(n * sizeof(T)) {
    if (keep || wants_huge_pages(bytes_)) {
      bytes_ = std::max(bytes_, huge_page_bytes);
      p_ = static_cast<T*>(allocate_huge(bytes_));
      kept_ = true;
      return;
    }
    owned_ = std::make_unique_for_overwrite<T[]>(n);
    p_ = owned_.get();
  }
  scratch_buffer(const scratch_buffer&) = delete;
  scratch_buffer& operator=(const scratch_buffer&) = delete;
  ~scratch_buffer() {
    if (kept_) free_huge(p_, bytes_);
  }
  [[nodiscard]] T& operator[](std::size_t i) noexcept { return p_[i]; }
  [[nodiscard]] T* data() noexcept { return p_; }

 private:
  std::size_t bytes_;
  T* p_ = nullptr;
  std::unique_ptr<T[]> owned_;
  bool kept_ = false;
};

}  // namespace splinekit::detail
