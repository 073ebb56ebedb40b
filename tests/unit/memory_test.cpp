// SPDX-License-Identifier: MIT
// The huge buffers splinekit keeps for reuse (detail/memory.hpp, huge_keep) and
// splinekit::release_buffers: what is kept, what is handed out again, the limits, and that a
// construction into a reused buffer gives the bits of one into fresh memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <functional>
#include <random>
#include <splinekit/cubic_spline.hpp>
#include <splinekit/memory.hpp>
#include <thread>
#include <vector>
#if defined(__unix__)
#include <sys/wait.h>
#include <unistd.h>
#endif

namespace {

namespace detail = splinekit::detail;
constexpr std::size_t MiB = std::size_t{1} << 20;

TEST(HugeKeep, AFreedBufferIsHandedToTheNextAllocationOfItsSize) {
  (void)splinekit::release_buffers();
  void* p = detail::allocate_huge(32 * MiB);
  std::memset(p, 1, 32 * MiB);
  detail::free_huge(p, 32 * MiB);
  // sizes round to whole huge pages: 31 MB + 1 byte asks for the same 32 MB
  void* q = detail::allocate_huge(31 * MiB + 1);
  EXPECT_EQ(q, p);
  detail::free_huge(q, 31 * MiB + 1);
  EXPECT_EQ(splinekit::release_buffers(), 32 * MiB);
  EXPECT_EQ(splinekit::release_buffers(), 0u);
}

// Only a buffer of the very size is handed out: its owner frees it with the size it asked
// for, so a larger one would come back smaller.
TEST(HugeKeep, ABufferOfAnotherSizeStaysKept) {
  (void)splinekit::release_buffers();
  void* p = detail::allocate_huge(32 * MiB);
  detail::free_huge(p, 32 * MiB);
  void* q = detail::allocate_huge(20 * MiB);
  EXPECT_NE(q, p);
  detail::free_huge(q, 20 * MiB);
  EXPECT_EQ(splinekit::release_buffers(), 52 * MiB);
}

TEST(HugeKeep, AtMostFourBuffersAnd128MBTheOldestGivenBackFirst) {
  (void)splinekit::release_buffers();
  std::vector<void*> ps;
  for (int i = 0; i < 5; ++i) ps.push_back(detail::allocate_huge(30 * MiB));
  for (void* p : ps) detail::free_huge(p, 30 * MiB);  // 30 MB is 15 huge pages: no rounding
  // four kept (120 MB); the first freed was given back
  std::vector<void*> back;
  for (int i = 0; i < 4; ++i) back.push_back(detail::allocate_huge(30 * MiB));
  for (int i = 1; i < 5; ++i) EXPECT_NE(std::find(back.begin(), back.end(), ps[i]), back.end());
  for (void* p : back) detail::free_huge(p, 30 * MiB);
  // 40 MB more: the oldest go until it fits (120 + 40 and 90 + 40 pass 128 MB)
  void* big = detail::allocate_huge(40 * MiB);
  detail::free_huge(big, 40 * MiB);
  EXPECT_EQ(splinekit::release_buffers(), 2 * 30 * MiB + 40 * MiB);
  // a buffer over 128 MB on its own is not kept
  void* huge = detail::allocate_huge(200 * MiB);
  detail::free_huge(huge, 200 * MiB);
  EXPECT_EQ(splinekit::release_buffers(), 0u);
}

TEST(HugeKeep, SizesRoundToWholeHugePages) {
  (void)splinekit::release_buffers();
  void* p = detail::allocate_huge(3 * MiB + 1);
  detail::free_huge(p, 3 * MiB + 1);
  EXPECT_EQ(splinekit::release_buffers(), 4 * MiB);
}

// A construction whose coefficient array is a reused buffer (still holding another spline's
// coefficients) gives the bits of one into fresh memory: every value is written.
TEST(HugeKeep, ConstructionIntoAReusedBufferGivesTheFreshBits) {
  const std::size_t n = 300000;  // 9.6 MB of coefficients: a huge buffer, the lanes
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> step(0.5, 1.5), val(-1, 1);
  std::vector<double> x(n), y1(n), y2(n);
  double a = 1e6;
  for (std::size_t i = 0; i < n; ++i) {
    a += step(g);
    x[i] = a;
    y1[i] = val(g);
    y2[i] = std::sin(1e-3 * a);
  }
  (void)splinekit::release_buffers();
  const auto fresh = splinekit::natural_cubic_spline(x, y2);
  const std::vector<double> want(fresh.coefficients().begin(), fresh.coefficients().end());
  for (int round = 0; round < 3; ++round) {
    const double* used = nullptr;
    {
      const auto other = splinekit::natural_cubic_spline(x, y1);  // freed into the keep
      used = other.coefficients().data();
    }
    const auto again = splinekit::natural_cubic_spline(x, y2);
    EXPECT_EQ(again.coefficients().data(), used) << "round " << round << ": not a reused buffer";
    ASSERT_EQ(again.coefficients().size(), want.size());
    EXPECT_EQ(std::memcmp(again.coefficients().data(), want.data(), want.size() * sizeof(double)),
              0)
        << "round " << round;
  }
  EXPECT_GT(splinekit::release_buffers(), 0u);
}

// Scratch asked to be kept comes from the keep even below one huge page, and goes back to
// it; other small scratch stays on the heap.
TEST(ScratchBuffer, AKeptScratchIsHandedToTheNextOfItsSize) {
  (void)splinekit::release_buffers();
  double* first = nullptr;
  {
    detail::scratch_buffer<double> s(1000, true);
    first = s.data();
    s[999] = 1.0;
  }
  {
    detail::scratch_buffer<double> s(1000, true);
    EXPECT_EQ(s.data(), first);
  }
  {
    detail::scratch_buffer<double> small(1000);
    small[0] = 2.0;
  }
  EXPECT_EQ(splinekit::release_buffers(), 2 * MiB);
}

// The cubic lanes' scratch is kept between constructions: while the spline lives (holding
// its coefficients and breakpoints), what is kept is that one huge page.
TEST(ScratchBuffer, TheCubicLanesKeepTheirScratch) {
  const std::size_t n = 300000;
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = 1e6 + static_cast<double>(i) + 0.25 * std::sin(static_cast<double>(i));
    y[i] = std::cos(1e-2 * static_cast<double>(i));
  }
  (void)splinekit::release_buffers();
  const auto s = splinekit::natural_cubic_spline(x, y);
  EXPECT_EQ(splinekit::release_buffers(), 2 * MiB);
  const auto t = splinekit::natural_cubic_spline(x, y);
  EXPECT_EQ(std::memcmp(s.coefficients().data(), t.coefficients().data(),
                        s.coefficients().size() * sizeof(double)),
            0);
  (void)splinekit::release_buffers();
}

