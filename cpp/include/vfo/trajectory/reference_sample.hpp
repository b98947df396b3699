#pragma once
/// @file
/// One sample of a nominal reference trajectory q_t(τ) of model (1) with its derivatives.

#include <Eigen/Core>

namespace vfo {

/// Reference state, velocity and acceleration at one instant (section 2 of the paper).
struct ReferenceSample {
  double theta = 0.0;  ///< θ_t: heading of the reference (continuous for circle and line) [rad]
  double x = 0.0;      ///< x_t [m]
  double y = 0.0;      ///< y_t [m]
  double dx = 0.0;     ///< ẋ_t [m/s]
  double dy = 0.0;     ///< ẏ_t [m/s]
  double ddx = 0.0;    ///< ẍ_t [m/s²]
  double ddy = 0.0;    ///< ÿ_t [m/s²]
  double u1 = 0.0;     ///< u1t = θ̇_t [rad/s]
  double u2 = 0.0;     ///< u2t, signed longitudinal speed (negative when driven backwards) [m/s]

  Eigen::Vector3d pose() const { return {theta, x, y}; }
  Eigen::Vector2d position() const { return {x, y}; }
  Eigen::Vector2d velocity() const { return {dx, dy}; }
  Eigen::Vector2d acceleration() const { return {ddx, ddy}; }
};

}  // namespace vfo
