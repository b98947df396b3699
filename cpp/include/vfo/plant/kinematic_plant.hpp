#pragma once
/// @file
/// Kinematic plant of model (2): q̇ = G(q)u + v_s, the disturbed unicycle of section 2, used to
/// verify the control theory. v_s may be constant, a function of time, or of state and input.

#include <functional>

#include <Eigen/Core>

namespace vfo {

/// v_s(t, q, u) = [ω_s, v_sx, v_sy] in the global frame [rad/s, m/s, m/s].
using SkidSlipField =
    std::function<Eigen::Vector3d(double t, const Eigen::Vector3d& q, const Eigen::Vector2d& u)>;

struct KinematicPlantParams {
  double step = 1e-3;  ///< RK4 step h > 0 [s]
};

class KinematicPlant {
 public:
  /// @throws std::invalid_argument if the step is not positive.
  explicit KinematicPlant(const KinematicPlantParams& params = {},
                          Eigen::Vector3d constant_skid_slip = Eigen::Vector3d::Zero());
  /// @throws std::invalid_argument if the step is not positive or the field is empty.
  KinematicPlant(const KinematicPlantParams& params, SkidSlipField skid_slip);

  void reset(const Eigen::Vector3d& q0, double t0 = 0.0);
  /// Input u = [u1, u2] held (zero-order hold) until the next call.
  void set_input(double u1, double u2) { u_ << u1, u2; }
  /// Integrates over `duration` in RK4 steps of at most `step` (the last one shortened).
  void advance(double duration);

  double time() const { return t_; }
  const Eigen::Vector3d& pose() const { return q_; }
  const Eigen::Vector2d& input() const { return u_; }
  /// v_s at the current time, state and input.
  Eigen::Vector3d skid_slip() const { return skid_slip_(t_, q_, u_); }
  /// q̇ = G(q)u + v_s now.
  Eigen::Vector3d pose_rate() const { return derivative(t_, q_); }

 private:
  Eigen::Vector3d derivative(double t, const Eigen::Vector3d& q) const;

  KinematicPlantParams params_;
  SkidSlipField skid_slip_;
  double t_ = 0.0;
  Eigen::Vector3d q_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d u_ = Eigen::Vector2d::Zero();
};

}  // namespace vfo
