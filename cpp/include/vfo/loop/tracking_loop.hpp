#pragma once
/// @file
/// The tracking loop of the paper's PC station (Fig. 3): pose filter → skid-slip estimator →
/// tracker (the VFO law, or a baseline chosen by `controller_kind`) → wheel mapping. It does no I/O and reads no clock: time comes only from the
/// frames' timestamps, so a replay of a log reproduces the live commands bit for bit.

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "vfo/control/tracker.hpp"
#include "vfo/control/wheel_mapping.hpp"
#include "vfo/estimation/pose_filter.hpp"
#include "vfo/estimation/skid_memory.hpp"
#include "vfo/estimation/skid_slip_estimator.hpp"
#include "vfo/estimation/skid_slip_observer.hpp"
#include "vfo/loop/command_history.hpp"
#include "vfo/trajectory/trajectory.hpp"

namespace vfo {

/// The skid-slip estimator kinds, the values of TrackingLoopParams::estimator_kind.
inline constexpr std::array<const char*, 2> kEstimatorKinds{"paper", "observer"};

struct TrackingLoopParams {
  /// Which tracker turns the reference, pose and skid estimate into (u1, u2), one of
  /// kTrackerKinds: "vfo", the paper's law, or a baseline "ramsete", "ltv", "kanayama", "dfl"; each
  /// kind's parameters are the member of the same name. The half-step prediction, latency
  /// handling and compensation switch apply to all.
  std::string controller_kind = "vfo";
  VfoParams vfo{};
  RamseteParams ramsete{};
  LtvUnicycleParams ltv{};
  KanayamaParams kanayama{};
  DflParams dfl{};
  PoseFilterParams filter{};
  /// Which skid-slip estimator feeds the compensation, one of kEstimatorKinds: "paper", (29)–(33)
  /// with the cautious δ's, or "observer", the extended-state observer; each kind's parameters are
  /// the member of the same name.
  std::string estimator_kind = "observer";
  SkidSlipEstimatorParams paper{};
  SkidSlipObserverParams observer{};
  /// The spatial skid memory (skid_memory.hpp): off by default; on, the law's feed-forward
  /// anticipates the skid the estimator attributed to the coming place on earlier laps.
  LearningParams learning{};
  WheelParams wheels{};
  /// Feed the controller the filter's pose estimate instead of the measured pose. Default false:
  /// as in the paper (Fig. 3) the Kalman filters serve velocity estimation and the controller sees
  /// the vision pose, which has no filter lag; at millimetre camera noise the raw pose is the better
  /// feedback. Turn it on for a noisy sensor.
  bool use_filtered_pose = false;
  bool compensation = true;  ///< initial compensator state (ON feeds the estimates to the controller)
  /// Frames arrive this long after their exposure (camera + image processing) [s]. The
  /// estimators then pair each frame with the command the robot applied at its exposure (a
  /// command history indexed by time), and the controller acts on the pose predicted from the
  /// exposure to now over the commands sent meanwhile. 0: frames arrive as exposed (the paper).
  double vision_latency = 0.0;
  /// Evaluate the law at the middle of the coming sample interval (pose and reference predicted
  /// T/2 ahead with the last command and the skid estimate while compensating): removes the
  /// first-order error of holding a continuous-time law over T (zero-order hold), ≈ 2 mm at
  /// 64 Hz on the paper's circle with compensated skid. false: the law at the frame (the paper).
  bool predict_half_step = true;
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
  ReferenceSample reference{};     ///< the reference at the frame time τ
  /// Pose fed to the law: the frame's (or the filter's), carried forward to the instant the law
  /// acts when vision_latency > 0 or predict_half_step (then control.e is the error there, against
  /// the reference at τ + that horizon).
  Eigen::Vector3d pose_used = Eigen::Vector3d::Zero();
  Eigen::Vector3d pose_estimate = Eigen::Vector3d::Zero();   ///< ẑ_iq
  Eigen::Vector3d velocity_estimate = Eigen::Vector3d::Zero();      ///< ẑ_iv
  Eigen::Vector3d acceleration_estimate = Eigen::Vector3d::Zero();  ///< ẑ_ia
  SkidSlipEstimate skid_slip{};     ///< the estimator's output, computed whether or not it is used
  /// The skid memory's correction c·sat(M(ahead)) in the robot frame [v_sx^l, v_sy^l] (zero with
  /// learning off; added to the fed-back estimate only while compensating).
  Eigen::Vector2d memory_correction = Eigen::Vector2d::Zero();
  double memory_confidence = 0.0;   ///< its confidence c ∈ [0, max_share]
  /// Tracker output (u1, u2 before rescaling); the VFO-only signals are zero for the baselines
  /// (see Tracker::compute).
  VfoOutput control{};
  WheelCommand command{};           ///< rescaled wheel speeds and the u they realise
  FrameCounters counters{};
};

/// The pose at exposure time t carried forward by `horizon` [s] over the commands of `history`
/// applied from t on (and the last one after them), with the skid-slip `estimate` added while
/// `compensating` (its robot-fixed part turning with the robot); `slip` (the estimate fed to the
/// law) becomes the estimate at the predicted heading. TrackingLoop's prediction, shared with the
/// tests that drive the same loop with another skid.
Eigen::Vector3d predict_pose(const CommandHistory& history, double t, const Eigen::Vector3d& pose, double horizon,
                             const SkidSlipEstimate& estimate, bool compensating, SkidSlip& slip) noexcept;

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
  /// Back to the state after construction (compensator state, explicit t0 and what the skid
  /// memory learned about the floor kept).
  void reset() noexcept;

