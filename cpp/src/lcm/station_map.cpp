#include "vfo/lcm/station_map.hpp"

#include <cstdio>
#include <stdexcept>

#include "vfo/estimation/skid_map_file.hpp"

namespace vfo {

StationMapKeeper::StationMapKeeper(StationCore& core, bool print)
    : core_(core), print_(print), seen_ends_(core.run_ends()) {
  const LearningParams& learning = core.loop().params().learning;
  if (learning.enabled) path_ = learning.save_file;
  if (!path_.empty()) {
    if (const std::string why = map_path_problem(path_); !why.empty()) {
      throw std::invalid_argument("[learning] save_file '" + path_ + "': " + why);
    }
  }
}

bool StationMapKeeper::update() {
  const std::int64_t ends = core_.run_ends();
  if (ends == seen_ends_) return false;
  seen_ends_ = ends;
  if (!active()) return false;
  const MapSaveResult r = save_map_atomically(core_.loop().memory(), path_);
  if (r.ok) {
    ++saves_;
    if (print_) {
      std::fprintf(stderr, "[vfo-station] skid map saved to '%s' (run end %lld, frame %lld)\n", path_.c_str(),
                   static_cast<long long>(ends), static_cast<long long>(core_.status().frame_sequence));
    }
  } else {
    ++failures_;
    std::fprintf(stderr, "[vfo-station] %s\n", r.error.c_str());
  }
  core_.set_map_saves(saves_, failures_);
  return true;
}

}  // namespace vfo
