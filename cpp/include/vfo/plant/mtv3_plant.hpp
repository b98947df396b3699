#pragma once
/// @file
/// Dynamic simulation of the MTv3 differentially driven robot (Michałek et al. 2009, Sec. 4.1):
/// planar rigid body, two driven wheels with on-board wheel-speed PI loops on geared DC motors,
/// creep-law wheel–ground friction (see ground.hpp) and a passive sliding support. It is the
/// "true" robot that produces the skid-slip velocity v_s of the paper's model (2).
///
/// Frames: body frame at the wheel-axle midpoint P, x forward, y to the left. The pose
/// q = [θ, x, y] is that of P (the point of the kinematic model (1)); θ is continuous.

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "vfo/plant/friction_field.hpp"
#include "vfo/plant/ground.hpp"
#include "vfo/plant/mtv3_params.hpp"

namespace vfo {

/// True skid-slip velocity of the paper's model (2), v_s = q̇ − G(q)u, G(q)u = [u1, u2 cosθ, u2 sinθ].
/// (Named apart from vfo::SkidSlip of control/skid_slip.hpp, the controller's input.)
struct TrueSkidSlip {
  double omega_s = 0.0;                                  // [rad/s] yaw-rate disturbance ω_s, u from the wheel command
  Eigen::Vector2d v_s = Eigen::Vector2d::Zero();         // [m/s] driving component v_s* (global frame), u from the command
  Eigen::Vector2d v_s_local = Eigen::Vector2d::Zero();   // [m/s] R(θ)ᵀ v_s*: [longitudinal, lateral] (paper Figs. 6, 11, 16)
  double delta_s = 0.0;                                  // [rad] skid-slip angle of A1: wrap(atan2(ẏ,ẋ) − θ); 0 when ‖q̇*‖ ≈ 0
  double omega_s_wheels = 0.0;                           // [rad/s] as omega_s, u from the measured wheel speeds
  Eigen::Vector2d v_s_wheels = Eigen::Vector2d::Zero();  // [m/s] as v_s, u from the measured wheel speeds
  Eigen::Vector2d v_s_local_wheels = Eigen::Vector2d::Zero();  // [m/s] as v_s_local, u from the measured wheel speeds
};

/// The simulated robot. Per-step calls (set_wheel_command, advance and the getters) neither
/// allocate nor throw.
class Mtv3Plant {
 public:
  /// Number of continuous states: θ, CoM position (2), CoM velocity (2, global), yaw rate,
  /// wheel speeds (2), motor torques (2), PI integrators (2).
  static constexpr int kStateSize = 12;
  using State = Eigen::Matrix<double, kStateSize, 1>;

  /// Builds the plant at rest at the origin.
  /// @throws std::invalid_argument naming the first invalid field of `params` or `ground`.
  explicit Mtv3Plant(const Mtv3Params& params = {}, const GroundParams& ground = ground_preset("A"));

  /// Restarts at pose q0 = [θ, x, y] of the axle midpoint, time 0, rolling without slip at
  /// `forward_speed` [m/s] and `yaw_rate` [rad/s]; the wheel command is set to the matching
  /// wheel speeds and each PI integrator to the torque that cancels the gearbox loss.
  void reset(const Eigen::Vector3d& q0, double forward_speed = 0.0, double yaw_rate = 0.0);

  /// Sets the PI set-points [rad/s], held until the next call (zero-order hold). A non-finite
  /// set-point is refused: the previous command stays, the call is counted in
  /// rejected_commands() and returns false (a NaN would otherwise poison the state for good).
  bool set_wheel_command(double omega_left, double omega_right) noexcept;
  /// Non-finite set-points refused since construction.
  std::int64_t rejected_commands() const noexcept { return rejected_commands_; }

  /// Disables (false) or enables the motors; disabled motors give zero torque (coasting) and
  /// the PI integrators are frozen.
  void set_drive_enabled(bool enabled) { drive_enabled_ = enabled; }

  /// Integrates over `duration` [s] with RK4 steps of integration_step(); a remainder shorter
  /// than a step is covered by one shorter step, so time() advances by exactly `duration`.
  /// A non-positive or non-finite duration does nothing.
  void advance(double duration);

  /// Changes the ground (e.g. between experiments) and re-derives the integration step.
  /// @throws std::invalid_argument naming the first invalid field.
  void set_ground(const GroundParams& ground);

