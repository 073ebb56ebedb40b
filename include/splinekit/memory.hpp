// SPDX-License-Identifier: MIT
#pragma once
// The memory splinekit keeps for reuse, and how to give it back.
//
// Large arrays (2 MB and more: coefficients of long splines, evaluation tables, scratch) are
// allocated on transparent huge pages, and when one is freed splinekit keeps it for the next
// large allocation, as malloc keeps freed heap blocks: at most 4 buffers and 128 MB in all,
// the oldest given back first; on Linux those of 32 MB and more are marked MADV_FREE, so the
// kernel may take their pages under memory pressure (smaller ones stay resident, as freed
// heap memory does). A program that builds large splines repeatedly then reuses the same
// pages instead of paying the kernel's zeroing of fresh ones (docs/benchmarks.md, "Kept
// huge buffers"). The cubic spline's construction scratch is kept the same way.

#include <cstddef>
#include <splinekit/detail/memory.hpp>

namespace splinekit {

/// Frees every buffer splinekit keeps for reuse; returns their bytes (0: none kept). For a
/// program that wants its memory back between bursts of work. Thread-safe.
///
///     splinekit::release_buffers();
inline std::size_t release_buffers() noexcept { return detail::huge_keep::instance().release(); }

}  // namespace splinekit
