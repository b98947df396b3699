#pragma once
/// @file
/// The PC station of the paper's Fig. 3 without any transport: tracking loop + vision watchdog +
/// fault state + counters + conversion between LCM messages (vfo_lcm) and the loop.
///
/// Replay exactness: every command that answers a frame is a pure function of the sequence of
/// messages handed to handle_vision() and handle_station_command() (their bytes and order), with
/// one exception, the frame-age check below. The monotonic times passed in (`now`) otherwise feed
/// only the wall-clock watchdog (check_watchdog), the latency telemetry and the utime of
/// watchdog/stop commands. The vision timeout acts on frames through their utime: a frame
/// arriving more than `watchdog_timeout` after the last valid one re-initialises the loop
/// (filter, estimator, controller; the reference clock keeps running), and a dropped frame that
/// late answers with a zero command.
///
/// Guards (issue 12, StationGuardParams), in this order, before a frame reaches the loop:
///  1. Frame clock: a utime that is not a step in (0, max_utime_step] after the last accepted
///     frame is rejected (counted, no command). A run of resync_frames rejected frames, each a
///     plausible step after the previous one, re-anchors the clock on them: the station's time
///     continues from the last accepted frame and the loop re-initialises at the next valid frame.
///     One far-future (or garbage) utime therefore never locks the station out.
///  2. Frame age, the only use of `now` for frames: a frame that arrives more than max_frame_age
///     later than the frame clock predicts for `now` — both from the last accepted frame and from
///     the best (utime − now) offset seen, which may fall behind at frame_clock_drift — is a
///     backlog frame (the kernel queue after a stall): zero command, FAULT, not fed to the loop.
///     With a constant `now` (the Python replay passes 0) or the receive times of a run without
///     stalls it never trips, so replay stays bit-exact.
///  3. Pose: a valid frame outside the workspace (|x|, |y| > workspace_bound, |θ| > theta_bound)
///     or outside the innovation gate around the last accepted pose (max_speed · Δt + margin,
///     max_yaw_rate · Δt + margin) is never fed to the loop and answers like a dropped frame. A
///     run of resync_frames gated poses consistent with each other (the robot was picked up and
///     moved) is accepted: the loop re-initialises from it.
/// Frames flagged invalid and gated poses never produce a tracking command: they answer with a
/// hold command (the last set-points repeated, SOURCE_HOLD — what the loop's command history
/// assumes the robot applies) while the vision is within its timeout and no FAULT is set, else
/// with a zero command. A non-finite loop output becomes a zero command (counted), resets the
/// loop and sets FAULT; no non-finite command is ever published. All utime arithmetic saturates.

#include <cstdint>
#include <memory>

#include "vfo/config/experiment_config.hpp"
#include "vfo/lcm/auth.hpp"
#include "vfo/loop/tracking_loop.hpp"
#include "vfo_lcm/mtv3_wheel_cmd_t.hpp"
#include "vfo_lcm/station_command_t.hpp"
#include "vfo_lcm/vfo_status_t.hpp"
#include "vfo_lcm/vision_pose_t.hpp"

namespace vfo {

/// Station parameters besides the loop's. Validated by the StationCore constructor.
struct StationParams {
  /// No valid frame for this long → zero command, FAULT [s, in (0, 3600]]. The default is [lcm]
  /// watchdog_timeout's (LcmConfig, its one home); load_station_config() applies overrides.
  double watchdog_timeout = LcmConfig{}.watchdog_timeout;
  bool autostart = true;          ///< track from the first frame (false: wait for START)
  std::int64_t config_hash = 0;   ///< identifies the configuration in the status (0 = defaults)
  /// Frame clock, pose gate and frame age ([station] in the TOML; StationGuardParams, its one
  /// home, documents the fields and units).
  StationGuardParams guard{};
};

enum class StationState : std::int8_t {
  kIdle = vfo_lcm::vfo_status_t::STATE_IDLE,
  kRunning = vfo_lcm::vfo_status_t::STATE_RUNNING,
  kFault = vfo_lcm::vfo_status_t::STATE_FAULT,
  kWaiting = vfo_lcm::vfo_status_t::STATE_WAITING,  ///< running, before the first valid frame
};

/// FNV-1a 64-bit hash of a byte string (the config file's text for StationParams::config_hash).
std::int64_t fnv1a64(const char* data, std::size_t size) noexcept;

class StationCore {
 public:
  /// @throws std::invalid_argument on an invalid loop parameter, a null trajectory, a
  ///         watchdog_timeout outside (0, 3600] s or a guard parameter out of range (named).
  StationCore(std::shared_ptr<const Trajectory> trajectory, const TrackingLoopParams& loop_params,
              const StationParams& params = {});

  /// Raw bytes of one message on the vision channel, received at monotonic time `now` [s].
  /// Undecodable or foreign bytes, a NaN/Inf pose or an implausible utime are counted and
  /// ignored (see the guards above). Returns true when command() holds a new command to publish; status() is updated
  /// on every call. Never throws, never allocates.
  bool handle_vision(const void* data, int size, double now) noexcept;
  /// The same for an already decoded frame.
  bool handle_frame(const vfo_lcm::vision_pose_t& frame, double now) noexcept;
  /// Raw bytes of one message on the station command channel. Returns true when a command is to
  /// be published (STOP publishes a zero command at once). Bad bytes are counted and ignored.
  bool handle_station_command(const void* data, int size, double now) noexcept;
  bool handle_command(const vfo_lcm::station_command_t& command, double now) noexcept;

