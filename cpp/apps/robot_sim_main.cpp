// vfo-robot-sim: a simulated MTv3 and overhead camera on LCM. Wheel commands in; vision frames
// (VisionSensor, 64 Hz) and wheel states out; the C++ Mtv3Plant integrates in between. Real time
// by default; --lockstep waits for the command answering each frame, paced at --speed × 64 Hz
// (--speed 0: unpaced, as fast as the station answers).
// The behaviour is RobotSimCore's (vfo/lcm/robot_sim_core.hpp); this program parses options,
// moves bytes, reads the clock and paces.

#include <lcm/lcm.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "lcm_cli.hpp"
#include "realtime.hpp"
#include "vfo/config/experiment_config.hpp"
#include "vfo/lcm/auth.hpp"
#include "vfo/lcm/channels.hpp"
#include "vfo/lcm/clock.hpp"
#include "vfo/lcm/robot_sim_core.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

constexpr int kBufferSize = 4096;  // larger than every vfo_lcm message

/// What the LCM handlers need: the core and, with authenticated LCM, the verifier.
struct Receiver {
  vfo::RobotSimCore* robot = nullptr;
  std::optional<vfo::LcmVerifier> verifier;

  /// Verifies in place (data, size become the message inside the envelope); false: rejected.
  bool accept(const char* channel, const void*& data, int& size) {
    if (!verifier) return true;
    const std::uint8_t* payload = nullptr;
    int payload_size = 0;
    const vfo::AuthResult r = verifier->verify(channel, data, size, static_cast<std::uint64_t>(vfo::realtime_utime()), payload,
                                                 payload_size);
    robot->set_auth_counters(verifier->counters());
    if (r != vfo::AuthResult::kOk) return false;
    data = payload;
    size = payload_size;
    return true;
  }
};

void on_command(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  auto* receiver = static_cast<Receiver*>(user);
  int size = static_cast<int>(std::min<std::uint32_t>(rbuf->data_size, INT_MAX));
  const void* data = rbuf->data;
  if (receiver->accept(channel, data, size)) receiver->robot->handle_command(data, size, vfo::monotonic_seconds());
}

void on_status(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  auto* receiver = static_cast<Receiver*>(user);
  int size = static_cast<int>(std::min<std::uint32_t>(rbuf->data_size, INT_MAX));
  const void* data = rbuf->data;
  if (receiver->accept(channel, data, size)) receiver->robot->handle_status(data, size, vfo::monotonic_seconds());
}

/// "START:DURATION" [s of simulated time]; the values are validated by RobotSimCore.
std::pair<double, double> parse_blackout(const std::string& s) {
  const auto colon = s.find(':');
  try {
    if (colon != std::string::npos) return {std::stod(s.substr(0, colon)), std::stod(s.substr(colon + 1))};
  } catch (const std::logic_error&) {
  }
  throw std::invalid_argument("--blackout expects START:DURATION, got '" + s + "'");
}

/// Waits up to `seconds` for LCM messages (at least 1 ms).
void handle_for(lcm_t* lcm, double seconds) {
  lcm_handle_timeout(lcm, std::max(1, static_cast<int>(std::ceil(seconds * 1e3))));
}

template <typename Msg>
void publish(lcm_t* lcm, const std::string& channel, const Msg& msg, vfo::LcmSigner* signer,
             std::vector<std::uint8_t>& buffer) {
  const int n = vfo::encode_message(msg, signer, channel.c_str(), buffer.data(), static_cast<int>(buffer.size()));
  if (n > 0) lcm_publish(lcm, channel.c_str(), buffer.data(), static_cast<unsigned>(n));
}

}  // namespace

