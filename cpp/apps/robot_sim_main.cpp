// vfo-robot-sim: a simulated MTv3 and overhead camera on LCM (wheel commands in, 64 Hz vision
// frames and wheel states out), in real time or --lockstep. The behaviour is RobotSimCore's, the
// transport RobotSimDriver's; this program parses options and wires them.

#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "lcm_cli.hpp"
#include "realtime.hpp"
#include "vfo/config/experiment_config.hpp"
#include "vfo/lcm/clock.hpp"
#include "vfo/lcm/robot_sim_core.hpp"
#include "vfo/lcm/robot_sim_driver.hpp"

int main(int argc, char** argv) {
  const CLI::Validator kNonNegative(
      [](const std::string& text) { return text.rfind('-', 0) == 0 ? "must be >= 0, got " + text : std::string(); },
      "INT >= 0");
  CLI::App app{"vfo-robot-sim: simulated MTv3 robot and 64 Hz vision system on LCM"};
  app.set_version_flag("--version", "vfo-robot-sim " VFO_VERSION);
  vfo::cli::LcmCliOptions lcm_options;
  vfo::cli::add_lcm_options(app, lcm_options, vfo::cli::LcmRole::kRobot);
  std::string ground;
  double command_timeout_ms = 100.0, lockstep_wait_ms = 1000.0, heartbeat_timeout_ms = 500.0;
  std::vector<double> offset;
  std::vector<std::string> blackouts;
  std::int64_t seed = -1, start_utime = -1;
  vfo::RobotSimParams params;
  vfo::RobotSimDriverOptions options;
  app.add_option("--ground", ground, "ground preset A, B, C or adhesive (overrides [ground])");
  app.add_option("--seed", seed, "vision noise seed, >= 0 (default [experiment] seed)")->check(kNonNegative);
  app.add_option("--initial-offset", offset, "initial pose minus reference start: dtheta dx dy [rad m m]")
      ->expected(3);
  app.add_option("--duration", params.duration, "simulated time to run [s]; 0 = until SIGINT/SIGTERM");
  app.add_flag("--lockstep", params.lockstep, "wait for the command answering each frame (paced by --speed; 0: unpaced)");
  app.add_option("--speed", options.speed,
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
  app.add_option("--camera", options.camera,
                 "noise: frames from the noise model ([sensor]) on the vision channel; synthetic: the true "
                 "pose of each exposure on --truth-channel, for vfo-vision --source synthetic to render")
      ->check(CLI::IsMember({"noise", "synthetic"}))->capture_default_str();
  app.add_option("--truth-channel", options.truth_channel, "--camera synthetic: channel of the true poses")
      ->capture_default_str();
  vfo::cli::RealtimeOptions realtime;
  vfo::cli::add_realtime_options(app, realtime);
  if (const int rc = vfo::cli::parse_command_line(app, argc, argv, "vfo-robot-sim"); rc >= 0) return rc;

  try {
    vfo::ExperimentConfig config = lcm_options.config_path.empty()
                                       ? vfo::default_experiment_config()
                                       : vfo::load_experiment_config_file(lcm_options.config_path);
    vfo::cli::apply_lcm_options(lcm_options, config.lcm);
    vfo::cli::check_lcm_security(lcm_options, config.lcm);
    // Before --ground and --seed: an override re-derives the sensor seed from the file's.
    if (offset.size() == 3) vfo::cli::override_key(config, "--initial-offset", "experiment.initial_offset", offset);
    vfo::ExperimentParams& ex = config.experiment;
    if (!ground.empty()) ex.ground = vfo::ground_preset(ground);
    ex.sensor.seed = seed >= 0 ? static_cast<std::uint64_t>(seed) : config.seed;
    options.lcm = config.lcm;
    if (options.camera == "synthetic" && ex.sensor.latency_frames != 0) {
      // The truth must be the pose at the exposure it stamps; the delay is vfo-vision's own.
      throw std::invalid_argument("--camera synthetic needs [sensor] latency_frames = 0, got " +
                                  std::to_string(ex.sensor.latency_frames));
    }
    options.latency_report = lcm_options.latency_report;
    if (lcm_options.quiet) options.print_period = 0.0;
    vfo::validated(options, params.lockstep);  // before the robot's own checks, as always
    params.command_timeout = 1e-3 * command_timeout_ms;
    params.lockstep_wait = 1e-3 * lockstep_wait_ms;
    params.heartbeat_timeout = 1e-3 * heartbeat_timeout_ms;
    for (const auto& b : blackouts) params.blackouts.push_back(vfo::cli::parse_blackout(b));
    params.start_utime = start_utime >= 0 ? start_utime : vfo::realtime_utime();
    vfo::RobotSimCore robot(*vfo::make_trajectory(config.trajectory), ex, params);
    vfo::RobotSimDriver driver(robot, options);
    vfo::cli::apply_realtime(realtime, "vfo-robot-sim");
    return driver.run(vfo::cli::stop_on_signals());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vfo-robot-sim: %s\n", e.what());
    return 2;
  }
}
