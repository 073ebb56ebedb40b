// SPDX-License-Identifier: MIT
// first_touch MB ADVISE: the first-touch cost of a fresh MB-megabyte buffer, aligned to 2 MB
// and (ADVISE = 1) advised to use transparent huge pages, every 64-byte line written once;
// then the mean time of 200000 random reads from it. Linux only; the measurement behind
// detail/memory.hpp's huge_page_threshold (docs/benchmarks.md, "One huge-page threshold").
// Build and run by hand, one fresh process per measurement:
//   g++ -O2 -o first_touch bench/first_touch.cpp
//   for r in 1 2 3 4 5; do for mb in 1 2 4 8 16 32; do for a in 0 1; do ./first_touch $mb $a; done;
//   done; done
// Output: MB ADVISE touch-microseconds read-nanoseconds checksum-bit
#include <sys/mman.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: first_touch MB ADVISE(0|1)\n");
    return 2;
  }
  const std::size_t mb = std::strtoul(argv[1], nullptr, 10);
  const bool advise = argv[2][0] == '1';
  const std::size_t huge = std::size_t{2} << 20, bytes = mb << 20;
  const std::size_t rounded = (bytes + huge - 1) / huge * huge;
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  char* p = static_cast<char*>(std::aligned_alloc(huge, rounded));
  if (!p) return 1;
  if (advise) (void)madvise(p, rounded, MADV_HUGEPAGE);
  for (std::size_t i = 0; i < bytes; i += 64) p[i] = static_cast<char>(i);
  const auto t1 = clock::now();
  unsigned long long s = 0, r = 88172645463325252ULL;  // xorshift64
  constexpr int reads = 200000;
  const auto t2 = clock::now();
  for (int k = 0; k < reads; ++k) {
    r ^= r << 13;
    r ^= r >> 7;
    r ^= r << 17;
    s += static_cast<unsigned char>(p[(r % (bytes / 64)) * 64]);
  }
  const auto t3 = clock::now();
  std::printf("%zu %d %.1f %.1f %llu\n", mb, advise ? 1 : 0,
              std::chrono::duration<double, std::micro>(t1 - t0).count(),
              std::chrono::duration<double, std::nano>(t3 - t2).count() / reads, s & 1);
  std::free(p);
  return 0;
}
