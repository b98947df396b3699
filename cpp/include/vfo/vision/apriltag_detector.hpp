#pragma once
/// @file
/// The robot's AprilTag through libapriltag (default family tag36h11: few false positives).
/// libapriltag finds the tag's four corners; the pose comes from the plane, not from a free
/// 6-DoF solve (an overhead camera looking straight down at a flat tag is exactly the case where
/// the 6-DoF pose flips): the corners are undistorted, their rays intersected with the tag's
/// plane z = h, and the tag's model corners fitted to them by a 2-D rigid transform.
///
/// Corner order (libapriltag): det->p[i] = H·(−1, +1), (1, 1), (1, −1), (−1, −1) in the
/// detector's tag coordinates, whose x runs along the printed tag's columns and y down its rows;
/// in the tag frame of AprilTagParams (x right, y up) these are (−s/2, −s/2), (s/2, −s/2),
/// (s/2, s/2), (−s/2, s/2), s the tag size. libapriltag's pixel coordinates put a pixel's
/// centre at i + 0.5; corners() are in OpenCV's (centre at i).
///
/// detect() never throws; libapriltag itself allocates per frame (its zarray results).

#include <array>

#include <Eigen/Core>

#include "vfo/vision/apriltag_family.hpp"
#include "vfo/vision/camera_model.hpp"
#include "vfo/vision/detection.hpp"
#include "vfo/vision/vision_params.hpp"

struct apriltag_detector;

namespace vfo::vision {

class AprilTagDetector {
 public:
  /// @throws std::invalid_argument naming the bad field of `params`.
  AprilTagDetector(const CameraModel& camera, const AprilTagParams& params);
  ~AprilTagDetector();
  AprilTagDetector(const AprilTagDetector&) = delete;
  AprilTagDetector& operator=(const AprilTagDetector&) = delete;

  /// The pose from one frame. Tags of the family with another id are counted in `features`
  /// and ignored; two tags with the robot's id: kAmbiguous.
  PoseDetection detect(const ImageView& image) noexcept;

  /// Corners (distorted pixels) of the robot's tag in the last detect() that found one.
  const std::array<Eigen::Vector2d, 4>& corners() const { return corners_; }

  const AprilTagParams& params() const { return params_; }
  const CameraModel& camera() const { return camera_; }

 private:
  CameraModel camera_;
  AprilTagParams params_;
  AprilTagFamilyPtr family_;
  apriltag_detector* td_ = nullptr;
  std::array<Eigen::Vector2d, 4> model_{};  ///< the tag's corners in the robot frame [m]
  std::array<Eigen::Vector2d, 4> corners_{};
};

}  // namespace vfo::vision
