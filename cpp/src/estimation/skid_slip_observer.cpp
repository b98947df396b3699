#include "vfo/estimation/skid_slip_observer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "vfo/util/validate.hpp"

namespace vfo {
namespace {

// Prior spread of the skid model before any frame: the skid magnitudes of a small robot on a
// slippery floor (paper, Sec. 4.3: lateral ≈ 0.1–0.2 m/s) and creep slopes of that order per
// m/s² of demand. Only the first seconds depend on them.
constexpr double kPriorSkid = 0.2;          // [m/s]
constexpr double kPriorYawSkid = 0.5;       // [rad/s]
constexpr double kPriorCoefficient = 0.05;  // [(m/s)/(m/s²)]
constexpr double kPriorYawCoefficient = 0.2;  // [(rad/s)/(m/s²)]

// R(angle) v for c = cos(angle), s = sin(angle) (one sincos serves every rotation by an angle).
Eigen::Vector2d rotate(double c, double s, const Eigen::Vector2d& v) {
  return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
}

// R(−angle) v = R(angle)ᵀ v: the same values as rotate(cos(−angle), sin(−angle), v), since
// cos(−a) = cos a and sin(−a) = −sin a exactly and x − (−y) = x + y.
Eigen::Vector2d rotate_back(double c, double s, const Eigen::Vector2d& v) {
  return {c * v[0] + s * v[1], -s * v[0] + c * v[1]};
}

// K = P Hᵀ S⁻¹, i.e. Kᵀ = S⁻¹ (P Hᵀ)ᵀ for the 2 × 2 innovation covariance S, solved as
// Eigen's LDLT solves it (S.ldlt().solve(PHt.transpose())), bit for bit: diagonal pivoting,
// S = Pᵀ L D Lᵀ P from the lower triangle, then P, L⁻¹, D⁻¹ (a zero pivot gives 0), L⁻ᵀ, Pᵀ per
// column. Written out because the general solver's dynamic-size triangular solves cost more than
// the rest of the position correction.
Eigen::Matrix<double, 10, 2> gain_ldlt(const Eigen::Matrix2d& S, const Eigen::Matrix<double, 10, 2>& PHt) {
  const bool swap = std::abs(S(1, 1)) > std::abs(S(0, 0));  // the larger diagonal first
  const double d0 = swap ? S(1, 1) : S(0, 0);
  const double other = swap ? S(0, 0) : S(1, 1);
  const double l = std::abs(d0) > 0.0 ? S(1, 0) / d0 : S(1, 0);
  const double d1 = other - l * (d0 * l);
  constexpr double kTiny = std::numeric_limits<double>::min();
  Eigen::Matrix<double, 10, 2> K;
  for (int i = 0; i < 10; ++i) {
    double b0 = PHt(i, 0), b1 = PHt(i, 1);
    if (swap) std::swap(b0, b1);
    b1 = b1 - b0 * l;
    b0 = std::abs(d0) > kTiny ? b0 / d0 : 0.0;
    b1 = std::abs(d1) > kTiny ? b1 / d1 : 0.0;
    b0 = b0 - b1 * l;
    if (swap) std::swap(b0, b1);
    K(i, 0) = b0;
    K(i, 1) = b1;
  }
  return K;
}

// sin(x)/x, accurate near 0.
double sinc(double x) { return std::abs(x) < 1e-4 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

}  // namespace

void validate(const SkidSlipObserverParams& p) {
  require_non_negative("SkidSlipObserverParams.position_noise", p.position_noise);
  require_non_negative("SkidSlipObserverParams.heading_noise", p.heading_noise);
  require_positive("SkidSlipObserverParams.skid_rate", p.skid_rate);
  require_positive("SkidSlipObserverParams.yaw_skid_rate", p.yaw_skid_rate);
  require_non_negative("SkidSlipObserverParams.coefficient_rate", p.coefficient_rate);
  require_non_negative("SkidSlipObserverParams.drift_rate", p.drift_rate);
  require_in_range("SkidSlipObserverParams.max_skid_angle", p.max_skid_angle, 0.0, 1.5);
}

SkidSlipObserver::SkidSlipObserver(const SkidSlipObserverParams& params,
                                   const PoseFilterParams& noise)
    : params_(params),
      r_theta_(noise.theta.sigma_y * noise.theta.sigma_y),
      r_position_(noise.position.sigma_y * noise.position.sigma_y) {
  validate(params);
  tan_max_skid_angle_ = std::tan(params.max_skid_angle);
  require_positive("PoseFilterParams.theta.sigma_y", noise.theta.sigma_y);
  require_positive("PoseFilterParams.position.sigma_y", noise.position.sigma_y);
  reset();
}

Eigen::Vector3d SkidSlipObserver::regressor(const ReferenceSample& r) noexcept {
  const double speed = std::hypot(r.dx, r.dy);
  const double a_lon =
      speed > 1e-9 ? (r.u2 < 0.0 ? -1.0 : 1.0) * (r.dx * r.ddx + r.dy * r.ddy) / speed : 0.0;
  return {1.0, r.u1 * r.u2, a_lon};
}

void SkidSlipObserver::reset() noexcept {
  initialised_ = false;
  t_ = heading_rate_ = speed_ = 0.0;
  weight_ = 1.0;
  phi_.setZero();
  phi_rate_.setZero();
  xh_.setZero();
  xp_.setZero();
  u_applied_.setZero();
  const double c = params_.feedforward ? 1.0 : 0.0;
  ph_.setZero();
  ph_.diagonal() << r_theta_, kPriorYawSkid * kPriorYawSkid,
      c * kPriorYawCoefficient * kPriorYawCoefficient, c * kPriorYawCoefficient * kPriorYawCoefficient;
  pp_.setZero();
  pp_.diagonal() << r_position_, r_position_, kPriorSkid * kPriorSkid,
      c * kPriorCoefficient * kPriorCoefficient, c * kPriorCoefficient * kPriorCoefficient,
      kPriorSkid * kPriorSkid, c * kPriorCoefficient * kPriorCoefficient,
      c * kPriorCoefficient * kPriorCoefficient, kPriorSkid * kPriorSkid, kPriorSkid * kPriorSkid;
  estimate_ = SkidSlipEstimate{};
}

void SkidSlipObserver::record_control(double t, double u1, double u2) noexcept {
  (void)t;
  u_applied_ << u1, u2;
}

Eigen::Vector3d SkidSlipObserver::pose() const { return {xh_[0], xp_[0], xp_[1]}; }

const SkidSlipEstimate& SkidSlipObserver::update(double t, bool measured,
                                                 const Eigen::Vector3d& pose,
                                                 const ReferenceSample& reference) noexcept {
  const Eigen::Vector3d phi = regressor(reference);
  if (!initialised_) {
    if (!measured || !std::isfinite(t)) return estimate_;
    initialised_ = true;
    speed_ = std::abs(reference.u2);
    t_ = t;
    phi_ = phi;
    xh_[0] = pose[0];
    xp_.head<2>() = pose.tail<2>();
    publish(phi);
    return estimate_;
  }
  if (!(t > t_)) return estimate_;
  const double T = t - t_;
  t_ = t;
  const Eigen::Vector3d phi_mean = 0.5 * (phi + phi_);
  phi_rate_ = (phi - phi_) / T;
  phi_ = phi;
  const double ff = params_.feedforward ? 1.0 : 0.0;
  const double yaw_coefficient_rate = params_.coefficient_rate * params_.yaw_skid_rate / params_.skid_rate;

  // Heading: θ⁺ = θ + T (u1 + φ̄ᵀ Θ_ω).
  const double theta_before = xh_[0];
  xh_[0] += T * (u_applied_[0] + phi_mean.dot(xh_.tail<3>()));
  predict_heading_covariance(T * phi_mean);
  // Unexplained motion per step: given, or one vision-noise variance per frame (automatic).
  const double q_heading = params_.heading_noise > 0.0 ? params_.heading_noise * params_.heading_noise
                                                       : r_theta_ / T;
  ph_.diagonal() += T * Vec4(q_heading,
                             params_.yaw_skid_rate * params_.yaw_skid_rate,
                             ff * yaw_coefficient_rate * yaw_coefficient_rate,
                             ff * yaw_coefficient_rate * yaw_coefficient_rate);

  // Position: p⁺ = p + T u2 sinc(Δθ/2) [cos θ̄, sin θ̄] + T R(θ̄) [φ̄ᵀΘ_x; φ̄ᵀΘ_y] + T g.
  const double dtheta = xh_[0] - theta_before;
  const double mid = theta_before + 0.5 * dtheta;
  const double c = std::cos(mid), s = std::sin(mid);
  const Eigen::Vector2d skid_local(phi_mean.dot(xp_.segment<3>(2)), phi_mean.dot(xp_.segment<3>(5)));
  xp_.head<2>() += T * u_applied_[1] * sinc(0.5 * dtheta) * Eigen::Vector2d(c, s) +
                   T * rotate(c, s, skid_local) + T * xp_.tail<2>();
  // Rows 0 and 1 of F (columns 2–9; columns 0, 1 are those of I).
  double f[2][8];
  for (int m = 0; m < 3; ++m) {
    f[0][m] = T * c * phi_mean[m];
    f[0][3 + m] = -T * s * phi_mean[m];
    f[1][m] = T * s * phi_mean[m];
    f[1][3 + m] = T * c * phi_mean[m];
  }
  f[0][6] = T;
  f[0][7] = 0.0;
  f[1][6] = 0.0;
  f[1][7] = T;
  predict_position_covariance(f);
  const double q_pos = params_.position_noise > 0.0 ? params_.position_noise * params_.position_noise
                                                   : r_position_ / T;
  const double q_skid = params_.skid_rate * params_.skid_rate;
  const double q_coef = ff * params_.coefficient_rate * params_.coefficient_rate;
  Vec10 q;
  const double q_drift = params_.drift_rate * params_.drift_rate;
  q << q_pos, q_pos, q_skid, q_coef, q_coef, q_skid, q_coef, q_coef, q_drift, q_drift;
  pp_.diagonal() += T * q;

  if (measured) {
    // Heading: scalar measurement of θ, Joseph form.
    {
      const double innovation = pose[0] - xh_[0];
      const double S = ph_(0, 0) + r_theta_;
      const Vec4 K = ph_.col(0) / S;
      xh_ += K * innovation;
      correct_heading_covariance(K);
    }
    // Position: measurement of (x, y), Joseph form, LDLT solve of the 2 × 2 innovation covariance.
    {
      const Eigen::Vector2d innovation = pose.tail<2>() - xp_.head<2>();
      const Eigen::Matrix2d S = pp_.topLeftCorner<2, 2>() + r_position_ * Eigen::Matrix2d::Identity();
      const Eigen::Matrix<double, 10, 2> K = gain_ldlt(S, pp_.leftCols<2>());
      xp_ += K * innovation;
      correct_position_covariance(K);
    }
  }
  heading_rate_ = u_applied_[0] + phi.dot(xh_.tail<3>());
  speed_ = std::abs(reference.u2);
  publish(phi);
  return estimate_;
}

// The covariance products below are F P Fᵀ and the Joseph form (I − K H) P (I − K H)ᵀ + K r Kᵀ
// written out for the sparsity of F and H: F and I − K H differ from I in two rows (columns) only.
// Each entry is the same sum, in the same order, as the dense Eigen product it replaces (the
// dropped terms are exact ×1 and +0), so the results are bit-identical; dense 10 × 10 products
// cost most of a loop step.

void SkidSlipObserver::predict_heading_covariance(const Eigen::Vector3d& f) noexcept {
  // F = I + e0 [0, fᵀ]: row 0 of F P, then column 0 of (F P) Fᵀ.
  Mat4& P = ph_;
  for (int j = 0; j < 4; ++j) P(0, j) = ((P(0, j) + f[0] * P(1, j)) + f[1] * P(2, j)) + f[2] * P(3, j);
  for (int i = 0; i < 4; ++i) P(i, 0) = ((P(i, 0) + P(i, 1) * f[0]) + P(i, 2) * f[1]) + P(i, 3) * f[2];
}

void SkidSlipObserver::correct_heading_covariance(const Vec4& K) noexcept {
  // I − K H = I − K e0ᵀ: column 0 is a = [1 − K0, −K1, −K2, −K3].
  Mat4& P = ph_;
  const double a[4] = {1.0 - K[0], -K[1], -K[2], -K[3]};
  Mat4 A;  // (I − K H) P
  for (int j = 0; j < 4; ++j) {
    A(0, j) = a[0] * P(0, j);
    for (int i = 1; i < 4; ++i) A(i, j) = a[i] * P(0, j) + P(i, j);
  }
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      const double ap = j == 0 ? A(i, 0) * a[0] : A(i, 0) * a[j] + A(i, j);
      P(i, j) = ap + (r_theta_ * K[i]) * K[j];
    }
  }
}

