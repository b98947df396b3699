#pragma once
/// @file
/// StationCore: the PC station of the paper's Fig. 3 without transport — the state machine (IDLE,
/// WAITING, RUNNING, FAULT) around the tracking loop, answering each frame FrameGuard passes with
/// a wheel command. A pure function of the messages' bytes and order (and, through FrameGuard's
/// age check only, of their receipt times), so a replay is bit-exact.
///
/// Dropped and gated frames answer with a hold command (the last set-points, SOURCE_HOLD: what the
/// loop's command history assumes the robot applies) while the vision is within watchdog_timeout
/// of frame time and no FAULT is set, else with a zero command; a valid frame later than that
/// re-initialises the loop. Backlog frames and non-finite loop outputs give a zero command and
/// FAULT; no non-finite command is ever published.

#include <cstdint>
#include <limits>
#include <memory>

#include "vfo/config/experiment_config.hpp"
#include "vfo/lcm/auth.hpp"
#include "vfo/lcm/frame_guard.hpp"
#include "vfo/loop/tracking_loop.hpp"
#include "vfo_lcm/mtv3_wheel_cmd_t.hpp"
#include "vfo_lcm/station_command_ack_t.hpp"
#include "vfo_lcm/station_command_t.hpp"
#include "vfo_lcm/vfo_status_t.hpp"
#include "vfo_lcm/vision_pose_t.hpp"

namespace vfo {

/// Station parameters besides the loop's. Validated by the StationCore constructor.
struct StationParams {
  /// No valid frame for this long → zero command, FAULT [s]. Default and range are [lcm]
  /// watchdog_timeout's (LcmConfig and the field list, their one home); load_station_config()
  /// applies overrides.
  double watchdog_timeout = LcmConfig{}.watchdog_timeout;
  bool autostart = true;          ///< track from the first frame (false: wait for START)
  /// Identifies the configuration in the status: config_hash() of it (0: not given).
  std::int64_t config_hash = 0;
  /// FrameGuard's bounds ([station] in the TOML; StationGuardParams documents the fields).
  StationGuardParams guard{};
  /// Reference time at which the run ends ([experiment] warmup + duration) [s]; infinity: never
  /// (vision loss is then always a trip).
  double run_end = std::numeric_limits<double>::infinity();
  double frame_period = 1.0 / 64.0;  ///< [s] the camera's ([sensor] rate): the run-end tolerance
};

enum class StationState : std::int8_t {
  kIdle = vfo_lcm::vfo_status_t::STATE_IDLE,
  kRunning = vfo_lcm::vfo_status_t::STATE_RUNNING,
  kFault = vfo_lcm::vfo_status_t::STATE_FAULT,
  kWaiting = vfo_lcm::vfo_status_t::STATE_WAITING,  ///< running, before the first valid frame
};

/// FNV-1a 64-bit hash of a byte string.
std::int64_t fnv1a64(const char* data, std::size_t size) noexcept;
/// StationParams::config_hash of a configuration: fnv1a64 of its TOML as to_toml() writes it (the
/// text the station publishes on [lcm] config_channel), so equal configurations hash equal
/// whatever the file's spelling.
std::int64_t config_hash(const ExperimentConfig& config);

class StationCore {
 public:
  /// @throws std::invalid_argument on an invalid loop parameter, a null trajectory, a
  ///         watchdog_timeout outside [lcm] watchdog_timeout's range or a guard parameter out of
  ///         range (named).
  StationCore(std::shared_ptr<const Trajectory> trajectory, const TrackingLoopParams& loop_params,
              const StationParams& params = {});

