#pragma once
/// @file
/// Parameters of one simulated experiment (experiment.hpp): the loop, the robot, the ground, the
/// camera and the Table 1 schedule, apart from the simulation itself.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "vfo/loop/tracking_loop.hpp"
#include "vfo/plant/ground.hpp"
#include "vfo/plant/mtv3_params.hpp"
#include "vfo/plant/vision_sensor_params.hpp"

namespace vfo {

/// Timing and compensator schedule. Times are measured from the end of the warm-up, so the
/// recorded trace shares Table 1's time axis (warm-up samples have t < 0).
struct ScheduleParams {
  double warmup = 10.0;    ///< warm-up with the compensator in `warmup_compensation` state [s]
  double duration = 80.0;  ///< recorded time after the warm-up [s]
  bool warmup_compensation = false;  ///< the paper keeps the compensator OFF for the first 10 s
  /// Intervals [start, end) with the compensator ON; outside them it is OFF. Table 1 by default.
  std::vector<std::pair<double, double>> compensation_on{{20.0, 40.0}, {60.0, 80.0}};
  /// Initial pose of the robot relative to the reference start [Δθ, Δx, Δy] [rad, m, m].
  Eigen::Vector3d initial_offset = Eigen::Vector3d::Zero();
  /// How the robot starts: "moving" with the reference's forward speed u2t(0) and yaw rate
  /// u1t(0) (the paper's runs start on the move), or "rest" (wheels and body still). Every shell
  /// (run_experiment, vfo-robot-sim) starts the plant through reset_plant_at_start().
  std::string start = "moving";
};

/// Everything an experiment needs besides the trajectory.
struct ExperimentParams {
  TrackingLoopParams loop{};
  Mtv3Params robot{};
  GroundParams ground = ground_preset("A");
  VisionSensorParams sensor{};
  ScheduleParams schedule{};
};

/// @throws std::invalid_argument naming the field if the schedule is invalid.
void validate_schedule(const ScheduleParams& schedule);

}  // namespace vfo
