#pragma once
/// @file
/// A deterministic synthetic overhead camera: 8-bit grayscale frames of the robot's marker from
/// its true pose. Pinhole + plumb_bob distortion (the LEDs through cv::projectPoints, the floor,
/// the robot's plate and the tag through the camera's undistorted pixel rays); LEDs as
/// pixel-integrated Gaussian spots with a bloom halo, clipped at 255 (saturation); motion blur
/// by averaging the scene over poses spread across the exposure; shot + read noise; a textured
/// floor; optional distractors (a reflection spot, a fourth LED-like blob), a partial or full
/// occlusion of one marker feature, and dropped frames. Frame k of seed s is always the same.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "vfo/vision/camera_model.hpp"
#include "vfo/vision/vision_params.hpp"

namespace vfo::vision {

/// A planar pose: heading and position of the axle midpoint in the floor frame.
struct Pose2 {
  double theta = 0.0;  ///< [rad]
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
};

struct SyntheticCameraParams {
  double led_sigma = 1.0;          ///< [px] σ of a still LED spot (visible ≥ 3 px across)
  double led_peak = 700.0;         ///< [counts] peak of a still LED spot before clipping at 255
  double bloom_sigma = 4.0;        ///< [px] σ of the halo around each LED
  double bloom_fraction = 0.03;    ///< halo peak / led_peak
  double floor_level = 70.0;       ///< [counts] mean floor brightness
  double texture_amplitude = 12.0; ///< [counts] floor texture (stripes and speckle)
  double plate_level = 35.0;       ///< [counts] the robot's top plate
  double plate_length = 0.26;      ///< [m] plate along the robot's x (centred on the axle)
  double plate_width = 0.22;       ///< [m] plate along the robot's y
  double tag_white = 210.0;        ///< [counts] white cells of an AprilTag
  double tag_black = 25.0;         ///< [counts] black cells
  int tag_supersampling = 3;       ///< sub-pixels per axis for the tag (anti-aliasing)
  double read_noise = 1.5;         ///< [counts RMS]
  double shot_gain = 4.0;          ///< electrons per count: shot variance = signal / gain
  int exposure_samples = 16;       ///< poses averaged over the exposure (motion blur)
  double reflection_probability = 0.0;  ///< per frame: a dim, wide reflection spot on the field
  double distractor_probability = 0.0;  ///< per frame: a fourth LED-like blob on the field
  double occlusion_probability = 0.0;   ///< per frame: one LED (or part of the tag) covered
  double drop_probability = 0.0;        ///< per frame: no frame delivered
  /// The field the distractors fall on (floor frame) [m].
  double field_x_min = -1.0, field_x_max = 1.0, field_y_min = -0.75, field_y_max = 0.75;
  std::uint64_t seed = 1;
};

/// @throws std::invalid_argument naming the field.
void validate(const SyntheticCameraParams& p);

/// One rendered frame and what was done to it.
struct SyntheticFrame {
  std::vector<std::uint8_t> pixels;  ///< row-major, stride = width
  int width = 0;
  int height = 0;
  std::uint64_t index = 0;
  bool dropped = false;     ///< no image (pixels unchanged)
  bool occluded = false;    ///< a marker feature was covered (partly or fully)
  bool reflection = false;  ///< a reflection spot was drawn
  bool distractor = false;  ///< a fourth LED-like blob was drawn
};

/// The poses of a unicycle moving with constant (ω, v) over an exposure of `exposure` seconds
/// whose middle is at `mid`, at the centres of n equal sub-intervals.
std::vector<Pose2> exposure_poses(const Pose2& mid, double omega, double v, double exposure, int n);

class SyntheticCamera {
 public:
  /// `vision` gives the marker (kind, LED geometry or tag) and the exposure.
  /// @throws std::invalid_argument on bad parameters or an unknown tag family.
  SyntheticCamera(const CameraModel& camera, const VisionParams& vision, const SyntheticCameraParams& params);

  /// Renders frame `index` with the robot at `poses` (spread over the exposure; one pose: no
  /// blur) into `out` (resized once).
  void render(const Pose2* poses, int n, std::uint64_t index, SyntheticFrame& out);
  /// Renders frame `index` of a robot at `mid` moving with (ω, v) (exposure_poses).
  void render_moving(const Pose2& mid, double omega, double v, std::uint64_t index, SyntheticFrame& out);

  const CameraModel& camera() const { return camera_; }
  const SyntheticCameraParams& params() const { return params_; }

  /// The tag's cells, row-major total_width², 1 = white (AprilTag marker only; empty otherwise).
  const std::vector<std::uint8_t>& tag_cells() const { return tag_cells_; }
  int tag_total_width() const { return tag_total_width_; }

 private:
  /// Floor-frame ray direction through pixel (u, v), bilinear in the per-pixel table.
  Eigen::Vector3d ray(double u, double v) const;
  double scene_on_marker_plane(const Eigen::Vector2d& robot_point) const;

  CameraModel camera_;
  VisionParams vision_;
  SyntheticCameraParams params_;
  int w_ = 0, h_ = 0;
  std::vector<float> floor_;         ///< the textured floor per pixel [counts]
  std::vector<Eigen::Vector3f> rays_;  ///< floor-frame ray direction per pixel centre
  std::vector<float> acc_;
  std::vector<float> noise_table_;
  std::vector<std::uint8_t> tag_cells_;
  int tag_total_width_ = 0;
  int tag_border_start_ = 0;
  int tag_width_at_border_ = 0;
};

}  // namespace vfo::vision
