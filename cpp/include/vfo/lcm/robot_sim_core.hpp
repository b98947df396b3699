#pragma once
/// @file
/// The simulated robot of the paper's Fig. 3 (MTv3 + overhead camera) without any transport, the
/// robot-side twin of StationCore: Mtv3Plant + VisionSensor + camera blackouts + the board's
/// command watchdog + lock-step bookkeeping + counters + conversion between the plant and the
/// LCM messages (vfo_lcm). vfo-robot-sim only moves bytes, reads the clock and paces.
///
/// Robot-side safety: a set-point beyond the loop's [wheels] omega_max is clamped to
/// ±omega_max (counted), a non-finite one is rejected (counted). The station's status messages
/// are its heartbeat: once one has arrived, no further one for heartbeat_timeout (checked by
/// check_watchdog() and waiting()) stops the wheels (heartbeat_losses counts it) and commands are
/// refused (commands_without_heartbeat) until the next status arrives — a station that died or
/// hangs cannot leave the robot obeying whoever else sends commands.
///
/// One step of simulated time k·T (T = 1/rate of the sensor) is
///   capture(now) → publish vision_pose() if it returned true, then wheel_state();
///   hand every received command to handle_command(); in real time call check_watchdog(now)
///   meanwhile, in lock-step wait while waiting(now);
///   advance().
/// The monotonic times passed in (`now`) feed only the watchdog, the lock-step wait and the
/// round-trip latency; the simulated trajectory is a pure function of the commands' bytes and the
/// step at which each arrives.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "vfo/lcm/auth.hpp"
#include "vfo/sim/experiment.hpp"
#include "vfo/trajectory/trajectory.hpp"
#include "vfo_lcm/mtv3_wheel_cmd_t.hpp"
#include "vfo_lcm/mtv3_wheel_state_t.hpp"
#include "vfo_lcm/vfo_status_t.hpp"
#include "vfo_lcm/vision_pose_t.hpp"

namespace vfo {

/// Longest time any RobotSimParams field may give: 10^9 s (32 years) [s].
inline constexpr double kMaxSimSeconds = 1e9;
/// Largest first-exposure utime: 2^62 us leaves 10^5 years before the int64 utime overflows [us].
inline constexpr std::int64_t kMaxStartUtime = std::int64_t{1} << 62;

/// Parameters of the simulated robot besides the plant's and the sensor's. Validated by the
/// RobotSimCore constructor (times in [0.001 s or 0, kMaxSimSeconds]).
struct RobotSimParams {
  double command_timeout = 0.1;  ///< board watchdog: no valid command for this long → wheels stopped [s]
  bool lockstep = false;         ///< wait for the command answering each frame instead of real time
  double lockstep_wait = 1.0;    ///< lock-step: longest wait for that command, then the wheels stop [s]
  /// No station status (heartbeat) for this long, once one has arrived → wheels stopped [s]
  double heartbeat_timeout = 0.5;
  /// Camera blackouts [start, start + duration) of simulated time: no vision message then [s].
  std::vector<std::pair<double, double>> blackouts{};
  double duration = 0.0;         ///< simulated time to run; 0 = unbounded [s]
  std::int64_t start_utime = 0;  ///< utime of the first exposure (t = 0) [us, 0 to kMaxStartUtime]
  std::size_t latency_capacity = 1u << 20;  ///< round-trip samples kept (preallocated)
};

/// What the robot has counted so far.
struct RobotSimCounters {
  std::int64_t frames_published = 0;   ///< vision messages prepared by capture()
  std::int64_t commands_received = 0;  ///< valid wheel commands applied to the plant
  std::int64_t bad_commands = 0;       ///< undecodable bytes or non-finite set-points: ignored
  std::int64_t command_timeouts = 0;   ///< times the watchdog (or the lock-step wait) stopped the wheels
  std::int64_t nonfinite_commands = 0; ///< set-points NaN or ±Inf: rejected (also in bad_commands)
  std::int64_t clamped_commands = 0;   ///< set-points beyond ±omega_max: applied clamped
  std::int64_t heartbeats = 0;         ///< station status messages received
  std::int64_t heartbeat_losses = 0;   ///< times no heartbeat for heartbeat_timeout stopped the wheels
  std::int64_t commands_without_heartbeat = 0;  ///< commands refused while the heartbeat is lost
  bool authenticated = false;          ///< authenticated LCM on: `auth` is the verifier's count
  AuthCounters auth{};                 ///< set by the transport (vfo-robot-sim), see auth.hpp
};

class RobotSimCore {
 public:
  /// Frames whose publish time is kept for the round-trip latency.
  static constexpr std::size_t kPublishRing = 1024;

  /// Builds the plant (experiment.robot, experiment.ground) and the camera (experiment.sensor,
  /// seeded by its `seed`) and puts the plant at the start of `trajectory` as
  /// reset_plant_at_start(experiment.schedule) says, with a zero set-point.
  /// @throws std::invalid_argument naming the parameter and its value (RobotSimParams, plant,
  ///         sensor or schedule).
  RobotSimCore(const Trajectory& trajectory, const ExperimentParams& experiment,
               const RobotSimParams& params = {});

