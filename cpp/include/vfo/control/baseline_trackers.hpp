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

// ---------------------------------------------------------------------------------- RAMSETE

/// RAMSETE gains (WPILib RamseteController defaults, b = 2 rad²/m², ζ = 0.7).
struct RamseteParams {
  double b = 2.0;     ///< aggressiveness b > 0 [rad²/m²]
  double zeta = 0.7;  ///< damping ζ ∈ (0, 1) [-]
};

/// RAMSETE (Samson's law as WPILib's RamseteController documents it):
///   k = 2ζ √(θ̇_c² + b v_c²),  u2 = v_c cos e_θ + k e_x,  u1 = ω_c + k e_θ + b v_c sinc(e_θ) e_y.
/// The gain k uses the corrected reference's yaw rate θ̇_c (θ̇_t without skid). Converges forward
/// and backward (v_c < 0): V = e_x² + e_y² + e_θ²/b decreases for either sign.
class RamseteController {
 public:
  /// @throws std::invalid_argument if b is not finite and > 0 or ζ not in (0, 1).
  explicit RamseteController(const RamseteParams& params = {});
  TrackerOutput compute(const ReferenceSample& ref, const Eigen::Vector3d& q,
                        const SkidSlip& slip = {}) noexcept;
  void reset() noexcept {}
  const RamseteParams& params() const { return params_; }

 private:
  RamseteParams params_;
};

// ---------------------------------------------------------------------------------- Kanayama

/// Gains of Kanayama, Kimura, Miyazaki and Noguchi (ICRA 1990), their simulation's values
/// (K_x = 10 1/s, K_y = 6.4e-3 1/cm², K_θ = 0.16 1/cm, critically damped: K_y = K_θ²/4) in SI.
struct KanayamaParams {
  double kx = 10.0;      ///< K_x > 0 [1/s]
  double ky = 64.0;      ///< K_y > 0 [1/m²]
  double ktheta = 16.0;  ///< K_θ > 0 [1/m]
};

/// Kanayama et al. 1990: u2 = v_c cos e_θ + K_x e_x, u1 = ω_c + v_c (K_y e_y + K_θ sin e_θ).
/// Their Lyapunov proof needs v_c > 0: driven backward the K_θ term destabilises the heading, so
/// the law as published does not track the backward circle.
class KanayamaController {
 public:
  /// @throws std::invalid_argument if a gain is not finite and > 0.
  explicit KanayamaController(const KanayamaParams& params = {});
  TrackerOutput compute(const ReferenceSample& ref, const Eigen::Vector3d& q,
                        const SkidSlip& slip = {}) noexcept;
  void reset() noexcept {}
  const KanayamaParams& params() const { return params_; }

 private:
  KanayamaParams params_;
};

// ---------------------------------------------------------------------------------- LTV LQR

/// Below this |v_c| the LTV model uses v = 1e-4 m/s: the DARE has no stabilising solution at
/// v = 0 (e_y uncontrollable); WPILib's LTVUnicycleController does the same [m/s].
inline constexpr double kLtvMinSpeed = 1e-4;

/// LTV unicycle LQR weights by Bryson's rule (WPILib LTVUnicycleController defaults) and the
/// discretisation period.
struct LtvUnicycleParams {
  double q_x = 0.0625;      ///< tolerated e_x > 0 (Q = diag(1/q²)) [m]
  double q_y = 0.125;       ///< tolerated e_y > 0 [m]
  double q_theta = 2.0;     ///< tolerated e_θ > 0 [rad]
  double r_v = 1.0;         ///< tolerated u2 correction > 0 (R = diag(1/r²)) [m/s]
  double r_omega = 2.0;     ///< tolerated u1 correction > 0 [rad/s]
  double period = 1.0 / 64.0;  ///< discretisation period T > 0: the camera's frame period [s]
};

