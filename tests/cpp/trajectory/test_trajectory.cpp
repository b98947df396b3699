#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "vfo/math/angles.hpp"
#include "vfo/trajectory/trajectory.hpp"

namespace vfo {
namespace {

std::vector<std::shared_ptr<Trajectory>> all_trajectories(bool backward) {
  CircleParams circle;
  circle.backward = backward;
  CircleParams cw = circle;
  cw.counterclockwise = false;
  LineParams line;
  line.heading = 0.7;
  line.backward = backward;
  SinusoidParams sine;
  sine.heading = -0.4;
  sine.backward = backward;
  LemniscateParams eight;
  eight.backward = backward;
  return {std::make_shared<CircleTrajectory>(circle), std::make_shared<CircleTrajectory>(cw),
          std::make_shared<LineTrajectory>(line), std::make_shared<SinusoidTrajectory>(sine),
          std::make_shared<LemniscateTrajectory>(eight)};
}

// Analytic derivatives against central differences of the sampled positions, and the nominal
// model (1): q̇_t* = u2t [cos θ_t, sin θ_t], θ̇_t = u1t.
TEST(Trajectory, DerivativesMatchFiniteDifferencesAndModel1) {
  const double h = 1e-5;
  for (bool backward : {false, true}) {
    for (const auto& traj : all_trajectories(backward)) {
      for (double tau = 0.0; tau < 12.0; tau += 0.173) {
        const ReferenceSample s = traj->sample(tau + h);
        const ReferenceSample a = traj->sample(tau + 2 * h);
        const ReferenceSample b = traj->sample(tau);
        SCOPED_TRACE(traj->describe());
        EXPECT_NEAR(s.dx, (a.x - b.x) / (2 * h), 1e-6);
        EXPECT_NEAR(s.dy, (a.y - b.y) / (2 * h), 1e-6);
        EXPECT_NEAR(s.ddx, (a.dx - b.dx) / (2 * h), 1e-5);
        EXPECT_NEAR(s.ddy, (a.dy - b.dy) / (2 * h), 1e-5);
        EXPECT_NEAR(s.u1, wrap_angle(a.theta - b.theta) / (2 * h), 1e-5);
        EXPECT_NEAR(s.dx, s.u2 * std::cos(s.theta), 1e-12);
        EXPECT_NEAR(s.dy, s.u2 * std::sin(s.theta), 1e-12);
        EXPECT_EQ(s.u2 < 0.0, backward);
        EXPECT_GT(std::abs(s.u2), 1e-3);
      }
    }
  }
}

TEST(CircleTrajectory, DefaultsAreThePapersCircleAtItsSpeedAndYawRate) {
  const CircleTrajectory circle;  // r = 0.3 m, 0.93 m/s
  const ReferenceSample s = circle.sample(1.0);
  EXPECT_NEAR(s.u1, 3.1, 1e-12);
  EXPECT_NEAR(s.u2, 0.93, 1e-12);
  EXPECT_NEAR(std::hypot(s.x, s.y), 0.3, 1e-12);
  EXPECT_NEAR(std::hypot(s.ddx, s.ddy), 0.93 * 0.93 / 0.3, 1e-12);  // 2.883 m/s²
}

TEST(Trajectory, ParametersBreakingPersistentExcitationThrow) {
  CircleParams zero_speed;
  zero_speed.speed = 0.0;
  EXPECT_THROW(CircleTrajectory{zero_speed}, std::invalid_argument);
  CircleParams negative_radius;
  negative_radius.radius = -1.0;
  EXPECT_THROW(CircleTrajectory{negative_radius}, std::invalid_argument);
  LineParams stopped;
  stopped.speed = 0.0;
  EXPECT_THROW(LineTrajectory{stopped}, std::invalid_argument);
  SinusoidParams no_axis;
  no_axis.axis_speed = 0.0;
  EXPECT_THROW(SinusoidTrajectory{no_axis}, std::invalid_argument);
  LemniscateParams frozen;
  frozen.angular_frequency = 0.0;
  EXPECT_THROW(LemniscateTrajectory{frozen}, std::invalid_argument);
  try {
    CircleTrajectory{zero_speed};
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("CircleParams.speed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vfo
