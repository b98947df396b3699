#include "vfo/estimation/pose_filter.hpp"

#include <cmath>

#include "vfo/math/angles.hpp"

namespace vfo {

const char* to_string(FrameStatus status) {
  switch (status) {
    case FrameStatus::kInitialised: return "initialised";
    case FrameStatus::kAccepted: return "accepted";
    case FrameStatus::kPredictedOnly: return "predicted_only";
    case FrameStatus::kRejectedTimestamp: return "rejected_timestamp";
  }
  return "unknown";
}

PoseFilter::PoseFilter(const PoseFilterParams& params)
    : params_(params),
      axes_{KalmanAxis(params.theta), KalmanAxis(params.position), KalmanAxis(params.position)} {}

void PoseFilter::reset() noexcept {
  for (auto& axis : axes_) axis.reset();
  initialised_ = false;
  t_ = 0.0;
  last_interval_ = 0.0;
  theta_measured_ = 0.0;
}

FrameStatus PoseFilter::predict_to(double t) noexcept {
  if (!std::isfinite(t) || (initialised_ && !(t > t_))) return FrameStatus::kRejectedTimestamp;
  if (!initialised_) return FrameStatus::kPredictedOnly;  // nothing to predict from yet
  const double T = t - t_;
  for (auto& axis : axes_) axis.predict(T);
  t_ = t;
  last_interval_ = T;
  return FrameStatus::kPredictedOnly;
}

FrameStatus PoseFilter::update(double t, double theta, double x, double y) noexcept {
  const bool pose_valid = std::isfinite(theta) && std::isfinite(x) && std::isfinite(y);
  if (!pose_valid) return predict_to(t);
  if (!std::isfinite(t) || (initialised_ && !(t > t_))) return FrameStatus::kRejectedTimestamp;
  if (!initialised_) {
    theta_measured_ = theta;
    axes_[0].initialise(theta);
    axes_[1].initialise(x);
    axes_[2].initialise(y);
    initialised_ = true;
    t_ = t;
    return FrameStatus::kInitialised;
  }
  const double T = t - t_;
  for (auto& axis : axes_) axis.predict(T);
  // Unwrap against the prediction, not the last measurement: robust to missed frames.
  theta_measured_ = axes_[0].position() + wrap_angle(theta - axes_[0].position());
  axes_[0].correct(theta_measured_);
  axes_[1].correct(x);
  axes_[2].correct(y);
  t_ = t;
  last_interval_ = T;
  return FrameStatus::kAccepted;
}

Eigen::Vector3d PoseFilter::pose() const {
  return {axes_[0].position(), axes_[1].position(), axes_[2].position()};
}

Eigen::Vector3d PoseFilter::velocity() const {
  return {axes_[0].velocity(), axes_[1].velocity(), axes_[2].velocity()};
}

Eigen::Vector3d PoseFilter::acceleration() const {
  return {axes_[0].acceleration(), axes_[1].acceleration(), axes_[2].acceleration()};
}

}  // namespace vfo
