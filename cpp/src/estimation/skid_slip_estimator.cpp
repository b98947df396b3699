#include "vfo/estimation/skid_slip_estimator.hpp"

#include <cmath>

#include "vfo/util/validate.hpp"

namespace vfo {

SkidSlipEstimator::SkidSlipEstimator(const SkidSlipEstimatorParams& params) : params_(params) {
  require_in_range("SkidSlipEstimatorParams.delta_omega", params.delta_omega, 0.0, 1.0);
  require_in_range("SkidSlipEstimatorParams.delta_x", params.delta_x, 0.0, 1.0);
  require_in_range("SkidSlipEstimatorParams.delta_y", params.delta_y, 0.0, 1.0);
  require_positive("SkidSlipEstimatorParams.u2_rate_time_constant", params.u2_rate_time_constant);
}

void SkidSlipEstimator::reset() noexcept {
  has_control_ = false;
  t_prev_ = u1_prev_ = u2_prev_ = du2_filtered_ = 0.0;
}

void SkidSlipEstimator::record_control(double t, double u1, double u2) noexcept {
  if (has_control_ && t > t_prev_) {
    const double T = t - t_prev_;
    const double raw_rate = (u2 - u2_prev_) / T;
    // Discretised first-order low-pass T_f ẏ + y = x (backward Euler: stable for any T).
    du2_filtered_ += T / (params_.u2_rate_time_constant + T) * (raw_rate - du2_filtered_);
  }
  has_control_ = true;
  t_prev_ = t;
  u1_prev_ = u1;
  u2_prev_ = u2;
}

SkidSlipEstimate SkidSlipEstimator::estimate(const PoseFilter& filter) const noexcept {
  SkidSlipEstimate out;
  out.du2_filtered = du2_filtered_;
  if (!filter.initialised()) return out;
  const Eigen::Vector3d z_q = filter.pose();
  const Eigen::Vector3d z_v = filter.velocity();
  const Eigen::Vector3d z_a = filter.acceleration();
  const double T = params_.align_to_filter_time ? filter.last_interval() : 0.0;
  const double heading_v = z_q[0] + 0.5 * T * z_v[0];  // the instant ẑ_v refers to
  const double cv = std::cos(heading_v), sv = std::sin(heading_v);
  const double ca = std::cos(z_q[0]), sa = std::sin(z_q[0]);
  const double u1 = u1_prev_;
  const double u2 = u2_prev_;
  const double du2 = du2_filtered_;
  out.raw.omega_s = z_v[0] - u1;                                   // (29), δω = 1
  out.raw.v_s << z_v[1] - u2 * cv, z_v[2] - u2 * sv;                // (30)–(31), δ = 1
  out.raw.dv_s << z_a[1] - du2 * ca, z_a[2] - du2 * sa;             // (32)–(33), δ = 1, ...
  out.raw.dv_s_du2 << z_v[0] * sa, -z_v[0] * ca;                     // ... + u2 · this
  out.slip.omega_s = params_.delta_omega * out.raw.omega_s;
  out.slip.v_s = Eigen::Vector2d(params_.delta_x, params_.delta_y).cwiseProduct(out.raw.v_s);
  out.slip.dv_s = Eigen::Vector2d(params_.delta_x, params_.delta_y).cwiseProduct(out.raw.dv_s);
  out.slip.dv_s_du2 =
      Eigen::Vector2d(params_.delta_x, params_.delta_y).cwiseProduct(out.raw.dv_s_du2);
  const double c = ca;  // R(θ) at ẑ1q: the same angle as (32)–(33)
  const double s = sa;
  const auto to_local = [c, s](const Eigen::Vector2d& v) {
    return Eigen::Vector2d(c * v[0] + s * v[1], -s * v[0] + c * v[1]);
  };
  out.v_s_local = to_local(out.slip.v_s);
  out.v_s_local_raw = to_local(out.raw.v_s);
  return out;
}

}  // namespace vfo
