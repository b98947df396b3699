// RobotSimDriver: options are refused before LCM opens, naming the option, and a lock-step run
// over memq:// (no station) ends at its duration with the latency report written.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "vfo/lcm/robot_sim_driver.hpp"

namespace vfo {
namespace {

RobotSimDriverOptions memq() {
  RobotSimDriverOptions o;
  o.lcm.url = "memq://";
  o.print_period = 0.0;
  return o;
}

std::string error(const RobotSimDriverOptions& options, bool lockstep) {
  try {
    validated(options, lockstep);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RobotSimDriver, RefusesASpeedOutsideItsRangeForTheMode) {
  RobotSimDriverOptions o = memq();
  EXPECT_EQ(error(o, false), "");
  o.speed = 0.0;  // unpaced: lock-step only
  EXPECT_EQ(error(o, true), "");
  EXPECT_EQ(error(o, false), "--speed must be in [0.001, 1000] (0 too with --lockstep), got 0");
  o.speed = 2000.0;
  EXPECT_NE(error(o, true).find("--speed must be in [0.001, 1000]"), std::string::npos);
  o.speed = std::nan("");
  EXPECT_NE(error(o, true).find("--speed"), std::string::npos);
}

TEST(RobotSimDriver, RefusesSelfLoopingChannelsAndAnUnwritableReport) {
  RobotSimDriverOptions o = memq();
  o.lcm.command_channel = "MTV3_.*";  // would hear its own wheel states
  EXPECT_NE(error(o, false).find("command_channel 'MTV3_.*' matches wheel_state_channel"), std::string::npos)
      << error(o, false);
  o = memq();
  o.latency_report = "/nonexistent-dir/report.json";
  EXPECT_EQ(error(o, false), "latency_report: cannot write '/nonexistent-dir/report.json'");
  // The constructor checks the same before opening LCM.
  RobotSimParams p;
  p.start_utime = 1;
  RobotSimCore robot(CircleTrajectory{}, ExperimentParams{}, p);
  EXPECT_THROW(RobotSimDriver(robot, o), std::invalid_argument);
}

TEST(RobotSimDriver, AnUnpacedLockStepRunEndsAtItsDurationAndWritesTheReport) {
  RobotSimParams p;
  p.lockstep = true;
  p.lockstep_wait = 1e-3;  // no station answers: give up on each frame after 1 ms
  p.duration = 0.25;       // 16 frames
  p.start_utime = 1;
  RobotSimCore robot(CircleTrajectory{}, ExperimentParams{}, p);
  RobotSimDriverOptions o = memq();
  o.speed = 0.0;
  const auto report = std::filesystem::temp_directory_path() / ("vfo_robot_" + std::to_string(::getpid()) + ".json");
  o.latency_report = report.string();
  RobotSimDriver driver(robot, o);
  const volatile std::sig_atomic_t stop = 0;
  EXPECT_EQ(driver.run(stop), 0);
  EXPECT_TRUE(robot.finished());
  EXPECT_EQ(robot.step(), 16);
  std::ifstream in(report);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(report);
  EXPECT_NE(text.str().find("\"count\": 0"), std::string::npos) << text.str();  // nothing answered
}

}  // namespace
}  // namespace vfo
