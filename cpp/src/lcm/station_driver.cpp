#include "vfo/lcm/station_driver.hpp"

#include <lcm/lcm.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "vfo/lcm/channels.hpp"
#include "vfo/util/validate.hpp"

namespace vfo {

namespace {

constexpr int kBufferSize = LcmEndpoint::kBufferSize;

const StationDriverOptions& validated(const StationDriverOptions& options) {
  require_in_range("fault_rate [Hz]", options.fault_rate, kMinFaultRate, kMaxFaultRate);
  const LcmConfig& c = options.lcm;
  validate_channels({{"vision_channel", c.vision_channel},
                     {"station_command_channel", c.station_command_channel}},
                    {{"command_channel", c.command_channel}, {"status_channel", c.status_channel}});
  if (!options.latency_report.empty()) require_writable_file("latency_report", options.latency_report);
  return options;
}

const char* state_name(std::int8_t state) {
  switch (state) {
    case vfo_lcm::vfo_status_t::STATE_IDLE: return "IDLE";
    case vfo_lcm::vfo_status_t::STATE_RUNNING: return "RUNNING";
    case vfo_lcm::vfo_status_t::STATE_FAULT: return "FAULT";
    case vfo_lcm::vfo_status_t::STATE_WAITING: return "WAITING";
    default: return "?";
  }
}

}  // namespace

StationDriver::StationDriver(StationCore& core, const StationDriverOptions& options)
    : core_(core), options_(validated(options)), map_(core, options.print_period > 0), lcm_(options.lcm) {
  if (const AuthCounters* counters = lcm_.auth_counters()) core_.set_auth_counters(*counters);
  // Preallocated and touched now (resize, then clear keeps the capacity), so that the buffers are
  // resident from the start and the RSS stays flat while they fill (the soak checks it).
  latencies_.resize(options.latency_capacity);
  latencies_.clear();
  socket_latencies_.clear();
  socket_latencies_.resize(options.latency_report.empty() ? 0 : options.latency_capacity);
  socket_latencies_.clear();
  // LCM drops the oldest queued messages of a subscription beyond its capacity (default 30);
  // every frame must reach the loop for the run to be a pure function of the frame sequence.
  config_message_.config_hash = core_.params().config_hash;
  config_message_.text = options_.config_text;
  lcm_.subscribe(options.lcm.vision_channel, &StationDriver::on_vision, this, 4096);
  lcm_.subscribe(options.lcm.station_command_channel, &StationDriver::on_station_command, this, 256);
}

void StationDriver::on_vision(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  auto* self = static_cast<StationDriver*>(user);
  const double received = monotonic_seconds();
  int size = rbuf->data_size > static_cast<std::uint32_t>(kBufferSize)
                 ? -1
                 : static_cast<int>(rbuf->data_size);
  const void* data = rbuf->data;
  // A rejected message publishes nothing (no answer to a stranger); the next status counts it.
  if (!self->lcm_.accept(self->core_, channel, data, size)) return;
  if (self->core_.handle_vision(data, size, received)) {
    self->publish_command();
    const double latency = monotonic_seconds() - received;
    self->core_.set_latency(latency);
    if (self->latencies_.size() < self->latencies_.capacity()) self->latencies_.push_back(latency);
    if (self->options_.print_period > 0) self->print_events();
    if (self->socket_latencies_.size() < self->socket_latencies_.capacity()) {
      // LCM stamps each datagram with the kernel's arrival time (SO_TIMESTAMP, CLOCK_REALTIME µs).
      self->socket_latencies_.push_back(1e-9 * static_cast<double>(realtime_nanoseconds() - 1000 * rbuf->recv_utime));
    }
  }
  self->publish_status();
}

void StationDriver::on_station_command(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  auto* self = static_cast<StationDriver*>(user);
  int size = rbuf->data_size > static_cast<std::uint32_t>(kBufferSize)
                 ? -1
                 : static_cast<int>(rbuf->data_size);
  const void* data = rbuf->data;
  if (!self->lcm_.accept(self->core_, channel, data, size)) {
    // Refused, and answered so (the sender learns why; nothing else is published).
    self->core_.refuse_command(self->lcm_.last_verdict(), data, size);
    self->publish_ack();
    return;
  }
  if (self->core_.handle_station_command(data, size, monotonic_seconds())) {
    self->publish_command();
  }
  self->publish_ack();
  self->publish_status();
  const auto& ack = self->core_.ack();
  if (ack.accepted && ack.command == vfo_lcm::station_command_t::START) self->publish_config();
}

namespace {

const char* command_name(std::int8_t command) {
  switch (command) {
    case vfo_lcm::station_command_t::START: return "START";
    case vfo_lcm::station_command_t::STOP: return "STOP";
    case vfo_lcm::station_command_t::COMPENSATION_ON: return "COMPENSATION_ON";
    case vfo_lcm::station_command_t::COMPENSATION_OFF: return "COMPENSATION_OFF";
    default: return "?";
  }
}

const char* reason_text(std::int8_t reason) {
  using A = vfo_lcm::station_command_ack_t;
  switch (reason) {
    case A::REASON_OK: return "accepted";
    case A::REASON_UNDECODABLE: return "refused: not a station_command_t";
    case A::REASON_UNKNOWN_COMMAND: return "refused: unknown command";
    case A::REASON_UNAUTHENTICATED: return "refused: not authenticated (no key)";
    case A::REASON_TRUNCATED: return "refused: envelope cut short";
    case A::REASON_WRONG_KEY: return "refused: sealed with another key";
    case A::REASON_BAD_TAG: return "refused: bad signature";
    case A::REASON_REPLAYED: return "refused: replayed (old or repeated counter)";
    default: return "refused";
  }
}

}  // namespace

void StationDriver::publish_ack() {
  const auto& ack = core_.ack();
  lcm_.publish(options_.lcm.command_ack_channel, ack);
  if (options_.print_period > 0) {
    std::fprintf(stderr, "[vfo-station] command %s (sequence %lld): %s\n", command_name(ack.command),
                 static_cast<long long>(ack.command_sequence), reason_text(ack.reason));
    if (ack.accepted && ack.command == vfo_lcm::station_command_t::STOP) {
      std::fprintf(stderr, "[vfo-station] stopped by the STOP command at frame %lld, t %.3f s\n",
                   static_cast<long long>(core_.status().frame_sequence), core_.status().t);
    }
  }
}

void StationDriver::publish_config() {
  last_config_ = monotonic_seconds();
  if (options_.config_text.empty()) return;
  config_message_.utime = realtime_utime();
  lcm_.publish_large(options_.lcm.config_channel, config_message_);
}

void StationDriver::publish_command() { lcm_.publish(options_.lcm.command_channel, core_.command()); }

void StationDriver::publish_status() { lcm_.publish(options_.lcm.status_channel, core_.status()); }

void StationDriver::print_line(double now) {
  const auto& s = core_.status();
  const double dt = now - last_print_;
  const double rate = dt > 0 ? static_cast<double>(s.frames_received - last_print_frames_) / dt : 0;
  std::fprintf(stderr,
               "[vfo-station] %-7s frames %lld (%.1f Hz) dropped %lld rejected %lld bad %lld | "
               "latency %.3f ms | |e*| %.4f m | comp %s | cmds %lld\n",
               state_name(s.state), static_cast<long long>(s.frames_received), rate,
               static_cast<long long>(s.frames_dropped), static_cast<long long>(s.frames_rejected),
               static_cast<long long>(s.decode_errors), 1e3 * s.last_latency, s.error_norm,
               s.compensation ? "ON" : "OFF", static_cast<long long>(s.commands_sent));
  last_print_ = now;
  last_print_frames_ = s.frames_received;
}

void StationDriver::print_events() {
  const auto& s = core_.status();
  const bool fault = s.state == vfo_lcm::vfo_status_t::STATE_FAULT;
  if (s.watchdog_trips > seen_trips_) {
    char cause[96];
    if (s.stale_frames > seen_stale_) {
      std::snprintf(cause, sizeof cause, "a frame older than the frame-age limit");
    } else if (s.nonfinite_commands > seen_nonfinite_) {
      std::snprintf(cause, sizeof cause, "a non-finite loop output");
    } else {
      std::snprintf(cause, sizeof cause, "no valid frame within %.3f s", s.watchdog_timeout);
    }
    std::fprintf(stderr, "[vfo-station] FAULT (trip %lld) after frame %lld, t %.3f s: %s; zero commands\n",
                 static_cast<long long>(s.watchdog_trips), static_cast<long long>(s.frame_sequence), s.t,
                 cause);
    seen_trips_ = s.watchdog_trips;
  }
  seen_stale_ = s.stale_frames;
  seen_nonfinite_ = s.nonfinite_commands;
  if (seen_fault_ && !fault) {
    std::fprintf(stderr, "[vfo-station] recovered from FAULT at frame %lld, t %.3f s: %s\n",
                 static_cast<long long>(s.frame_sequence), s.t, state_name(s.state));
  }
  seen_fault_ = fault;
  if (core_.runs_completed() > seen_runs_completed_) {
    std::fprintf(stderr, "[vfo-station] run complete after frame %lld, t %.3f s (the vision ended at the "
                 "experiment's end): stopped, %s\n", static_cast<long long>(s.frame_sequence), s.t,
                 s.state == vfo_lcm::vfo_status_t::STATE_IDLE ? "IDLE" : "waiting for the next run");
    seen_runs_completed_ = core_.runs_completed();
  }
  if (s.recoveries > seen_recoveries_) {
    std::fprintf(stderr, "[vfo-station] loop re-initialised (recovery %lld) at frame %lld, t %.3f s\n",
                 static_cast<long long>(s.recoveries), static_cast<long long>(s.frame_sequence), s.t);
    seen_recoveries_ = s.recoveries;
  }
}

void StationDriver::print_summary() const {
  const auto& s = core_.status();
  const LatencyStats lat = latency_stats(latencies_);
  std::fprintf(stderr,
               "[vfo-station] summary: frames %lld (accepted %lld, dropped %lld, rejected %lld, bad %lld, "
               "gaps %lld) | trips %lld, recoveries %lld | commands %lld | latency p50 %.3f ms, "
               "p99 %.3f ms over %zu frames\n",
               static_cast<long long>(s.frames_received), static_cast<long long>(s.frames_accepted),
               static_cast<long long>(s.frames_dropped), static_cast<long long>(s.frames_rejected),
               static_cast<long long>(s.decode_errors), static_cast<long long>(s.sequence_gaps),
               static_cast<long long>(s.watchdog_trips), static_cast<long long>(s.recoveries),
               static_cast<long long>(s.commands_sent), 1e3 * lat.median, 1e3 * lat.p99, lat.count);
  if (s.authenticated != 0) {
    std::fprintf(stderr,
                 "[vfo-station] authenticated LCM: accepted %lld, rejected: unauthenticated %lld, "
                 "truncated %lld, wrong key %lld, bad tag %lld, replayed %lld\n",
                 static_cast<long long>(s.auth_accepted), static_cast<long long>(s.auth_unauthenticated),
                 static_cast<long long>(s.auth_truncated), static_cast<long long>(s.auth_wrong_key),
                 static_cast<long long>(s.auth_bad_tag), static_cast<long long>(s.auth_replayed));
  }
}

int poll_timeout_ms(double seconds) noexcept {
  // Rounded down: the driver wakes at the deadline or before it (then polls again with 0 ms),
  // never after it.
  if (!(seconds > 0.0)) return 0;
  return seconds >= 60.0 ? 60000 : static_cast<int>(std::floor(seconds * 1e3));
}

int StationDriver::run(const volatile std::sig_atomic_t& stop_flag) {
  // The driver sleeps until the watchdog deadline (or the next zero command while in FAULT), at
  // most kPollPeriod, so that FAULT starts at the timeout itself.
  const double fault_period = 1.0 / options_.fault_rate;
  double next_fault_publish = 0.0;
  bool in_fault = false;
  last_print_ = monotonic_seconds();
  core_.check_watchdog(last_print_);
  publish_config();
  int rc = 0;
  while (stop_flag == 0) {
    const double now = monotonic_seconds();
    if (options_.config_period > 0 && now - last_config_ >= options_.config_period) publish_config();
    if (core_.check_watchdog(now)) {
      if (!in_fault || now >= next_fault_publish) {
        core_.watchdog_command(now);
        publish_command();
        publish_status();
        next_fault_publish = (in_fault ? next_fault_publish : now) + fault_period;
        if (next_fault_publish < now) next_fault_publish = now + fault_period;
      }
      in_fault = true;
      if (options_.print_period > 0) print_events();
    } else {
      in_fault = false;
    }
    if (options_.print_period > 0 && now - last_print_ >= options_.print_period) print_line(now);
    const double wake =
        std::min(now + kPollPeriod, in_fault ? next_fault_publish : core_.watchdog_deadline());
    const int r = lcm_.handle(poll_timeout_ms(wake - monotonic_seconds()));
    if (r < 0 && errno != EINTR) {
      std::fprintf(stderr, "[vfo-station] LCM receive error\n");
      rc = 1;
      break;
    }
    // A run ended in that message (STOP, FAULT, run complete) or in the watchdog check: its zero
    // command is out; now the map, then the status that counts it.
    if (map_.update()) publish_status();
  }
  core_.stop(monotonic_seconds());
  publish_command();
  map_.update();
  publish_status();
  if (options_.print_period > 0) {
    std::fprintf(stderr, "[vfo-station] stopped%s at frame %lld, t %.3f s\n", rc == 0 ? " by a signal" : "",
                 static_cast<long long>(core_.status().frame_sequence), core_.status().t);
    print_summary();
  }
  if (!options_.latency_report.empty() && !write_latency_report()) rc = 2;
  return rc;
}

bool StationDriver::write_latency_report() const {
  const LatencyStats s = latency_stats(latencies_);
  const LatencyStats k = latency_stats(socket_latencies_);
  std::FILE* f = std::fopen(options_.latency_report.c_str(), "w");
  if (f == nullptr) {
    std::fprintf(stderr, "vfo-station: latency_report: cannot write '%s'\n",
                 options_.latency_report.c_str());
    return false;
  }
  std::fprintf(f,
               "{\"what\": \"station receive -> command published\", \"count\": %zu, "
               "\"median_s\": %.9g, \"p99_s\": %.9g, \"max_s\": %.9g, "
               "\"socket_what\": \"kernel receive timestamp (SO_TIMESTAMP) -> command published\", "
               "\"socket_count\": %zu, \"socket_median_s\": %.9g, \"socket_p99_s\": %.9g, "
               "\"socket_max_s\": %.9g}\n",
               s.count, s.median, s.p99, s.max, k.count, k.median, k.p99, k.max);
  return std::fclose(f) == 0;
}

}  // namespace vfo
