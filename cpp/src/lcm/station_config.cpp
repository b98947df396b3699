#include "vfo/lcm/station_config.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vfo {

ExperimentConfig load_station_config(const std::string& path, StationParams& params) {
  if (path.empty()) {
    params.config_hash = 0;
    return default_experiment_config();
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read config file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  params.config_hash = fnv1a64(s.data(), s.size());
  return load_experiment_config_file(path);
}

std::unique_ptr<StationCore> make_station_core(const ExperimentConfig& config,
                                               const StationParams& params) {
  return std::make_unique<StationCore>(make_trajectory(config.trajectory), config.experiment.loop,
                                       params);
}

}  // namespace vfo