void SkidSlipObserver::predict_position_covariance(const double (&f)[2][8]) noexcept {
  // F = I except rows 0 and 1 (f: their columns 2–9): rows 0, 1 of F P, then columns 0, 1 of
  // (F P) Fᵀ. Column-wise Eigen expressions: each element is the same sum in the same order as
  // in the dense product, two elements per SIMD operation.
  Mat10& P = pp_;
  Eigen::Vector2d fk[8];  // column k of the two rows
  for (int k = 0; k < 8; ++k) fk[k] = Eigen::Vector2d(f[0][k], f[1][k]);
  for (int j = 0; j < 10; ++j) {
    Eigen::Vector2d acc = P.block<2, 1>(0, j);
    for (int k = 0; k < 8; ++k) acc += fk[k] * P(2 + k, j);
    P.block<2, 1>(0, j) = acc;
  }
  for (int j = 0; j < 2; ++j) {
    Vec10 acc = P.col(j);
    for (int k = 0; k < 8; ++k) acc += P.col(2 + k) * f[j][k];
    P.col(j) = acc;
  }
}

void SkidSlipObserver::correct_position_covariance(const Eigen::Matrix<double, 10, 2>& K) noexcept {
  // I − K H with H = [I2 0]: columns 0, 1 are a(·, c) = e_c − K(·, c), the rest those of I.
  // A = (I − K H) P has A(i, j) = a(i, 0) P(0, j) + a(i, 1) P(1, j) (+ P(i, j) for i ≥ 2), and
  // P⁺(i, j) = A(i, 0) a(j, 0) + A(i, 1) a(j, 1) (+ A(i, j) for j ≥ 2) + r K(i, ·) K(j, ·)ᵀ,
  // evaluated a column at a time.
  Mat10& P = pp_;
  const Vec10 a0 = Vec10::Unit(0) - K.col(0), a1 = Vec10::Unit(1) - K.col(1);
  Vec10 A0 = a0 * P(0, 0) + a1 * P(1, 0);  // columns 0 and 1 of A
  Vec10 A1 = a0 * P(0, 1) + a1 * P(1, 1);
  A0.tail<8>() += P.col(0).tail<8>();
  A1.tail<8>() += P.col(1).tail<8>();
  const double r = r_position_;
  for (int j = 0; j < 2; ++j) {
    P.col(j) = (A0 * a0[j] + A1 * a1[j]) + r * (K.col(0) * K(j, 0) + K.col(1) * K(j, 1));
  }
  for (int j = 2; j < 10; ++j) {
    Vec10 aj = a0 * P(0, j) + a1 * P(1, j);  // column j of A
    aj.tail<8>() += P.col(j).tail<8>();
    P.col(j) = ((A0 * a0[j] + A1 * a1[j]) + aj) + r * (K.col(0) * K(j, 0) + K.col(1) * K(j, 1));
  }
}

