#pragma once
/// @file
/// FNV-1a, 64 bits: the one definition behind the station's config hash (vfo::fnv1a64), the skid
/// map's content hash (memory_hash) and the authenticated channels' name hash. Not cryptographic.

#include <cstddef>
#include <cstdint>

namespace vfo {

/// Incremental FNV-1a 64: add() the bytes in order; value() is the hash of all bytes added.
class Fnv1a64 {
 public:
  static constexpr std::uint64_t kOffsetBasis = 14695981039346656037ull;
  static constexpr std::uint64_t kPrime = 1099511628211ull;

  void add(const void* data, std::size_t size) noexcept {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      h_ ^= bytes[i];
      h_ *= kPrime;
    }
  }
  std::uint64_t value() const noexcept { return h_; }

 private:
  std::uint64_t h_ = kOffsetBasis;
};

}  // namespace vfo
