#include "vfo/plant/vision_sensor.hpp"

#include <sstream>
#include <stdexcept>

#include "vfo/math/angles.hpp"
#include "vfo/util/validate.hpp"

namespace vfo {

VisionSensor::VisionSensor(const VisionSensorParams& params) : params_(params) {
  validate(params_);
  reset(params_.seed);
}

void VisionSensor::reset(std::uint64_t seed) {
  engine_.seed(seed);
  normal_.reset();
  uniform_.reset();
  ring_.fill(VisionFrame{});
  exposures_ = 0;
  drop_frames_left_ = 0;
}

VisionFrame VisionSensor::capture(double t_exposure, const Eigen::Vector3d& true_pose) {
  const double n_theta = normal_(engine_);
  const double n_x = normal_(engine_);
  const double n_y = normal_(engine_);
  const double draw = uniform_(engine_);

  // Burst model: outside a burst a new one starts with drop_probability and covers this frame
  // and the next drop_burst_length − 1 frames.
  bool dropped = false;
  if (drop_frames_left_ > 0) {
    dropped = true;
    --drop_frames_left_;
  } else if (draw < params_.drop_probability) {
    dropped = true;
    drop_frames_left_ = params_.drop_burst_length - 1;
  }

  VisionFrame& exposed = ring_[exposures_ % kRingSize];
  exposed = VisionFrame{};
  exposed.t = t_exposure;
  exposed.sequence = exposures_;
  if (!dropped) {
    exposed.theta = wrap_angle(true_pose[0] + params_.sigma_theta * n_theta);
    exposed.x = true_pose[1] + params_.sigma_position * n_x;
    exposed.y = true_pose[2] + params_.sigma_position * n_y;
    exposed.valid = true;
  }
  ++exposures_;

  const auto latency = static_cast<std::uint64_t>(params_.latency_frames);
  if (exposures_ <= latency) {
    VisionFrame none;
    none.sequence = VisionFrame::kNoSequence;
    return none;
  }
  return ring_[(exposures_ - 1 - latency) % kRingSize];
}

}  // namespace vfo
