// RobotSimCore: the board's command watchdog, frame → vision_pose_t, plant → mtv3_wheel_state_t,
// lock-step bookkeeping, bad command bytes, the round-trip latency ring, and the simulated robot
// wired to StationCore by bytes alone (no network).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "../loop/allocation_counter.hpp"
#include "lcm_fixtures.hpp"
#include "vfo/lcm/robot_sim_core.hpp"
#include "vfo/lcm/station_core.hpp"
#include "vfo/math/angles.hpp"

namespace vfo {
namespace {

using vfo_lcm::mtv3_wheel_cmd_t;
using vfo_lcm::vision_pose_t;

using test::encode;
using test::kBaseUtime;

const CircleTrajectory& circle() {
  static const CircleTrajectory trajectory{};
  return trajectory;
}

/// The paper's experiment with a noise-free camera, so that a frame is the plant's pose.
ExperimentParams noiseless() {
  ExperimentParams p;
  p.sensor.sigma_position = 0.0;
  p.sensor.sigma_theta = 0.0;
  return p;
}

RobotSimParams at_base() {
  RobotSimParams p;
  p.start_utime = kBaseUtime;
  p.latency_capacity = 4096;
  return p;
}

mtv3_wheel_cmd_t command(std::int64_t frame_sequence, double left, double right) {
  mtv3_wheel_cmd_t c{};
  c.frame_sequence = frame_sequence;
  c.omega_left = left;
  c.omega_right = right;
  return c;
}

template <typename Msg>
bool hand(RobotSimCore& robot, const Msg& msg, double now) {
  const auto b = encode(msg);
  return robot.handle_command(b.data(), static_cast<int>(b.size()), now);
}

TEST(RobotSimCore, StartsAtTheReferenceWithAZeroSetPoint) {
  RobotSimCore robot(circle(), noiseless(), at_base());
  // Circle of radius 0.3 m about the origin, start phase 0, counter-clockwise: θ = π/2 at (0.3, 0).
  EXPECT_NEAR(robot.plant().pose()[0], M_PI / 2, 1e-12);
  EXPECT_NEAR(robot.plant().pose()[1], 0.3, 1e-12);
  EXPECT_NEAR(robot.plant().pose()[2], 0.0, 1e-12);
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d::Zero());
  EXPECT_DOUBLE_EQ(robot.period(), kFramePeriod);
}

TEST(RobotSimCore, CommandWatchdogStopsTheWheelsCountsOnceAndRecovers) {
  RobotSimParams params = at_base();
  params.command_timeout = 0.1;
  RobotSimCore robot(circle(), noiseless(), params);
  EXPECT_FALSE(robot.check_watchdog(10.0));  // starts the clock
  ASSERT_TRUE(robot.handle_wheel_command(command(-1, 2.0, 3.0), 10.0));
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d(2.0, 3.0));
  EXPECT_FALSE(robot.check_watchdog(10.09));
  EXPECT_TRUE(robot.check_watchdog(10.11));  // 110 ms without a command > 100 ms
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d::Zero());
  EXPECT_TRUE(robot.check_watchdog(10.5));
  EXPECT_EQ(robot.counters().command_timeouts, 1);  // once per stop, not per call
  robot.capture(10.5);
  EXPECT_EQ(robot.wheel_state().watchdog_stopped, 1);
  EXPECT_EQ(robot.wheel_state().command_timeouts, 1);

  ASSERT_TRUE(robot.handle_wheel_command(command(-1, 4.0, 5.0), 10.6));
  EXPECT_FALSE(robot.watchdog_stopped());
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d(4.0, 5.0));
  EXPECT_FALSE(robot.check_watchdog(10.69));
  EXPECT_TRUE(robot.check_watchdog(10.71));
  EXPECT_EQ(robot.counters().command_timeouts, 2);
  EXPECT_EQ(robot.counters().commands_received, 2);
}