#if defined(__unix__)
// A fork while another thread allocates and frees huge buffers leaves the child a keep it
// can use (the lock is held across fork and released on both sides).
TEST(HugeKeep, AForkWhileAnotherThreadUsesTheKeepLeavesTheChildsUsable) {
  (void)splinekit::release_buffers();
  std::atomic<bool> stop{false};
  std::thread busy([&] {
    while (!stop.load()) detail::free_huge(detail::allocate_huge(2 * MiB), 2 * MiB);
  });
  for (int i = 0; i < 20; ++i) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      // the child: one thread; the keep must not be locked (a deadlock ends by SIGALRM)
      alarm(10);
      void* p = detail::allocate_huge(4 * MiB);
      detail::free_huge(p, 4 * MiB);
      (void)splinekit::release_buffers();
      _exit(0);
    }
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "fork " << i;
  }
  stop = true;
  busy.join();
  (void)splinekit::release_buffers();
}
#endif

TEST(HugeKeep, ThreadsAllocatingAndFreeingKeepTheirOwnData) {
  (void)splinekit::release_buffers();
  auto work = [](unsigned char tag, bool& ok) {
    for (int i = 0; i < 50; ++i) {
      const std::size_t bytes = (2 + static_cast<std::size_t>(i % 3)) * MiB;
      auto* p = static_cast<unsigned char*>(detail::allocate_huge(bytes));
      std::memset(p, tag, bytes);
      std::this_thread::yield();
      for (std::size_t k = 0; k < bytes; k += 4096) ok = ok && p[k] == tag;
      detail::free_huge(p, bytes);
    }
  };
  bool ok1 = true, ok2 = true;
  std::thread t1(work, 0x5a, std::ref(ok1)), t2(work, 0xa5, std::ref(ok2));
  t1.join();
  t2.join();
  EXPECT_TRUE(ok1);
  EXPECT_TRUE(ok2);
  (void)splinekit::release_buffers();
}

}  // namespace
