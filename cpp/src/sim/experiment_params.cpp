#include "vfo/sim/experiment_params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "vfo/util/validate.hpp"

namespace vfo {

void validate_schedule(const ScheduleParams& s) {
  require_non_negative("ScheduleParams.warmup", s.warmup);
  require_positive("ScheduleParams.duration", s.duration);
  for (const auto& [start, end] : s.compensation_on) {
    if (!(std::isfinite(start) && std::isfinite(end) && start < end)) {
      std::ostringstream os;
      os << "ScheduleParams.compensation_on needs finite intervals with start < end, got [" << start
         << ", " << end << "]";
      throw std::invalid_argument(os.str());
    }
  }
  require_finite("ScheduleParams.initial_offset[0]", s.initial_offset[0]);
  require_finite("ScheduleParams.initial_offset[1]", s.initial_offset[1]);
  require_finite("ScheduleParams.initial_offset[2]", s.initial_offset[2]);
  if (s.start != "moving" && s.start != "rest") {
    throw std::invalid_argument("ScheduleParams.start must be 'moving' or 'rest', got '" + s.start + "'");
  }
}

}  // namespace vfo
