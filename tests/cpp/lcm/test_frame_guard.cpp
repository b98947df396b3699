// FrameGuard: one verdict per frame from its utime, its age at receipt and its pose; the frame
// clock's re-anchoring and the pose gate's resynchronisation. No loop, no LCM transport.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "lcm_fixtures.hpp"
#include "vfo/lcm/frame_guard.hpp"
#include "vfo/lcm/station_lcm.hpp"

namespace vfo {
namespace {

/// Frame k of the robot driving the circle, as values.
PoseFrame frame(std::int64_t k, bool valid = true) { return to_pose_frame(test::circle_frame(k, valid)); }

TEST(FrameGuard, AcceptsFramesOnTheFrameClockAtExactMultiplesOfThePeriod) {
  FrameGuard guard(StationGuardParams{});
  for (int k = 0; k < 64; ++k) {
    const FrameCheck c = guard.check(frame(k), 0.0);
    ASSERT_EQ(c.verdict, FrameVerdict::kAccepted) << k;
    EXPECT_EQ(c.t, k * kFramePeriod) << k;  // bit for bit: utimes of whole µs, divided by 1e6
    EXPECT_EQ(c.missed, 0);
    EXPECT_FALSE(c.reanchored);
    EXPECT_FALSE(c.pose_resync);
  }
}

TEST(FrameGuard, RefusesANonFinitePoseOrANegativeSequenceAsMalformed) {
  FrameGuard guard(StationGuardParams{});
  PoseFrame nan = frame(0);
  nan.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(guard.check(nan, 0.0).verdict, FrameVerdict::kMalformed);
  PoseFrame negative = frame(0);
  negative.sequence = -1;
  EXPECT_EQ(guard.check(negative, 0.0).verdict, FrameVerdict::kMalformed);
  // A dropped frame carries no pose: its NaN does not matter, it starts the frame clock.
  PoseFrame dropped = frame(0, false);
  dropped.theta = std::numeric_limits<double>::infinity();
  EXPECT_EQ(guard.check(dropped, 0.0).verdict, FrameVerdict::kDropped);
  EXPECT_EQ(guard.check(frame(1), 0.0).verdict, FrameVerdict::kAccepted);
}

TEST(FrameGuard, RefusesUtimesThatDoNotStepForwardWithinTheMaximumStep) {
  FrameGuard guard(StationGuardParams{});  // max_utime_step 1 s
  ASSERT_EQ(guard.check(frame(10), 0.0).verdict, FrameVerdict::kAccepted);
  EXPECT_EQ(guard.check(frame(10), 0.0).verdict, FrameVerdict::kBadTime);  // the same utime
  EXPECT_EQ(guard.check(frame(9), 0.0).verdict, FrameVerdict::kBadTime);   // back in time
  PoseFrame far = frame(11);
  far.utime += 1'000'000;  // 1 s + T after frame 10
  EXPECT_EQ(guard.check(far, 0.0).verdict, FrameVerdict::kBadTime);
  PoseFrame overflow = frame(11);
  overflow.utime = std::numeric_limits<std::int64_t>::max();
  EXPECT_EQ(guard.check(overflow, 0.0).verdict, FrameVerdict::kBadTime);
  // The clock did not move: the next real frame is one period after frame 10.
  const FrameCheck c = guard.check(frame(11), 0.0);
  EXPECT_EQ(c.verdict, FrameVerdict::kAccepted);
  EXPECT_EQ(c.t, kFramePeriod);
}

TEST(FrameGuard, ReanchorsTheClockOnAConsistentRunOfRejectedUtimes) {
  FrameGuard guard(StationGuardParams{});  // resync_frames 5
  for (int k = 0; k < 50; ++k) ASSERT_EQ(guard.check(frame(k), 0.0).verdict, FrameVerdict::kAccepted);
  // The camera restarts with its clock 10 s back.
  for (int k = 50; k < 54; ++k) {
    PoseFrame f = frame(k);
    f.utime -= 10'000'000;
    EXPECT_EQ(guard.check(f, 0.0).verdict, FrameVerdict::kBadTime) << k;
  }
  PoseFrame f = frame(54);
  f.utime -= 10'000'000;
  const FrameCheck c = guard.check(f, 0.0);
  EXPECT_TRUE(c.reanchored);
  // The pose gate forgot its centre with the clock: the frame is a pose for the loop again.
  EXPECT_EQ(c.verdict, FrameVerdict::kAccepted);
  // t goes on from frame 49 by the run's extent (4 periods) plus one mean step: 54 T.
  EXPECT_EQ(c.t, 54 * kFramePeriod);
}

TEST(FrameGuard, CountsTheFramesMissingBySequence) {
  FrameGuard guard(StationGuardParams{});
  ASSERT_EQ(guard.check(frame(0), 0.0).missed, 0);
  EXPECT_EQ(guard.check(frame(1), 0.0).missed, 0);
  EXPECT_EQ(guard.check(frame(5), 0.0).missed, 3);  // 2, 3, 4
  EXPECT_EQ(guard.check(frame(6, false), 0.0).missed, 0);
}

TEST(FrameGuard, RefusesABacklogAfterAStallButNotLiveFrames) {
  FrameGuard guard(StationGuardParams{});  // max_frame_age 0.1 s
  const double latency = 0.001;            // [s] exposure → receipt
  std::int64_t k = 0;
  for (; k < 64; ++k) {
    ASSERT_EQ(guard.check(frame(k), k * kFramePeriod + latency).verdict, FrameVerdict::kAccepted);
  }
  // Frozen 0.5 s: the first frame after the stall arrives 0.5 s late.
  EXPECT_EQ(guard.check(frame(k), k * kFramePeriod + 0.5).verdict, FrameVerdict::kBacklog);
  ++k;
  EXPECT_EQ(guard.check(frame(k), k * kFramePeriod + latency).verdict, FrameVerdict::kAccepted);
}

TEST(FrameGuard, NeverCallsAFrameOldUnderAConstantReceiptTime) {
  FrameGuard guard(StationGuardParams{});
  for (int k = 0; k < 640; ++k) {
    ASSERT_EQ(guard.check(frame(k), 0.0).verdict, FrameVerdict::kAccepted) << k;
  }
}

TEST(FrameGuard, GatesPosesOutsideTheWorkspaceOrTheInnovationGate) {
  FrameGuard guard(StationGuardParams{});  // workspace 100 m, 2 m/s + 0.1 m
  for (int k = 0; k < 10; ++k) ASSERT_EQ(guard.check(frame(k), 0.0).verdict, FrameVerdict::kAccepted);
  PoseFrame outside = frame(10);
  outside.x = 1e308;
  EXPECT_EQ(guard.check(outside, 0.0).verdict, FrameVerdict::kGated);
  PoseFrame jump = frame(11);
  jump.x += 0.5;  // 0.5 m in 2 periods: beyond 2 m/s · 31 ms + 0.1 m
  const FrameCheck c = guard.check(jump, 0.0);
  EXPECT_EQ(c.verdict, FrameVerdict::kGated);
  EXPECT_EQ(c.t, 11 * kFramePeriod);  // the frame clock moved on
  EXPECT_EQ(guard.check(frame(12), 0.0).verdict, FrameVerdict::kAccepted);
}

TEST(FrameGuard, AcceptsAMovedRobotAfterAConsistentRunOfGatedPoses) {
  FrameGuard guard(StationGuardParams{});  // resync_frames 5
  for (int k = 0; k < 30; ++k) ASSERT_EQ(guard.check(frame(k), 0.0).verdict, FrameVerdict::kAccepted);
  for (int k = 30; k < 34; ++k) {
    PoseFrame f = frame(k);
    f.x += 1.0;
    EXPECT_EQ(guard.check(f, 0.0).verdict, FrameVerdict::kGated) << k;
  }
  PoseFrame f = frame(34);
  f.x += 1.0;
  const FrameCheck c = guard.check(f, 0.0);
  EXPECT_EQ(c.verdict, FrameVerdict::kAccepted);
  EXPECT_TRUE(c.pose_resync);
  // The gate's centre is the new pose now.
  PoseFrame next = frame(35);
  next.x += 1.0;
  EXPECT_EQ(guard.check(next, 0.0).verdict, FrameVerdict::kAccepted);
}

TEST(FrameGuard, GivesTheUtimeOfAMonotonicTimeFromTheLastFrame) {
  FrameGuard guard(StationGuardParams{});
  EXPECT_EQ(guard.utime_at(5.0), 0);  // no frame yet
  ASSERT_EQ(guard.check(frame(0), 5.0).verdict, FrameVerdict::kAccepted);
  EXPECT_EQ(guard.utime_at(5.25), test::kBaseUtime + 250'000);
  EXPECT_EQ(guard.utime_at(1e300), std::numeric_limits<std::int64_t>::max());  // saturated
  EXPECT_EQ(guard.utime_at(std::nan("")), test::kBaseUtime);
}

// ---------------------------------------------------------------- the frame clock's model

/// Frame k of the circle shifted by `shift_us` on the frame clock (its sequence unchanged).
PoseFrame shifted(std::int64_t k, std::int64_t shift_us, bool valid = true) {
  PoseFrame f = frame(k, valid);
  f.utime += shift_us;
  return f;
}

/// Feeds frames from..to−1 at receipt times k T + 1 ms and expects each accepted at t = k T.
void expect_on_the_clock(FrameGuard& guard, std::int64_t from, std::int64_t to) {
  for (std::int64_t k = from; k < to; ++k) {
    const FrameCheck c = guard.check(frame(k), k * kFramePeriod + 0.001);
    ASSERT_EQ(c.verdict, FrameVerdict::kAccepted) << k;
    ASSERT_EQ(c.t, k * kFramePeriod) << k;
    ASSERT_FALSE(c.reanchored) << k;
  }
}

TEST(FrameGuard, AStrayEarlyFrameIsRejectedAndLeavesTheTimeBaseWhereItWas) {
  for (const std::int64_t early : {200'000, 500'000, 900'000}) {  // inside max_utime_step 1 s
    for (const bool valid : {true, false}) {
      FrameGuard guard(StationGuardParams{});
      expect_on_the_clock(guard, 0, 64);
      // The next frame number with a utime `early` ahead of the last genuine frame.
      PoseFrame stray = shifted(63, early, valid);
      stray.sequence = 64;
      EXPECT_EQ(guard.check(stray, 64 * kFramePeriod).verdict, FrameVerdict::kBadTime) << early;
      // Every genuine frame after it keeps its own time: the base did not move.
      expect_on_the_clock(guard, 64, 200);
    }
  }
}

TEST(FrameGuard, AStrayLateFrameIsRejectedAndLeavesTheTimeBaseWhereItWas) {
  FrameGuard guard(StationGuardParams{});
  expect_on_the_clock(guard, 0, 64);
  PoseFrame late = shifted(64, -300'000);  // 0.3 s older than its number says: not a step back
  EXPECT_EQ(guard.check(late, 64 * kFramePeriod).verdict, FrameVerdict::kBadTime);
  PoseFrame skewed = shifted(64, kFramePeriodUs * 6 / 10);  // 0.6 T off: nearer frame 65's time
  EXPECT_EQ(guard.check(skewed, 64 * kFramePeriod).verdict, FrameVerdict::kBadTime);
  PoseFrame ahead = shifted(63, 8);  // a copy of frame 63 numbered 65, 8 us later
  ahead.sequence = 65;
  EXPECT_EQ(guard.check(ahead, 64 * kFramePeriod).verdict, FrameVerdict::kBadTime);
  expect_on_the_clock(guard, 64, 128);
}

TEST(FrameGuard, AcceptsStampJitterWithinTheClockToleranceAndFrameGapsByTheirNumbers) {
  FrameGuard guard(StationGuardParams{});
  expect_on_the_clock(guard, 0, 64);
  // Stamps a fifth of a period early or late, then 40 frames lost in transport (on the line:
  // the numbers say so).
  for (std::int64_t k = 64; k < 128; ++k) {
    const FrameCheck c = guard.check(shifted(k, (k % 2 == 0 ? 1 : -1) * kFramePeriodUs / 5), k * kFramePeriod);
    ASSERT_EQ(c.verdict, FrameVerdict::kAccepted) << k;
  }
  const FrameCheck c = guard.check(frame(168), 168 * kFramePeriod);
  EXPECT_EQ(c.verdict, FrameVerdict::kAccepted);
  EXPECT_EQ(c.missed, 40);
  EXPECT_EQ(c.t, 168 * kFramePeriod);
}

TEST(FrameGuard, TakesARealClockChangeOnlyAfterAConsistentRunAndContinuesTheTime) {
  FrameGuard guard(StationGuardParams{});  // resync_frames 5
  expect_on_the_clock(guard, 0, 64);
  // The camera's clock jumps 0.5 s ahead for good (its frame counter goes on).
  for (std::int64_t k = 64; k < 68; ++k) {
    EXPECT_EQ(guard.check(shifted(k, 500'000), k * kFramePeriod).verdict, FrameVerdict::kBadTime) << k;
  }
  FrameCheck c = guard.check(shifted(68, 500'000), 68 * kFramePeriod);
  EXPECT_TRUE(c.reanchored);
  EXPECT_EQ(c.t, 68 * kFramePeriod);  // the station time goes on by the frame numbers
  for (std::int64_t k = 69; k < 200; ++k) {
    c = guard.check(shifted(k, 500'000), k * kFramePeriod);
    ASSERT_EQ(c.verdict, FrameVerdict::kAccepted) << k;
    ASSERT_EQ(c.t, k * kFramePeriod) << k;
  }
}

TEST(FrameGuard, AStrayFirstOrSecondFrameDoesNotFixTheTimeBase) {
  // The first frame 0.5 s ahead of the camera: the genuine run re-anchors from it.
  FrameGuard first(StationGuardParams{});
  ASSERT_EQ(first.check(shifted(0, 500'000), 0.0).verdict, FrameVerdict::kAccepted);
  for (std::int64_t k = 1; k < 5; ++k) EXPECT_EQ(first.check(frame(k), 0.0).verdict, FrameVerdict::kBadTime);
  FrameCheck c = first.check(frame(5), 0.0);
  EXPECT_TRUE(c.reanchored);
  EXPECT_EQ(c.t, 5 * kFramePeriod);
  for (std::int64_t k = 6; k < 64; ++k) ASSERT_EQ(first.check(frame(k), 0.0).t, k * kFramePeriod) << k;

  // The second frame 0.5 s ahead (no period known yet, so it passes): the unconfirmed line is
  // overridden from its anchor, not from the stray.
  FrameGuard second(StationGuardParams{});
  ASSERT_EQ(second.check(frame(0), 0.0).verdict, FrameVerdict::kAccepted);
  ASSERT_EQ(second.check(shifted(1, 500'000), 0.0).verdict, FrameVerdict::kAccepted);
  for (std::int64_t k = 2; k < 6; ++k) EXPECT_EQ(second.check(frame(k), 0.0).verdict, FrameVerdict::kBadTime);
  c = second.check(frame(6), 0.0);
  EXPECT_TRUE(c.reanchored);
  EXPECT_EQ(c.t, 6 * kFramePeriod);
  for (std::int64_t k = 7; k < 64; ++k) ASSERT_EQ(second.check(frame(k), 0.0).t, k * kFramePeriod) << k;
}

TEST(FrameGuard, HoldsTheClockAtLockStepPaceAndUnderAConstantReceiptTime) {
  // A lock-step robot: utime 15.625 ms per frame, receipts 0.2 ms apart; a replay: now = 0.
  for (const double pace : {0.0002, 0.0}) {
    FrameGuard guard(StationGuardParams{});
    for (std::int64_t k = 0; k < 640; ++k) {
      if (k == 300) {
        PoseFrame stray = shifted(299, 200'000);
        stray.sequence = 300;
        ASSERT_EQ(guard.check(stray, k * pace).verdict, FrameVerdict::kBadTime);
      }
      const FrameCheck c = guard.check(frame(k), k * pace);
      ASSERT_EQ(c.verdict, FrameVerdict::kAccepted) << k;
      ASSERT_EQ(c.t, k * kFramePeriod) << k;
    }
  }
}

TEST(FrameGuard, DecidesTheClockFromTheMessagesAloneSoAReplayGivesTheSameVerdicts) {
  // Strays, a clock change and lost frames, received live (k T + 1 ms) and replayed (now = 0).
  std::vector<PoseFrame> frames;
  std::vector<double> receipts;
  std::mt19937_64 rng(7);
  for (std::int64_t k = 0; k < 2000; ++k) {
    if (rng() % 7 == 0) continue;  // lost
    const std::int64_t shift = k >= 1000 ? 3'000'000 : 0;
    frames.push_back(shifted(k, shift, rng() % 5 != 0));
    receipts.push_back(k * kFramePeriod + 0.001);
    if (rng() % 11 == 0) {
      PoseFrame stray = shifted(k, shift + static_cast<std::int64_t>(rng() % 900'000) + 100'000);
      stray.sequence = k + static_cast<std::int64_t>(rng() % 3);
      stray.valid = rng() % 2 == 0;
      frames.push_back(stray);
      receipts.push_back(k * kFramePeriod + 0.002);
    }
  }
  FrameGuard live(StationGuardParams{}), replay(StationGuardParams{});
  int accepted = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const FrameCheck a = live.check(frames[i], receipts[i]);
    const FrameCheck b = replay.check(frames[i], 0.0);
    ASSERT_EQ(a.verdict, b.verdict) << i;
    ASSERT_EQ(a.t, b.t) << i;
    ASSERT_EQ(a.reanchored, b.reanchored) << i;
    accepted += a.verdict == FrameVerdict::kAccepted;
  }
  EXPECT_GT(accepted, 1200);
}

TEST(FrameGuard, ResyncsTheLatencyAfterTheCameraSidePausedButDropsABacklog) {
  const StationGuardParams p;  // resync_frames 5, max_frame_age 0.1 s
  // The camera side stopped 1 s: its stamps go on where they stopped, 1 s late for good.
  FrameGuard paused(p);
  std::int64_t k = 0;
  for (; k < 64; ++k) ASSERT_EQ(paused.check(frame(k), k * kFramePeriod + 0.001).verdict, FrameVerdict::kAccepted);
  for (int i = 0; i < p.resync_frames - 1; ++i, ++k) {
    EXPECT_EQ(paused.check(frame(k), k * kFramePeriod + 1.001).verdict, FrameVerdict::kBacklog) << k;
  }
  for (; k < 200; ++k) {
    ASSERT_EQ(paused.check(frame(k), k * kFramePeriod + 1.001).verdict, FrameVerdict::kAccepted) << k;
  }
  // The station stopped 1 s: 64 frames wait in the kernel queue and arrive at once. Dropped, all
  // but the last few (younger than max_frame_age), and the live frames after them are tracked.
  FrameGuard stalled(p);
  for (k = 0; k < 64; ++k) ASSERT_EQ(stalled.check(frame(k), k * kFramePeriod + 0.001).verdict, FrameVerdict::kAccepted);
  const double resume = 128 * kFramePeriod + 0.001;
  int old = 0;
  for (int i = 0; i < 64; ++i, ++k) {
    const FrameCheck c = stalled.check(frame(k), resume + 1e-5 * i);
    const double age = resume + 1e-5 * i - (k * kFramePeriod + 0.001);
    if (age > p.max_frame_age + kFramePeriod) {
      EXPECT_EQ(c.verdict, FrameVerdict::kBacklog) << k;
      ++old;
    }
  }
  EXPECT_GE(old, 56);
  for (; k < 200; ++k) {
    ASSERT_EQ(stalled.check(frame(k), k * kFramePeriod + 0.001).verdict, FrameVerdict::kAccepted) << k;
  }
}

TEST(FrameGuard, BadParametersThrowNamingTheField) {
  StationGuardParams p;
  p.resync_frames = 1;
  try {
    FrameGuard guard(p);
    FAIL() << "resync_frames = 1 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("StationGuardParams.resync_frames"), std::string::npos) << e.what();
  }
  p = {};
  p.max_frame_age = std::nan("");
  EXPECT_THROW(FrameGuard{p}, std::invalid_argument);
}

}  // namespace
}  // namespace vfo