TEST(RobotSimCore, FramesBecomeVisionPoseMessages) {
  RobotSimCore robot(circle(), noiseless(), at_base());
  robot.handle_wheel_command(command(-1, 20.0, 30.0), 0.0);  // moving, so every pose differs
  const Eigen::Vector3d start = robot.plant().pose();
  for (std::int64_t k = 0; k < 64; ++k) {
    const Eigen::Vector3d q = robot.plant().pose();
    ASSERT_TRUE(robot.capture(0.0)) << k;
    const vision_pose_t& m = robot.vision_pose();
    EXPECT_EQ(m.utime, kBaseUtime + k * kFramePeriodUs) << k;  // base + round(t · 1e6)
    EXPECT_EQ(m.sequence, k);
    EXPECT_EQ(m.valid, 1);
    EXPECT_EQ(m.quality, 1.0f);
    EXPECT_EQ(m.theta, wrap_angle(q[0])) << k;
    EXPECT_EQ(m.x, q[1]) << k;
    EXPECT_EQ(m.y, q[2]) << k;
    robot.advance();
  }
  EXPECT_EQ(robot.counters().frames_published, 64);
  // It moved: 1 s at u2 = r (ωL + ωR) / 2 = 0.5 m/s on an arc.
  EXPECT_GT(std::hypot(robot.plant().pose()[1] - start[1], robot.plant().pose()[2] - start[2]), 0.2);
}

TEST(RobotSimCore, DroppedFramesAreFlaggedBlackoutsAndLatencyWarmUpPublishNothing) {
  ExperimentParams dropping = noiseless();
  dropping.sensor.drop_probability = 1.0;  // the camera loses the markers in every frame
  RobotSimCore blind(circle(), dropping, at_base());
  ASSERT_TRUE(blind.capture(0.0));
  EXPECT_EQ(blind.vision_pose().valid, 0);
  EXPECT_EQ(blind.vision_pose().quality, 0.0f);
  EXPECT_EQ(blind.vision_pose().x, 0.0);
  EXPECT_EQ(blind.vision_pose().sequence, 0);

  ExperimentParams late = noiseless();
  late.sensor.latency_frames = 2;
  RobotSimParams params = at_base();
  params.blackouts = {{0.5, 0.25}};  // frames 32..47 (t = 0.5 … 0.734375 s) are dark
  RobotSimCore robot(circle(), late, params);
  std::vector<std::int64_t> published;
  for (int k = 0; k < 64; ++k) {
    if (robot.capture(0.0)) {
      published.push_back(robot.vision_pose().sequence);
      // Delivered two frames late, stamped with its own exposure.
      EXPECT_EQ(robot.vision_pose().utime, kBaseUtime + robot.vision_pose().sequence * kFramePeriodUs);
      EXPECT_EQ(robot.vision_pose().sequence, k - 2);
    }
    robot.advance();
  }
  // 64 steps − 2 warm-up − 16 dark = 46 messages; the first is exposure 0, none of 30..45
  // (delivered at steps 32..47) is published, 46 is.
  ASSERT_EQ(published.size(), 46u);
  EXPECT_EQ(published.front(), 0);
  EXPECT_EQ(published[29], 29);
  EXPECT_EQ(published[30], 46);
  EXPECT_EQ(robot.counters().frames_published, 46);
}

TEST(RobotSimCore, WheelStateCarriesSpeedsSetPointsAndCounters) {
  RobotSimCore robot(circle(), noiseless(), at_base());
  ASSERT_TRUE(robot.handle_wheel_command(command(-1, 5.0, 6.0), 0.0));
  for (int k = 0; k < 10; ++k) {
    robot.capture(0.0);
    const auto& s = robot.wheel_state();
    EXPECT_EQ(s.utime, kBaseUtime + k * kFramePeriodUs);
    EXPECT_EQ(s.sequence, k);
    EXPECT_EQ(s.omega_left, robot.plant().wheel_speeds()[0]);
    EXPECT_EQ(s.omega_right, robot.plant().wheel_speeds()[1]);
    EXPECT_EQ(s.omega_left_cmd, 5.0);
    EXPECT_EQ(s.omega_right_cmd, 6.0);
    EXPECT_EQ(s.commands_received, 1);
    EXPECT_EQ(s.command_timeouts, 0);
    EXPECT_EQ(s.watchdog_stopped, 0);
    robot.advance();
  }
  // The wheel PI loops (~100 rad/s bandwidth) follow the set-point within 0.14 s.
  EXPECT_NEAR(robot.wheel_state().omega_left, 5.0, 0.5);
  EXPECT_NEAR(robot.wheel_state().omega_right, 6.0, 0.5);
}