  const TrackingStatus& status() const { return status_; }
  const FrameCounters& counters() const { return status_.counters; }
  const TrackingLoopParams& params() const { return params_; }
  const Trajectory& trajectory() const { return *trajectory_; }
  const PoseFilter& filter() const { return filter_; }
  const SkidSlipObserver& observer() const { return observer_; }
  const Tracker& tracker() const { return tracker_; }
  /// The skid memory (a minimal empty grid while learning is off).
  const SkidMemory& memory() const { return memory_; }

 private:
  /// `measured`: this frame's vision pose (θ unwrapped), nullptr for a missing frame.
  void run_control(double t, const Eigen::Vector3d& pose, const Eigen::Vector3d* measured) noexcept;

  std::shared_ptr<const Trajectory> trajectory_;
  TrackingLoopParams params_;
  PoseFilter filter_;
  SkidSlipEstimator estimator_;
  SkidSlipObserver observer_;
  bool use_observer_;
  Tracker tracker_;
  WheelMapping wheels_;
  SkidMemory memory_;
  bool learning_;
  double tan_sliding_;   // tan(learning.sliding_angle)
  double tan_max_skid_;  // tan(observer.max_skid_angle)
  double compensating_since_ = std::numeric_limits<double>::quiet_NaN();  // [s] start of this ON stretch
  /// ILC on the position error (skid_memory.hpp): learns at the frame q_length/2 back the error
  /// averaged about it, then adds the memory's correction at the coming pose to `slip` (the
  /// estimate fed to the law at `pose_used`, the law's horizon ahead of the frame; `now` the reference there).
  void apply_memory(const Eigen::Vector3d* measured, const Eigen::Vector3d& pose_used, const ReferenceSample& now,
                    SkidSlip& slip) noexcept;
  void learn(const Eigen::Vector3d& measured) noexcept;
  /// The measured frames of the last Q-filter window while compensating, numbered from the
  /// loop's reset (frame i in slot i mod kLearnedFrames).
  struct LearnedFrame {
    double t = 0.0;                                         // [s]
    Eigen::Vector3d pose = Eigen::Vector3d::Zero();         // [rad, m, m]
    Eigen::Vector2d error = Eigen::Vector2d::Zero();        // reference − pose, world frame [m]
    double distance = 0.0;                                  // since the previous frame [m]
    double grip = 1.0;                                      // 1: wheels gripping, 0: sliding [-]
    double path = 0.0;                                      // Σ distance from the window's start [m]
    Eigen::Vector2d error_sum = Eigen::Vector2d::Zero();    // Σ distance · error from it [m²]
    double cos_theta = 1.0, sin_theta = 0.0;                // of pose[0]
  };
  static constexpr std::size_t kLearnedFrames = 128;
  std::array<LearnedFrame, kLearnedFrames> learned_{};
  LearnedFrame& learned_frame(std::int64_t i) noexcept {
    return learned_[static_cast<std::size_t>(i) % kLearnedFrames];
  }
  /// A new window from the next frame on (at a reset and while not compensating).
  void start_window() noexcept {
    window_begin_ = learn_a_ = learn_c_ = learn_b_ = grip_scanned_ = frames_end_;
    last_slide_ = frames_end_ - 1;
    compensating_since_ = std::numeric_limits<double>::quiet_NaN();
  }
  std::int64_t frames_end_ = 0;    // the next frame's number
  std::int64_t window_begin_ = 0;  // the window's first frame
  std::int64_t learn_a_ = 0;       // the first frame of the smoothing window ending at the newest
  std::int64_t learn_c_ = 0;       // the frame learned last (the Q-window's centre)
  std::int64_t learn_b_ = 0;       // the frame before the Q-window's start
  std::int64_t grip_scanned_ = 0;  // frames up to this one were checked for a slide
  std::int64_t last_slide_ = -1;   // the latest of them where the wheels slid
  double odometer_ = 0.0;  // path travelled while learning [m]: the memory's clock
  CommandHistory history_;
  bool compensation_;
  bool t0_fixed_ = false;
  bool t0_set_ = false;
  double t0_ = 0.0;  // [s]
  TrackingStatus status_{};
};

}  // namespace vfo
