#pragma once
/// @file
/// StationMapKeeper: vfo-station keeps what its skid memory learned. At the end of each run
/// (StationCore::run_ends(): a STOP, a completed run, a FAULT, the shutdown) it writes the loop's
/// map to `[learning] save_file` with save_map_atomically() — a temporary beside it, checked, then
/// renamed, so a crash mid-write never leaves half a map and a failure keeps the previous file —
/// and reports the counts in the core's status (map_saves, map_save_failures). A failure is one
/// line on stderr, never an exception. The shell's I/O: the core only counts the run ends.

#include <cstdint>
#include <string>

#include "vfo/lcm/station_core.hpp"

namespace vfo {

class StationMapKeeper {
 public:
  /// Keeps core's map when its loop learns ([learning] enabled) and save_file is set; otherwise
  /// update() does nothing. `print`: a line on stderr for each map written (failures always).
  /// @throws std::invalid_argument if save_file cannot be written (map_path_problem(): checked at
  ///         start, so that a run's learning is not lost to a typo).
  explicit StationMapKeeper(StationCore& core, bool print = true);

  /// Writes the map if a run ended since the last call. Returns true when it wrote or tried
  /// (the status' counts changed: publish it).
  bool update();

  bool active() const { return !path_.empty(); }
  const std::string& path() const { return path_; }
  std::int64_t saves() const { return saves_; }
  std::int64_t failures() const { return failures_; }

 private:
  StationCore& core_;
  std::string path_;  // empty: nothing to keep
  bool print_;
  std::int64_t seen_ends_ = 0;
  std::int64_t saves_ = 0;
  std::int64_t failures_ = 0;
};

}  // namespace vfo
