#include "vfo/plant/friction_field.hpp"

#include <algorithm>
#include <cmath>

#include "vfo/util/validate.hpp"

namespace vfo {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// SplitMix64 (Steele, Lea and Flood, OOPSLA 2014): a portable, well-mixed 64-bit stream.
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform on [0, 1) from the top 53 bits.
double uniform01(std::uint64_t& state) {
  return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;
}

}  // namespace

FrictionField::FrictionField(double mu_variation, double patch_size, std::uint64_t seed) {
  require_in_range("GroundParams.mu_variation", mu_variation, 0.0, 1.0);
  require_positive("GroundParams.patch_size", patch_size);
  amplitude_ = mu_variation;
  // Covariance exp(−r²/(2ℓ²)) ↔ wave vectors ~ N(0, I/ℓ²); |k| is Rayleigh(1/ℓ) with quantile
  // function (1/ℓ) sqrt(−2 ln(1 − P)), taken at the mid-quantiles P = (i + ½)/N.
  const double inv_length = 2.0 / patch_size;  // 1/ℓ [rad/m]
  std::uint64_t state = seed;
  for (int i = 0; i < kModes; ++i) {
    const double quantile = (static_cast<double>(i) + 0.5) / kModes;
    const double radius = inv_length * std::sqrt(-2.0 * std::log(1.0 - quantile));
    const double direction = kTwoPi * uniform01(state);
    modes_[i].kx = radius * std::cos(direction);
    modes_[i].ky = radius * std::sin(direction);
    modes_[i].phase = kTwoPi * uniform01(state);
  }
}

double FrictionField::shape(double x, double y) const noexcept {
  if (amplitude_ == 0.0) return 0.0;
  double sum = 0.0;
  for (const Mode& m : modes_) sum += std::cos(m.kx * x + m.ky * y + m.phase);
  return std::sqrt(2.0 / kModes) * sum;
}

double FrictionField::factor(double x, double y) const noexcept {
  if (amplitude_ == 0.0) return 1.0;
  return std::max(1.0 + amplitude_ * shape(x, y), kMinFactor);
}

}  // namespace vfo
