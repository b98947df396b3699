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
    kx_[i] = radius * std::cos(direction);
    ky_[i] = radius * std::sin(direction);
    phase_[i] = kTwoPi * uniform01(state);
  }
}

namespace {

// cos(a) to ~1e-9 from + and × only: a is reduced to r ∈ [−π, π], then cos r = 1 − 2 sin²(r/2)
// with sin by its Taylor series to degree 15 on [−π/2, π/2] (remainder < 1e-9). The field is
// evaluated at three contacts in every RK4 step, and this inlined, branch-free form lets the
// compiler vectorise the sum over modes, where std::cos made it cost most of the run time.
inline double field_cos(double a) noexcept {
  constexpr double kInvTwoPi = 0.15915494309189533577;
  constexpr double kTwoPi = 6.28318530717958647693;
  // Round to the nearest integer by adding and removing 1.5·2⁵² (exact for |a| < 2⁵⁰ rad under
  // IEEE round-to-nearest): unlike std::floor it is plain arithmetic, so it vectorises.
  constexpr double kRoundMagic = 6755399441055744.0;
  const double turns = (a * kInvTwoPi + kRoundMagic) - kRoundMagic;
  const double r = a - kTwoPi * turns;
  const double h = 0.5 * r;
  const double h2 = h * h;
  const double sin_h =
      h * (1.0 + h2 * (-1.0 / 6 + h2 * (1.0 / 120 + h2 * (-1.0 / 5040 + h2 * (1.0 / 362880 +
      h2 * (-1.0 / 39916800 + h2 * (1.0 / 6227020800 + h2 * (-1.0 / 1307674368000))))))));
  return 1.0 - 2.0 * sin_h * sin_h;
}

}  // namespace

// Two builds of the sum over modes, chosen at load time: AVX (four lanes) where the CPU has it,
// SSE2 otherwise. AVX without FMA performs the same IEEE operations per lane, and the sum over
// terms stays sequential, so both give the same bits (tests/cpp/plant: FrictionField). GCC only:
// clang 14 leaves member functions with target_clones unresolved at link time (the fuzz build).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define VFO_AVX_CLONES __attribute__((target_clones("avx", "default")))
#else
#define VFO_AVX_CLONES
#endif

VFO_AVX_CLONES
double FrictionField::shape(double x, double y) const noexcept {
  if (amplitude_ == 0.0) return 0.0;
  std::array<double, kModes> terms;
  for (int i = 0; i < kModes; ++i) terms[i] = field_cos(kx_[i] * x + ky_[i] * y + phase_[i]);
  double sum = 0.0;
  for (double term : terms) sum += term;
  return std::sqrt(2.0 / kModes) * sum;
}

VFO_AVX_CLONES
void FrictionField::factors(const double (&x)[3], const double (&y)[3], double (&out)[3]) const noexcept {
  if (amplitude_ == 0.0) {
    out[0] = out[1] = out[2] = 1.0;
    return;
  }
  std::array<double, kModes> terms[3];
  for (int p = 0; p < 3; ++p) {
    for (int i = 0; i < kModes; ++i) terms[p][i] = field_cos(kx_[i] * x[p] + ky_[i] * y[p] + phase_[i]);
  }
  double sum[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < kModes; ++i) {  // each sum in the order of shape()
    for (int p = 0; p < 3; ++p) sum[p] += terms[p][i];
  }
  for (int p = 0; p < 3; ++p) out[p] = std::max(1.0 + amplitude_ * (std::sqrt(2.0 / kModes) * sum[p]), kMinFactor);
}

double FrictionField::factor(double x, double y) const noexcept {
  if (amplitude_ == 0.0) return 1.0;
  return std::max(1.0 + amplitude_ * shape(x, y), kMinFactor);
}

}  // namespace vfo
