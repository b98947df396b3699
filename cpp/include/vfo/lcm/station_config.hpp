#pragma once
/// @file
/// Building a StationCore from the experiment TOML format (vfo/config/experiment_config.hpp), the
/// same way vfo-station and the Python replay do, so that a replay runs the station's exact code.

#include <memory>
#include <optional>
#include <string>

#include "vfo/config/experiment_config.hpp"
#include "vfo/lcm/station_core.hpp"

namespace vfo {

/// Loads the TOML file at `path` (empty: default_experiment_config()), sets
/// `params.config_hash` to the FNV-1a hash of the file's text (0 for the defaults) and
/// `params.watchdog_timeout` to the file's [lcm] watchdog_timeout, overridden by
/// `watchdog_timeout` if given (checked as the key is, its range included), and `params.guard`
/// to the file's [station] table. This is the one override rule of every program and binding.
/// The file is read with read_config_text() (at most kMaxConfigBytes).
/// @throws std::invalid_argument on an unreadable or too large file or a bad key (named).
ExperimentConfig load_station_config(const std::string& path, StationParams& params,
                                     std::optional<double> watchdog_timeout = std::nullopt);

/// The station of `config` (its loop parameters and trajectory) with `params`.
/// @throws std::invalid_argument on an invalid parameter (named).
std::unique_ptr<StationCore> make_station_core(const ExperimentConfig& config,
                                               const StationParams& params);

}  // namespace vfo