  double time() const { return time_; }  // [s]
  /// Pose q = [θ, x, y] of the axle midpoint; θ continuous [rad], x, y [m].
  Eigen::Vector3d pose() const;
  /// q̇ = [θ̇, ẋ, ẏ] of the axle midpoint in the global frame [rad/s, m/s, m/s].
  Eigen::Vector3d pose_rate() const;
  /// Measured (encoder) wheel speeds [ω_L, ω_R] [rad/s].
  Eigen::Vector2d wheel_speeds() const { return state_.segment<2>(kWheelL); }
  /// Current PI set-points [ω_L, ω_R] [rad/s].
  Eigen::Vector2d wheel_command() const { return command_; }
  /// Motor torques at the wheels [τ_L, τ_R] [N m].
  Eigen::Vector2d motor_torques() const { return state_.segment<2>(kTorqueL); }
  /// True skid-slip of model (2) relative to the wheel command (and to the measured wheels).
  TrueSkidSlip skid_slip() const;
  /// Static normal loads [left wheel, right wheel, support] [N].
  Eigen::Vector3d normal_loads() const { return normal_; }
  /// RK4 step actually used [s]: Mtv3Params.dt divided into equal sub-steps so that the fastest
  /// contact mode of the ground has |λ| h ≲ 1 (RK4 is stable to 2.78).
  double integration_step() const { return step_; }
  const Mtv3Params& params() const { return params_; }
  const GroundParams& ground() const { return ground_; }
  /// The ground's friction field (uniform unless ground().mu_variation > 0).
  const FrictionField& friction_field() const { return field_; }
  const State& state() const { return state_; }

 private:
  enum Index { kTheta = 0, kComX, kComY, kVelX, kVelY, kYawRate, kWheelL, kWheelR,
               kTorqueL, kTorqueR, kIntegralL, kIntegralR };

  // Constants of derivative(), derived once from params_ and ground_ (set_ground): the contact
  // arms and the reciprocals its divisions would otherwise repeat in every stage.
  struct Coefficients {
    double arm_x[3] = {0.0, 0.0, 0.0};  // [m] contact arms from the CoM, body frame: left, right, support
    double arm_y[3] = {0.0, 0.0, 0.0};  // [m]
    double inv_creep_x[3] = {0.0, 0.0, 0.0};  // [s/m] 1/creep velocity, longitudinal
    double inv_creep_y[3] = {0.0, 0.0, 0.0};  // [s/m] 1/creep velocity, lateral
    double inv_mass = 0.0;                 // [1/kg]
    double inv_yaw_inertia = 0.0;          // [1/(kg m²)]
    double inv_wheel_inertia = 0.0;        // [1/(kg m²)]
    double inv_motor_time_constant = 0.0;  // [1/s]
    double inv_free_speed = 0.0;           // [s/rad]
  };
  static Coefficients coefficients(const Mtv3Params& p, const GroundParams& g);

  // ẋ at x, given c = cos x[kTheta] and s = sin x[kTheta] (rk4_step derives them for all stages
  // from one sincos).
  State derivative(const State& x, double c, double s) const;
  // Samples the friction field at the three contacts of state_ (heading cos c, sin s) into
  // contact_factor_ and the contacts' μN into max_force_. Done once per RK4 step (≤ 1 ms, ≤ 1 mm
  // of travel against patch wavelengths of several cm): μ is held over the step, which costs a
  // quarter of sampling it at every stage.
  void update_contact_friction(double c, double s);
  void sample_contact_friction(double c, double s);  // contact_factor_ from the field
  void rk4_step(double h);

  Mtv3Params params_;
  GroundParams ground_;
  FrictionField field_;
  Coefficients coef_;
  Eigen::Vector3d contact_factor_ = Eigen::Vector3d::Ones();  // [-] local μ/μ0: left, right, support
  double max_force_[3] = {0.0, 0.0, 0.0};  // [N] μ N of each contact over the current RK4 step
  Eigen::Vector3d normal_ = Eigen::Vector3d::Zero();  // [N] left, right, support
  double step_ = 1e-3;                                // [s]
  State state_ = State::Zero();
  Eigen::Vector2d command_ = Eigen::Vector2d::Zero();  // [rad/s]
  std::int64_t rejected_commands_ = 0;
  bool drive_enabled_ = true;
  double time_ = 0.0;  // [s]
};

}  // namespace vfo
