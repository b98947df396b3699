#include "vfo/vision/marker_detector.hpp"

namespace vfo::vision {

CameraModel make_camera_model(const VisionParams& p) {
  validate(p);
  const CameraIntrinsics k = p.intrinsics_file.empty() ? CameraIntrinsics{} : read_camera_info(p.intrinsics_file);
  FloorPose pose;
  pose.rvec = p.rvec;
  pose.tvec = p.tvec;
  return CameraModel(k, pose);
}

MarkerDetector::MarkerDetector(const CameraModel& camera, const VisionParams& p) : camera_(camera), params_(p) {
  validate(params_);
  if (params_.marker == "led3") {
    led3_ = std::make_unique<Led3Detector>(camera_, params_.led3);
  } else {
    apriltag_ = std::make_unique<AprilTagDetector>(camera_, params_.apriltag);
  }
}

PoseDetection MarkerDetector::detect(const ImageView& image) noexcept {
  return led3_ ? led3_->detect(image) : apriltag_->detect(image);
}

}  // namespace vfo::vision