TEST(RobotSimCore, LockStepAwaitsTheFrameAndStopsTheWheelsOnTimeout) {
  RobotSimParams params = at_base();
  params.lockstep = true;
  params.lockstep_wait = 0.5;
  RobotSimCore robot(circle(), noiseless(), params);
  EXPECT_EQ(robot.awaited_sequence(), -1);
  ASSERT_TRUE(robot.capture(1.0));
  EXPECT_EQ(robot.awaited_sequence(), 0);
  EXPECT_FALSE(robot.awaited_arrived());
  EXPECT_TRUE(robot.waiting(1.2));
  EXPECT_DOUBLE_EQ(robot.wait_deadline(), 1.5);
  ASSERT_TRUE(robot.handle_wheel_command(command(0, 1.0, 2.0), 1.3));
  EXPECT_TRUE(robot.awaited_arrived());
  EXPECT_FALSE(robot.waiting(1.3));
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d(1.0, 2.0));
  robot.advance();

  ASSERT_TRUE(robot.capture(2.0));
  EXPECT_EQ(robot.awaited_sequence(), 1);
  ASSERT_TRUE(robot.handle_wheel_command(command(0, 3.0, 4.0), 2.1));  // late answer to frame 0
  EXPECT_FALSE(robot.awaited_arrived());
  EXPECT_TRUE(robot.waiting(2.49));
  EXPECT_FALSE(robot.waiting(2.5));  // gave up: zero set-point, one timeout
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d::Zero());
  EXPECT_TRUE(robot.watchdog_stopped());
  EXPECT_FALSE(robot.waiting(2.6));
  EXPECT_EQ(robot.counters().command_timeouts, 1);
  robot.advance();
  // The next frame goes unanswered too: still the same stop, counted once.
  ASSERT_TRUE(robot.capture(2.6));
  EXPECT_TRUE(robot.waiting(2.7));
  EXPECT_FALSE(robot.waiting(3.1));
  EXPECT_EQ(robot.counters().command_timeouts, 1);
  robot.advance();
  // The answer to the next frame restarts the wheels.
  ASSERT_TRUE(robot.capture(3.2));
  ASSERT_TRUE(robot.handle_wheel_command(command(3, 5.0, 6.0), 3.3));
  EXPECT_FALSE(robot.waiting(3.3));
  EXPECT_FALSE(robot.watchdog_stopped());
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d(5.0, 6.0));

  // In real time nothing is awaited.
  RobotSimCore real_time(circle(), noiseless(), at_base());
  ASSERT_TRUE(real_time.capture(0.0));
  EXPECT_FALSE(real_time.waiting(100.0));
  EXPECT_EQ(real_time.counters().command_timeouts, 0);
}

