#pragma once
/// @file
/// The LCM side of vfo-station: one LcmEndpoint, the vision and station-command subscriptions,
/// and a handle_timeout loop that runs the wall-clock vision watchdog and prints a status line.
/// It answers every operator command on lcm.command_ack_channel (StationCore::ack(); a command
/// the verifier refuses too, naming why) and publishes the config text on lcm.config_channel.
/// All decisions are StationCore's; this class only moves bytes and reads the monotonic clock
/// (for the watchdog and the latency telemetry, never for control). With learning on and
/// `[learning] save_file` set it writes the skid map at the end of each run (StationMapKeeper).

#include <csignal>
#include <cstdint>
#include <string>
#include <vector>

#include "vfo/config/experiment_config.hpp"
#include "vfo/lcm/auth.hpp"
#include "vfo/lcm/clock.hpp"
#include "vfo/lcm/lcm_endpoint.hpp"
#include "vfo/lcm/station_core.hpp"
#include "vfo/lcm/station_map.hpp"
#include "vfo_lcm/station_config_t.hpp"

struct _lcm_recv_buf_t;

namespace vfo {

inline constexpr double kMinFaultRate = 0.1;     ///< [Hz]
inline constexpr double kMaxFaultRate = 1000.0;  ///< [Hz]
inline constexpr double kPollPeriod = 0.005;     ///< longest sleep of the handle loop [s]

/// Milliseconds to pass lcm_handle_timeout() to sleep `seconds` without overshooting: rounded
/// down, 0 for a past deadline (or NaN), at most 60 s.
int poll_timeout_ms(double seconds) noexcept;

struct StationDriverOptions {
  LcmConfig lcm{};
  double fault_rate = 20.0;       ///< rate of the zero command while in FAULT [Hz, 0.1 to 1000]
  double print_period = 1.0;      ///< status line period on stderr; ≤ 0: none, and no event
                                  ///< lines (FAULT entered / left, recoveries) nor exit summary [s]
  std::string latency_report;     ///< if not empty, JSON latency statistics written here on exit
  std::size_t latency_capacity = 1u << 20;  ///< latencies kept for the report (preallocated)
  /// The station's whole configuration as to_toml() writes it, published on lcm.config_channel
  /// at start, after every accepted START and every config_period (so that a log started late
  /// carries it too); empty: to_toml() of the defaults is not assumed, nothing is published.
  std::string config_text;
  double config_period = 1.0;     ///< [s]; ≤ 0: only at start and on START
};

class StationDriver {
 public:
  /// With lcm.key_file set, every message received is verified (vfo/lcm/auth.hpp) before the core
  /// sees it — a rejected one is counted in the status (auth_*) and otherwise ignored — and every
  /// message published is sealed.
  /// @throws std::invalid_argument on a bad option (fault_rate out of range, a bad or self-looping
  ///         channel, an unwritable latency_report, a bad key_file), std::runtime_error if LCM
  ///         cannot open the URL.
  StationDriver(StationCore& core, const StationDriverOptions& options);
  StationDriver(const StationDriver&) = delete;
  StationDriver& operator=(const StationDriver&) = delete;

  /// Handles messages until `stop_flag` becomes non-zero (set by a signal handler), then
  /// publishes a zero stop command, writes the skid map if the run learned (a failed write is
  /// reported, not an error exit), publishes the final status and prints "stopped" (not a trip).
  /// Returns the process exit code (1: LCM receive error, 2: the latency report could not be
  /// written).
  int run(const volatile std::sig_atomic_t& stop_flag);

  /// Receive → command-published latencies recorded so far [s].
  const std::vector<double>& latencies() const { return latencies_; }

 private:
  static void on_vision(const _lcm_recv_buf_t* rbuf, const char* channel, void* user);
  static void on_station_command(const _lcm_recv_buf_t* rbuf, const char* channel, void* user);
  void publish_command();
  void publish_status();
  void publish_config();
  void publish_ack();
  void print_line(double now);
  /// One stderr line per watchdog trip, per return from FAULT and per loop recovery since the
  /// last call (compares the status counters with those last seen).
  void print_events();
  /// The exit summary on stderr: frames, drops, rejections, trips, recoveries, latency p50/p99.
  void print_summary() const;
  bool write_latency_report() const;

  StationCore& core_;
  StationDriverOptions options_;
  StationMapKeeper map_;
  LcmEndpoint lcm_;
  std::vector<double> latencies_;     // reserved once
  // Kernel arrival of the frame's datagram → command published: unlike latencies_ it includes
  // LCM's hand-over from its receive thread to the handle loop (telemetry only) [s].
  std::vector<double> socket_latencies_;
  double last_print_ = 0.0;
  std::int64_t last_print_frames_ = 0;
  std::int64_t seen_trips_ = 0;       // watchdog_trips already printed
  std::int64_t seen_recoveries_ = 0;  // recoveries already printed
  std::int64_t seen_stale_ = 0;       // stale_frames at the last print_events (the trip's cause)
  std::int64_t seen_nonfinite_ = 0;   // nonfinite_commands at the last print_events
  bool seen_fault_ = false;           // FAULT already printed (a return from it is printed once)
  std::int64_t seen_runs_completed_ = 0;  // runs_completed already printed
  double last_config_ = 0.0;          // [s] monotonic time of the last config message
  vfo_lcm::station_config_t config_message_{};  // built once: its text is options_.config_text
};

}  // namespace vfo
