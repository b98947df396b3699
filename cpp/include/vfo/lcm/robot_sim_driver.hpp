#pragma once
/// @file
/// The LCM side of vfo-robot-sim, in the shape of StationDriver: one LcmEndpoint, the command and
/// station-status subscriptions, the step loop (real time, or lock-step paced by `speed`) and the
/// status lines. All decisions are RobotSimCore's; this class only moves bytes, reads the
/// monotonic clock and paces.

#include <csignal>
#include <cstdint>
#include <string>

#include "vfo/config/experiment_config.hpp"
#include "vfo/lcm/lcm_endpoint.hpp"
#include "vfo/lcm/robot_sim_core.hpp"

struct _lcm_recv_buf_t;

namespace vfo {

struct RobotSimDriverOptions {
  LcmConfig lcm{};
  /// Frames at speed × 64 Hz of wall time: real time in [0.001, 1000], lock-step in [0, 1000]
  /// (0: unpaced, as fast as the station answers).
  double speed = 1.0;
  double print_period = 1.0;   ///< status line period on stderr; ≤ 0: no lines at all [s]
  std::string latency_report;  ///< if not empty, the core's latency report written here on exit
  /// "noise": frames from the noise model ([sensor]) on the vision channel; "synthetic": the true
  /// pose of each exposure on truth_channel, for vfo-vision --source synthetic to render.
  std::string camera = "noise";
  std::string truth_channel = "VISION_TRUTH";
};

/// Checks the options a robot in `lockstep` (or real time) runs with; returns `options`.
/// @throws std::invalid_argument on a bad option: `speed` out of range (`lockstep`: the robot's
///         mode), a bad or self-looping channel, an unwritable latency_report, an unknown camera.
const RobotSimDriverOptions& validated(const RobotSimDriverOptions& options, bool lockstep);

class RobotSimDriver {
 public:
  /// With lcm.key_file set, every message received is verified (vfo/lcm/auth.hpp) before the core
  /// sees it and every message published is sealed.
  /// @throws std::invalid_argument on a bad option (see validated()) or key_file,
  ///         std::runtime_error if LCM cannot open the URL or subscribe.
  RobotSimDriver(RobotSimCore& robot, const RobotSimDriverOptions& options);
  RobotSimDriver(const RobotSimDriver&) = delete;
  RobotSimDriver& operator=(const RobotSimDriver&) = delete;

  /// Steps the robot until `stop_flag` becomes non-zero (set by a signal handler) or the core has
  /// finished. Returns the process exit code (2: the latency report could not be written).
  int run(const volatile std::sig_atomic_t& stop_flag);

 private:
  /// The LCM handler of a subscription whose messages go to RobotSimCore::*Handle.
  template <bool (RobotSimCore::*Handle)(const void*, int, double) noexcept>
  static void on_message(const _lcm_recv_buf_t* rbuf, const char* channel, void* user);
  /// Waits up to `seconds` for LCM messages (at least 1 ms).
  void handle_for(double seconds);
  /// Real time: handles messages and runs the board watchdog until the next tick.
  void wait_for_tick(double next_tick, const volatile std::sig_atomic_t& stop_flag);
  void print_status(double t) const;
  void print_heartbeat_loss(double t);
  bool write_latency_report() const;

  RobotSimCore& robot_;
  RobotSimDriverOptions options_;
  LcmEndpoint lcm_;
  std::int64_t seen_losses_ = 0;  // heartbeat losses already printed
};

}  // namespace vfo
