#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "vfo/control/wheel_mapping.hpp"

namespace vfo {
namespace {

TEST(WheelMapping, RoundTripWithinLimit) {
  const WheelMapping map;  // r = 0.02 m, b = 0.066 m
  const WheelCommand cmd = map.to_wheels(3.1, 0.93);
  // By hand: ω_R = (0.93 + 3.1·0.033)/0.02 = 51.615, ω_L = (0.93 − 0.1023)/0.02 = 41.385.
  EXPECT_NEAR(cmd.omega_right, 51.615, 1e-9);
  EXPECT_NEAR(cmd.omega_left, 41.385, 1e-9);
  EXPECT_EQ(cmd.scale, 1.0);
  EXPECT_NEAR(cmd.u_applied[0], 3.1, 1e-12);
  EXPECT_NEAR(cmd.u_applied[1], 0.93, 1e-12);
}

TEST(WheelMapping, RescalingKeepsCurvatureAndLimit) {
  WheelParams p;
  p.omega_max = 30.0;
  const WheelMapping map(p);
  for (double u1 : {-12.0, -3.0, 0.0, 2.0, 25.0}) {
    for (double u2 : {-1.5, -0.2, 0.4, 2.0}) {
      const WheelCommand cmd = map.to_wheels(u1, u2);
      EXPECT_LE(std::max(std::abs(cmd.omega_left), std::abs(cmd.omega_right)), 30.0 + 1e-12);
      EXPECT_NEAR(cmd.u_applied[0] * u2, cmd.u_applied[1] * u1, 1e-12);  // u1/u2 kept
      EXPECT_NEAR(cmd.u_applied[0], cmd.scale * u1, 1e-12);
      EXPECT_GT(cmd.scale, 0.0);
      EXPECT_LE(cmd.scale, 1.0);
    }
  }
  const WheelCommand big = map.to_wheels(0.0, 2.0);  // 100 rad/s asked on both wheels
  EXPECT_NEAR(big.scale, 0.3, 1e-12);
}

TEST(WheelMapping, NonFiniteInputGivesZeroCommand) {
  const WheelMapping map;
  const WheelCommand cmd = map.to_wheels(std::nan(""), 0.5);
  EXPECT_EQ(cmd.omega_left, 0.0);
  EXPECT_EQ(cmd.omega_right, 0.0);
  EXPECT_EQ(cmd.scale, 0.0);
}

TEST(WheelMapping, InvalidParametersThrow) {
  for (double bad : {0.0, -0.1}) {
    WheelParams p;
    p.wheel_radius = bad;
    EXPECT_THROW(WheelMapping{p}, std::invalid_argument);
    p = WheelParams{};
    p.track_width = bad;
    EXPECT_THROW(WheelMapping{p}, std::invalid_argument);
    p = WheelParams{};
    p.omega_max = bad;
    EXPECT_THROW(WheelMapping{p}, std::invalid_argument);
  }
}

}  // namespace
}  // namespace vfo
