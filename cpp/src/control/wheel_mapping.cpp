#include "vfo/control/wheel_mapping.hpp"

#include <algorithm>
#include <cmath>

#include "vfo/util/validate.hpp"

namespace vfo {

WheelMapping::WheelMapping(const WheelParams& params) : params_(params) {
  require_positive("WheelParams.wheel_radius", params.wheel_radius);
  require_positive("WheelParams.track_width", params.track_width);
  require_positive("WheelParams.omega_max", params.omega_max);
}

WheelCommand WheelMapping::to_wheels(double u1, double u2) const noexcept {
  WheelCommand cmd;
  if (!std::isfinite(u1) || !std::isfinite(u2)) {
    cmd.scale = 0.0;
    return cmd;
  }
  const double half_track = 0.5 * params_.track_width;
  double left = (u2 - u1 * half_track) / params_.wheel_radius;
  double right = (u2 + u1 * half_track) / params_.wheel_radius;
  const double largest = std::max(std::abs(left), std::abs(right));
  if (largest > params_.omega_max) {
    cmd.scale = params_.omega_max / largest;
    left *= cmd.scale;
    right *= cmd.scale;
  }
  cmd.omega_left = left;
  cmd.omega_right = right;
  cmd.u_applied = to_platform(left, right);
  return cmd;
}

Eigen::Vector2d WheelMapping::to_platform(double omega_left, double omega_right) const noexcept {
  const double r = params_.wheel_radius;
  return {r * (omega_right - omega_left) / params_.track_width,
          0.5 * r * (omega_right + omega_left)};
}

}  // namespace vfo
