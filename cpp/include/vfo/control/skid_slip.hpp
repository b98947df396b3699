#pragma once
/// @file
/// The skid-slip disturbance of model (2) as the VFO controller consumes it.

#include <Eigen/Core>

namespace vfo {

/// Skid-slip velocity v_s = [ω_s, v_s*ᵀ]ᵀ and the acceleration v̇_s* of (17), global frame.
///
/// The acceleration is affine in the current pushing control: v̇_s* = dv_s + u2 · dv_s_du2. The
/// estimates (32)–(33) contain the current u2, which the controller knows only after (20); it
/// evaluates this sum then, so no algebraic loop arises. A known v̇_s* is given as dv_s alone.
struct SkidSlip {
  double omega_s = 0.0;                              ///< ω_s, yaw-rate disturbance [rad/s]
  Eigen::Vector2d v_s = Eigen::Vector2d::Zero();      ///< v_s* = [v_sx, v_sy] [m/s]
  Eigen::Vector2d dv_s = Eigen::Vector2d::Zero();     ///< part of v̇_s* free of u2 [m/s²]
  Eigen::Vector2d dv_s_du2 = Eigen::Vector2d::Zero(); ///< ∂v̇_s*/∂u2 [1/s]

  /// v̇_s* for the pushing control u2 [m/s²].
  Eigen::Vector2d acceleration(double u2) const { return dv_s + u2 * dv_s_du2; }
};

}  // namespace vfo
