#pragma once
/// @file
/// FrameGuard: the station's checks of one vision frame before it may reach the tracking loop —
/// its utime (frame clock), its age at receipt (backlog) and its pose (workspace and innovation
/// gate) — giving one verdict per frame. StationGuardParams documents the bounds.

#include <cstdint>

#include "vfo/config/experiment_config.hpp"

namespace vfo {

/// One camera frame as values (the vision_pose_t fields the station uses).
struct PoseFrame {
  std::int64_t utime = 0;     ///< exposure time [us]
  std::int64_t sequence = 0;  ///< the camera's frame counter
  double theta = 0.0;         ///< [rad]
  double x = 0.0;             ///< [m]
  double y = 0.0;             ///< [m]
  bool valid = false;         ///< false: the camera lost the robot (no pose)
};

/// What happens to a frame, checked in this order.
enum class FrameVerdict : std::int8_t {
  kMalformed,  ///< a valid frame with a non-finite pose, or a negative sequence: ignored
  kBadTime,    ///< utime not on the frame clock (FrameGuard): ignored
  kBacklog,    ///< arrived more than max_frame_age later than the frame clock predicts: too old
  kDropped,    ///< flagged invalid by the camera: its time counts, it has no pose
  kGated,      ///< a pose outside the workspace or the innovation gate: treated as dropped
  kAccepted,   ///< a pose for the loop
};

/// The verdict on one frame and what the station needs besides it.
struct FrameCheck {
  FrameVerdict verdict = FrameVerdict::kMalformed;
  /// A run of resync_frames frames with rejected utimes, consistent with each other, ends with
  /// this one: the clock re-anchored on it (its utime still counts as rejected) and the loop
  /// must re-initialise at the next accepted pose.
  bool reanchored = false;
  /// Accepted as the last of a run of resync_frames gated poses consistent with each other (the
  /// robot was moved): the loop re-initialises from it.
  bool pose_resync = false;
  std::int64_t missed = 0;  ///< frames missing by sequence since the last accepted-time frame
  double t = 0.0;           ///< [s] the frame's station time (verdicts kDropped, kGated, kAccepted)
};

/// Frame clock, backlog age and pose gate of the station. Per frame: check(); never throws or
/// allocates; all utime arithmetic saturates.
///
/// Frame clock: a line utime = u_a + (sequence − s_a) · P through an anchor frame, its period P
/// [us per frame number] estimated over the whole span since the anchor. A frame is on the clock
/// when its number is later, its utime steps forward by at most max_utime_step and lies within
/// kClockTolerance periods of the line's prediction from the last frame on it (closer to its own
/// number's time than to a neighbour's); any other frame (an early or late stamp, valid or not,
/// a copy with a bit flipped) is rejected and moves nothing. A run of resync_frames rejected frames that form
/// a clock of their own re-anchors the line (a real clock change); the station time continues
/// from the last confirmed frame by the sequence numbers. Until resync_frames frames agree with
/// it, the first frame's line is unconfirmed and a consistent run overrides it from the anchor,
/// so neither a stray first frame nor a stray second one shifts the time base.
/// Why the sequence number and not the receipt clock: the camera numbers and stamps a frame
/// together, so the line is a pure function of the message bytes (a replay under any `now` makes
/// the same decisions) and holds at any pace (a lock-step robot faster than real time, a replay
/// with a constant `now`), where a utime-against-receipt model (libbot2's bot_timestamp_sync,
/// Olson 2010; a convex hull or a Kalman clock) has no rate to bound; and Olson's rule believes
/// any low-latency arrival, which an early stamp is.
/// Age (receipt clock, Olson's passive rule): a frame is a backlog frame (the kernel queue after
/// a stall) when it arrives more than max_frame_age later than predicted both from the last
/// accepted frame and from the best (utime − now) offset seen (the lowest-latency arrivals), which
/// falls behind at frame_clock_drift. resync_frames frames arriving at the frame rate with a
/// consistent latency re-sync the offset at once (the camera side paused: its stamps are late
/// for good); a backlog, delivered in a burst, never does and is dropped. A constant `now`
/// (replay) or the receive times of a run without stalls never trip it.
class FrameGuard {
 public:
  /// @throws std::invalid_argument naming a field of `params` out of range.
  explicit FrameGuard(const StationGuardParams& params);

