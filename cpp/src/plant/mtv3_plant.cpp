#include "vfo/plant/mtv3_plant.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "../util/target_clones.hpp"
#include "vfo/math/angles.hpp"
#include "vfo/math/series.hpp"
#include "vfo/util/validate.hpp"

namespace vfo {
namespace {

// Below this speed the direction of q̇* (and so δ_s) is not meaningful.
constexpr double kStillSpeed = 1e-3;  // [m/s]

// Bound on (eigenvalue estimate) × h. The estimate of set_ground() is 2–4× the true fastest
// |λ| (checked with a numerical Jacobian on all presets: |λ| ≈ 800 1/s on A–C), so A–C run at the
// 1 kHz base step with true |λ| h ≈ 0.8, where RK4 (stable to 2.78) still damps these contact
// modes to within 0.5 % (R(−0.8) = 0.452 against e^−0.8 = 0.449). Halving or thirding the step
// changes the closed-loop figures of the calibration test in the fourth digit only.
constexpr double kStepTimesRate = 4.5;

}  // namespace

Mtv3Plant::Mtv3Plant(const Mtv3Params& params, const GroundParams& ground) : params_(params) {
  validate(params_);
  const double weight = params_.mass * params_.gravity;
  const double support_load = weight * params_.com_offset / params_.support_x;
  normal_ = {(weight - support_load) / 2.0, (weight - support_load) / 2.0, support_load};
  set_ground(ground);
  reset(Eigen::Vector3d::Zero());
}

Mtv3Plant::Coefficients Mtv3Plant::coefficients(const Mtv3Params& p, const GroundParams& g) {
  const double half_b = p.track_width / 2.0;
  return {{-p.com_offset, -p.com_offset, p.support_x - p.com_offset},
          {half_b, -half_b, 0.0},
          {1.0 / g.creep_longitudinal, 1.0 / g.creep_longitudinal, 1.0 / g.support_creep},
          {1.0 / g.creep_lateral, 1.0 / g.creep_lateral, 1.0 / g.support_creep},
          1.0 / p.mass,
          1.0 / p.yaw_inertia,
          1.0 / p.wheel_inertia,
          1.0 / p.motor_time_constant,
          1.0 / p.free_speed};
}

void Mtv3Plant::set_ground(const GroundParams& ground) {
  validate(ground);
  field_ = FrictionField(ground.mu_variation, ground.patch_size, ground.field_seed,
                         ground.field_grid ? FrictionField::GridSharing::kShared : FrictionField::GridSharing::kNone);
  ground_ = ground;
  coef_ = coefficients(params_, ground);
  // Upper bound on the fastest eigenvalue: the trace of (contact stiffness × mobility of each
  // contact direction) plus the drive-loop rates, with the creep slope μN/v_creep at zero slip.
  const Mtv3Params& p = params_;
  const double d = p.com_offset;
  const double half_b = p.track_width / 2.0;
  const double lever_s = p.support_x - d;
  // On a non-uniform ground the stiffness scales with the local μ; 1 + 3a covers the field's
  // 3σ highs (rarer, higher peaks stay within the 2–4× margin of the estimate).
  const double grip = 1.0 + 3.0 * ground_.mu_variation;
  const double k_long = grip * ground_.mu * normal_[0] / ground_.creep_longitudinal;
  const double k_lat = grip * ground_.mu * normal_[0] / ground_.creep_lateral;
  const double k_support = grip * ground_.support_mu * normal_[2] / ground_.support_creep;
  const double mob_long = 1.0 / p.mass + (half_b * half_b + d * d) / p.yaw_inertia +
                          p.wheel_radius * p.wheel_radius / p.wheel_inertia;
  const double mob_lat = 1.0 / p.mass + d * d / p.yaw_inertia;
  const double mob_support = 2.0 / p.mass + lever_s * lever_s / p.yaw_inertia;
  const double rate = 2.0 * (k_long * mob_long + k_lat * mob_lat) + k_support * mob_support +
                      1.0 / p.motor_time_constant + p.pi_kp / p.wheel_inertia + p.pi_antiwindup;
  const double substeps = std::max(1.0, std::ceil(p.dt * rate / kStepTimesRate));
  step_ = p.dt / substeps;
}

void Mtv3Plant::reset(const Eigen::Vector3d& q0, double forward_speed, double yaw_rate) {
  const double th = q0[0];
  const double c = std::cos(th);
  const double s = std::sin(th);
  const double d = params_.com_offset;
  const double r = params_.wheel_radius;
  const double half_b = params_.track_width / 2.0;
  state_.setZero();
  state_[kTheta] = th;
  state_[kComX] = q0[1] + d * c;
  state_[kComY] = q0[2] + d * s;
  // CoM velocity = axle velocity + ω × (R d e_x).
  state_[kVelX] = forward_speed * c - yaw_rate * d * s;
  state_[kVelY] = forward_speed * s + yaw_rate * d * c;
  state_[kYawRate] = yaw_rate;
  command_ = {(forward_speed - yaw_rate * half_b) / r, (forward_speed + yaw_rate * half_b) / r};
  state_.segment<2>(kWheelL) = command_;
  // Steady torque of pure rolling: the gearbox loss (support drag is left to the PI loop).
  state_.segment<2>(kTorqueL) = params_.wheel_damping * command_;
  state_.segment<2>(kIntegralL) = state_.segment<2>(kTorqueL);
  time_ = 0.0;
}

bool Mtv3Plant::set_wheel_command(double omega_left, double omega_right) noexcept {
  if (!std::isfinite(omega_left) || !std::isfinite(omega_right)) {
    ++rejected_commands_;
    return false;
  }
  command_ = {omega_left, omega_right};
  return true;
}

VFO_INLINE_INTO_CLONES Mtv3Plant::State Mtv3Plant::derivative(const State& x, double c, double s) const {
  const Mtv3Params& p = params_;
  const Coefficients& k = coef_;
  const double w = x[kYawRate];
  const double r = p.wheel_radius;
  const double vel_x = c * x[kVelX] + s * x[kVelY];  // CoM velocity, body frame
  const double vel_y = -s * x[kVelX] + c * x[kVelY];

  // Creep law of ground.hpp at the left wheel, right wheel and support contacts:
  // F = −μN tanh(|s̃|) s̃/|s̃|, s̃ = (s_x/c_x, s_y/c_y), s the contact's slip velocity (body frame,
  // the wheel rims' speed taken off), all three side by side; the gain tanh(|s̃|)/|s̃| from |s̃|²
  // (tanh_ratio_of_square: a gripping contact needs no square root or exp).
  const double rim[3] = {r * x[kWheelL], r * x[kWheelR], 0.0};
  double sx[3], sy[3], gain[3];
  for (int i = 0; i < 3; ++i) {
    sx[i] = (vel_x - w * k.arm_y[i] - rim[i]) * k.inv_creep_x[i];
    sy[i] = (vel_y + w * k.arm_x[i]) * k.inv_creep_y[i];
  }
  for (int i = 0; i < 3; ++i) gain[i] = -max_force_[i] * tanh_ratio_of_square(sx[i] * sx[i] + sy[i] * sy[i]);
  double fx[3], fy[3];
  for (int i = 0; i < 3; ++i) {
    fx[i] = gain[i] * sx[i];
    fy[i] = gain[i] * sy[i];
  }
  const double f_body_x = fx[0] + fx[1] + fx[2];
  const double f_body_y = fy[0] + fy[1] + fy[2];
  double moment = 0.0;  // about the CoM: arm × F
  for (int i = 0; i < 3; ++i) moment += k.arm_x[i] * fy[i] - k.arm_y[i] * fx[i];

  State dx;
  dx[kTheta] = w;
  dx[kComX] = x[kVelX];
  dx[kComY] = x[kVelY];
  dx[kVelX] = (c * f_body_x - s * f_body_y) * k.inv_mass;
  dx[kVelY] = (s * f_body_x + c * f_body_y) * k.inv_mass;
  dx[kYawRate] = moment * k.inv_yaw_inertia;

  for (int i = 0; i < 2; ++i) {
    const double speed = x[kWheelL + i];
    const double torque = x[kTorqueL + i];
    const double ground_torque = -r * fx[i];
    dx[kWheelL + i] = (torque + ground_torque - p.wheel_damping * speed) * k.inv_wheel_inertia;
    if (!drive_enabled_) {
      dx[kTorqueL + i] = -torque * k.inv_motor_time_constant;
      dx[kIntegralL + i] = 0.0;
      continue;
    }
    // DC-motor envelope at full voltage: back-EMF shrinks the driving torque linearly to zero
    // at free_speed; the current limit caps both directions at stall_torque.
    const double back_emf = speed * k.inv_free_speed;
    const double upper = std::clamp(p.stall_torque * (1.0 - back_emf), -p.stall_torque, p.stall_torque);
    const double lower = std::clamp(-p.stall_torque * (1.0 + back_emf), -p.stall_torque, p.stall_torque);
    const double error = command_[i] - speed;
    const double demand = p.pi_kp * error + x[kIntegralL + i];
    const double applied = std::clamp(demand, lower, upper);
    dx[kTorqueL + i] = (applied - torque) * k.inv_motor_time_constant;
    dx[kIntegralL + i] = p.pi_ki * error + p.pi_antiwindup * (applied - demand);
  }
  return dx;
}

void Mtv3Plant::update_contact_friction(double c, double s) {
  if (field_.uniform()) {
    contact_factor_.setOnes();
  } else {
    sample_contact_friction(c, s);
  }
  // (factor × μ) × N, the order the creep law had it in.
  max_force_[0] = contact_factor_[0] * ground_.mu * normal_[0];
  max_force_[1] = contact_factor_[1] * ground_.mu * normal_[1];
  max_force_[2] = contact_factor_[2] * ground_.support_mu * normal_[2];
}

void Mtv3Plant::sample_contact_friction(double c, double s) {
  const Coefficients& k = coef_;
  double x[3], y[3], factor[3];
  for (int i = 0; i < 3; ++i) {
    x[i] = state_[kComX] + c * k.arm_x[i] - s * k.arm_y[i];
    y[i] = state_[kComY] + s * k.arm_x[i] + c * k.arm_y[i];
  }
  field_.sampled_factors(x, y, factor);
  contact_factor_ << factor[0], factor[1], factor[2];
}

VFO_AVX_CLONES
void Mtv3Plant::rk4_step(double h) {
  // One sincos per step: the later stages' headings are the first's rotated by their small
  // angle steps (rotate_by_small_angle).
  const double theta = state_[kTheta];
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  update_contact_friction(c, s);
  double c2, s2, c3, s3, c4, s4;
  const State k1 = derivative(state_, c, s);
  rotate_by_small_angle(c, s, theta, 0.5 * h * k1[kTheta], c2, s2);
  const State k2 = derivative(state_ + 0.5 * h * k1, c2, s2);
  rotate_by_small_angle(c, s, theta, 0.5 * h * k2[kTheta], c3, s3);
  const State k3 = derivative(state_ + 0.5 * h * k2, c3, s3);
  rotate_by_small_angle(c, s, theta, h * k3[kTheta], c4, s4);
  const State k4 = derivative(state_ + h * k3, c4, s4);
  state_ += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}
void Mtv3Plant::advance(double duration) {
  if (!(duration > 0.0) || !std::isfinite(duration)) return;
  // The small tolerance absorbs rounding of durations that are whole multiples of the step.
  const long full_steps = static_cast<long>(std::floor(duration / step_ + 1e-6));
  for (long k = 0; k < full_steps; ++k) rk4_step(step_);
  const double remainder = duration - static_cast<double>(full_steps) * step_;
  if (remainder > 1e-9 * step_) rk4_step(remainder);
  time_ += duration;
}

Eigen::Vector3d Mtv3Plant::pose() const {
  const double th = state_[kTheta];
  const double d = params_.com_offset;
  return {th, state_[kComX] - d * std::cos(th), state_[kComY] - d * std::sin(th)};
}

Eigen::Vector3d Mtv3Plant::pose_rate() const {
  const double th = state_[kTheta];
  const double w = state_[kYawRate];
  const double d = params_.com_offset;
  // Axle velocity = CoM velocity − ω × (R d e_x).
  return {w, state_[kVelX] + w * d * std::sin(th), state_[kVelY] - w * d * std::cos(th)};
}

TrueSkidSlip Mtv3Plant::skid_slip() const {
  const Eigen::Vector3d qd = pose_rate();
  const double th = state_[kTheta];
  const double c = std::cos(th);
  const double s = std::sin(th);
  const double r = params_.wheel_radius;
  const double b = params_.track_width;
  const Eigen::Vector2d wheels = wheel_speeds();
  const auto to_local = [c, s](const Eigen::Vector2d& v) { return Eigen::Vector2d(c * v.x() + s * v.y(), -s * v.x() + c * v.y()); };

  TrueSkidSlip out;
  const double u1 = r * (command_[1] - command_[0]) / b;
  const double u2 = r * (command_[1] + command_[0]) / 2.0;
  out.omega_s = qd[0] - u1;
  out.v_s = qd.tail<2>() - u2 * Eigen::Vector2d(c, s);
  out.v_s_local = to_local(out.v_s);
  const double u1w = r * (wheels[1] - wheels[0]) / b;
  const double u2w = r * (wheels[1] + wheels[0]) / 2.0;
  out.omega_s_wheels = qd[0] - u1w;
  out.v_s_wheels = qd.tail<2>() - u2w * Eigen::Vector2d(c, s);
  out.v_s_local_wheels = to_local(out.v_s_wheels);
  out.delta_s = qd.tail<2>().norm() < kStillSpeed ? 0.0 : wrap_angle(std::atan2(qd[2], qd[1]) - th);
  return out;
}

}  // namespace vfo