  /// Wall-clock watchdog, called often (every few ms). Returns true while no valid frame has
  /// arrived for more than watchdog_timeout (counted from the first call at first); status()
  /// then reports FAULT (a trip), or WAITING before the first valid frame (not a trip). The
  /// caller publishes watchdog_command() at its fixed rate meanwhile.
  bool check_watchdog(double now) noexcept;
  /// The monotonic time [s] at which check_watchdog() trips unless a valid frame arrives first:
  /// the last valid frame's receive time + watchdog_timeout (NaN before the first check or frame).
  /// The driver sleeps until it, so that FAULT starts at the timeout, not a poll period later.
  double watchdog_deadline() const noexcept { return last_valid_now_ + params_.watchdog_timeout; }
  /// Prepares the zero command of the FAULT state (a new command sequence number) and returns it.
  const vfo_lcm::mtv3_wheel_cmd_t& watchdog_command(double now) noexcept;
  /// A zero command for shutdown (SIGINT/SIGTERM); also leaves the RUNNING state.
  const vfo_lcm::mtv3_wheel_cmd_t& stop(double now) noexcept;
  /// Authenticated LCM: the transport (StationDriver) verifies every message before it reaches
  /// handle_vision()/handle_station_command() and reports its verifier's counters here; the
  /// status then says authenticated = 1 and carries them.
  void set_auth_counters(const AuthCounters& counters) noexcept;
  /// Records the receive → publish latency [s] of the last command in the status (telemetry).
  void set_latency(double seconds) noexcept { status_.last_latency = seconds; }

  const vfo_lcm::mtv3_wheel_cmd_t& command() const { return command_; }
  const vfo_lcm::vfo_status_t& status() const { return status_; }
  StationState state() const { return static_cast<StationState>(status_.state); }
  const TrackingLoop& loop() const { return loop_; }
  const StationParams& params() const { return params_; }

 private:
  /// IDLE, FAULT, WAITING or RUNNING from the flags.
  std::int8_t current_state() const noexcept;
  /// Rejected frames that may turn out to be the truth (see the guards above).
  struct FrameRun {
    int length = 0;
    std::int64_t first_utime = 0;  // [us]
    std::int64_t utime = 0;        // [us] the run's last frame
    bool has_pose = false;
    std::int64_t pose_utime = 0;   // [us]
    double theta = 0.0, x = 0.0, y = 0.0;  // [rad, m, m] the run's last valid pose
  };

  bool plausible_step(std::int64_t step_us) const noexcept;
  bool in_workspace(const vfo_lcm::vision_pose_t& frame) const noexcept;
  bool within_gate(double theta, double x, double y, std::int64_t utime,
                   const vfo_lcm::vision_pose_t& frame) const noexcept;
  int extend(FrameRun& run, const vfo_lcm::vision_pose_t& frame) const noexcept;
  void reanchor(const vfo_lcm::vision_pose_t& frame, std::int64_t step_us) noexcept;
  bool is_backlog(std::int64_t utime, double now) const noexcept;
  void update_clock_mapping(std::int64_t utime, double now) noexcept;
  void answer_without_loop(const vfo_lcm::vision_pose_t& frame, bool stale) noexcept;
  void track(const vfo_lcm::vision_pose_t& frame, double t, bool reinit) noexcept;
  void enter_fault() noexcept;
  void zero_command(std::int8_t source, std::int64_t frame_sequence, std::int64_t utime) noexcept;
  void publish_command() noexcept;
  void fill_status_from_loop() noexcept;
  std::int64_t clock_utime(double now) const noexcept;

  TrackingLoop loop_;
  StationParams params_;
  std::int64_t timeout_us_;        // [us] watchdog_timeout
  std::int64_t max_step_us_;       // [us] guard.max_utime_step
  bool running_;
  bool fault_ = false;
  bool have_frame_ = false;        // any frame with a valid utime seen
  bool have_valid_ = false;        // a valid frame seen since the last (re)start or re-anchor
  bool seen_valid_ = false;        // a valid frame ever used: WAITING (not FAULT) before it
  bool reference_started_ = false; // t0 fixed since the last START
  bool reinit_pending_ = false;    // the clock was re-anchored: re-initialise at the next valid frame
  std::int64_t utime_base_ = 0;    // [us] t = (utime − base) / 1e6
  std::int64_t last_utime_ = 0;    // [us] last accepted-time frame
  std::int64_t last_valid_utime_ = 0;  // [us]
  std::int64_t last_sequence_ = -1;
  double last_valid_now_;          // [s] monotonic receive time of the last valid frame
  double last_frame_now_ = 0.0;    // [s] monotonic receive time of the last frame with a time
  // The pose gate's centre: the last pose fed to the loop.
  bool have_pose_ = false;
  std::int64_t pose_utime_ = 0;    // [us]
  double pose_theta_ = 0.0, pose_x_ = 0.0, pose_y_ = 0.0;  // [rad, m, m]
  FrameRun time_run_{};            // frames rejected for their utime
  FrameRun pose_run_{};            // valid frames rejected by the innovation gate
  // utime ↔ monotonic mapping: offset = (utime − map_utime0) / 1e6 − (now − map_now0) [s].
  bool have_mapping_ = false;
  std::int64_t map_utime0_ = 0;    // [us]
  double map_now0_ = 0.0;          // [s]
  double last_offset_ = 0.0;       // [s] of the last accepted frame
  double best_offset_ = 0.0;       // [s] largest offset, falling behind at frame_clock_drift
  double best_now_ = 0.0;          // [s] when best_offset_ was last updated
  std::int64_t next_command_sequence_ = 0;
  vfo_lcm::mtv3_wheel_cmd_t command_{};
  vfo_lcm::vfo_status_t status_{};
};

}  // namespace vfo
