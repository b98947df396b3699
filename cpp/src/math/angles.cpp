#include "vfo/math/angles.hpp"

#include <cmath>

namespace vfo {

double wrap_angle(double angle) {
  // Already in (−π, π]: remainder would return it unchanged (n = 0, also at the tie x = π).
  if (angle > -kPi && angle <= kPi) return angle;
  if (!std::isfinite(angle)) return angle;
  double wrapped = std::remainder(angle, 2.0 * kPi);  // in [−π, π]
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

double atan2c(double y, double x, double previous) {
  if (x == 0.0 && y == 0.0) return previous;
  const double principal = std::atan2(y, x);
  return previous + wrap_angle(principal - previous);
}

double AngleUnwrapper::unwrap(double wrapped) {
  if (!std::isfinite(wrapped)) return wrapped;
  if (!initialised_) {
    initialised_ = true;
    last_ = wrapped;
    return last_;
  }
  last_ += wrap_angle(wrapped - last_);
  return last_;
}

}  // namespace vfo
