#pragma once
// Fixtures of the LCM tests and of fuzz/write_seeds: 64 Hz vision frames on the paper's circle and
// message encoding.

#include <cstdint>
#include <memory>
#include <vector>

#include "vfo/plant/vision_sensor_params.hpp"
#include "vfo/trajectory/trajectory.hpp"
#include "vfo_lcm/vision_pose_t.hpp"

namespace vfo::test {

inline constexpr std::int64_t kBaseUtime = 1700000000000000;  ///< [us] an epoch-like first exposure

/// The paper's circle (r = 0.3 m, 0.93 m/s), shared.
std::shared_ptr<const Trajectory> circle();

/// Frame k (utime kBaseUtime + k kFramePeriodUs, sequence k) of a robot resting at the circle's
/// start point (θ = π/2 at (0.3, 0)).
vfo_lcm::vision_pose_t resting_frame(std::int64_t k, bool valid = true);

/// Frame k of a robot driving the circle exactly on the reference.
vfo_lcm::vision_pose_t circle_frame(std::int64_t k, bool valid = true);

/// The LCM encoding of `message`.
template <typename Msg>
std::vector<std::uint8_t> encode(const Msg& message) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

}  // namespace vfo::test
