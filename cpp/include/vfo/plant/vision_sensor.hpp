#pragma once
/// @file
/// Model of the overhead vision system of the paper's setup (Michałek et al. 2009, Sec. 4.1):
/// 64 Hz frames locating the robot by three LED markers, with Gaussian pose noise, a latency of
/// whole frames and bursts of dropped frames. Seeded, so a run is reproducible.

#include <array>
#include <cstdint>
#include <limits>
#include <random>

#include <Eigen/Core>

#include "vfo/plant/vision_sensor_params.hpp"

namespace vfo {

/// One delivered frame.
struct VisionFrame {
  double t = std::numeric_limits<double>::quiet_NaN();  // [s] exposure time; NaN while nothing has been delivered yet
  std::uint64_t sequence = 0;  // index of the exposure (0 for the first capture call); kNoSequence if none
  double theta = std::numeric_limits<double>::quiet_NaN();  // [rad] measured heading, wrapped to (−π, π]
  double x = std::numeric_limits<double>::quiet_NaN();      // [m]
  double y = std::numeric_limits<double>::quiet_NaN();      // [m]
  bool valid = false;  // false for a dropped frame (pose fields NaN) and during the latency warm-up

  static constexpr std::uint64_t kNoSequence = std::numeric_limits<std::uint64_t>::max();
};

/// The simulated camera. capture() neither allocates nor throws.
class VisionSensor {
 public:
  /// Ring-buffer capacity; latency_frames must be < kRingSize.
  static constexpr int kRingSize = 32;
  static constexpr int kMaxLatencyFrames = kMaxVisionLatencyFrames;
  static_assert(kMaxLatencyFrames == kRingSize - 1, "the delay ring holds kMaxLatencyFrames frames");

  /// @throws std::invalid_argument naming the first invalid field and its value.
  explicit VisionSensor(const VisionSensorParams& params = {});

  /// Exposes a frame of `true_pose` = [θ, x, y] (θ may be continuous) at `t_exposure` [s] and
  /// returns the frame delivered now: the one exposed latency_frames calls ago (its own `t` and
  /// `sequence`). During the first latency_frames calls nothing has arrived yet: the result is
  /// invalid with t = NaN and sequence = kNoSequence. Call once per period().
  /// Each call draws three normals and one uniform whether or not the frame is dropped, so the
  /// noise of a frame does not depend on the drop history.
  VisionFrame capture(double t_exposure, const Eigen::Vector3d& true_pose);

  /// Restarts the stream (ring buffer, sequence, drop state) with `seed`.
  void reset(std::uint64_t seed);

  double period() const { return 1.0 / params_.rate; }  // [s]
  const VisionSensorParams& params() const { return params_; }

 private:
  VisionSensorParams params_;
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::array<VisionFrame, kRingSize> ring_{};
  std::uint64_t exposures_ = 0;  // number of capture calls so far
  int drop_frames_left_ = 0;     // frames still to drop in the current burst
};

}  // namespace vfo
