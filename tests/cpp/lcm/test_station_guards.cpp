// StationCore's answers to bad frames: one packet must neither lock the station out nor poison it.
// Each case below was reproduced on the station before FrameGuard; the tests assert the counts and
// the commands. FrameGuard's own verdicts: test_frame_guard.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "lcm_fixtures.hpp"
#include "vfo/lcm/station_core.hpp"

namespace vfo {
namespace {

using test::circle;
using test::kBaseUtime;
using vfo_lcm::mtv3_wheel_cmd_t;
using vfo_lcm::vision_pose_t;

constexpr std::int64_t kMaxUtime = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kMinUtime = std::numeric_limits<std::int64_t>::min();

bool finite(const mtv3_wheel_cmd_t& c) { return std::isfinite(c.omega_left) && std::isfinite(c.omega_right); }

void expect_same_command(const StationCore& a, const StationCore& b, std::int64_t k) {
  EXPECT_EQ(a.command().omega_left, b.command().omega_left) << "frame " << k;
  EXPECT_EQ(a.command().omega_right, b.command().omega_right) << "frame " << k;
  EXPECT_EQ(a.command().source, b.command().source) << "frame " << k;
}

/// A frame whose every byte is random but whose encoding keeps the fingerprint (what a fuzzer
/// or a broken camera sends); NaN poses included.
vision_pose_t garbage(std::mt19937_64& rng) {
  vision_pose_t f{};
  const auto bits = [&rng]() {
    const std::uint64_t u = rng();
    double d;
    std::memcpy(&d, &u, sizeof d);
    return d;
  };
  f.utime = static_cast<std::int64_t>(rng());
  f.sequence = static_cast<std::int64_t>(rng());
  f.theta = bits();
  f.x = bits();
  f.y = bits();
  f.valid = static_cast<std::int8_t>(rng());
  f.quality = 1.0f;
  return f;
}

// One frame with a far-future utime once made every later real frame "non-increasing": FAULT for
// ever, START did not clear it, ‖e*‖ = 6.5e261 in the status.
TEST(StationGuards, FarFutureUtimeOrGarbageNeverLocksTheStationOut) {
  StationCore core(circle(), TrackingLoopParams{});
  StationCore clean(circle(), TrackingLoopParams{});
  for (int k = 0; k < 50; ++k) {
    ASSERT_TRUE(core.handle_frame(test::circle_frame(k), 0.0));
    ASSERT_TRUE(clean.handle_frame(test::circle_frame(k), 0.0));
  }
  vision_pose_t future = test::circle_frame(50);
  future.utime = kBaseUtime + 1'000'000'000'000'000'000;  // 31,700 years ahead
  EXPECT_FALSE(core.handle_frame(future, 0.0));
  std::mt19937_64 rng(12);
  int answered = 0;
  for (int i = 0; i < 1000; ++i) answered += core.handle_frame(garbage(rng), 0.0) ? 1 : 0;
  EXPECT_EQ(answered, 0);  // none of the garbage is a plausible step after frame 49
  EXPECT_EQ(core.status().frames_rejected, 1001);
  // The real frames go on as if nothing had arrived: the same commands bit for bit.
  for (int k = 50; k < 100; ++k) {
    ASSERT_TRUE(core.handle_frame(test::circle_frame(k), 0.0));
    ASSERT_TRUE(clean.handle_frame(test::circle_frame(k), 0.0));
    expect_same_command(core, clean, k);
  }
  EXPECT_EQ(core.status().frames_accepted, 100);
  EXPECT_EQ(core.state(), StationState::kRunning);
  EXPECT_LT(core.status().error_norm, 1e-6);
  EXPECT_EQ(core.status().clock_reanchors, 0);
}

TEST(StationGuards, AConsistentRunOfFramesReanchorsTheClock) {
  // The camera restarts with its clock 10 s back: resync_frames (5) mutually consistent frames
  // re-anchor the clock, the station's time goes on increasing and tracking resumes.
  StationCore core(circle(), TrackingLoopParams{});
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(core.handle_frame(test::circle_frame(k), 0.0));
  const double t_before = core.status().t;
  for (int k = 50; k < 54; ++k) {
    vision_pose_t f = test::circle_frame(k);
    f.utime -= 10'000'000;
    EXPECT_FALSE(core.handle_frame(f, 0.0)) << k;
  }
  vision_pose_t f = test::circle_frame(54);
  f.utime -= 10'000'000;
  ASSERT_TRUE(core.handle_frame(f, 0.0));
  EXPECT_EQ(core.status().clock_reanchors, 1);
  EXPECT_EQ(core.status().utime_rejected, 5);
  EXPECT_EQ(core.command().source, +mtv3_wheel_cmd_t::SOURCE_TRACKING);
  EXPECT_EQ(core.status().recoveries, 1);
  // t continues: the run's extent (4 periods) plus one mean step after the last accepted frame.
  EXPECT_DOUBLE_EQ(core.status().t, t_before + 5 * kFramePeriod);
  for (int k = 55; k < 60; ++k) {
    vision_pose_t g = test::circle_frame(k);
    g.utime -= 10'000'000;
    ASSERT_TRUE(core.handle_frame(g, 0.0));
    EXPECT_EQ(core.command().source, +mtv3_wheel_cmd_t::SOURCE_TRACKING);
  }
  EXPECT_EQ(core.state(), StationState::kRunning);
}

// One frame at x = 1e308 (finite) once gave zero commands for ever with NaN estimates while the
// status said RUNNING; outliers of 0.5 m … 1e20 m pushed ‖e*‖ to 0.26–0.95 m.
TEST(StationGuards, PoseOutliersAreHeldAndNeverReachTheLoop) {
  const std::vector<double> outliers{0.5, 1.0, 10.0, 1e3, 1e20, 1e308};
  StationCore core(circle(), TrackingLoopParams{});
  StationCore clean(circle(), TrackingLoopParams{});  // never sees the outlier frames
  std::int64_t k = 0;
  for (; k < 30; ++k) {
    core.handle_frame(test::circle_frame(k), 0.0);
    clean.handle_frame(test::circle_frame(k), 0.0);
  }
  for (const double d : outliers) {
    vision_pose_t bad = test::circle_frame(k);
    bad.x += d;
    const mtv3_wheel_cmd_t last = core.command();
    ASSERT_TRUE(core.handle_frame(bad, 0.0));
    // Held, answering the frame; the loop never saw it.
    EXPECT_EQ(core.command().source, +mtv3_wheel_cmd_t::SOURCE_HOLD) << d;
    EXPECT_EQ(core.command().omega_left, last.omega_left) << d;
    EXPECT_EQ(core.command().frame_sequence, k);
    ++k;
    for (int i = 0; i < 10; ++i, ++k) {
      ASSERT_TRUE(core.handle_frame(test::circle_frame(k), 0.0));
      ASSERT_TRUE(clean.handle_frame(test::circle_frame(k), 0.0));
      expect_same_command(core, clean, k);
    }
    EXPECT_LT(core.status().error_norm, 1e-3) << d;
    EXPECT_TRUE(std::isfinite(core.status().pose_estimate[1])) << d;
  }
  EXPECT_EQ(core.status().pose_rejected, static_cast<std::int64_t>(outliers.size()));
  EXPECT_EQ(core.status().pose_reinits, 0);
  EXPECT_EQ(core.status().recoveries, 0);
  EXPECT_EQ(core.state(), StationState::kRunning);
  // A heading flip by π is gated too.
  vision_pose_t flipped = test::circle_frame(k);
  flipped.theta += M_PI;
  ASSERT_TRUE(core.handle_frame(flipped, 0.0));
  EXPECT_EQ(core.status().pose_rejected, static_cast<std::int64_t>(outliers.size()) + 1);
}

TEST(StationGuards, ARealJumpIsAcceptedAfterAShortRun) {
  // The robot is picked up and put down 1 m away: resync_frames − 1 frames are held, the next
  // one re-initialises the loop from the new pose.
  StationCore core(circle(), TrackingLoopParams{});
  for (int k = 0; k < 30; ++k) core.handle_frame(test::circle_frame(k), 0.0);
  for (int k = 30; k < 34; ++k) {
    vision_pose_t f = test::circle_frame(k);
    f.x += 1.0;
    ASSERT_TRUE(core.handle_frame(f, 0.0));
    EXPECT_EQ(core.command().source, +mtv3_wheel_cmd_t::SOURCE_HOLD) << k;
  }
  vision_pose_t f = test::circle_frame(34);
  f.x += 1.0;
  ASSERT_TRUE(core.handle_frame(f, 0.0));
  EXPECT_EQ(core.command().source, +mtv3_wheel_cmd_t::SOURCE_TRACKING);
  EXPECT_EQ(core.loop().status().frame, FrameStatus::kInitialised);
  EXPECT_EQ(core.status().pose_rejected, 4);
  EXPECT_EQ(core.status().pose_reinits, 1);
  EXPECT_EQ(core.status().recoveries, 1);
  EXPECT_NEAR(core.status().pose_used[1], f.x, 0.02);
}

// Found by libFuzzer: a NaN wheel command after 242 runs (first frame θ = 0, x = −8.19e306), and
// signed overflow in the utime arithmetic.
TEST(StationGuards, FuzzedFramesNeverGiveANonFiniteCommandOrOverflow) {
  StationCore core(circle(), TrackingLoopParams{});
  vision_pose_t first{};
  first.utime = 1;
  first.x = -8.19e306;
  first.valid = 1;
  ASSERT_TRUE(core.handle_frame(first, 0.0));
  EXPECT_EQ(core.command().omega_left, 0.0);
  EXPECT_EQ(core.status().pose_rejected, 1);
  // Extreme utimes in every order: each difference would overflow int64.
  for (const std::int64_t u : {kMaxUtime, kMinUtime, kMaxUtime - 1, kMinUtime + 1, std::int64_t{0},
                               kMaxUtime, kMaxUtime}) {
    vision_pose_t f = test::circle_frame(0);
    f.utime = u;
    core.handle_frame(f, 1e300);
    EXPECT_TRUE(finite(core.command()));
    EXPECT_TRUE(std::isfinite(core.status().error_norm));
  }
  std::mt19937_64 rng(242);
  for (int i = 0; i < 5000; ++i) {
    vision_pose_t f = garbage(rng);
    if (i % 3 == 0) f.valid = 1;
    if (i % 5 == 0) f.utime = kMaxUtime - static_cast<std::int64_t>(rng() % 1000);
    core.handle_frame(f, static_cast<double>(i));
    ASSERT_TRUE(finite(core.command())) << i;
    ASSERT_TRUE(std::isfinite(core.status().error_norm)) << i;
    for (const double e : core.status().error) ASSERT_TRUE(std::isfinite(e)) << i;
  }
  // Watchdog commands at absurd monotonic times saturate instead of overflowing.
  StationCore fresh(circle(), TrackingLoopParams{});
  ASSERT_TRUE(fresh.handle_frame(test::circle_frame(0), 0.0));
  EXPECT_EQ(fresh.watchdog_command(1e300).utime, kMaxUtime);
  EXPECT_EQ(fresh.watchdog_command(-1e300).utime, kBaseUtime + kMinUtime);
  EXPECT_EQ(fresh.watchdog_command(std::nan("")).utime, kBaseUtime);
}

/// A trajectory that turns NaN after 0.5 s: the only way left to make the loop's output
/// non-finite, for the last guard before publishing.
class PoisonedTrajectory final : public Trajectory {
 public:
  ReferenceSample sample(double tau) const noexcept override {
    ReferenceSample r = circle_.sample(tau);
    if (tau > 0.5) r.x = r.y = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  std::string describe() const override { return "poisoned circle"; }

 private:
  CircleTrajectory circle_;
};

TEST(StationGuards, NonFiniteLoopOutputBecomesACountedZeroCommand) {
  StationCore core(std::make_shared<PoisonedTrajectory>(), TrackingLoopParams{});
  std::int64_t nonzero = 0;
  for (int k = 0; k < 64; ++k) {
    ASSERT_TRUE(core.handle_frame(test::circle_frame(k), 0.0));
    ASSERT_TRUE(finite(core.command())) << k;
    ASSERT_TRUE(std::isfinite(core.status().error_norm)) << k;
    nonzero += core.command().omega_left != 0.0 ? 1 : 0;
  }
  // Frames 0 … 31 were tracked: the law looks T/2 ahead (predict_half_step), τ + T/2 ≤ 0.5 s.
  EXPECT_EQ(nonzero, 32);
  EXPECT_EQ(core.status().nonfinite_commands, 32);
  EXPECT_EQ(core.command().source, +mtv3_wheel_cmd_t::SOURCE_WATCHDOG);
  EXPECT_EQ(core.state(), StationState::kFault);
}

// Frames flagged invalid whose utime advances 1 us each once gave 20,000 non-zero tracking
// commands in 2 s while the status said FAULT. (Off the camera's clock, the first resync_frames − 1
// are rejected; the clock then re-anchors on them and they are answered.)
TEST(StationGuards, InvalidFramesNeverProduceTrackingCommands) {
  StationCore core(circle(), TrackingLoopParams{});  // watchdog_timeout 0.1 s
  double now = 0.0;
  for (int k = 0; k < 20; ++k, now += kFramePeriod) {
    ASSERT_TRUE(core.handle_frame(test::circle_frame(k), now));
    core.check_watchdog(now);
  }
  const double last_valid = now - kFramePeriod;
  vision_pose_t f = test::circle_frame(19, false);
  int tracking = 0, held = 0, zero = 0, zero_after_trip = 0, answered = 0;
  for (int i = 0; i < 20000; ++i) {
    now += 1e-4;  // 20,000 frames in 2 s of wall time
    ++f.utime;
    ++f.sequence;
    const bool tripped = core.check_watchdog(now);
    if (!core.handle_frame(f, now)) continue;
    ++answered;
    const auto& c = core.command();
    tracking += c.source == mtv3_wheel_cmd_t::SOURCE_TRACKING ? 1 : 0;
    if (c.source == mtv3_wheel_cmd_t::SOURCE_HOLD) {
      ++held;
      EXPECT_LT(now - last_valid, 0.1 + 1e-9) << i;  // holding only within the vision timeout
    }
    zero += c.source != mtv3_wheel_cmd_t::SOURCE_HOLD && c.omega_left == 0.0 && c.omega_right == 0.0 ? 1 : 0;
    if (tripped) {
      zero_after_trip += c.omega_left == 0.0 && c.omega_right == 0.0 ? 1 : 0;
      EXPECT_EQ(core.state(), StationState::kFault);
    }
  }
  const int rejected = StationGuardParams{}.resync_frames - 1;
  EXPECT_EQ(answered, 20000 - rejected);
  EXPECT_EQ(core.status().clock_reanchors, 1);
  EXPECT_EQ(tracking, 0);
  EXPECT_EQ(held + zero, answered);
  EXPECT_GT(zero_after_trip, 19000);  // zero commands from the wall-clock trip on (0.1 s)
  EXPECT_EQ(core.status().frames_dropped, answered);
}

// One frame 0.2 / 0.5 / 0.9 s ahead (inside max_utime_step, so once accepted) moved the station's
// time base for good; copies of real frames with bits flipped ratcheted it second by second.
TEST(StationGuards, StrayFramesAndBitFlippedCopiesLeaveEveryRealCommandAsInACleanRun) {
  StationCore core(circle(), TrackingLoopParams{});
  StationCore clean(circle(), TrackingLoopParams{});
  std::mt19937_64 rng(19);
  int injected = 0;
  for (std::int64_t k = 0; k < 1024; ++k) {
    const vision_pose_t real = test::circle_frame(k);
    const std::vector<std::uint8_t> bytes = test::encode(real);
    const double now = k * kFramePeriod + 0.001;
    ASSERT_TRUE(core.handle_vision(bytes.data(), static_cast<int>(bytes.size()), now));
    ASSERT_TRUE(clean.handle_vision(bytes.data(), static_cast<int>(bytes.size()), now));
    expect_same_command(core, clean, k);
    ASSERT_EQ(core.status().t, clean.status().t) << k;
    if (k == 300 || k == 400 || k == 500) {
      vision_pose_t stray = real;
      stray.sequence = k + 1;
      stray.utime += k == 300 ? 200'000 : k == 400 ? 500'000 : 900'000;
      stray.valid = k == 400 ? 0 : 1;
      EXPECT_FALSE(core.handle_frame(stray, now + 0.0005)) << k;
      ++injected;
    }
    for (int i = 0; i < 20; ++i, ++injected) {
      std::vector<std::uint8_t> copy = bytes;
      const int flips = 1 + static_cast<int>(rng() % 3);
      for (int f = 0; f < flips; ++f) {
        const std::size_t at = 8 + rng() % (copy.size() - 8);  // after the type fingerprint
        copy[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
      }
      core.handle_vision(copy.data(), static_cast<int>(copy.size()), now + 0.0005);
    }
  }
  EXPECT_GT(injected, 20000);
  EXPECT_EQ(core.status().frames_accepted, 1024);
  EXPECT_EQ(core.status().clock_reanchors, 0);
  EXPECT_EQ(core.status().watchdog_trips, 0);
}

// A station frozen 500 ms (SIGSTOP) then resumed once sent tracking commands from frames up to
// 501 ms old: the kernel queue delivered them all at once.
TEST(StationGuards, BacklogAfterAStallAnswersWithZeroCommands) {
  StationCore core(circle(), TrackingLoopParams{});  // max_frame_age 0.1 s
  const double latency = 0.001;  // [s] exposure → receipt
  std::int64_t k = 0;
  for (; k < 64; ++k) ASSERT_TRUE(core.handle_frame(test::circle_frame(k), k * kFramePeriod + latency));
  // Frozen for 32 frames (500 ms); on resume all of them arrive within 1 ms.
  const double resume = k * kFramePeriod + 0.5;
  int old_tracked = 0, stale = 0;
  for (int i = 0; i < 32; ++i, ++k) {
    const double now = resume + 1e-5 * i;
    ASSERT_TRUE(core.handle_frame(test::circle_frame(k), now));
    const double age = now - (k * kFramePeriod + latency);
    if (core.command().source == mtv3_wheel_cmd_t::SOURCE_TRACKING) {
      old_tracked += age > 0.1 + kFramePeriod ? 1 : 0;
    } else {
      EXPECT_EQ(core.command().source, +mtv3_wheel_cmd_t::SOURCE_WATCHDOG);
      EXPECT_EQ(core.command().omega_left, 0.0);
      EXPECT_EQ(core.state(), StationState::kFault);
      ++stale;
    }
  }
  EXPECT_EQ(old_tracked, 0);
  EXPECT_GE(stale, 24);  // ages 0.5 … 0.11 s (the best offset is forgotten by 10 ms meanwhile)
  EXPECT_EQ(core.status().stale_frames, stale);
  // Live frames again: tracked, RUNNING.
  for (int i = 0; i < 10; ++i, ++k) {
    ASSERT_TRUE(core.handle_frame(test::circle_frame(k), k * kFramePeriod + latency));
    EXPECT_EQ(core.command().source, +mtv3_wheel_cmd_t::SOURCE_TRACKING);
  }
  EXPECT_EQ(core.state(), StationState::kRunning);
}

TEST(StationGuards, FrameAgeIgnoresASlowCameraAndConstantReplayTime) {
  // A simulation at half speed (frames every 2 T of wall time) and a replay (now constant) are
  // never old; a permanent 200 ms increase of the latency (frames still arriving at 64 Hz) is
  // accepted at the resync_frames-th late frame: 4 frames answered with a zero command.
  StationCore slow(circle(), TrackingLoopParams{});
  StationCore replay(circle(), TrackingLoopParams{});
  for (int k = 0; k < 640; ++k) {
    slow.handle_frame(test::circle_frame(k), 2.0 * k * kFramePeriod);
    replay.handle_frame(test::circle_frame(k), 0.0);
  }
  EXPECT_EQ(slow.status().stale_frames, 0);
  EXPECT_EQ(replay.status().stale_frames, 0);
  EXPECT_EQ(slow.status().frames_accepted, 640);

  StationCore shifted(circle(), TrackingLoopParams{});
  int k = 0;
  for (; k < 64; ++k) shifted.handle_frame(test::circle_frame(k), k * kFramePeriod);
  for (; k < 64 * 8; ++k) shifted.handle_frame(test::circle_frame(k), k * kFramePeriod + 0.2);
  EXPECT_EQ(shifted.status().stale_frames, StationGuardParams{}.resync_frames - 1);
  EXPECT_EQ(shifted.command().source, +mtv3_wheel_cmd_t::SOURCE_TRACKING);
  EXPECT_EQ(shifted.state(), StationState::kRunning);
}

TEST(StationGuards, WatchdogDeadlineIsTheLastValidReceiptPlusTheTimeout) {
  StationParams p;
  p.watchdog_timeout = 0.1;
  StationCore core(circle(), TrackingLoopParams{}, p);
  EXPECT_TRUE(std::isnan(core.watchdog_deadline()));
  EXPECT_FALSE(core.check_watchdog(5.0));
  EXPECT_DOUBLE_EQ(core.watchdog_deadline(), 5.1);
  ASSERT_TRUE(core.handle_frame(test::circle_frame(0), 5.05));
  EXPECT_DOUBLE_EQ(core.watchdog_deadline(), 5.05 + 0.1);
  // Invalid frames do not move it.
  ASSERT_TRUE(core.handle_frame(test::circle_frame(1, false), 5.07));
  EXPECT_DOUBLE_EQ(core.watchdog_deadline(), 5.05 + 0.1);
  EXPECT_FALSE(core.check_watchdog(std::nextafter(core.watchdog_deadline(), 0.0)));
  EXPECT_TRUE(core.check_watchdog(core.watchdog_deadline()));  // trips at the deadline itself
  EXPECT_EQ(core.state(), StationState::kFault);
}

TEST(StationGuards, BadGuardParametersThrowNamingTheField) {
  const auto message = [](const StationParams& p) -> std::string {
    try {
      StationCore core(circle(), TrackingLoopParams{}, p);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  StationParams p;
  p.watchdog_timeout = 1e300;
  EXPECT_NE(message(p).find("StationParams.watchdog_timeout"), std::string::npos);
  p = {};
  p.guard.max_utime_step = 0.0;
  EXPECT_NE(message(p).find("StationGuardParams.max_utime_step"), std::string::npos);
  p = {};
  p.guard.resync_frames = 1;
  EXPECT_NE(message(p).find("StationGuardParams.resync_frames: 1 is outside the plausible range [2.0, 1000.0] frames"),
            std::string::npos) << message(p);
  p = {};
  p.guard.max_speed = std::nan("");
  EXPECT_NE(message(p).find("StationGuardParams.max_speed"), std::string::npos);
  p = {};
  p.guard.frame_clock_drift = 2.0;
  EXPECT_NE(message(p).find("StationGuardParams.frame_clock_drift"), std::string::npos);
  EXPECT_EQ(message(StationParams{}), "");
}

}  // namespace
}  // namespace vfo
