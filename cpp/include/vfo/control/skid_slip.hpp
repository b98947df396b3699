#pragma once
/// @file
/// The skid-slip disturbance of model (2) as the VFO controller consumes it.

#include <Eigen/Core>

namespace vfo {

/// Skid-slip velocity v_s = [ω_s, v_s*ᵀ]ᵀ and the acceleration v̇_s* of (17), global frame.
struct SkidSlip {
  double omega_s = 0.0;                          ///< ω_s, yaw-rate disturbance [rad/s]
  Eigen::Vector2d v_s = Eigen::Vector2d::Zero();  ///< v_s* = [v_sx, v_sy] [m/s]
  Eigen::Vector2d dv_s = Eigen::Vector2d::Zero(); ///< v̇_s* [m/s²]
};

}  // namespace vfo
