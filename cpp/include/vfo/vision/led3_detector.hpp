#pragma once
/// @file
/// The paper's marker (Sec. 4.1): three LEDs in an asymmetric triangle on the robot's top.
/// Per frame: bright spots above a threshold (4-connected regions), each located by its
/// background-subtracted, intensity-weighted centroid over a window around the region (a
/// saturated core is a flat top of a symmetric spot: its centroid stays unbiased, so saturation
/// needs no special fit; regions larger than max_area are glare, not LEDs); the centroids are
/// undistorted and intersected with the LED plane z = h; every triple of spots is compared with
/// the model's side lengths and orientation; exactly one matching triple gives the pose by a
/// 2-D rigid fit. No match, two matches, or a residual above max_residual: no pose (never a
/// guess). Extra spots that form no matching triple are ignored.
///
/// Buffers are sized once for the camera's image in the constructor; detect() allocates nothing
/// of its own and never throws (cv::undistortPoints runs on preallocated buffers).

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "vfo/vision/camera_model.hpp"
#include "vfo/vision/detection.hpp"
#include "vfo/vision/vision_params.hpp"

namespace vfo::vision {

/// One bright spot of a frame.
struct Spot {
  Eigen::Vector2d pixel{0.0, 0.0};  ///< sub-pixel centroid (distorted image) [px]
  Eigen::Vector2d plane{0.0, 0.0};  ///< on the LED plane, floor frame [m]
  int area = 0;                     ///< pixels above the threshold
  int saturated = 0;                ///< pixels at 255
  double mass = 0.0;                ///< background-subtracted intensity sum
};

class Led3Detector {
 public:
  /// Spots examined per frame at most; more: kTooManySpots.
  static constexpr int kMaxSpots = 24;

  /// @throws std::invalid_argument naming the bad field of `params`.
  Led3Detector(const CameraModel& camera, const Led3Params& params);

  /// The pose from one frame. Never throws, allocates nothing.
  PoseDetection detect(const ImageView& image) noexcept;

  /// The spots of the last detect() (for drawing and diagnostics).
  const Spot* spots() const { return spots_.data(); }
  int spot_count() const { return spot_count_; }
  /// Indices into spots() of the LEDs 0, 1, 2 of the last valid pose.
  const std::array<int, 3>& matched() const { return matched_; }

  const Led3Params& params() const { return params_; }
  const CameraModel& camera() const { return camera_; }

 private:
  int find_spots(const ImageView& image) noexcept;
  void measure(const ImageView& image, int x0, int y0, int x1, int y1, Spot& s) const noexcept;

  CameraModel camera_;
  Led3Params params_;
  std::array<Eigen::Vector2d, 3> model_;
  std::array<double, 3> sides_;  ///< side opposite LED i: |m_j − m_k| [m]
  double orientation_;           ///< sign of (m1 − m0) × (m2 − m0)
  std::vector<std::uint8_t> visited_;
  std::vector<std::int32_t> stack_;
  std::array<Spot, kMaxSpots> spots_{};
  std::array<Eigen::Vector2d, kMaxSpots> pixels_{};
  std::array<Eigen::Vector2d, kMaxSpots> normalised_{};
  int spot_count_ = 0;
  std::array<int, 3> matched_{{-1, -1, -1}};
};

}  // namespace vfo::vision
