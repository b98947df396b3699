// LcmEndpoint over memq:// (no network): what it publishes comes back sealed with a key and as
// plain LCM bytes without one, accept() unwraps and reports the verifier's counters, and a channel
// LCM refuses is named.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <lcm/lcm.h>

#include "lcm_fixtures.hpp"
#include "vfo/lcm/lcm_endpoint.hpp"
#include "vfo_lcm/vision_pose_t.hpp"

namespace vfo {
namespace {

/// What a core sees of the endpoint: the decoded frames and the verifier's counters.
struct Receiver {
  LcmEndpoint* endpoint = nullptr;
  std::vector<vfo_lcm::vision_pose_t> frames;
  std::vector<std::uint8_t> raw;  // the bytes of the last message as received
  int rejected = 0;
  bool authenticated = false;
  AuthCounters counters{};

  void set_auth_counters(const AuthCounters& c) {
    authenticated = true;
    counters = c;
  }
  static void on(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
    auto* self = static_cast<Receiver*>(user);
    const auto* bytes = static_cast<const std::uint8_t*>(rbuf->data);
    self->raw.assign(bytes, bytes + rbuf->data_size);
    const void* data = rbuf->data;
    int size = static_cast<int>(rbuf->data_size);
    if (!self->endpoint->accept(*self, channel, data, size)) {
      ++self->rejected;
      return;
    }
    vfo_lcm::vision_pose_t f;
    ASSERT_EQ(f.decode(data, 0, size), size);
    self->frames.push_back(f);
  }
};

LcmConfig memq(const std::string& key_file = "") {
  LcmConfig c;
  c.url = "memq://";
  c.key_file = key_file;
  return c;
}

TEST(LcmEndpoint, WithoutAKeyPublishesPlainLcmBytesAndAcceptsThemAsTheyAre) {
  LcmEndpoint endpoint(memq());
  EXPECT_FALSE(endpoint.authenticated());
  EXPECT_EQ(endpoint.auth_counters(), nullptr);
  Receiver receiver;
  receiver.endpoint = &endpoint;
  endpoint.subscribe("VISION_POSE", &Receiver::on, &receiver, 16);
  const vfo_lcm::vision_pose_t f = test::circle_frame(3);
  endpoint.publish("VISION_POSE", f);
  ASSERT_GT(endpoint.handle(100), 0);  // a message handled
  ASSERT_EQ(receiver.frames.size(), 1u);
  EXPECT_EQ(receiver.raw, test::encode(f));  // the bytes of an unauthenticated run, unchanged
  EXPECT_EQ(receiver.frames[0].utime, f.utime);
  EXPECT_FALSE(receiver.authenticated);
}

TEST(LcmEndpoint, WithAKeySealsWhatItPublishesAndUnwrapsWhatItAccepts) {
  const auto dir = std::filesystem::temp_directory_path() / ("vfo_endpoint_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string key = (dir / "key").string();
  {
    std::ofstream out(key, std::ios::binary);
    for (int i = 0; i < 32; ++i) out.put(static_cast<char>(i));
  }
  std::filesystem::permissions(key, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  LcmEndpoint endpoint(memq(key));
  std::filesystem::remove_all(dir);
  EXPECT_TRUE(endpoint.authenticated());
  Receiver receiver;
  receiver.endpoint = &endpoint;
  endpoint.subscribe("VISION_POSE", &Receiver::on, &receiver);
  const vfo_lcm::vision_pose_t f = test::circle_frame(4);
  endpoint.publish("VISION_POSE", f);
  ASSERT_GT(endpoint.handle(100), 0);  // a message handled
  ASSERT_EQ(receiver.frames.size(), 1u);
  EXPECT_EQ(receiver.raw.size(), test::encode(f).size() + kAuthOverhead);
  EXPECT_EQ(receiver.frames[0].sequence, 4);
  EXPECT_TRUE(receiver.authenticated);
  EXPECT_EQ(receiver.counters.accepted, 1);
  ASSERT_NE(endpoint.auth_counters(), nullptr);
  EXPECT_EQ(endpoint.auth_counters()->accepted, 1);
}

TEST(LcmEndpoint, NamesAChannelLcmRefusesAndAUrlItCannotOpen) {
  LcmEndpoint endpoint(memq());
  Receiver receiver;
  try {
    endpoint.subscribe("[", &Receiver::on, &receiver);
    FAIL() << "an invalid channel pattern was subscribed";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "LCM: cannot subscribe to '['");
  }
  LcmConfig bad = memq();
  bad.url = "nosuchprovider://";
  EXPECT_THROW(LcmEndpoint{bad}, std::runtime_error);
}

}  // namespace
}  // namespace vfo