void SkidSlipObserver::publish(const Eigen::Vector3d& phi) noexcept {
  SkidSlipEstimate& e = estimate_;
  const double theta = xh_[0];
  // The translational skid in the world frame: the robot-frame model's part plus the drift g.
  const Eigen::Vector2d model_local(phi.dot(xp_.segment<3>(2)), phi.dot(xp_.segment<3>(5)));
  const double c = std::cos(theta), s = std::sin(theta);
  const Eigen::Vector2d model = rotate(c, s, model_local);
  const Eigen::Vector2d drift = xp_.tail<2>();
  const Eigen::Vector2d learned = model + drift;
  // Past a skid angle of max_skid_angle the contacts slide rather than creep: the kinematic
  // compensation would only demand grip the ground does not have. The fed-back estimate fades
  // out between one and two times that angle (the model keeps learning meanwhile).
  const double limit = tan_max_skid_angle_ * speed_;
  const double norm = learned.norm();
  const double weight = norm <= limit ? 1.0 : limit > 0.0 ? std::max(0.0, 2.0 - norm / limit) : 0.0;
  weight_ = weight;
  e.raw.omega_s = phi.dot(xh_.tail<3>());
  e.raw.v_s = learned;
  // v̇_s* = θ' J R(θ) Θφ + R(θ) Θ φ̇ (Θ, g constant over a step), J v = [−v_y, v_x].
  const Eigen::Vector2d model_rate_local(phi_rate_.dot(xp_.segment<3>(2)), phi_rate_.dot(xp_.segment<3>(5)));
  e.raw.dv_s = heading_rate_ * Eigen::Vector2d(-model[1], model[0]) + rotate(c, s, model_rate_local);
  e.raw.dv_s_du2.setZero();
  e.slip.omega_s = weight * e.raw.omega_s;
  e.slip.v_s = weight * e.raw.v_s;
  e.slip.dv_s = weight * e.raw.dv_s;
  e.slip.dv_s_du2.setZero();
  e.v_s_world_fixed = weight * drift;
  e.v_s_local_raw = rotate_back(c, s, learned);
  e.v_s_local = weight * e.v_s_local_raw;
  e.du2_filtered = 0.0;
}

}  // namespace vfo
