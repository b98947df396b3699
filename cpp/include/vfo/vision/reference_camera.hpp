#pragma once
/// @file
/// The reference camera of the vision targets: a 640×480 camera 2.5 m above the
/// 2 × 1.5 m field (floor origin at its centre), with the mild distortion and the ~1.5° tilt of a
/// real mount — unlike the configuration's default camera (VisionParams, CameraIntrinsics), which
/// looks exactly straight down through an ideal lens. The tests, the accuracy and speed benchmarks
/// and the report's figures measure the detectors on this one setup, so that their figures are
/// about the same camera.

#include "vfo/vision/camera_model.hpp"
#include "vfo/vision/vision_params.hpp"

namespace vfo::vision {

/// 640×480, f ≈ 640 px (2.5 × 1.875 m of floor in view from 2.5 m), principal point a few pixels
/// off centre, barrel distortion k1 = −0.18 with small tangential terms.
inline CameraIntrinsics reference_intrinsics() {
  CameraIntrinsics k;
  k.fx = 641.3;
  k.fy = 639.2;
  k.cx = 322.1;
  k.cy = 237.4;
  k.distortion = {-0.18, 0.05, 0.0008, -0.0006, -0.004};
  return k;
}

/// 2.5 m above the floor origin, about 1.5° off straight down, 2 cm / 1 cm off centre.
inline FloorPose reference_floor_pose() {
  FloorPose p;
  p.rvec = {3.12, 0.03, -0.02};
  p.tvec = {0.02, -0.01, 2.5};
  return p;
}

inline CameraModel reference_camera() { return CameraModel(reference_intrinsics(), reference_floor_pose()); }

/// VisionParams of marker kind `marker` with the reference camera's pose (its intrinsics are not
/// part of VisionParams: pass reference_camera() to the detectors and the synthetic camera).
inline VisionParams reference_vision(const char* marker = "led3") {
  VisionParams v;
  v.marker = marker;
  v.rvec = reference_floor_pose().rvec;
  v.tvec = reference_floor_pose().tvec;
  v.exposure_time = 0.005;
  return v;
}

}  // namespace vfo::vision