  /// The verdict on `frame` received at monotonic time `now` [s] (the only use of `now`: the
  /// age check). Frames up to kBacklog update the clock; kAccepted moves the gate's centre.
  FrameCheck check(const PoseFrame& frame, double now) noexcept;

  /// The utime [us] the frame clock gives monotonic time `now` [s] (0 before the first frame).
  std::int64_t utime_at(double now) const noexcept;

  const StationGuardParams& params() const noexcept { return params_; }

 private:
  /// Tolerance of the frame clock [periods]: a stamp this far off its number's time is not on
  /// the line (it is nearer a neighbour's). Stamp jitter of a camera must stay below it.
  static constexpr double kClockTolerance = 0.5;

  /// Rejected frames that may turn out to be the truth.
  struct FrameRun {
    int length = 0;
    std::int64_t first_utime = 0;  // [us]
    std::int64_t first_sequence = 0;
    std::int64_t utime = 0;        // [us] the run's last frame
    std::int64_t sequence = 0;
    bool has_pose = false;
    std::int64_t pose_utime = 0;   // [us]
    double theta = 0.0, x = 0.0, y = 0.0;  // [rad, m, m] the run's last valid pose
  };

  bool plausible_step(std::int64_t step_us) const noexcept;
  /// Does (utime, sequence) step forward from (from_utime, from_sequence) on a line of `period`
  /// [us per frame number; ≤ 0: unknown, any plausible forward step]?
  bool on_line(std::int64_t from_utime, std::int64_t from_sequence, double period,
               const PoseFrame& frame) const noexcept;
  void accept_time(const PoseFrame& frame, double now) noexcept;
  /// Extends the run of backlog frames with a consistent latency; true when it re-syncs.
  bool extend_offset_run(double offset, std::int64_t utime, double now) noexcept;
  bool in_workspace(const PoseFrame& frame) const noexcept;
  bool within_gate(double theta, double x, double y, std::int64_t utime,
                   const PoseFrame& frame) const noexcept;
  int extend(FrameRun& run, const PoseFrame& frame) const noexcept;
  void reanchor(const PoseFrame& frame) noexcept;
  bool is_backlog(std::int64_t utime, double now) const noexcept;
  void update_clock_mapping(std::int64_t utime, double now) noexcept;
  FrameVerdict check_pose(const PoseFrame& frame, bool& resync) noexcept;

  StationGuardParams params_;
  std::int64_t max_step_us_;       // [us] max_utime_step
  // The frame clock: t = (utime − base) / 1e6.
  bool have_frame_ = false;        // any frame with a valid utime seen
  std::int64_t utime_base_ = 0;    // [us]
  std::int64_t last_utime_ = 0;    // [us] last accepted-time frame
  std::int64_t last_sequence_ = -1;
  // The frame clock's line: its anchor, its period and the frames on it since the anchor.
  std::int64_t anchor_utime_ = 0;  // [us]
  std::int64_t anchor_sequence_ = 0;
  double period_ = 0.0;            // [us per frame number] 0: unknown (one frame on the line)
  int line_frames_ = 0;            // frames on the line, up to resync_frames (then confirmed)
  double last_frame_now_ = 0.0;    // [s] monotonic receive time of the last accepted-time frame
  FrameRun time_run_{};            // frames rejected for their utime
  // The pose gate's centre: the last accepted pose.
  bool have_pose_ = false;
  std::int64_t pose_utime_ = 0;    // [us]
  double pose_theta_ = 0.0, pose_x_ = 0.0, pose_y_ = 0.0;  // [rad, m, m]
  FrameRun pose_run_{};            // valid frames rejected by the innovation gate
  // utime ↔ monotonic mapping: offset = (utime − map_utime0) / 1e6 − (now − map_now0) [s].
  bool have_mapping_ = false;
  std::int64_t map_utime0_ = 0;    // [us]
  double map_now0_ = 0.0;          // [s]
  double last_offset_ = 0.0;       // [s] of the last accepted frame
  double best_offset_ = 0.0;       // [s] largest offset, falling behind at frame_clock_drift
  double best_now_ = 0.0;          // [s] when best_offset_ was last updated
  // Backlog frames with a consistent latency (a camera side that paused): the offset's re-sync.
  int offset_run_length_ = 0;
  double offset_run_offset_ = 0.0;  // [s] of its first frame
  double offset_run_now_ = 0.0;     // [s] receipt of its first frame
  std::int64_t offset_run_utime_ = 0;  // [us] of its first frame
};

}  // namespace vfo
