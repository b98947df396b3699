#pragma once
// Saturating int64 arithmetic on utimes (private to vfo::lcm_driver): utimes come from the network
// and may be anything.

#include <cmath>
#include <cstdint>
#include <limits>

namespace vfo::detail {

inline constexpr std::int64_t kMaxUtime = std::numeric_limits<std::int64_t>::max();
inline constexpr std::int64_t kMinUtime = std::numeric_limits<std::int64_t>::min();

inline std::int64_t sat_sub(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t r;
  return __builtin_sub_overflow(a, b, &r) ? (b < 0 ? kMaxUtime : kMinUtime) : r;
}

inline std::int64_t sat_add(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t r;
  return __builtin_add_overflow(a, b, &r) ? (b < 0 ? kMinUtime : kMaxUtime) : r;
}

/// `seconds` in whole microseconds, saturated (NaN → 0).
inline std::int64_t to_us(double seconds) noexcept {
  const double us = std::round(seconds * 1e6);
  if (!(us == us)) return 0;
  if (us >= 9.2e18) return kMaxUtime;
  if (us <= -9.2e18) return kMinUtime;
  return static_cast<std::int64_t>(us);
}

}  // namespace vfo::detail
