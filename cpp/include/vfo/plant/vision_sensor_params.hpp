#pragma once
/// @file
/// Parameters of the simulated camera (vision_sensor.hpp), apart from the sensor model.

#include <cstdint>

namespace vfo {

/// The paper's camera frame period 1/f_v (64 Hz) in whole microseconds: a binary fraction of a
/// second, so that frame utimes k · kFramePeriodUs give the station t = k T bit for bit.
inline constexpr std::int64_t kFramePeriodUs = 15625;  // [us]
inline constexpr double kFramePeriod = static_cast<double>(kFramePeriodUs) / 1e6;  // [s]

/// The longest delivery delay of the simulated camera [frames] (its delay ring holds this many).
inline constexpr int kMaxVisionLatencyFrames = 31;

/// Vision-system parameters. Validated by validate() (the VisionSensor constructor calls it).
struct VisionSensorParams {
  double rate = 1.0 / kFramePeriod;  // [Hz] frame rate f_v of the paper's camera (64 Hz)
  double sigma_position = 0.001;  // [m] per axis; assumed ~1 mm: marker centroiding plus marker-mast calibration error
  double sigma_theta = 0.005;     // [rad] assumed: heading from the marker triangle, ≈ √2 · 0.2 mm / 0.06 m baseline
  int latency_frames = 0;         // [frames] 0..kMaxVisionLatencyFrames; 0 = the frame exposed now is delivered now
  double drop_probability = 0.0;  // [-] per frame, probability that a drop burst starts
  int drop_burst_length = 1;      // [frames] ≥ 1, length of each drop burst
  std::uint64_t seed = 1;         // seed of the sensor's own std::mt19937_64
};

/// @throws std::invalid_argument naming the field and value.
void validate(const VisionSensorParams& p);

}  // namespace vfo
