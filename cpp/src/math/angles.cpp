#include "vfo/math/angles.hpp"

#include <cmath>

namespace vfo {
namespace detail {
namespace {

constexpr double kTwoPi = 2.0 * kPi;
// 2π = kTwoPiHi + kTwoPiLo, each of at most 27 significant bits (Veltkamp split with 2²⁷ + 1),
// so n · kTwoPiHi and n · kTwoPiLo are exact for every integer |n| < 2²⁶.
constexpr double kSplit = 134217729.0;
constexpr double kTwoPiHi = kTwoPi * kSplit - (kTwoPi * kSplit - kTwoPi);
constexpr double kTwoPiLo = kTwoPi - kTwoPiHi;
constexpr double kRoundMagic = 6755399441055744.0;  // 1.5 · 2⁵²: (q + it) − it rounds q to an integer

// std::remainder(angle, 2π) bit for bit, without the libm call (it cost a fifth of the VFO law,
// whose θ_a − atan2 difference grows by 2π a turn). n = round(angle / 2π), then
// r = (angle − n·hi) − n·lo: both products are exact, the first difference is exact (Sterbenz:
// angle and n·hi are within a factor 2 of each other for n ≠ 0), and the second is exact because
// the true remainder angle − n·2π is a representable double. |r| < π proves n was the right
// quotient; the ties (|r| = π, where remainder picks the even n) and |n| ≥ 2²⁶ go to libm.
double remainder_two_pi(double angle) {
  const double q = angle * (1.0 / kTwoPi);
  if (std::abs(q) < 67108864.0) {  // 2²⁶
    const double n = (q + kRoundMagic) - kRoundMagic;
    const double r = (angle - n * kTwoPiHi) - n * kTwoPiLo;
    if (r == 0.0) return std::copysign(0.0, angle);  // remainder's zero has the sign of angle
    if (std::abs(r) < kPi) return r;
  }
  return std::remainder(angle, kTwoPi);
}

}  // namespace

double wrap_angle_slow(double angle) {
  if (!std::isfinite(angle)) return angle;
  double wrapped = remainder_two_pi(angle);  // in [−π, π]
  if (wrapped <= -kPi) wrapped += kTwoPi;
  return wrapped;
}

}  // namespace detail
}  // namespace vfo