  /// Raw bytes of one message on the vision channel, received at monotonic time `now` [s].
  /// Undecodable or foreign bytes and the frames FrameGuard ignores (kMalformed, kBadTime) are
  /// counted and answer nothing. Returns true when command() holds a new command to publish;
  /// status() is updated on every call. Never throws, never allocates.
  bool handle_vision(const void* data, int size, double now) noexcept;
  /// The same for an already decoded frame.
  bool handle_frame(const vfo_lcm::vision_pose_t& frame, double now) noexcept;
  bool handle_frame(const PoseFrame& frame, double now) noexcept;
  /// Raw bytes of one message on the station command channel. Returns true when a command is to
  /// be published (STOP publishes a zero command at once). Bad bytes are counted and ignored.
  /// Every call leaves the answer to publish in ack(): accepted, or refused and why.
  bool handle_station_command(const void* data, int size, double now) noexcept;
  bool handle_command(const vfo_lcm::station_command_t& command, double now) noexcept;
  /// A message on the station command channel that the transport's verifier refused (`why`, not
  /// kOk): nothing is applied; ack() refuses it, naming the command's sequence when the bytes
  /// (a plain message, or the payload of an envelope) decode as one.
  void refuse_command(AuthResult why, const void* data, int size) noexcept;
  /// The answer to the last operator command (station_command_ack_t).
  const vfo_lcm::station_command_ack_t& ack() const { return ack_; }
  /// Runs that ended normally: the vision stopped once the reference time had reached the end of
  /// the experiment ([experiment] warmup + duration, less 1.5 frame periods: the last frame of
  /// a run is one period before its end; see
  /// check_watchdog()). Not trips.
  std::int64_t runs_completed() const noexcept { return runs_completed_; }
  /// Ends of runs in which the loop tracked at least one frame: a STOP (command or stop()), a run
  /// completed, a FAULT entered (what the skid memory learned until the fault is still valid).
  /// The shell saves the skid map at each (StationMapKeeper): the core does no I/O.
  std::int64_t run_ends() const noexcept { return run_ends_; }
  /// The shell's count of skid maps written to [learning] save_file and of failed writes, shown
  /// in the status (map_saves, map_save_failures).
  void set_map_saves(std::int64_t saves, std::int64_t failures) noexcept {
    status_.map_saves = saves;
    status_.map_save_failures = failures;
  }

  /// Wall-clock watchdog, called often (every few ms). Returns true while no valid frame has
  /// arrived for more than watchdog_timeout (counted from the first call at first); status()
  /// then reports FAULT (a trip), or WAITING before the first valid frame (not a trip). The
  /// caller publishes watchdog_command() at its fixed rate meanwhile. Not a trip either: the
  /// station stopped (IDLE), or the last valid frame was the run's end (its reference time at
  /// least StationParams::run_end − 1.5 frame periods): the run is complete, counted in
  /// runs_completed(), and the station waits for the next run (WAITING; IDLE without autostart).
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
  void answer_without_loop(const PoseFrame& frame, bool stale) noexcept;
  void track(const PoseFrame& frame, double t, bool reinit) noexcept;
  void enter_fault() noexcept;
  /// Counts a run end if the loop tracked since the last one.
  void end_run() noexcept;
  void zero_command(std::int8_t source, std::int64_t frame_sequence, std::int64_t utime) noexcept;
  void publish_command() noexcept;
  void fill_status_from_loop() noexcept;
  void answer(const vfo_lcm::station_command_t* command, std::int8_t reason) noexcept;

  TrackingLoop loop_;
  StationParams params_;
  FrameGuard guard_;
  std::int64_t timeout_us_;        // [us] watchdog_timeout
  bool running_;
  bool fault_ = false;
  bool have_valid_ = false;        // a valid frame seen since the last (re)start or re-anchor
  bool seen_valid_ = false;        // a valid frame ever used: WAITING (not FAULT) before it
  bool reference_started_ = false; // t0 fixed since the last START
  bool reinit_pending_ = false;    // the clock was re-anchored: re-initialise at the next valid frame
  std::int64_t last_valid_utime_ = 0;  // [us]
  double last_valid_now_;          // [s] monotonic receive time of the last valid frame
  std::int64_t next_command_sequence_ = 0;
  vfo_lcm::mtv3_wheel_cmd_t command_{};
  vfo_lcm::vfo_status_t status_{};
  vfo_lcm::station_command_ack_t ack_{};
  double last_valid_tau_ = -std::numeric_limits<double>::infinity();  // [s] reference time
  std::int64_t runs_completed_ = 0;
  std::int64_t run_ends_ = 0;
  bool tracked_since_end_ = false;  // the loop stepped since the last run end
};

}  // namespace vfo
