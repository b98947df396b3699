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

void KalmanAxis::reset() noexcept {
  initialised_ = false;
  z_.setZero();
  P_.setIdentity();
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
  // z ← F z, P ← F P Fᵀ + W written out for F = [[1,T,0],[0,1,T],[0,0,1]]: the same products
  // as the 3×3 matrix form (the dropped terms are exact ×1 and +0), ~5× faster.
  z_[0] += T * z_[1];
  z_[1] += T * z_[2];
  Eigen::Matrix3d A;  // F P
  for (int j = 0; j < 3; ++j) {
    A(0, j) = P_(0, j) + T * P_(1, j);
    A(1, j) = P_(1, j) + T * P_(2, j);
    A(2, j) = P_(2, j);
  }
  for (int i = 0; i < 3; ++i) {  // (F P) Fᵀ + W, W diagonal
    P_(i, 0) = A(i, 0) + T * A(i, 1) + (i == 0 ? W_(0, 0) : 0.0);
    P_(i, 1) = A(i, 1) + T * A(i, 2) + (i == 1 ? W_(1, 1) : 0.0);
    P_(i, 2) = A(i, 2) + (i == 2 ? W_(2, 2) : 0.0);
  }
}

void KalmanAxis::correct(double y) noexcept {
  // Scalar innovation: S = cᵀPc + σy² = P(0,0) + σy², so the solve is one division.
  const double r = params_.sigma_y * params_.sigma_y;
  const double S = P_(0, 0) + r;
  const double K[3] = {P_(0, 0) / S, P_(1, 0) / S, P_(2, 0) / S};
  const double innovation = y - z_[0];
  for (int i = 0; i < 3; ++i) z_[i] += K[i] * innovation;
  // Joseph form P ← (I − K cᵀ) P (I − K cᵀ)ᵀ + K r Kᵀ written out: I − K cᵀ differs from I only
  // in column 0, [1 − K0, −K1, −K2]. The same products as the matrix form (dropped terms are
  // exact ×1 and +0).
  const double a0 = 1.0 - K[0];
  Eigen::Matrix3d A;  // (I − K cᵀ) P
  for (int j = 0; j < 3; ++j) {
    A(0, j) = a0 * P_(0, j);
    A(1, j) = P_(1, j) - K[1] * P_(0, j);
    A(2, j) = P_(2, j) - K[2] * P_(0, j);
  }
  for (int i = 0; i < 3; ++i) {
    const double Kr = K[i] * r;
    P_(i, 0) = A(i, 0) * a0 + Kr * K[0];
    P_(i, 1) = (A(i, 1) - A(i, 0) * K[1]) + Kr * K[1];
    P_(i, 2) = (A(i, 2) - A(i, 0) * K[2]) + Kr * K[2];
  }
}

}  // namespace vfo
