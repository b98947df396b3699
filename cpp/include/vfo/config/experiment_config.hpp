#pragma once
/// @file
/// One TOML file describes a whole experiment or station run: robot, ground, sensor, filter
/// noises, gains, δ's, trajectory, schedule, seed, LCM. An unknown key or a bad value is rejected
/// with std::invalid_argument naming the key (e.g. "controller.k1"). configs/paper.toml holds
/// the paper's values; every key is optional and defaults to them.
///
/// Sections: [experiment] (seed, warmup, duration, warmup_compensation, compensation_on,
/// initial_offset), [trajectory] (type = circle | line | sinusoid | lemniscate, then that
/// trajectory's fields), [controller] (kind = vfo | ramsete | ltv | kanayama | dfl, then that
/// law's gains), [loop] (use_filtered_pose, compensation),
/// [estimator], [filter.theta], [filter.position], [robot] (Mtv3Params), [wheels] (omega_max and,
/// when the controller's model differs from the robot, wheel_radius, track_width), [ground]
/// (preset, then overrides), [sensor] (VisionSensorParams), [lcm] (LcmConfig), [station]
/// (StationGuardParams), [vision] (vision::VisionParams; marker = led3 | apriltag, then its keys).

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "vfo/sim/experiment.hpp"
#include "vfo/trajectory/trajectory_config.hpp"
#include "vfo/vision/vision_params.hpp"

namespace vfo {

/// LCM transport of the station and the simulated robot.
struct LcmConfig {
  std::string url = "udpm://239.255.76.67:7667?ttl=0";  ///< ttl=0: never leaves the host
  std::string vision_channel = "VISION_POSE";
  std::string command_channel = "MTV3_WHEEL_CMD";
  std::string status_channel = "VFO_STATUS";
  std::string station_command_channel = "VFO_COMMAND";
  std::string wheel_state_channel = "MTV3_WHEEL_STATE";
  double watchdog_timeout = 0.1;  ///< no valid frame for this long → zero command, FAULT [s]
  /// Authenticated LCM (vfo/lcm/auth.hpp): a file of ≥ 32 raw key bytes; empty: off.
  std::string key_file;
};

/// The station's guards against bad frames (vfo-station, StationCore; issue 12): each frame is
/// checked against the last accepted one before it reaches the tracking loop. The defaults suit
/// the MTv3 (r ω_max = 1.6 m/s, 2 r ω_max / b = 48 rad/s) under a 64 Hz camera.
struct StationGuardParams {
  /// A frame whose utime is more than this ahead of the last accepted frame is rejected [s].
  double max_utime_step = 1.0;
  /// Rejected frames that form a consistent run this long (each a plausible step after the
  /// previous: 0 < Δutime ≤ max_utime_step, poses within the gate) are taken as the truth: the
  /// frame clock re-anchors on them or the loop re-initialises from them [frames, ≥ 2].
  int resync_frames = 5;
  double workspace_bound = 100.0;  ///< a pose with |x| or |y| beyond this is rejected [m]
  double theta_bound = 1e6;        ///< a heading with |θ| beyond this is rejected [rad]
  /// Innovation gate: a pose farther from the last accepted one than max_speed · Δt +
  /// gate_margin_position (or a heading change beyond max_yaw_rate · Δt + gate_margin_theta),
  /// Δt the frame time between them, is rejected.
  double max_speed = 2.0;              ///< [m/s]
  double max_yaw_rate = 50.0;          ///< [rad/s]
  double gate_margin_position = 0.1;   ///< [m] (noise and skid beyond the speed bound)
  double gate_margin_theta = 0.5;      ///< [rad]
  /// A frame that arrives more than this later than the frame clock predicts for its receive
  /// time (a backlog after a stall) answers with a zero command, FAULT [s].
  double max_frame_age = 0.1;
  /// Rate at which the best (utime − now) offset seen is forgotten [s/s, in [0, 1]]: a lasting
  /// increase ΔL of the latency is accepted after (ΔL − max_frame_age) / frame_clock_drift, and a
  /// stall of S lets frames up to max_frame_age + S · frame_clock_drift old through. (A camera or
  /// simulation slower than real time is never old: the age is also taken from the last frame.)
  double frame_clock_drift = 0.02;
};

/// @throws std::invalid_argument naming the field of `p` that is out of range and its value.
void validate(const StationGuardParams& p);

struct ExperimentConfig {
  ExperimentParams experiment{};
  TrajectoryConfig trajectory{};
  LcmConfig lcm{};
  StationGuardParams station{};
  vision::VisionParams vision{};  ///< [vision]: vfo-vision's camera and marker
  std::uint64_t seed = 1;
};

/// The defaults of every parameter struct: the paper's values, but the skid-slip observer as the
/// estimator (its defaults need no per-robot or per-ground tuning).
ExperimentConfig default_experiment_config();
/// The paper's experiment (configs/paper.toml): the defaults with the paper's estimator (29)–(33)
/// and its cautious coefficients, the law evaluated at the frame (no half-step prediction).
ExperimentConfig paper_experiment_config();
/// Parses TOML text. @throws std::invalid_argument naming the offending key (or the parse error).
ExperimentConfig parse_experiment_config(const std::string& toml_text);
/// Reads and parses a TOML file. @throws std::invalid_argument (file or key named).
ExperimentConfig load_experiment_config_file(const std::string& path);

/// Applies TOML text holding only the keys to change (dotted keys work: `controller.k1 = 2.5`,
/// `trajectory.type = "lemniscate"`) to `config`, with the same checks as the file reader: an
/// unknown key or a bad value is named and leaves `config` unchanged. A new trajectory type
/// selects that trajectory's own keys; a new ground preset resets the ground to it before any
/// ground key of the same text. The controller's wheel model keeps following the robot's
/// (`[wheels]` wheel_radius, track_width) unless it differed before or is set here.
/// @throws std::invalid_argument naming the key.
void apply_overrides(ExperimentConfig& config, const std::string& toml_text);

/// The configuration as TOML text, every key with its unit and meaning as a comment; parsing it
/// gives back `config` exactly (doubles in shortest round-trip form).
std::string to_toml(const ExperimentConfig& config);

/// A string as a TOML basic string (quoted, escaped).
std::string toml_quote(const std::string& s);
/// A double as a TOML float in the shortest form that reads back to the same bits (inf, nan too).
std::string toml_float(double x);

/// One configurable key, as the key table lists it.
struct ConfigKey {
  std::string key;            ///< dotted TOML key, e.g. "controller.k1"
  std::string type;           ///< float | integer | boolean | string | array
  std::string default_value;  ///< the paper's value, as TOML
  std::string unit;           ///< "-" for none
  std::string meaning;
  std::string applies_to;     ///< "" or the selector it belongs to, e.g. "type = lemniscate"
  std::string range;          ///< plausibility range, e.g. "(0.0, 1000.0]"; "" for none
  std::string range_why;      ///< why the range is what it is ("" for none)
};

/// Every key of the file format with its default (from default_experiment_config()), in file
/// order; the trajectory keys of every type.
std::vector<ConfigKey> config_keys();


/// config_keys() as a Markdown document (configs/README.md is this text).
std::string config_keys_markdown();
/// Constructs every component once so that a bad value fails now, naming its parameter, then
/// checks every numeric key against its plausibility range (config_keys() lists them).
/// @throws std::invalid_argument naming the key, its value and the range.
void validate(const ExperimentConfig& config);

}  // namespace vfo
