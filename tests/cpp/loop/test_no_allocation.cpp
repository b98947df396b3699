// Heap allocations per tracking-loop step must be zero (STYLE.md: per-step calls never
// allocate). The global operator new/delete of this file replaces the default ones for the
// whole vfo_tests binary; it forwards to malloc/free and counts only while a
// vfo::testing::AllocationCounter is alive, so every other test is unaffected.

#include "allocation_counter.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <string>

#include <gtest/gtest.h>

#include "vfo/loop/tracking_loop.hpp"

namespace vfo::testing {

std::atomic<bool> AllocationCounter::counting_{false};
std::atomic<std::uint64_t> AllocationCounter::count_{0};

}  // namespace vfo::testing

namespace {

void* counted_alloc(std::size_t size) {
  vfo::testing::AllocationCounter::record();
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

void* counted_aligned_alloc(std::size_t size, std::size_t alignment) {
  vfo::testing::AllocationCounter::record();
  if (alignment < sizeof(void*)) alignment = sizeof(void*);
  void* p = nullptr;
  if (posix_memalign(&p, alignment, size == 0 ? 1 : size) != 0) throw std::bad_alloc();
  return p;
}

}  // namespace

// Every replaceable form: plain, array, nothrow, sized delete and the C++17 aligned variants.
void* operator new(std::size_t size) { return counted_alloc(size); }
void* operator new[](std::size_t size) { return counted_alloc(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_alloc(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void* operator new(std::size_t size, std::align_val_t al) {
  return counted_aligned_alloc(size, static_cast<std::size_t>(al));
}
void* operator new[](std::size_t size, std::align_val_t al) {
  return counted_aligned_alloc(size, static_cast<std::size_t>(al));
}
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  try {
    return counted_aligned_alloc(size, static_cast<std::size_t>(al));
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t& tag) noexcept {
  return operator new(size, al, tag);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

namespace vfo {
namespace {

using testing::AllocationCounter;

TEST(NoAllocation, CounterSeesAnAllocationInItsWindow) {
  // The counter itself must work, or a 0 below proves nothing.
  AllocationCounter counter;
  auto p = std::make_unique<double>(1.0);
  EXPECT_EQ(counter.count(), 1u);
  EXPECT_EQ(*p, 1.0);
}

// 10,000 steps of the paper's circle with a skidding robot, including non-finite poses, missing
// frames and rejected timestamps (non-finite, repeated, going back), with the compensator toggled,
// for every tracker kind (a baseline's steps too: the LTV's DARE, the DFL's integrator).
void expect_no_allocation(const std::string& kind, bool learning = false) {
  SCOPED_TRACE(kind + (learning ? " with the skid memory" : ""));
  auto circle = std::make_shared<CircleTrajectory>();
  TrackingLoopParams params;
  params.controller_kind = kind;
  params.learning.enabled = learning;
  TrackingLoop loop(circle, params);
  const double T = 1.0 / 64.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t allocations = 0;
  {
    AllocationCounter counter;
    for (int n = 0; n < 10000; ++n) {
      const double t = n * T;
      const ReferenceSample r = circle->sample(t);
      // The robot lags the reference by 5 cm and drifts outwards: the loop has work to do.
      const double theta = wrap_angle(r.theta - 0.1 + 0.01 * std::sin(0.3 * n));
      const double x = r.x * 1.1 - 0.05;
      const double y = r.y * 1.1;
      loop.set_compensation((n / 640) % 2 == 1);
      switch (n % 97) {
        case 13: loop.step(t, nan, x, y); break;                   // non-finite pose
        case 29: loop.step_missing(t); break;                      // dropped frame
        case 41: loop.step(nan, theta, x, y); break;               // non-finite time
        case 53: loop.step(t - 2 * T, theta, x, y); break;         // time going back
        case 67: loop.step(t, theta, x, y); loop.step(t, theta, x, y); break;  // repeated time
        default: loop.step(t, theta, x, y); break;
      }
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0u);
  // The frames really took every path.
  const FrameCounters& c = loop.counters();
  EXPECT_GT(c.accepted, 9000u);
  EXPECT_GT(c.predicted_only, 150u);
  EXPECT_GT(c.rejected_timestamp, 300u);
  EXPECT_TRUE(std::isfinite(loop.status().command.omega_left));
}

TEST(NoAllocation, TrackingLoopStepNeverAllocates) {
  for (const char* kind : kTrackerKinds) expect_no_allocation(kind);
}

TEST(NoAllocation, TrackingLoopStepWithTheSkidMemoryNeverAllocates) { expect_no_allocation("vfo", true); }

}  // namespace
}  // namespace vfo
