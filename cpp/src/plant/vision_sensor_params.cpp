#include "vfo/plant/vision_sensor_params.hpp"

#include <sstream>
#include <stdexcept>

#include "vfo/util/validate.hpp"

namespace vfo {
namespace {

void require_int_in_range(const char* name, int value, int lower, int upper) {
  if (value < lower || value > upper) {
    std::ostringstream msg;
    msg << name << " must be in [" << lower << ", " << upper << "], got " << value;
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

void validate(const VisionSensorParams& p) {
  require_positive("VisionSensorParams.rate", p.rate);
  require_non_negative("VisionSensorParams.sigma_position", p.sigma_position);
  require_non_negative("VisionSensorParams.sigma_theta", p.sigma_theta);
  require_int_in_range("VisionSensorParams.latency_frames", p.latency_frames, 0, kMaxVisionLatencyFrames);
  require_in_range("VisionSensorParams.drop_probability", p.drop_probability, 0.0, 1.0);
  require_int_in_range("VisionSensorParams.drop_burst_length", p.drop_burst_length, 1, 1 << 30);
}

}  // namespace vfo