int main(int argc, char** argv) {
  const CLI::Validator kNonNegative(
      [](const std::string& text) { return text.rfind('-', 0) == 0 ? "must be >= 0, got " + text : std::string(); },
      "INT >= 0");
  CLI::App app{"vfo-robot-sim: simulated MTv3 robot and 64 Hz vision system on LCM"};
  app.set_version_flag("--version", "vfo-robot-sim " VFO_VERSION);
  vfo::cli::LcmCliOptions lcm_options;
  vfo::cli::add_lcm_options(app, lcm_options, vfo::cli::LcmRole::kRobot);
  std::string ground;
  double command_timeout_ms = 100.0, lockstep_wait_ms = 1000.0, speed = 1.0, heartbeat_timeout_ms = 500.0;
  std::vector<double> offset;
  std::vector<std::string> blackouts;
  std::int64_t seed = -1, start_utime = -1;
  std::string camera = "noise", truth_channel = "VISION_TRUTH";
  vfo::RobotSimParams params;
  app.add_option("--ground", ground, "ground preset A, B, C or adhesive (overrides [ground])");
  app.add_option("--seed", seed, "vision noise seed, >= 0 (default [experiment] seed)")
      ->check(kNonNegative);
  app.add_option("--initial-offset", offset, "initial pose minus reference start: dtheta dx dy [rad m m]")
      ->expected(3);
  app.add_option("--duration", params.duration, "simulated time to run [s]; 0 = until SIGINT/SIGTERM");
  app.add_flag("--lockstep", params.lockstep, "wait for the command answering each frame (paced by --speed; 0: unpaced)");
  app.add_option("--speed", speed,
                 "frames at speed × 64 Hz of wall time (real time: > 0; lock-step: 0 = unpaced)")
      ->capture_default_str();
  app.add_option("--lockstep-wait-ms", lockstep_wait_ms, "lock-step: longest wait for a command [ms]")
      ->capture_default_str();
  app.add_option("--command-timeout-ms", command_timeout_ms,
                 "board watchdog: no command for this long stops the wheels [ms]")->capture_default_str();
  app.add_option("--heartbeat-timeout-ms", heartbeat_timeout_ms,
                 "no station status for this long, once one arrived, stops the wheels [ms]")->capture_default_str();
  app.add_option("--blackout", blackouts, "START:DURATION [s]: the camera publishes nothing then (repeatable)");
  app.add_option("--start-utime", start_utime, "utime of the first exposure [us], >= 0 (default: wall clock)")
      ->check(kNonNegative);
  app.add_option("--camera", camera,
                 "noise: frames from the noise model ([sensor]) on the vision channel; synthetic: the true "
                 "pose of each exposure on --truth-channel, for vfo-vision --source synthetic to render")
      ->check(CLI::IsMember({"noise", "synthetic"}))->capture_default_str();
  app.add_option("--truth-channel", truth_channel, "--camera synthetic: channel of the true poses")
      ->capture_default_str();
  vfo::cli::RealtimeOptions realtime;
  vfo::cli::add_realtime_options(app, realtime);
  if (const int rc = vfo::cli::parse_command_line(app, argc, argv, "vfo-robot-sim"); rc >= 0) return rc;

  lcm_t* lcm = nullptr;
  try {
    vfo::ExperimentConfig config = lcm_options.config_path.empty()
                                       ? vfo::default_experiment_config()
                                       : vfo::load_experiment_config_file(lcm_options.config_path);
    vfo::LcmConfig& lc = config.lcm;
    vfo::cli::apply_lcm_options(lcm_options, lc);
    vfo::ExperimentParams& ex = config.experiment;
    if (!ground.empty()) ex.ground = vfo::ground_preset(ground);
    ex.sensor.seed = seed >= 0 ? static_cast<std::uint64_t>(seed) : config.seed;
    if (offset.size() == 3) ex.schedule.initial_offset = Eigen::Vector3d(offset[0], offset[1], offset[2]);
    if (!(speed >= 0.0 && speed <= 1000.0) || (!params.lockstep && speed < 1e-3)) {
      std::ostringstream what;
      what << "--speed must be in [0.001, 1000] (0 too with --lockstep), got " << speed;
      throw std::invalid_argument(what.str());
    }
    vfo::validate_channels({{"command_channel", lc.command_channel}, {"status_channel", lc.status_channel}},
                           {{"vision_channel", lc.vision_channel},
                            {"wheel_state_channel", lc.wheel_state_channel}});
    if (!lcm_options.latency_report.empty()) {
      vfo::require_writable_file("latency_report", lcm_options.latency_report);
    }
    const bool synthetic = camera == "synthetic";
    if (synthetic && ex.sensor.latency_frames != 0) {
      // The truth must be the pose at the exposure it stamps; the delay is vfo-vision's own.
      throw std::invalid_argument("--camera synthetic needs [sensor] latency_frames = 0, got " +
                                  std::to_string(ex.sensor.latency_frames));
    }
    params.command_timeout = 1e-3 * command_timeout_ms;
    params.lockstep_wait = 1e-3 * lockstep_wait_ms;
    params.heartbeat_timeout = 1e-3 * heartbeat_timeout_ms;
    for (const auto& b : blackouts) params.blackouts.push_back(parse_blackout(b));
    params.start_utime = start_utime >= 0 ? start_utime : vfo::realtime_utime();
    vfo::RobotSimCore robot(*vfo::make_trajectory(config.trajectory), ex, params);
    Receiver receiver;
    receiver.robot = &robot;
    std::optional<vfo::LcmSigner> signer;
    if (!lc.key_file.empty()) {
      const vfo::LcmAuthKey key = vfo::load_lcm_key(lc.key_file);
      signer.emplace(key);
      receiver.verifier.emplace(key);
      robot.set_auth_counters(receiver.verifier->counters());
    }
    vfo::LcmSigner* const sign = signer ? &*signer : nullptr;

    lcm = lcm_create(lc.url.c_str());
    if (lcm == nullptr) throw std::runtime_error("LCM: cannot open URL '" + lc.url + "'");
    for (const auto& [channel, handler] : {std::pair{&lc.command_channel, &on_command},
                                           std::pair{&lc.status_channel, &on_status}}) {
      if (lcm_subscribe(lcm, channel->c_str(), handler, &receiver) == nullptr) {
        throw std::runtime_error("LCM: cannot subscribe to '" + *channel + "'");
      }
    }
    vfo::cli::apply_realtime(realtime, "vfo-robot-sim");

    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaction(sig, &sa, nullptr);

    std::vector<std::uint8_t> buffer(kBufferSize);
    std::fprintf(stderr, "[vfo-robot-sim] %s: %s -> %s, ground %s, %s%s\n", lc.url.c_str(),
                 lc.command_channel.c_str(), lc.vision_channel.c_str(), ex.ground.name.c_str(),
                 params.lockstep ? "lock-step" : "real time", sign != nullptr ? ", authenticated LCM" : "");
    const double tick = speed > 0.0 ? robot.period() / speed : 0.0;  // [s] wall time per frame
    double next_tick = vfo::monotonic_seconds();
    robot.check_watchdog(next_tick);  // the command timeout counts from now
    double last_print = next_tick;
    std::int64_t seen_losses = 0;  // heartbeat losses already printed
    const auto print_status = [&](double t) {
      const Eigen::Vector3d q = robot.plant().pose();
      const vfo::RobotSimCounters& c = robot.counters();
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
                   static_cast<long long>(c.command_timeouts), robot.watchdog_stopped() ? " STOPPED" : "",
                   static_cast<long long>(c.heartbeat_losses), robot.heartbeat_lost() ? " LOST" : "",
                   static_cast<long long>(c.commands_without_heartbeat), auth, q[0], q[1], q[2]);
    };
    while (g_stop == 0 && !robot.finished()) {
      if (robot.capture(vfo::monotonic_seconds())) {
        if (synthetic) {
          // The true pose at this exposure; vfo-vision renders, detects and publishes the frame.
          vfo_lcm::vision_pose_t truth = robot.vision_pose();
          const Eigen::Vector3d q = robot.plant().pose();
          truth.theta = q[0];
          truth.x = q[1];
          truth.y = q[2];
          truth.valid = 1;
          truth.quality = 1.0f;
          publish(lcm, truth_channel, truth, sign, buffer);
        } else {
          publish(lcm, lc.vision_channel, robot.vision_pose(), sign, buffer);
        }
      }
      publish(lcm, lc.wheel_state_channel, robot.wheel_state(), sign, buffer);
      if (params.lockstep) {
        for (double now = vfo::monotonic_seconds(); g_stop == 0 && robot.waiting(now);
             now = vfo::monotonic_seconds()) {
          handle_for(lcm, robot.wait_deadline() - now);
        }
        if (speed > 0.0) {
          // Paced lock-step: bursts of thousands of messages a second overflow the UDP receive
          // buffers of other listeners (lcm-logger) and they lose messages.
          next_tick += tick;
          vfo::sleep_until(next_tick);
        }
      } else {
        next_tick += tick;
        for (;;) {
          const double now = vfo::monotonic_seconds();
          robot.check_watchdog(now);
          const double left = next_tick - now;
          if (left <= 0.0 || g_stop != 0) break;
          handle_for(lcm, std::min(left, 0.005));
        }
        if (vfo::monotonic_seconds() - next_tick > 0.5) next_tick = vfo::monotonic_seconds();  // fell behind
        vfo::sleep_until(next_tick);
      }
      const double t = robot.time();
      robot.advance();
      const double now = vfo::monotonic_seconds();
      // Checked every frame against the wall clock, so a line comes about once a second at any
      // --speed, 0 (unpaced lock-step) included.
      if (!lcm_options.quiet && robot.counters().heartbeat_losses > seen_losses) {
        seen_losses = robot.counters().heartbeat_losses;
        std::fprintf(stderr, "[vfo-robot-sim] t %.2f s: no station heartbeat on %s for %.3f s: wheels stopped "
                     "(loss %lld)\n", t, lc.status_channel.c_str(), params.heartbeat_timeout,
                     static_cast<long long>(seen_losses));
      }
      if (!lcm_options.quiet && now - last_print >= 1.0) {
        print_status(t);
        last_print = now;
      }
    }
    if (!lcm_options.quiet) print_status(robot.time());  // the last line: where the run ended
    int rc = 0;
    if (!lcm_options.latency_report.empty()) {
      std::FILE* f = std::fopen(lcm_options.latency_report.c_str(), "w");
      if (f == nullptr || std::fputs(robot.latency_report_json().c_str(), f) < 0 || std::fclose(f) != 0) {
        std::fprintf(stderr, "vfo-robot-sim: latency_report: cannot write '%s'\n",
                     lcm_options.latency_report.c_str());
        rc = 2;
      }
    }
    lcm_destroy(lcm);
    return rc;
  } catch (const std::exception& e) {
    if (lcm != nullptr) lcm_destroy(lcm);
    std::fprintf(stderr, "vfo-robot-sim: %s\n", e.what());
    return 2;
  }
}
