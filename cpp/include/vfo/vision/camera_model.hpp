#pragma once
/// @file
/// The overhead camera: intrinsics in OpenCV's plumb_bob model (k1, k2, p1, p2, k3; the ROS
/// camera_info convention) and the camera's pose over the floor, X_cam = R·X_floor + t (OpenCV
/// rvec/tvec). Projects floor-frame points to distorted pixels (cv::projectPoints) and takes
/// distorted pixels back to points of a horizontal plane z = h (cv::undistortPoints, then the
/// ray from the camera centre intersected with the plane).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace vfo::vision {

/// Pinhole intrinsics with plumb_bob distortion. Pixel coordinates follow OpenCV: the centre of
/// the top-left pixel is (0, 0).
struct CameraIntrinsics {
  int width = 640;    ///< [px]
  int height = 480;   ///< [px]
  /// [px] from 2.5 m, 2.5 × 1.875 m of floor in view: the 2 × 1.5 m field with room for a
  /// marker 0.12 m above its edge
  double fx = 640.0;
  double fy = 640.0;  ///< [px]
  double cx = 319.5;  ///< [px]
  double cy = 239.5;  ///< [px]
  std::array<double, 5> distortion{0.0, 0.0, 0.0, 0.0, 0.0};  ///< k1, k2, p1, p2, k3
};

/// @throws std::invalid_argument naming the field (sizes ≥ 1, focal lengths > 0, finite values).
void validate(const CameraIntrinsics& k);

/// Parses ROS camera_info YAML text (image_width, image_height, camera_matrix {rows, cols, data},
/// distortion_model plumb_bob, distortion_coefficients {rows, cols, data}; other keys ignored).
/// @throws std::invalid_argument naming the missing or malformed key.
CameraIntrinsics parse_camera_info(const std::string& yaml_text);
/// Reads a camera_info YAML file. @throws std::invalid_argument (file or key named).
CameraIntrinsics read_camera_info(const std::string& path);
/// The intrinsics as ROS camera_info YAML (rectification identity, projection = camera matrix).
std::string camera_info_yaml(const CameraIntrinsics& k, const std::string& camera_name = "vfo_camera");

/// OpenCV's pose of the floor in the camera: X_cam = R(rvec)·X_floor + tvec.
struct FloorPose {
  Eigen::Vector3d rvec{3.141592653589793, 0.0, 0.0};  ///< [rad] Rodrigues vector
  Eigen::Vector3d tvec{0.0, 0.0, 2.5};                ///< [m]
};

class CameraModel {
 public:
  /// @throws std::invalid_argument on bad intrinsics or a non-finite pose.
  CameraModel(const CameraIntrinsics& intrinsics, const FloorPose& pose);

  const CameraIntrinsics& intrinsics() const { return k_; }
  const FloorPose& pose() const { return pose_; }
  const Eigen::Matrix3d& rotation() const { return R_; }  ///< R of X_cam = R·X_floor + t
  const Eigen::Vector3d& center() const { return center_; }  ///< camera centre in the floor frame [m]

  /// Floor-frame points → distorted pixels (cv::projectPoints). Allocates: not for a frame loop.
  std::vector<Eigen::Vector2d> project(const std::vector<Eigen::Vector3d>& points_floor) const;
  Eigen::Vector2d project(const Eigen::Vector3d& point_floor) const;

  /// Distorted pixels → unit-depth normalised camera coordinates (cv::undistortPoints, iterated
  /// to 1e-12). `pixels` and `normalised` hold n points; the buffers are the caller's.
  void undistort(const Eigen::Vector2d* pixels, int n, Eigen::Vector2d* normalised) const;

  /// Distorted pixels → points (x, y) of the plane z = height of the floor frame. Returns false
  /// for a point whose ray does not meet the plane in front of the camera (its output is NaN).
  bool pixels_to_plane(const Eigen::Vector2d* pixels, int n, double height, Eigen::Vector2d* out) const;
  /// Normalised camera coordinates → point of the plane z = height; false if the ray misses it.
  bool normalised_to_plane(const Eigen::Vector2d& normalised, double height, Eigen::Vector2d& out) const;

 private:
  CameraIntrinsics k_;
  FloorPose pose_;
  Eigen::Matrix3d R_;
  Eigen::Vector3d center_;
  cv::Matx33d K_;
  cv::Vec<double, 5> D_;
};

}  // namespace vfo::vision
