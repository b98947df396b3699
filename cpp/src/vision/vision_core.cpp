#include "vfo/vision/vision_core.hpp"

#include <cmath>

namespace vfo::vision {

VisionCore::VisionCore(const CameraModel& camera, const VisionParams& params)
    : detector_(camera, params), latency_us_(std::llround(params.exposure_latency * 1e6)) {}

const vfo_lcm::vision_pose_t& VisionCore::process(const ImageView& image, std::int64_t capture_utime,
                                                  std::int64_t sequence) noexcept {
  detection_ = detector_.detect(image);
  ++counters_.frames;
  ++counters_.by_status[static_cast<std::size_t>(detection_.status) % counters_.by_status.size()];
  msg_.utime = capture_utime - latency_us_;
  msg_.sequence = sequence;
  msg_.valid = detection_.valid ? 1 : 0;
  msg_.theta = detection_.valid ? detection_.theta : 0.0;
  msg_.x = detection_.valid ? detection_.x : 0.0;
  msg_.y = detection_.valid ? detection_.y : 0.0;
  msg_.quality = detection_.valid ? quality_from_residual(detection_.residual) : 0.0f;
  (detection_.valid ? counters_.valid : counters_.invalid) += 1;
  return msg_;
}

}  // namespace vfo::vision
