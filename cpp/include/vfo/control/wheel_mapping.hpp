#pragma once
/// @file
/// Differential-drive wheel mapping (u1, u2) ↔ (ω_L, ω_R) with curvature-preserving rescaling:
/// the PC station of the paper sends "rescaled wheel velocities" (section 4.1).

#include <Eigen/Core>

namespace vfo {

/// Wheel geometry and limit. Defaults are the simulated MTv3's (see plant/mtv3_plant.hpp).
struct WheelParams {
  double wheel_radius = 0.02;  ///< r > 0 [m]
  double track_width = 0.066;  ///< b > 0, distance between the wheel contact points [m]
  double omega_max = 80.0;     ///< ω_max > 0, largest wheel speed command [rad/s]
};

/// A wheel-speed command and how it was obtained.
struct WheelCommand {
  double omega_left = 0.0;   ///< ω_L [rad/s]
  double omega_right = 0.0;  ///< ω_R [rad/s]
  /// Factor in (0, 1] applied to both wheels; 1 when no wheel exceeded ω_max.
  double scale = 1.0;
  /// The platform velocities the rescaled wheel speeds realise: [u1, u2] [rad/s, m/s].
  Eigen::Vector2d u_applied = Eigen::Vector2d::Zero();
};

class WheelMapping {
 public:
  /// @throws std::invalid_argument if any parameter is not finite and positive.
  explicit WheelMapping(const WheelParams& params = {});

  /// ω_R = (u2 + u1 b/2)/r, ω_L = (u2 − u1 b/2)/r; if max |ω| > ω_max both wheels are divided by
  /// one factor, which keeps the curvature u1/u2 and the sign of each wheel. Non-finite input
  /// gives a zero command with scale 0.
  WheelCommand to_wheels(double u1, double u2) const noexcept;

  /// Inverse map: [u1, u2] = [r(ω_R − ω_L)/b, r(ω_R + ω_L)/2].
  Eigen::Vector2d to_platform(double omega_left, double omega_right) const noexcept;

  const WheelParams& params() const { return params_; }

 private:
  WheelParams params_;
};

}  // namespace vfo
