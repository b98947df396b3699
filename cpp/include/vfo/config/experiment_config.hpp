#pragma once
/// @file
/// One TOML file describes a whole experiment or station run: robot, ground, sensor, filter
/// noises, gains, δ's, trajectory, schedule, seed, LCM. An unknown key or a bad value is rejected
/// with std::invalid_argument naming the key (e.g. "controller.k1"). configs/paper.toml holds
/// the paper's values; every key is optional and defaults to them.
///
/// Sections: [experiment] (seed, warmup, duration, warmup_compensation, compensation_on,
/// initial_offset), [trajectory] (type = circle | line | sinusoid | lemniscate, then that
/// trajectory's fields), [controller] (VfoParams), [loop] (use_filtered_pose, compensation),
/// [estimator], [filter.theta], [filter.position], [robot] (Mtv3Params), [wheels] (omega_max and,
/// when the controller's model differs from the robot, wheel_radius, track_width), [ground]
/// (preset, then overrides), [sensor] (VisionSensorParams), [lcm] (LcmConfig).

#include <cstdint>
#include <memory>
#include <string>

#include "vfo/sim/experiment.hpp"
#include "vfo/trajectory/trajectory.hpp"

namespace vfo {

/// Which trajectory and its parameters (only the one named by `type` is used).
struct TrajectoryConfig {
  std::string type = "circle";
  CircleParams circle{};
  LineParams line{};
  SinusoidParams sinusoid{};
  LemniscateParams lemniscate{};
};

/// LCM transport of the station and the simulated robot.
struct LcmConfig {
  std::string url = "udpm://239.255.76.67:7667?ttl=0";  ///< ttl=0: never leaves the host
  std::string vision_channel = "VISION_POSE";
  std::string command_channel = "MTV3_WHEEL_CMD";
  std::string status_channel = "VFO_STATUS";
  std::string station_command_channel = "VFO_COMMAND";
  std::string wheel_state_channel = "MTV3_WHEEL_STATE";
  double watchdog_timeout = 0.1;  ///< no valid frame for this long → zero command, FAULT [s]
};

struct ExperimentConfig {
  ExperimentParams experiment{};
  TrajectoryConfig trajectory{};
  LcmConfig lcm{};
  std::uint64_t seed = 1;
};

/// The paper's configuration (the same as configs/paper.toml).
ExperimentConfig default_experiment_config();
/// Parses TOML text. @throws std::invalid_argument naming the offending key (or the parse error).
ExperimentConfig parse_experiment_config(const std::string& toml_text);
/// Reads and parses a TOML file. @throws std::invalid_argument (file or key named).
ExperimentConfig load_experiment_config_file(const std::string& path);
/// Builds the trajectory named by `config.type`. @throws std::invalid_argument on a bad type/value.
std::shared_ptr<const Trajectory> make_trajectory(const TrajectoryConfig& config);
/// Constructs every component once so that a bad value fails now, naming its parameter.
void validate(const ExperimentConfig& config);

}  // namespace vfo