/// LQR on the unicycle error dynamics linearised about the reference (WPILib LTVUnicycleController):
/// x = [e_x, e_y, e_θ], δu = [δu2, δu1], A = [[0,0,0],[0,0,v],[0,0,0]], B = [[1,0],[0,0],[0,1]],
/// v = v_c (|v_c| < kLtvMinSpeed → kLtvMinSpeed); zero-order-hold discretisation at T (A² = 0:
/// A_d = I + A T, B_d = (I T + A T²/2) B); P the stabilising solution of the DARE
/// P = A_dᵀ P A_d − A_dᵀ P B_d (B_dᵀ P B_d + R)⁻¹ B_dᵀ P A_d + Q (structure-preserving doubling,
/// quadratic convergence, fixed-size 3×3 algebra); K = (B_dᵀ P B_d + R)⁻¹ B_dᵀ P A_d;
/// [u2, u1] = [v_c, ω_c] + K x. K is cached for the last speed (constant on a circle).
class LtvUnicycleController {
 public:
  /// @throws std::invalid_argument if a tolerance or the period is not finite and > 0.
  explicit LtvUnicycleController(const LtvUnicycleParams& params = {});
  TrackerOutput compute(const ReferenceSample& ref, const Eigen::Vector3d& q,
                        const SkidSlip& slip = {}) noexcept;
  /// The LQR gain K (2×3, rows δu2, δu1) for the linearisation speed v [m/s].
  Eigen::Matrix<double, 2, 3> gain(double v) const noexcept;
  void reset() noexcept { has_cache_ = false; }
  const LtvUnicycleParams& params() const { return params_; }

 private:
  LtvUnicycleParams params_;
  Eigen::Matrix3d Q_;
  Eigen::Matrix2d R_;
  bool has_cache_ = false;
  double cached_v_ = 0.0;  // [m/s]
  Eigen::Matrix<double, 2, 3> cached_K_ = Eigen::Matrix<double, 2, 3>::Zero();
};

// ---------------------------------------------------------------------------------- DFL

/// Gains of the dynamic feedback linearisation (per output axis, poles of s² + kd s + kp).
struct DflParams {
  double kp = 2.0;          ///< proportional gain kp > 0 on the position error [1/s²]
  double kd = 3.0;          ///< derivative gain kd > 0 on the velocity error [1/s]
  /// |ξ| below this is replaced by ±min_speed in the division by ξ (the singularity ξ = 0) [m/s]
  double min_speed = 0.05;
  double period = 1.0 / 64.0;  ///< integration period T > 0 of ξ: the camera's frame period [s]
};

/// Dynamic feedback linearisation (Oriolo, De Luca, Vendittelli, IEEE TCST 2002): an integrator
/// on the speed, u2 = ξ, makes the output y = (x, y) flat with ÿ = ξ̇ g(θ) + ξ θ̇ g⊥(θ) + v̇_s.
/// The law asks ÿ = r with r = ẇ + kp (p_t − p) + kd (w − ξ g(θ)), w = q̇_t* − v̂_s*,
/// ẇ = q̈_t* − v̇̂_s*(ξ) (so ẏ − v̂_s = ξ g is matched to w: skid feed-forward on velocity and
/// acceleration), and solves ξ̇ = r·g(θ), θ̇ = r·g⊥(θ)/ξ, u1 = θ̇ − ω̂_s, u2 = ξ; then ξ += T ξ̇.
/// Singularity: |ξ| ≤ min_speed divides by ±min_speed instead (sign of ξ, else of u2t) and
/// flags singular. The first call (and after reset) sets ξ = w·g(θ), the feed-forward speed on the
/// robot's heading (±min_speed if smaller). Tracks forward and backward (ξ keeps its sign).
class DflController {
 public:
  /// @throws std::invalid_argument if a gain, min_speed or the period is not finite and > 0.
  explicit DflController(const DflParams& params = {});
  TrackerOutput compute(const ReferenceSample& ref, const Eigen::Vector3d& q,
                        const SkidSlip& slip = {}) noexcept;
  void reset() noexcept { has_xi_ = false; xi_ = 0.0; }
  /// The integrator state ξ after the last call [m/s].
  double xi() const { return xi_; }
  const DflParams& params() const { return params_; }

 private:
  DflParams params_;
  bool has_xi_ = false;
  double xi_ = 0.0;  // [m/s]
};

}  // namespace vfo
