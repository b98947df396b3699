// StationDriver: bad options and channel names are refused at construction, naming the option,
// and the poll never sleeps past a deadline. memq:// only, no network.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "lcm_fixtures.hpp"
#include "vfo/lcm/channels.hpp"
#include "vfo/lcm/station_core.hpp"
#include "vfo/lcm/station_driver.hpp"

namespace vfo {
namespace {

using test::circle;

// `--vision-channel "["` once segfaulted (lcm_subscribe returned NULL, then
// lcm_subscription_set_queue_capacity on it); `--status-channel VISION_POSE` or
// `--vision-channel '.*'` made the station hear its own messages.
TEST(StationDriver, BadOrSelfLoopingChannelsAreRejectedAtConstruction) {
  const auto message = [](const LcmConfig& lcm) -> std::string {
    StationCore core(circle(), TrackingLoopParams{});
    StationDriverOptions options;
    options.lcm = lcm;
    options.lcm.url = "memq://";
    try {
      StationDriver driver(core, options);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  LcmConfig lcm;
  EXPECT_EQ(message(lcm), "");
  lcm.vision_channel = "[";
  EXPECT_NE(message(lcm).find("vision_channel '[' is not a valid LCM channel pattern"),
            std::string::npos) << message(lcm);
  lcm = {};
  lcm.station_command_channel = "(";
  EXPECT_NE(message(lcm).find("station_command_channel '('"), std::string::npos);
  lcm = {};
  lcm.status_channel = lcm.vision_channel;
  EXPECT_NE(message(lcm).find("vision_channel 'VISION_POSE' matches status_channel 'VISION_POSE'"),
            std::string::npos) << message(lcm);
  lcm = {};
  lcm.vision_channel = ".*";
  EXPECT_NE(message(lcm).find("matches command_channel"), std::string::npos) << message(lcm);
  lcm = {};
  lcm.command_channel = "";
  EXPECT_NE(message(lcm).find("command_channel must be 1 to 63 characters"), std::string::npos);
  lcm = {};
  lcm.vision_channel = "VISION_(POSE|POSE2)";  // a valid pattern that hears nothing of ours
  EXPECT_EQ(message(lcm), "");
  // The robot's side: the same check.
  EXPECT_THROW(validate_channels({{"command_channel", "MTV3_.*"}},
                                 {{"vision_channel", "VISION_POSE"}, {"wheel_state_channel", "MTV3_WHEEL_STATE"}}),
               std::invalid_argument);
}

TEST(StationDriver, OptionsOutOfRangeAreRejected) {
  StationCore core(circle(), TrackingLoopParams{});
  StationDriverOptions options;
  options.lcm.url = "memq://";
  options.fault_rate = 1e12;
  EXPECT_THROW(StationDriver(core, options), std::invalid_argument);
  options.fault_rate = std::nan("");
  EXPECT_THROW(StationDriver(core, options), std::invalid_argument);
  options.fault_rate = 20.0;
  options.latency_report = "/nonexistent-dir/report.json";
  EXPECT_THROW(StationDriver(core, options), std::invalid_argument);
  // The poll never sleeps past a deadline: rounded down, 0 for a past one.
  EXPECT_EQ(poll_timeout_ms(0.0049), 4);
  EXPECT_EQ(poll_timeout_ms(0.0009), 0);
  EXPECT_EQ(poll_timeout_ms(-1.0), 0);
  EXPECT_EQ(poll_timeout_ms(std::nan("")), 0);
  EXPECT_EQ(poll_timeout_ms(1e300), 60000);
}

}  // namespace
}  // namespace vfo
