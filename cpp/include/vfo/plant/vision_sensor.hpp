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

namespace vfo {

/// The paper's camera frame period 1/f_v (64 Hz) in whole microseconds: a binary fraction of a
/// second, so that frame utimes k · kFramePeriodUs give the station t = k T bit for bit.
inline constexpr std::int64_t kFramePeriodUs = 15625;  // [us]
inline constexpr double kFramePeriod = static_cast<double>(kFramePeriodUs) / 1e6;  // [s]

/// Vision-system parameters. Validated by the VisionSensor constructor.
struct VisionSensorParams {
  double rate = 1.0 / kFramePeriod;  // [Hz] frame rate f_v of the paper's camera (64 Hz)
  double sigma_position = 0.001;  // [m] per axis; assumed ~1 mm: marker centroiding plus marker-mast calibration error
  double sigma_theta = 0.005;     // [rad] assumed: heading from the marker triangle, ≈ √2 · 0.2 mm / 0.06 m baseline
  int latency_frames = 0;         // [frames] 0..kMaxLatencyFrames; 0 = the frame exposed now is delivered now
  double drop_probability = 0.0;  // [-] per frame, probability that a drop burst starts
  int drop_burst_length = 1;      // [frames] ≥ 1, length of each drop burst
  std::uint64_t seed = 1;         // seed of the sensor's own std::mt19937_64
};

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
  static constexpr int kMaxLatencyFrames = kRingSize - 1;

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
