#pragma once
// Counts heap allocations made through the global operator new while an AllocationCounter is
// alive. The replacement operators live in loop/test_no_allocation.cpp (once per binary).

#include <atomic>
#include <cstdint>

namespace vfo::testing {

class AllocationCounter {
 public:
  AllocationCounter() {
    count_.store(0);
    counting_.store(true);
  }
  ~AllocationCounter() { counting_.store(false); }
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  std::uint64_t count() const { return count_.load(); }

  /// Called by the replaced operator new on every allocation.
  static void record() noexcept {
    if (counting_.load(std::memory_order_relaxed)) count_.fetch_add(1, std::memory_order_relaxed);
  }

 private:
  static std::atomic<bool> counting_;
  static std::atomic<std::uint64_t> count_;
};

}  // namespace vfo::testing
