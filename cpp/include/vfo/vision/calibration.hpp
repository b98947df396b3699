#pragma once
/// @file
/// Calibration of the overhead camera: intrinsics from checkerboard images (OpenCV
/// findChessboardCorners, cornerSubPix, calibrateCamera with plumb_bob k1, k2, p1, p2, k3) and
/// the floor pose (rvec/tvec, X_cam = R·X_floor + t) from ≥ 4 known floor points or from an
/// AprilTag lying at the floor origin (solvePnP). Also renders synthetic checkerboard images.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "vfo/vision/camera_model.hpp"
#include "vfo/vision/detection.hpp"
#include "vfo/vision/vision_params.hpp"

namespace vfo::vision {

/// A checkerboard: inner corners per row and per column, square edge.
struct Checkerboard {
  int columns = 9;       ///< inner corners along the board's x
  int rows = 6;          ///< inner corners along the board's y
  double square = 0.03;  ///< [m]
};

struct IntrinsicsCalibration {
  CameraIntrinsics intrinsics{};
  double rms = 0.0;        ///< RMS reprojection error [px]
  int images_used = 0;     ///< images in which the board was found
  std::vector<int> used;   ///< their indices
};

/// @throws std::invalid_argument for a bad board, images of different sizes or fewer than 3
///         images with the board found.
IntrinsicsCalibration calibrate_intrinsics(const std::vector<ImageView>& images, const Checkerboard& board);

struct FloorCalibration {
  FloorPose pose{};
  double rms = 0.0;  ///< RMS reprojection error of the points used [px]
};

/// From n ≥ 4 floor points (z = 0 of the floor frame) and their pixels (distorted image).
/// @throws std::invalid_argument for fewer than 4 pairs or a failed solve.
FloorCalibration calibrate_floor_points(const CameraIntrinsics& k, const std::vector<Eigen::Vector3d>& floor_points,
                                        const std::vector<Eigen::Vector2d>& pixels);

/// From an AprilTag lying flat at the floor origin, its x along the floor's x (the tag frame of
/// AprilTagParams), found in `image`; `tag.size`, `tag.family`, `tag.id` are used.
/// @throws std::invalid_argument if the tag is not found exactly once.
FloorCalibration calibrate_floor_apriltag(const CameraIntrinsics& k, const ImageView& image, const AprilTagParams& tag);

/// A synthetic image of `board` seen with `k` from board pose (X_cam = R·X_board + t), the
/// board's first inner corner at the board origin, one square of white margin around it;
/// anti-aliased (4×4 sub-pixels), mild noise of `noise` counts RMS from `seed`.
std::vector<std::uint8_t> render_checkerboard(const CameraIntrinsics& k, const FloorPose& board_pose,
                                              const Checkerboard& board, double noise = 1.0,
                                              unsigned seed = 1);

}  // namespace vfo::vision
