#pragma once
/// @file
/// The configured vision system in one object: the camera (intrinsics file or the built-in
/// target camera, the floor pose of [vision]) and the detector of the configured marker kind.

#include <memory>

#include "vfo/vision/apriltag_detector.hpp"
#include "vfo/vision/camera_model.hpp"
#include "vfo/vision/detection.hpp"
#include "vfo/vision/led3_detector.hpp"
#include "vfo/vision/vision_params.hpp"

namespace vfo::vision {

/// The camera of `p`: its intrinsics file (or CameraIntrinsics{} when empty) and rvec/tvec.
/// @throws std::invalid_argument (file, key or value named).
CameraModel make_camera_model(const VisionParams& p);

class MarkerDetector {
 public:
  /// @throws std::invalid_argument naming the bad field.
  MarkerDetector(const CameraModel& camera, const VisionParams& p);
  explicit MarkerDetector(const VisionParams& p) : MarkerDetector(make_camera_model(p), p) {}

  PoseDetection detect(const ImageView& image) noexcept;

  const CameraModel& camera() const { return camera_; }
  const VisionParams& params() const { return params_; }
  /// The detector of the configured kind (the other is null).
  const Led3Detector* led3() const { return led3_.get(); }
  const AprilTagDetector* apriltag() const { return apriltag_.get(); }

 private:
  CameraModel camera_;
  VisionParams params_;
  std::unique_ptr<Led3Detector> led3_;
  std::unique_ptr<AprilTagDetector> apriltag_;
};

}  // namespace vfo::vision
