#pragma once
/// @file
/// Baseline trajectory trackers for the unicycle, to compare the VFO law with. Each is
/// written from its publication; the symbols follow it. All four share the posture error of the
/// paper's (3), e = q_t − q, and its robot-frame form
///   e_x = cos θ (x_t − x) + sin θ (y_t − y),  e_y = −sin θ (x_t − x) + cos θ (y_t − y),
///   e_θ = wrap(θ_c − θ),
/// and act on the *skid-corrected reference* of skid_corrected_reference(): the reference the
/// wheels must realise so that model (2), q̇ = G(q)u + v_s, moves the robot along q_t. With a zero
/// SkidSlip it is q_t itself and every law is the published one.
///
/// Per-step calls are noexcept and allocation-free (fixed-size Eigen only), like the VFO law.

#include <Eigen/Core>

#include "vfo/control/skid_slip.hpp"
#include "vfo/trajectory/reference_sample.hpp"

namespace vfo {

/// What any tracker computed at one step.
struct TrackerOutput {
  double u1 = 0.0;  ///< angular velocity command [rad/s]
  double u2 = 0.0;  ///< signed longitudinal velocity command [m/s]
  /// Posture error (3): [e_θ wrapped to (−π, π], e_x, e_y] of q_t − q, global frame [rad, m, m].
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  /// The law ran a fallback this step: the corrected reference speed ‖q̇_t − v̂_s‖ below
  /// kMinCorrectedSpeed, the LTV speed below kLtvMinSpeed, or the DFL state |ξ| below min_speed.
  bool singular = false;
};

/// Below this ‖q̇_t − v̂_s‖ the corrected heading is undefined and the nominal one is kept [m/s].
inline constexpr double kMinCorrectedSpeed = 1e-3;

/// The reference the wheels must realise under model (2) with the skid-slip estimate v̂_s, ω̂_s:
/// the world velocity w = q̇_t* − v̂_s* the wheels must add to the skid, its heading and signed
/// speed, and the yaw rate. If the robot holds θ = θ_c, u2 = v, u1 = omega, then q̇* = q̇_t* and
/// θ̇ = θ̇_c: the error dynamics of (2) become those of the skid-free unicycle about (θ_c, v, θ̇_c),
/// so each baseline's published law applies to them unchanged.
struct CorrectedReference {
  double theta = 0.0;   ///< θ_c = θ_t + ∠(g(θ_t), σ w), σ = sgn(u2t) [rad]
  double v = 0.0;       ///< v_c = σ ‖w‖, feed-forward speed [m/s]
  double dtheta = 0.0;  ///< θ̇_c = (w × ẇ)/‖w‖², yaw rate of the corrected heading [rad/s]
  double omega = 0.0;   ///< ω_c = θ̇_c − ω̂_s, feed-forward yaw-rate command [rad/s]
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();      ///< w = q̇_t* − v̂_s* [m/s]
  /// ẇ = q̈_t* − v̇̂_s*(v_c): the skid's acceleration at u2 = v_c, the feed-forward speed, since
  /// the law's u2 follows from this reference (no algebraic loop) [m/s²].
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();
  bool singular = false;  ///< ‖w‖ ≤ kMinCorrectedSpeed: θ_c = θ_t, θ̇_c = u1t, v_c = w·g(θ_t)
};

/// The skid-corrected reference (see CorrectedReference). A zero `slip` returns q_t exactly:
/// θ_c = θ_t, v_c = u2t, θ̇_c = ω_c = u1t.
CorrectedReference skid_corrected_reference(const ReferenceSample& ref, const SkidSlip& slip) noexcept;

/// The robot-frame error [e_x, e_y, e_θ] of q_t − q with e_θ = wrap(theta_ref − θ) [m, m, rad].
Eigen::Vector3d robot_frame_error(const ReferenceSample& ref, double theta_ref,
                                  const Eigen::Vector3d& q) noexcept;

}  // namespace vfo