TEST(RobotSimCore, BadCommandBytesAreCountedAndIgnored) {
  RobotSimCore robot(circle(), noiseless(), at_base());
  const auto good = encode(command(0, 1.0, 2.0));
  EXPECT_FALSE(robot.handle_command(good.data(), static_cast<int>(good.size()) - 1, 0.0));  // truncated
  const std::uint8_t junk[3] = {1, 2, 3};
  EXPECT_FALSE(robot.handle_command(junk, 3, 0.0));
  EXPECT_FALSE(robot.handle_command(nullptr, 0, 0.0));
  vision_pose_t foreign{};  // another type's fingerprint
  EXPECT_FALSE(hand(robot, foreign, 0.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(hand(robot, command(0, nan, 1.0), 0.0));
  EXPECT_FALSE(hand(robot, command(0, 1.0, -inf), 0.0));
  EXPECT_EQ(robot.counters().bad_commands, 6);
  EXPECT_EQ(robot.counters().commands_received, 0);
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d::Zero());
  EXPECT_TRUE(robot.handle_command(good.data(), static_cast<int>(good.size()), 0.0));
  EXPECT_EQ(robot.plant().wheel_command(), Eigen::Vector2d(1.0, 2.0));
  EXPECT_EQ(robot.counters().commands_received, 1);
}

TEST(RobotSimCore, LatencyRingKeepsOneSamplePerFrameMatchedBySequence) {
  RobotSimCore robot(circle(), noiseless(), at_base());
  for (int k = 0; k < 5; ++k) {
    ASSERT_TRUE(robot.capture(k));
    robot.advance();
  }
  // Answers out of order, after k + 1 ms; frame 2 twice; a frame never published; no frame.
  for (int k : {3, 0, 1, 2, 4}) robot.handle_wheel_command(command(k, 0.0, 0.0), k + 1e-3 * (k + 1));
  robot.handle_wheel_command(command(2, 0.0, 0.0), 10.0);
  robot.handle_wheel_command(command(99, 0.0, 0.0), 10.0);
  robot.handle_wheel_command(command(-1, 0.0, 0.0), 10.0);
  const std::vector<double>& l = robot.latencies();
  ASSERT_EQ(l.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const int k = std::vector<int>{3, 0, 1, 2, 4}[i];
    EXPECT_NEAR(l[i], 1e-3 * (k + 1), 1e-9) << i;
  }
  EXPECT_EQ(robot.counters().commands_received, 8);
  const std::string report = robot.latency_report_json();
  EXPECT_NE(report.find("\"count\": 5,"), std::string::npos) << report;
  EXPECT_NE(report.find("\"max_s\": 0.005,"), std::string::npos) << report;
  EXPECT_NE(report.find("\"frames\": 5, \"commands\": 8, \"command_timeouts\": 0"), std::string::npos)
      << report;

  // A frame whose ring slot was reused (1024 frames later) is no longer timed.
  for (std::size_t k = 5; k <= RobotSimCore::kPublishRing; ++k) {
    robot.capture(20.0);
    robot.advance();
  }
  robot.handle_wheel_command(command(0, 0.0, 0.0), 21.0);  // slot 0 now holds frame 1024
  EXPECT_EQ(robot.latencies().size(), 5u);
  robot.handle_wheel_command(command(1024, 0.0, 0.0), 21.0);
  ASSERT_EQ(robot.latencies().size(), 6u);
  EXPECT_DOUBLE_EQ(robot.latencies().back(), 1.0);
}

TEST(RobotSimCore, BadParametersThrowNamingTheParameter) {
  const auto message = [](const RobotSimParams& p) -> std::string {
    try {
      RobotSimCore robot(circle(), noiseless(), p);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  RobotSimParams p;
  p.command_timeout = 0.0;
  EXPECT_NE(message(p).find("RobotSimParams.command_timeout must be in [0.001, 1e+09], got 0"),
            std::string::npos) << message(p);
  p = {};
  p.lockstep_wait = std::nan("");
  EXPECT_NE(message(p).find("RobotSimParams.lockstep_wait"), std::string::npos);
  p = {};
  p.duration = -1.0;
  EXPECT_NE(message(p).find("RobotSimParams.duration"), std::string::npos);
  p = {};
  p.blackouts = {{1.0, 0.5}, {-1.0, 0.5}};
  EXPECT_NE(message(p).find("RobotSimParams.blackouts[1].start"), std::string::npos) << message(p);
  p.blackouts = {{1.0, 0.0}};
  EXPECT_NE(message(p).find("RobotSimParams.blackouts[0].duration"), std::string::npos);
  ExperimentParams bad = noiseless();
  bad.schedule.start = "flying";
  EXPECT_THROW(RobotSimCore(circle(), bad, {}), std::invalid_argument);
  EXPECT_EQ(message(RobotSimParams{}), "");
}

// `--start-utime 9223372036854775807` once overflowed the frame utime, and
// `[robot] dt = 1e-12` spun the simulator at 100 % (ignoring SIGINT): both are refused at
// construction, naming the field.
TEST(RobotSimCore, ImplausibleStartUtimeAndPlantStepAreRejected) {
  const auto message = [](const ExperimentParams& e, const RobotSimParams& p) -> std::string {
    try {
      RobotSimCore robot(circle(), e, p);
    } catch (const std::invalid_argument& ex) {
      return ex.what();
    }
    return "";
  };
  RobotSimParams p;
  p.start_utime = std::numeric_limits<std::int64_t>::max();
  EXPECT_NE(message(noiseless(), p).find("RobotSimParams.start_utime"), std::string::npos);
  p.start_utime = -1;
  EXPECT_NE(message(noiseless(), p).find("RobotSimParams.start_utime"), std::string::npos);
  p.start_utime = kMaxStartUtime;  // the largest accepted: a day of frames does not overflow
  EXPECT_EQ(message(noiseless(), p), "");
  p = {};
  p.duration = 1e300;
  EXPECT_NE(message(noiseless(), p).find("RobotSimParams.duration"), std::string::npos);
  ExperimentParams e = noiseless();
  e.robot.dt = 1e-12;
  EXPECT_NE(message(e, {}).find("Mtv3Params.dt"), std::string::npos) << message(e, {});
  e.robot.dt = 1e-5;
  EXPECT_EQ(message(e, {}), "");
}

TEST(RobotSimCore, DurationEndsTheRun) {
  RobotSimParams params = at_base();
  params.duration = 0.5;
  RobotSimCore robot(circle(), noiseless(), params);
  int steps = 0;
  for (; !robot.finished(); ++steps) robot.advance();
  EXPECT_EQ(steps, 32);  // 0.5 s at 64 Hz
}

TEST(RobotSimCore, PerStepCallsDoNotAllocate) {
  RobotSimParams params = at_base();
  params.lockstep = true;
  params.blackouts = {{0.2, 0.1}};
  RobotSimCore robot(circle(), noiseless(), params);
  const auto bytes = encode(command(0, 1.0, 1.0));
  testing::AllocationCounter allocations;
  for (int k = 0; k < 200; ++k) {
    robot.capture(k);
    robot.handle_command(bytes.data(), static_cast<int>(bytes.size()), k);
    robot.handle_command(bytes.data(), 3, k);
    robot.check_watchdog(k);
    robot.waiting(k + 2.0);
    robot.advance();
  }
  EXPECT_EQ(allocations.count(), 0u);
}

/// The simulated robot and the station joined by their messages' bytes, as vfo-robot-sim
/// --lockstep and vfo-station run on LCM, with simulated time for the clock.
TEST(RobotSimStation, WiredByBytesTheyTrackThePaperCircle) {
  ExperimentParams experiment;  // the paper's robot, ground A and noisy 64 Hz camera
  experiment.schedule.initial_offset = Eigen::Vector3d(0.0, -0.1, 0.1);  // 14 cm off the start
  RobotSimParams params = at_base();
  params.lockstep = true;
  params.duration = 16.0;
  RobotSimCore robot(circle(), experiment, params);
  StationCore station(std::make_shared<CircleTrajectory>(), experiment.loop);

  double first_error = 0.0, last_sum = 0.0, last_max = 0.0, true_max = 0.0;
  int last_count = 0;
  std::vector<std::uint8_t> frame_bytes, command_bytes;
  while (!robot.finished()) {
    const double now = robot.time();
    ASSERT_TRUE(robot.capture(now));
    frame_bytes = encode(robot.vision_pose());
    ASSERT_TRUE(station.handle_vision(frame_bytes.data(), static_cast<int>(frame_bytes.size()), now));
    command_bytes = encode(station.command());
    ASSERT_TRUE(robot.handle_command(command_bytes.data(), static_cast<int>(command_bytes.size()), now));
    ASSERT_FALSE(robot.waiting(now));
    const auto& s = station.status();
    if (robot.step() == 0) first_error = s.error_norm;
    if (s.t > 12.0) {
      // The true position error against the reference the station tracks, besides its own.
      const Eigen::Vector3d q = robot.plant().pose();
      true_max = std::max(true_max, std::hypot(q[1] - s.reference[1], q[2] - s.reference[2]));
      last_sum += s.error_norm;
      last_max = std::max(last_max, s.error_norm);
      ++last_count;
    }
    robot.advance();
  }
  EXPECT_NEAR(first_error, std::hypot(0.1, 0.1), 0.005);
  ASSERT_EQ(last_count, 255);  // frames with 12 s < t < 16 s
  // Measured: mean 7.3 mm, max 13.7 mm, true max 11.7 mm (seeded camera noise, deterministic).
  EXPECT_LT(last_sum / last_count, 0.01);
  EXPECT_LT(last_max, 0.02);
  EXPECT_LT(true_max, 0.02);
  EXPECT_EQ(robot.counters().frames_published, 1024);
  EXPECT_EQ(robot.counters().commands_received, 1024);
  EXPECT_EQ(robot.counters().command_timeouts, 0);
  EXPECT_EQ(robot.counters().bad_commands, 0);
  EXPECT_EQ(robot.latencies().size(), 1024u);
  EXPECT_EQ(station.status().frames_accepted, 1024);
  EXPECT_EQ(station.status().commands_sent, 1024);
}

}  // namespace
}  // namespace vfo
