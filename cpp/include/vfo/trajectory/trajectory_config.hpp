#pragma once
/// @file
/// Which reference trajectory a configuration names (`[trajectory] type`), and building it.

#include <array>
#include <memory>
#include <string>

#include "vfo/trajectory/trajectory.hpp"

namespace vfo {

/// The trajectory types, the values of TrajectoryConfig::type.
inline constexpr std::array<const char*, 4> kTrajectoryTypes{"circle", "line", "sinusoid", "lemniscate"};

/// Which trajectory and its parameters (only the one named by `type` is used).
struct TrajectoryConfig {
  std::string type = "circle";
  CircleParams circle{};
  LineParams line{};
  SinusoidParams sinusoid{};
  LemniscateParams lemniscate{};
};

/// Builds the trajectory named by `config.type`. @throws std::invalid_argument on a bad type/value.
std::shared_ptr<const Trajectory> make_trajectory(const TrajectoryConfig& config);

}  // namespace vfo