  /// Exposes the frame of the current step (t = step · period()). Returns true when
  /// vision_pose() holds a message to publish: not while the camera is dark (blackout) or nothing
  /// has been delivered yet (sensor latency); a frame the camera dropped is published with
  /// valid = 0. The publish time `now` [s] is kept for the round-trip latency and, in lock-step,
  /// the frame becomes the awaited one. wheel_state() is prepared on every call.
  bool capture(double now) noexcept;

  /// Raw bytes of one message on the command channel, received at monotonic time `now` [s].
  /// Undecodable bytes or a non-finite set-point are counted (bad_commands) and ignored.
  /// Returns true when the command was applied to the plant.
  bool handle_command(const void* data, int size, double now) noexcept;
  /// The same for an already decoded command.
  bool handle_wheel_command(const vfo_lcm::mtv3_wheel_cmd_t& command, double now) noexcept;

  /// Raw bytes of one message on the station's status channel: a vfo_status_t is a heartbeat
  /// (other bytes are ignored). Returns true for a heartbeat.
  bool handle_status(const void* data, int size, double now) noexcept;
  /// A heartbeat of the station at `now`; clears a heartbeat loss.
  void handle_heartbeat(double now) noexcept;
  /// True while the heartbeat is lost (see the safety paragraph above).
  bool heartbeat_lost() const noexcept { return heartbeat_lost_; }
  /// Authenticated LCM: the transport's verifier counters (printed and in the latency report).
  void set_auth_counters(const AuthCounters& counters) noexcept;
  /// The largest set-point magnitude applied: the loop's [wheels] omega_max [rad/s].
  double omega_max() const noexcept { return omega_max_; }

  /// Real-time board watchdog, called often (every few ms). When no valid command has arrived for
  /// more than command_timeout (counted from the first call at first) the set-point becomes zero
  /// and command_timeouts counts once, until the next valid command. Returns watchdog_stopped().
  bool check_watchdog(double now) noexcept;

  /// Lock-step: true while the frame published in this step awaits its command and lockstep_wait
  /// has not passed since it was published. When the wait expires unanswered, the set-point
  /// becomes zero (counted once, as the watchdog) and false is returned. Always false in real time
  /// or when this step published no frame.
  bool waiting(double now) noexcept;
  /// Lock-step: monotonic time at which the current wait gives up [s].
  double wait_deadline() const noexcept { return wait_deadline_; }

  /// Integrates the plant over one period and moves to the next step.
  void advance() noexcept;

  /// True once the simulated time reached params().duration (never when it is 0).
  bool finished() const noexcept;

  const vfo_lcm::vision_pose_t& vision_pose() const noexcept { return vision_pose_; }
  const vfo_lcm::mtv3_wheel_state_t& wheel_state() const noexcept { return wheel_state_; }

  double period() const noexcept { return period_; }   ///< [s] vision period
  double time() const noexcept { return static_cast<double>(step_) * period_; }  ///< [s] simulated
  std::int64_t step() const noexcept { return step_; }
  bool watchdog_stopped() const noexcept { return watchdog_stopped_; }
  /// Lock-step: sequence of the frame whose command is awaited (-1 before the first frame).
  std::int64_t awaited_sequence() const noexcept { return awaited_sequence_; }
  /// Lock-step: the command answering awaited_sequence() has arrived.
  bool awaited_arrived() const noexcept { return awaited_arrived_; }
  const RobotSimCounters& counters() const noexcept { return counters_; }
  /// Frame published → its first command received, one sample per answered frame [s].
  const std::vector<double>& latencies() const noexcept { return latencies_; }
  /// The round-trip statistics and the counters as one JSON object (for --latency-report).
  std::string latency_report_json() const;

  const Mtv3Plant& plant() const noexcept { return plant_; }
  const VisionSensor& sensor() const noexcept { return sensor_; }
  const RobotSimParams& params() const noexcept { return params_; }

 private:
  bool dark(double t) const noexcept;
  void stop_wheels() noexcept;
  void check_heartbeat(double now) noexcept;
  void fill_wheel_state() noexcept;

  RobotSimParams params_;
  Mtv3Plant plant_;
  VisionSensor sensor_;
  double period_;
  std::int64_t step_ = 0;
  std::int64_t state_sequence_ = 0;
  double last_command_now_;           // [s] monotonic time of the last valid command (NaN: none yet)
  double omega_max_;                  // [rad/s] set-point bound
  double last_heartbeat_now_;         // [s] monotonic time of the last heartbeat (NaN: none yet)
  bool heartbeat_lost_ = false;
  bool watchdog_stopped_ = false;
  std::int64_t awaited_sequence_ = -1;
  bool awaited_arrived_ = false;
  bool published_ = false;            // this step published a frame
  double wait_deadline_ = 0.0;        // [s] monotonic
  std::array<double, kPublishRing> publish_now_{};        // [s] monotonic publish time
  std::array<std::int64_t, kPublishRing> publish_sequence_{};  // -1: free or already answered
  std::vector<double> latencies_;     // reserved once
  RobotSimCounters counters_{};
  vfo_lcm::vision_pose_t vision_pose_{};
  vfo_lcm::mtv3_wheel_state_t wheel_state_{};
};

}  // namespace vfo
