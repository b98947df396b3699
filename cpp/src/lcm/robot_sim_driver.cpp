#include "vfo/lcm/robot_sim_driver.hpp"

#include <lcm/lcm.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "vfo/lcm/channels.hpp"
#include "vfo/lcm/clock.hpp"

namespace vfo {

const RobotSimDriverOptions& validated(const RobotSimDriverOptions& options, bool lockstep) {
  const double speed = options.speed;
  if (!(speed >= 0.0 && speed <= 1000.0) || (!lockstep && speed < 1e-3)) {
    std::ostringstream what;
    what << "--speed must be in [0.001, 1000] (0 too with --lockstep), got " << speed;
    throw std::invalid_argument(what.str());
  }
  const LcmConfig& c = options.lcm;
  validate_channels({{"command_channel", c.command_channel}, {"status_channel", c.status_channel}},
                    {{"vision_channel", c.vision_channel}, {"wheel_state_channel", c.wheel_state_channel}});
  if (!options.latency_report.empty()) require_writable_file("latency_report", options.latency_report);
  if (options.camera != "noise" && options.camera != "synthetic") {
    throw std::invalid_argument("camera must be 'noise' or 'synthetic', got '" + options.camera + "'");
  }
  if (options.camera == "synthetic") validate_channels({{"truth_channel", options.truth_channel}}, {});
  return options;
}

RobotSimDriver::RobotSimDriver(RobotSimCore& robot, const RobotSimDriverOptions& options)
    : robot_(robot), options_(validated(options, robot.params().lockstep)), lcm_(options.lcm) {
  if (const AuthCounters* counters = lcm_.auth_counters()) robot_.set_auth_counters(*counters);
  lcm_.subscribe(options.lcm.command_channel, &on_message<&RobotSimCore::handle_command>, this);
  lcm_.subscribe(options.lcm.status_channel, &on_message<&RobotSimCore::handle_status>, this);
}

template <bool (RobotSimCore::*Handle)(const void*, int, double) noexcept>
void RobotSimDriver::on_message(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  auto* self = static_cast<RobotSimDriver*>(user);
  int size = static_cast<int>(std::min<std::uint32_t>(rbuf->data_size, INT_MAX));
  const void* data = rbuf->data;
  if (!self->lcm_.accept(self->robot_, channel, data, size)) return;
  (self->robot_.*Handle)(data, size, monotonic_seconds());
}

void RobotSimDriver::handle_for(double seconds) {
  lcm_.handle(std::max(1, static_cast<int>(std::ceil(seconds * 1e3))));
}

void RobotSimDriver::wait_for_tick(double next_tick, const volatile std::sig_atomic_t& stop_flag) {
  for (;;) {
    const double now = monotonic_seconds();
    robot_.check_watchdog(now);
    const double left = next_tick - now;
    if (left <= 0.0 || stop_flag != 0) break;
    handle_for(std::min(left, 0.005));
  }
}

int RobotSimDriver::run(const volatile std::sig_atomic_t& stop_flag) {
  const LcmConfig& lc = options_.lcm;
  const bool lockstep = robot_.params().lockstep;
  const bool print = options_.print_period > 0;
  std::fprintf(stderr, "[vfo-robot-sim] %s: %s -> %s, ground %s, %s%s\n", lc.url.c_str(),
               lc.command_channel.c_str(), lc.vision_channel.c_str(), robot_.plant().ground().name.c_str(),
               lockstep ? "lock-step" : "real time", lcm_.authenticated() ? ", authenticated LCM" : "");
  const double speed = options_.speed;
  const double tick = speed > 0.0 ? robot_.period() / speed : 0.0;  // [s] wall time per frame
  double next_tick = monotonic_seconds();
  robot_.check_watchdog(next_tick);  // the command timeout counts from now
  double last_print = next_tick;
  while (stop_flag == 0 && !robot_.finished()) {
    if (robot_.capture(monotonic_seconds())) {
      if (options_.camera == "synthetic") {
        // The true pose at this exposure; vfo-vision renders, detects and publishes the frame.
        vfo_lcm::vision_pose_t truth = robot_.vision_pose();
        const Eigen::Vector3d q = robot_.plant().pose();
        truth.theta = q[0];
        truth.x = q[1];
        truth.y = q[2];
        truth.valid = 1;
        truth.quality = 1.0f;
        lcm_.publish(options_.truth_channel, truth);
      } else {
        lcm_.publish(lc.vision_channel, robot_.vision_pose());
      }
    }
    lcm_.publish(lc.wheel_state_channel, robot_.wheel_state());
    if (lockstep) {
      for (double now = monotonic_seconds(); stop_flag == 0 && robot_.waiting(now); now = monotonic_seconds()) {
        handle_for(robot_.wait_deadline() - now);
      }
      if (speed > 0.0) {
        // Paced lock-step: bursts of thousands of messages a second overflow the UDP receive
        // buffers of other listeners (lcm-logger) and they lose messages.
        next_tick += tick;
        sleep_until(next_tick);
      }
    } else {
      next_tick += tick;
      wait_for_tick(next_tick, stop_flag);
      if (monotonic_seconds() - next_tick > 0.5) next_tick = monotonic_seconds();  // fell behind
      sleep_until(next_tick);
    }
    const double t = robot_.time();
    robot_.advance();
    const double now = monotonic_seconds();
    // Checked every frame against the wall clock, so a line comes about once a period at any
    // speed, 0 (unpaced lock-step) included.
    if (print) print_heartbeat_loss(t);
    if (print && now - last_print >= options_.print_period) {
      print_status(t);
      last_print = now;
    }
  }
  if (print) print_status(robot_.time());  // the last line: where the run ended
  return !options_.latency_report.empty() && !write_latency_report() ? 2 : 0;
}

void RobotSimDriver::print_heartbeat_loss(double t) {
  const std::int64_t losses = robot_.counters().heartbeat_losses;
  if (losses <= seen_losses_) return;
  seen_losses_ = losses;
  std::fprintf(stderr, "[vfo-robot-sim] t %.2f s: no station heartbeat on %s for %.3f s: wheels stopped "
               "(loss %lld)\n", t, options_.lcm.status_channel.c_str(), robot_.params().heartbeat_timeout,
               static_cast<long long>(seen_losses_));
}

void RobotSimDriver::print_status(double t) const {
  const Eigen::Vector3d q = robot_.plant().pose();
  const RobotSimCounters& c = robot_.counters();
  char auth[160] = "";
  if (c.authenticated) {
    std::snprintf(auth, sizeof auth,
                  " | auth ok %lld, rejected %lld (none %lld, cut %lld, key %lld, tag %lld, replay %lld)",
                  static_cast<long long>(c.auth.accepted), static_cast<long long>(c.auth.rejected()),
                  static_cast<long long>(c.auth.unauthenticated), static_cast<long long>(c.auth.truncated),
                  static_cast<long long>(c.auth.wrong_key), static_cast<long long>(c.auth.bad_tag),
                  static_cast<long long>(c.auth.replayed));
  }
  std::fprintf(stderr,
               "[vfo-robot-sim] t %.2f s | frames %lld | commands %lld (bad %lld, non-finite %lld, "
               "clamped %lld) | timeouts %lld%s | heartbeat losses %lld%s (refused %lld)%s | "
               "q [%.3f %.3f %.3f]\n",
               t, static_cast<long long>(c.frames_published),
               static_cast<long long>(c.commands_received), static_cast<long long>(c.bad_commands),
               static_cast<long long>(c.nonfinite_commands), static_cast<long long>(c.clamped_commands),
               static_cast<long long>(c.command_timeouts), robot_.watchdog_stopped() ? " STOPPED" : "",
               static_cast<long long>(c.heartbeat_losses), robot_.heartbeat_lost() ? " LOST" : "",
               static_cast<long long>(c.commands_without_heartbeat), auth, q[0], q[1], q[2]);
}

bool RobotSimDriver::write_latency_report() const {
  std::FILE* f = std::fopen(options_.latency_report.c_str(), "w");
  if (f == nullptr || std::fputs(robot_.latency_report_json().c_str(), f) < 0 || std::fclose(f) != 0) {
    std::fprintf(stderr, "vfo-robot-sim: latency_report: cannot write '%s'\n",
                 options_.latency_report.c_str());
    return false;
  }
  return true;
}

}  // namespace vfo
