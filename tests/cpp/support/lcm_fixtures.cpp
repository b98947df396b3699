#include "lcm_fixtures.hpp"

#include <cmath>

namespace vfo::test {

namespace {

vfo_lcm::vision_pose_t frame_at(std::int64_t k, double theta, double x, double y, bool valid) {
  vfo_lcm::vision_pose_t f{};
  f.utime = kBaseUtime + k * kFramePeriodUs;
  f.sequence = k;
  f.theta = theta;
  f.x = x;
  f.y = y;
  f.valid = valid ? 1 : 0;
  f.quality = 1.0f;
  return f;
}

}  // namespace

std::shared_ptr<const Trajectory> circle() {
  static const std::shared_ptr<const Trajectory> trajectory = std::make_shared<CircleTrajectory>();
  return trajectory;
}

vfo_lcm::vision_pose_t resting_frame(std::int64_t k, bool valid) {
  return frame_at(k, M_PI / 2, 0.3, 0.0, valid);
}

vfo_lcm::vision_pose_t circle_frame(std::int64_t k, bool valid) {
  const ReferenceSample r = CircleTrajectory().sample(static_cast<double>(k) * kFramePeriod);
  return frame_at(k, r.theta, r.x, r.y, valid);
}

}  // namespace vfo::test
