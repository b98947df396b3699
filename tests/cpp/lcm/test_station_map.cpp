// The station keeps what the skid memory learned: the core counts the ends of runs (STOP, FAULT,
// run complete, shutdown), a second run continues with the memory, and StationMapKeeper (the
// driver's) writes the map at each end, counting a failure in the status instead of failing.

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "lcm_fixtures.hpp"
#include "vfo/lcm/clock.hpp"
#include "vfo/estimation/skid_map_file.hpp"
#include "vfo/lcm/station_core.hpp"
#include "vfo/lcm/station_driver.hpp"
#include "vfo/lcm/station_map.hpp"

namespace vfo {
namespace {

using test::circle;
using vfo_lcm::station_command_t;

constexpr int kLap = 129;  // frames of one lap of the paper's circle (2π·0.3 / 0.93 s at 64 Hz ≈ 2.03 s)

TrackingLoopParams learning_loop(const std::string& save_file = "") {
  TrackingLoopParams loop;
  loop.compensation = true;
  loop.learning.enabled = true;
  loop.learning.save_file = save_file;
  return loop;
}

void command(StationCore& core, std::int8_t which) {
  station_command_t cmd{};
  cmd.command = which;
  core.handle_command(cmd, 0.0);
}

// Frames first..last-1 of the robot on the circle, received at `now` [s] (monotonic clock).
void drive(StationCore& core, int first, int last, double now = 0.0) {
  for (int k = first; k < last; ++k) core.handle_frame(test::circle_frame(k), now);
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(StationMap, EveryEndOfARunThatTrackedIsCountedOnce) {
  StationCore core(circle(), learning_loop());
  EXPECT_EQ(core.run_ends(), 0);
  command(core, station_command_t::STOP);  // nothing tracked: no run ended
  EXPECT_EQ(core.run_ends(), 0);
  command(core, station_command_t::START);
  drive(core, 0, 2 * kLap);
  command(core, station_command_t::STOP);
  EXPECT_EQ(core.run_ends(), 1);
  command(core, station_command_t::STOP);  // already stopped
  core.stop(1.0);                           // the shutdown after it
  EXPECT_EQ(core.run_ends(), 1);
  // A FAULT ends the run too: the vision stops (the wall-clock watchdog trips).
  command(core, station_command_t::START);
  drive(core, 2 * kLap, 2 * kLap + 20);
  EXPECT_FALSE(core.check_watchdog(0.0));
  EXPECT_TRUE(core.check_watchdog(10.0));
  EXPECT_EQ(core.state(), StationState::kFault);
  EXPECT_EQ(core.run_ends(), 2);
  EXPECT_TRUE(core.check_watchdog(20.0));  // still the same FAULT
  core.stop(30.0);
  EXPECT_EQ(core.run_ends(), 2);
  // A completed run (the vision ends at [experiment] warmup + duration).
  StationParams ends;
  ends.run_end = 1.0;
  StationCore complete(circle(), learning_loop(), ends);
  drive(complete, 0, 70);  // 69 frame periods ≈ 1.08 s of reference time
  EXPECT_TRUE(complete.check_watchdog(10.0));
  EXPECT_EQ(complete.runs_completed(), 1);
  EXPECT_EQ(complete.run_ends(), 1);
}

TEST(StationMap, ASecondRunStartsWithWhatTheFirstLearned) {
  StationCore core(circle(), learning_loop());
  EXPECT_EQ(core.status().map_hash, 0);  // started empty
  drive(core, 0, 3 * kLap);
  command(core, station_command_t::STOP);
  const std::int64_t learned = memory_hash(core.loop().memory());
  ASSERT_NE(learned, 0);
  // START re-initialises the loop (a new reference from the next frame) and keeps the memory.
  command(core, station_command_t::START);
  EXPECT_EQ(memory_hash(core.loop().memory()), learned);
  drive(core, 3 * kLap, 3 * kLap + 1);
  EXPECT_GT(core.status().memory_confidence, 0.0);
  // A station without the memory sees none on the same frame.
  StationCore fresh(circle(), learning_loop());
  drive(fresh, 3 * kLap, 3 * kLap + 1);
  EXPECT_EQ(fresh.status().memory_confidence, 0.0);
}

TEST(StationMap, TheKeeperWritesTheMapAtEachRunEndAndCountsIt) {
  const std::string path = ::testing::TempDir() + "station_map_keeper.txt";
  std::remove(path.c_str());
  StationCore core(circle(), learning_loop(path));
  StationMapKeeper keeper(core, false);
  ASSERT_TRUE(keeper.active());
  EXPECT_FALSE(keeper.update());  // no run ended yet: nothing written
  EXPECT_FALSE(std::ifstream(path).good());
  drive(core, 0, 2 * kLap);
  EXPECT_FALSE(keeper.update());  // still running
  command(core, station_command_t::STOP);
  EXPECT_TRUE(keeper.update());
  const std::string reference = ::testing::TempDir() + "station_map_reference.txt";
  core.loop().memory().save(reference);
  const std::string first = read(path);
  EXPECT_EQ(first, read(reference));
  EXPECT_GT(first.size(), 1000u);
  EXPECT_EQ(core.status().map_saves, 1);
  EXPECT_EQ(core.status().map_save_failures, 0);
  // The next run continues and its end replaces the file with the larger map.
  command(core, station_command_t::START);
  drive(core, 2 * kLap, 4 * kLap);
  core.stop(0.0);
  EXPECT_TRUE(keeper.update());
  core.loop().memory().save(reference);
  EXPECT_EQ(read(path), read(reference));
  EXPECT_NE(read(path), first);
  EXPECT_EQ(core.status().map_saves, 2);
  // A station started from that map holds it (its status says which map: the same hash).
  TrackingLoopParams again = learning_loop();
  again.learning.map_file = path;
  const StationCore second(circle(), again);
  EXPECT_EQ(second.status().map_hash, memory_hash(core.loop().memory()));
  EXPECT_NE(second.status().map_hash, 0);
  std::remove(path.c_str());
  std::remove(reference.c_str());
}

TEST(StationMap, AFailedWriteIsOneLineAndCountedNeverAnError) {
  const std::string dir = ::testing::TempDir() + "station_map_gone";
  ::mkdir(dir.c_str(), 0755);
  const std::string path = dir + "/map.txt";
  StationCore core(circle(), learning_loop(path));
  StationMapKeeper keeper(core, false);
  drive(core, 0, kLap);
  ::rmdir(dir.c_str());  // the folder went away during the run (a removed stick)
  command(core, station_command_t::STOP);
  ::testing::internal::CaptureStderr();
  EXPECT_TRUE(keeper.update());
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.find("[vfo-station] cannot write the skid map '" + path + "'"), 0u) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1);  // one line
  EXPECT_EQ(core.status().map_saves, 0);
  EXPECT_EQ(core.status().map_save_failures, 1);
  EXPECT_EQ(keeper.failures(), 1);
  // The station goes on: the next run's end tries again.
  ::mkdir(dir.c_str(), 0755);
  command(core, station_command_t::START);
  drive(core, kLap, kLap + 10);
  command(core, station_command_t::STOP);
  EXPECT_TRUE(keeper.update());
  EXPECT_EQ(core.status().map_saves, 1);
  EXPECT_EQ(core.status().map_save_failures, 1);
  std::remove(path.c_str());
  ::rmdir(dir.c_str());
}

// The signal path: the driver's run() ends (its stop flag set), stops the core and writes the map
// before the final status, which counts it.
TEST(StationMap, TheDriverWritesTheMapWhenASignalEndsTheRun) {
  const std::string path = ::testing::TempDir() + "station_map_driver.txt";
  std::remove(path.c_str());
  StationCore core(circle(), learning_loop(path));
  StationDriverOptions options;
  options.lcm.url = "memq://";
  options.print_period = 0.0;
  StationDriver driver(core, options);
  drive(core, 0, 2 * kLap, monotonic_seconds());  // as the driver's vision callback hands them over
  const volatile std::sig_atomic_t stop = 1;
  EXPECT_EQ(driver.run(stop), 0);
  EXPECT_EQ(core.run_ends(), 1);  // the shutdown's stop (or a trip, on a machine stalled 0.1 s)
  const std::string reference = ::testing::TempDir() + "station_map_driver_reference.txt";
  core.loop().memory().save(reference);
  EXPECT_EQ(read(path), read(reference));
  EXPECT_GT(read(path).size(), 1000u);
  EXPECT_EQ(core.status().map_saves, 1);
  // A save_file whose folder is missing stops the driver at construction, naming the key.
  StationCore bad(circle(), learning_loop(::testing::TempDir() + "no_such_folder_for_driver_maps/map.txt"));
  EXPECT_THROW(StationDriver(bad, options), std::invalid_argument);
  std::remove(path.c_str());
  std::remove(reference.c_str());
}

TEST(StationMap, AnUnwritableSaveFileIsRefusedAtStartAndLearningOffKeepsNothing) {
  StationCore bad(circle(), learning_loop(::testing::TempDir() + "no_such_folder_for_station_maps/map.txt"));
  try {
    StationMapKeeper keeper(bad);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("[learning] save_file"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  const std::string path = ::testing::TempDir() + "station_map_learning_off.txt";
  std::remove(path.c_str());
  TrackingLoopParams off = learning_loop(path);
  off.learning.enabled = false;
  StationCore core(circle(), off);
  StationMapKeeper keeper(core);
  EXPECT_FALSE(keeper.active());
  drive(core, 0, 10);
  command(core, station_command_t::STOP);
  EXPECT_FALSE(keeper.update());
  EXPECT_FALSE(std::ifstream(path).good());
  EXPECT_EQ(core.status().memory_confidence, 0.0);
}

}  // namespace
}  // namespace vfo
