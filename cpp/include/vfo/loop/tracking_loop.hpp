#pragma once
/// @file
/// The tracking loop of the paper's PC station (Fig. 3): pose filter → skid-slip estimator →
/// VFO controller → wheel mapping. It does no I/O and reads no clock: time comes only from the
/// frames' timestamps, so a replay of a log reproduces the live commands bit for bit.

#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "vfo/control/vfo_controller.hpp"
#include "vfo/control/wheel_mapping.hpp"
#include "vfo/estimation/pose_filter.hpp"
#include "vfo/estimation/skid_slip_estimator.hpp"
#include "vfo/trajectory/trajectory.hpp"

namespace vfo {

struct TrackingLoopParams {
  VfoParams controller{};
  PoseFilterParams filter{};
  SkidSlipEstimatorParams estimator{};
  WheelParams wheels{};
  /// Feed the controller the filter's pose estimate instead of the measured pose. Default false:
  /// as in the paper (Fig. 3) the Kalman filters serve velocity estimation and the controller sees
  /// the vision pose, which has no filter lag; at millimetre camera noise the raw pose is the better
  /// feedback. Turn it on for a noisy sensor.
  bool use_filtered_pose = false;
  bool compensation = true;  ///< initial compensator state (ON feeds the estimates to the controller)
};

/// Running counts of what the loop did with its input.
struct FrameCounters {
  std::uint64_t received = 0;           ///< calls to step
  std::uint64_t accepted = 0;           ///< valid frames used (including the first)
  std::uint64_t predicted_only = 0;     ///< missing/non-finite pose: ran on the filter prediction
  std::uint64_t rejected_timestamp = 0; ///< non-finite or non-increasing time: command held
};

/// Every signal of one step.
struct TrackingStatus {
  double t = 0.0;    ///< frame time [s]
  double tau = 0.0;  ///< reference time t − t0 [s]
  FrameStatus frame = FrameStatus::kRejectedTimestamp;
  bool compensation = false;        ///< compensator state used in this step
  ReferenceSample reference{};
  Eigen::Vector3d pose_used = Eigen::Vector3d::Zero();       ///< pose fed to the controller
  Eigen::Vector3d pose_estimate = Eigen::Vector3d::Zero();   ///< ẑ_iq
  Eigen::Vector3d velocity_estimate = Eigen::Vector3d::Zero();      ///< ẑ_iv
  Eigen::Vector3d acceleration_estimate = Eigen::Vector3d::Zero();  ///< ẑ_ia
  SkidSlipEstimate skid_slip{};     ///< estimate (29)–(33), computed whether or not it is used
  VfoOutput control{};              ///< controller output (u1, u2 before rescaling)
  WheelCommand command{};           ///< rescaled wheel speeds and the u they realise
  FrameCounters counters{};
};

class TrackingLoop {
 public:
  /// @throws std::invalid_argument on an invalid parameter (named) or a null trajectory.
  TrackingLoop(std::shared_ptr<const Trajectory> trajectory, const TrackingLoopParams& params = {});

  /// One vision frame (t [s], θ [rad] wrapped or not, x, y [m]) → one wheel command.
  /// A non-finite pose runs the loop on the filter's prediction; a non-finite or non-increasing t
  /// holds the previous command. Never throws, never allocates.
  const TrackingStatus& step(double t, double theta, double x, double y) noexcept;
  /// A frame known to be missing at time t (dropped by the camera).
  const TrackingStatus& step_missing(double t) noexcept;

  void set_compensation(bool on) noexcept { compensation_ = on; }
  bool compensation() const { return compensation_; }
  /// Fixes the reference start time t0 (otherwise the first frame's time).
  void set_reference_start(double t0) noexcept;
  /// Back to the state after construction (compensator state and explicit t0 kept).
  void reset() noexcept;

  const TrackingStatus& status() const { return status_; }
  const FrameCounters& counters() const { return status_.counters; }
  const TrackingLoopParams& params() const { return params_; }
  const Trajectory& trajectory() const { return *trajectory_; }
  const PoseFilter& filter() const { return filter_; }

 private:
  void run_control(double t, const Eigen::Vector3d& pose) noexcept;

  std::shared_ptr<const Trajectory> trajectory_;
  TrackingLoopParams params_;
  PoseFilter filter_;
  SkidSlipEstimator estimator_;
  VfoController controller_;
  WheelMapping wheels_;
  bool compensation_;
  bool t0_fixed_ = false;
  bool t0_set_ = false;
  double t0_ = 0.0;  // [s]
  TrackingStatus status_{};
};

}  // namespace vfo
