#pragma once
/// @file
/// VFO tracking controller with nonlinear feed-forward skid-slip compensation, eqs. (10)–(20).
///
/// Order of computation (no algebraic loop): H* (22), u2 (20), ė* = q̇_t* − (g2* u2 + v_s*),
/// Ḣ* = kp ė* + q̈_t* − v̇_s*(u2), θ_a (13), θ̇_a (17), u1 (19).
/// Symbols follow the paper: e* position error (3), H* = kp e* + q̇_t* − v_s* (22),
/// θ_a = Atan2c(σH3, σH2) with σ = sgn(u2t) (13), e_a = θ_a − θ (14), θ̇_a (17),
/// u1 = k1 e_a + θ̇_a − ω_s (19), u2 = H2 cos θ + H3 sin θ (20).

#include <cmath>

#include <Eigen/Core>

#include "vfo/control/skid_slip.hpp"
#include "vfo/math/angles.hpp"
#include "vfo/trajectory/reference_sample.hpp"

namespace vfo {

/// Gains of the VFO law; defaults are the paper's (section 4.3).
struct VfoParams {
  double k1 = 2.0;       ///< orienting gain k1 > 0 [1/s]
  double kp = 1.0;       ///< position gain kp > 0 [1/s]
  /// Radius ε > 0 of the vicinity of H* = 0 in which θ_a is held and θ̇_a = 0 (section 3) [m/s].
  /// The paper requires ε < inf ‖q̇_t* − v_s*‖; 1 mm/s is far below the 0.93 m/s of its circle.
  double epsilon = 1e-3;
};

/// Everything the controller computed at one step, so every signal of the paper's figures can be
/// plotted.
struct VfoOutput {
  double u1 = 0.0;        ///< orienting control (19) [rad/s]
  double u2 = 0.0;        ///< pushing control (20) [m/s]
  double theta_a = 0.0;   ///< auxiliary orientation (13), continuous [rad]
  double dtheta_a = 0.0;  ///< θ̇_a (17) [rad/s]
  double e_a = 0.0;       ///< auxiliary error (14) [rad]
  Eigen::Vector2d H = Eigen::Vector2d::Zero();   ///< H* (22) [m/s]
  Eigen::Vector2d dH = Eigen::Vector2d::Zero();  ///< Ḣ* [m/s²]
  /// Posture error e (3): [e_θ wrapped to (−π, π], e_x, e_y] [rad, m, m].
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  bool in_vicinity = false;  ///< ‖H*‖ ≤ ε: θ_a held, θ̇_a = 0
};

/// The VFO law. It keeps two pieces of state: the previous θ_a (for the continuous Atan2c and
/// the ε-vicinity hold) and an unwrapper that makes the measured θ continuous.
class VfoController {
 public:
  /// @throws std::invalid_argument if k1, kp or epsilon is not finite and positive.
  explicit VfoController(const VfoParams& params = {});

  /// One evaluation of (19)–(20) at the reference `ref`, the pose q = [θ, x, y] (θ wrapped or
  /// continuous) and the skid-slip `slip` (zero gives the nominal VFO law). Finite inputs give
  /// finite outputs. Allocation-free.
  VfoOutput compute(const ReferenceSample& ref, const Eigen::Vector3d& q,
                    const SkidSlip& slip = {}) noexcept;

  /// Forgets θ_a and the θ history: the next call picks θ_a on the branch nearest the robot's θ.
  void reset() noexcept;

  const VfoParams& params() const { return params_; }

 private:
  VfoParams params_;
  AngleUnwrapper theta_unwrapper_;
  bool has_theta_a_ = false;
  double theta_a_ = 0.0;  // [rad]
};

// Inline: a few dozen flops around three libm calls, so a call and the 120-byte result written
// through memory cost a fifth of it (bench_floors.cpp compares it with a plain-doubles floor).
inline VfoOutput VfoController::compute(const ReferenceSample& ref, const Eigen::Vector3d& q,
                                        const SkidSlip& slip) noexcept {
  VfoOutput out;
  const double theta = theta_unwrapper_.unwrap(q[0]);
  const Eigen::Vector2d g2(std::cos(theta), std::sin(theta));
  const Eigen::Vector2d e_pos = ref.position() - q.tail<2>();

  // (22) and (20): u2 needs only H*, so it is computed before Ḣ* (no algebraic loop).
  out.H = params_.kp * e_pos + ref.velocity() - slip.v_s;
  out.u2 = out.H.dot(g2);
  const Eigen::Vector2d de_pos = ref.velocity() - (g2 * out.u2 + slip.v_s);
  out.dH = params_.kp * de_pos + ref.acceleration() - slip.acceleration(out.u2);

  const double sigma = ref.u2 < 0.0 ? -1.0 : 1.0;  // sgn(u2t), footnote 4
  const double h_norm_sq = out.H.squaredNorm();
  out.in_vicinity = !(std::sqrt(h_norm_sq) > params_.epsilon);
  if (!out.in_vicinity) {
    // The first θ_a is taken on the branch nearest θ, so that |e_a(0)| ≤ π.
    const double previous = has_theta_a_ ? theta_a_ : theta;
    theta_a_ = atan2c(sigma * out.H[1], sigma * out.H[0], previous);
    out.dtheta_a = (out.dH[1] * out.H[0] - out.H[1] * out.dH[0]) / h_norm_sq;  // (17)
  } else {
    if (!has_theta_a_) theta_a_ = theta;  // nothing to hold yet: keep the current heading
    out.dtheta_a = 0.0;
  }
  has_theta_a_ = true;
  out.theta_a = theta_a_;
  out.e_a = theta_a_ - theta;                                         // (14)
  out.u1 = params_.k1 * out.e_a + out.dtheta_a - slip.omega_s;        // (19)
  out.e << wrap_angle(ref.theta - theta), e_pos;                      // (3)
  return out;
}

}  // namespace vfo
