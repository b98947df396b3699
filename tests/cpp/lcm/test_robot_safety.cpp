// RobotSimCore's robot-side safety: set-points clamped to [wheels] omega_max, non-finite
// ones rejected, and the station's status as a heartbeat whose loss stops the wheels.

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "vfo/lcm/robot_sim_core.hpp"
#include "vfo_lcm/vfo_status_t.hpp"

namespace vfo {
namespace {

using vfo_lcm::mtv3_wheel_cmd_t;

const CircleTrajectory& circle() {
  static const CircleTrajectory trajectory{};
  return trajectory;
}

mtv3_wheel_cmd_t command(double left, double right) {
  mtv3_wheel_cmd_t c{};
  c.frame_sequence = -1;
  c.omega_left = left;
  c.omega_right = right;
  return c;
}

std::vector<std::uint8_t> status_bytes() {
  vfo_lcm::vfo_status_t s{};
  std::vector<std::uint8_t> b(static_cast<std::size_t>(s.getEncodedSize()));
  s.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

bool heartbeat(RobotSimCore& robot, double now) {
  const auto b = status_bytes();
  return robot.handle_status(b.data(), static_cast<int>(b.size()), now);
}

TEST(RobotSafety, SetPointsBeyondOmegaMaxAreClampedAndCounted) {
  ExperimentParams e;
  ASSERT_EQ(e.loop.wheels.omega_max, 80.0);
  RobotSimCore robot(circle(), e);
  EXPECT_EQ(robot.omega_max(), 80.0);
  // The spoofed command of the issue, and one of 1e308 (its wheels then stuck at (−92, 86) rad/s).
  EXPECT_TRUE(robot.handle_wheel_command(command(1e308, -1e308), 0.0));
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d(80.0, -80.0));
  EXPECT_TRUE(robot.handle_wheel_command(command(80.0, -80.0), 0.0));  // at the bound: not clamped
  EXPECT_TRUE(robot.handle_wheel_command(command(10.0, -80.5), 0.0));
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d(10.0, -80.0));
  EXPECT_EQ(robot.counters().clamped_commands, 2);
  EXPECT_EQ(robot.counters().commands_received, 3);
  e.loop.wheels.omega_max = 20.0;
  RobotSimCore slow(circle(), e);
  EXPECT_TRUE(slow.handle_wheel_command(command(30.0, 5.0), 0.0));
  EXPECT_EQ(slow.plant().wheel_command(), Eigen::Vector2d(20.0, 5.0));
}

TEST(RobotSafety, NonFiniteSetPointsAreRejectedAndCounted) {
  RobotSimCore robot(circle(), ExperimentParams{});
  ASSERT_TRUE(robot.handle_wheel_command(command(3.0, 4.0), 0.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(robot.handle_wheel_command(command(nan, 1.0), 0.01));
  EXPECT_FALSE(robot.handle_wheel_command(command(1.0, inf), 0.02));
  EXPECT_FALSE(robot.handle_wheel_command(command(-inf, nan), 0.03));
  EXPECT_EQ(robot.counters().nonfinite_commands, 3);
  EXPECT_EQ(robot.counters().bad_commands, 3);
  EXPECT_EQ(robot.counters().commands_received, 1);
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d(3.0, 4.0));  // the last valid one holds
  robot.advance();
  EXPECT_TRUE(robot.plant().pose().allFinite());
}

TEST(RobotSafety, HeartbeatLossStopsTheWheelsAndRefusesCommandsUntilItReturns) {
  RobotSimParams p;
  p.heartbeat_timeout = 0.5;
  p.command_timeout = 10.0;  // the command watchdog stays out of it
  RobotSimCore robot(circle(), ExperimentParams{}, p);
  robot.check_watchdog(0.0);
  // No heartbeat yet: not armed (a robot driven without a station keeps working).
  ASSERT_TRUE(robot.handle_wheel_command(command(5.0, 6.0), 1.0));
  robot.check_watchdog(2.0);
  EXPECT_FALSE(robot.heartbeat_lost());
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d(5.0, 6.0));

  EXPECT_TRUE(heartbeat(robot, 2.0));
  EXPECT_TRUE(robot.handle_wheel_command(command(7.0, 8.0), 2.2));
  robot.check_watchdog(2.5);  // 0.5 s: not yet
  EXPECT_FALSE(robot.heartbeat_lost());
  EXPECT_TRUE(robot.handle_wheel_command(command(7.0, 8.0), 2.55));  // commands keep coming
  robot.check_watchdog(2.6);  // > 0.5 s since the last heartbeat
  EXPECT_TRUE(robot.heartbeat_lost());
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d::Zero());
  EXPECT_EQ(robot.counters().heartbeat_losses, 1);
  EXPECT_FALSE(robot.handle_wheel_command(command(80.0, -80.0), 2.7));  // e.g. spoofed
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d::Zero());
  EXPECT_EQ(robot.counters().commands_without_heartbeat, 1);
  robot.check_watchdog(5.0);
  EXPECT_EQ(robot.counters().heartbeat_losses, 1);  // counted once per loss
  EXPECT_EQ(robot.counters().command_timeouts, 0);  // not the command watchdog

  EXPECT_TRUE(heartbeat(robot, 5.1));  // the station is back
  EXPECT_FALSE(robot.heartbeat_lost());
  EXPECT_TRUE(robot.handle_wheel_command(command(1.0, 2.0), 5.1));
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(robot.counters().heartbeats, 2);
  // The lock-step wait checks the heartbeat too.
  EXPECT_FALSE(robot.waiting(5.7));
  EXPECT_TRUE(robot.heartbeat_lost());
  EXPECT_EQ(robot.counters().heartbeat_losses, 2);
}

TEST(RobotSafety, OnlyAStatusMessageIsAHeartbeat) {
  RobotSimCore robot(circle(), ExperimentParams{});
  const auto c = command(1.0, 1.0);
  std::vector<std::uint8_t> b(static_cast<std::size_t>(c.getEncodedSize()));
  c.encode(b.data(), 0, static_cast<int>(b.size()));
  EXPECT_FALSE(robot.handle_status(b.data(), static_cast<int>(b.size()), 0.0));
  const auto s = status_bytes();
  EXPECT_FALSE(robot.handle_status(s.data(), static_cast<int>(s.size()) - 1, 0.0));
  EXPECT_FALSE(robot.handle_status(nullptr, 0, 0.0));
  EXPECT_EQ(robot.counters().heartbeats, 0);
  robot.check_watchdog(100.0);
  EXPECT_FALSE(robot.heartbeat_lost());  // never armed
}

TEST(RobotSafety, HeartbeatTimeoutIsValidated) {
  RobotSimParams p;
  p.heartbeat_timeout = 0.0;
  EXPECT_THROW(RobotSimCore(circle(), ExperimentParams{}, p), std::invalid_argument);
  p.heartbeat_timeout = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(RobotSimCore(circle(), ExperimentParams{}, p), std::invalid_argument);
}

}  // namespace
}  // namespace vfo
