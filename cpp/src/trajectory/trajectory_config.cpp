#include "vfo/trajectory/trajectory_config.hpp"

#include <stdexcept>

namespace vfo {

std::shared_ptr<const Trajectory> make_trajectory(const TrajectoryConfig& config) {
  if (config.type == "circle") return std::make_shared<CircleTrajectory>(config.circle);
  if (config.type == "line") return std::make_shared<LineTrajectory>(config.line);
  if (config.type == "sinusoid") return std::make_shared<SinusoidTrajectory>(config.sinusoid);
  if (config.type == "lemniscate") return std::make_shared<LemniscateTrajectory>(config.lemniscate);
  throw std::invalid_argument("TrajectoryConfig.type must be circle, line, sinusoid or lemniscate, got '" +
                              config.type + "'");
}

}  // namespace vfo
