#include "vfo/loop/tracking_loop.hpp"

#include <cmath>
#include <stdexcept>

namespace vfo {
namespace {

// What the controller is fed while the compensator is OFF: the nominal VFO law.
const SkidSlip kNoSlip{};

}  // namespace

TrackingLoop::TrackingLoop(std::shared_ptr<const Trajectory> trajectory,
                           const TrackingLoopParams& params)
    : trajectory_(std::move(trajectory)),
      params_(params),
      filter_(params.filter),
      estimator_(params.estimator),
      controller_(params.controller),
      wheels_(params.wheels),
      compensation_(params.compensation) {
  if (!trajectory_) throw std::invalid_argument("TrackingLoop: trajectory must not be null");
}

void TrackingLoop::set_reference_start(double t0) noexcept {
  t0_ = t0;
  t0_fixed_ = true;
  t0_set_ = true;
}

void TrackingLoop::reset() noexcept {
  filter_.reset();
  estimator_.reset();
  controller_.reset();
  t0_set_ = t0_fixed_;
  status_ = TrackingStatus{};
}

const TrackingStatus& TrackingLoop::step(double t, double theta, double x, double y) noexcept {
  ++status_.counters.received;
  const FrameStatus frame = filter_.update(t, theta, x, y);
  status_.frame = frame;
  switch (frame) {
    case FrameStatus::kRejectedTimestamp:
      ++status_.counters.rejected_timestamp;
      return status_;  // previous command held
    case FrameStatus::kPredictedOnly:
      ++status_.counters.predicted_only;
      if (!filter_.initialised()) return status_;  // nothing known yet: zero command stands
      run_control(t, filter_.pose());
      return status_;
    case FrameStatus::kInitialised:
    case FrameStatus::kAccepted:
      ++status_.counters.accepted;
      break;
  }
  const Eigen::Vector3d measured(filter_.last_theta_measurement(), x, y);
  run_control(t, params_.use_filtered_pose ? filter_.pose() : measured);
  return status_;
}

const TrackingStatus& TrackingLoop::step_missing(double t) noexcept {
  return step(t, std::nan(""), std::nan(""), std::nan(""));
}

void TrackingLoop::run_control(double t, const Eigen::Vector3d& pose) noexcept {
  if (!t0_set_) {
    t0_ = t;
    t0_set_ = true;
  }
  status_.t = t;
  status_.tau = t - t0_;
  status_.compensation = compensation_;
  status_.reference = trajectory_->sample(status_.tau);
  status_.pose_used = pose;
  status_.pose_estimate = filter_.pose();
  status_.velocity_estimate = filter_.velocity();
  status_.acceleration_estimate = filter_.acceleration();
  status_.skid_slip = estimator_.estimate(filter_);
  status_.control = controller_.compute(status_.reference, pose,
                                        compensation_ ? status_.skid_slip.slip : kNoSlip);
  status_.command = wheels_.to_wheels(status_.control.u1, status_.control.u2);
  // The estimator's u⁻ is the input the robot really receives: the rescaled one.
  estimator_.record_control(t, status_.command.u_applied[0], status_.command.u_applied[1]);
}

}  // namespace vfo
