#include "vfo/estimation/kalman_axis.hpp"

#include "vfo/util/validate.hpp"

namespace vfo {

KalmanAxis::KalmanAxis(const KalmanAxisParams& params) : params_(params) {
  require_non_negative("KalmanAxisParams.sigma_q", params.sigma_q);
  require_non_negative("KalmanAxisParams.sigma_v", params.sigma_v);
  require_non_negative("KalmanAxisParams.sigma_a", params.sigma_a);
  require_positive("KalmanAxisParams.sigma_y", params.sigma_y);
  require_positive("KalmanAxisParams.initial_sigma_v", params.initial_sigma_v);
  require_positive("KalmanAxisParams.initial_sigma_a", params.initial_sigma_a);
  W_ = Eigen::Vector3d(params.sigma_q * params.sigma_q, params.sigma_v * params.sigma_v,
                       params.sigma_a * params.sigma_a)
           .asDiagonal();
}

Eigen::Matrix3d KalmanAxis::transition(double T) noexcept {
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 1) = T;
  F(1, 2) = T;
  return F;
}

void KalmanAxis::initialise(double y) noexcept {
  z_ << y, 0.0, 0.0;
  P_ = Eigen::Vector3d(params_.sigma_y * params_.sigma_y,
                       params_.initial_sigma_v * params_.initial_sigma_v,
                       params_.initial_sigma_a * params_.initial_sigma_a)
           .asDiagonal();
  initialised_ = true;
}

KalmanAxis::State KalmanAxis::predicted(double T) const noexcept { return transition(T) * z_; }

void KalmanAxis::predict(double T) noexcept {
  const Eigen::Matrix3d F = transition(T);
  z_ = F * z_;
  P_ = F * P_ * F.transpose() + W_;
}

void KalmanAxis::correct(double y) noexcept {
  // Scalar innovation: S = cᵀPc + σy² = P(0,0) + σy², so the solve is one division.
  const double r = params_.sigma_y * params_.sigma_y;
  const Eigen::Vector3d Pc = P_.col(0);
  const double S = Pc[0] + r;
  const Eigen::Vector3d K = Pc / S;
  z_ += K * (y - z_[0]);
  Eigen::Matrix3d I_KC = Eigen::Matrix3d::Identity();
  I_KC.col(0) -= K;
  P_ = I_KC * P_ * I_KC.transpose() + (K * r) * K.transpose();
}

}  // namespace vfo
