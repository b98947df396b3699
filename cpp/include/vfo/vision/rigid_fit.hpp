#pragma once
/// @file
/// Least-squares rigid motion in the plane (Kabsch/Umeyama in 2-D, no scale): the (θ, x, y)
/// that maps model points m_i onto observed points p_i, p_i ≈ R(θ)·m_i + (x, y), with the RMS
/// of what is left. With the model in the robot frame (origin at the axle midpoint) and the
/// observations on the floor, (θ, x, y) is the robot's pose.

#include <Eigen/Core>

namespace vfo::vision {

struct RigidFit2 {
  double theta = 0.0;     ///< [rad] in (-π, π]
  double x = 0.0;         ///< [m]
  double y = 0.0;         ///< [m]
  double residual = 0.0;  ///< RMS of |R·m_i + t − p_i| [m]
};

/// Fits n ≥ 2 pairs (model[i] → observed[i]). No allocation. Closed form: with centred points
/// m̃, p̃, θ = atan2(Σ m̃ × p̃, Σ m̃ · p̃) and t = p̄ − R m̄.
RigidFit2 fit_rigid_2d(const Eigen::Vector2d* model, const Eigen::Vector2d* observed, int n) noexcept;

}  // namespace vfo::vision
