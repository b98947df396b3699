// FrameGuard: one verdict per frame from its utime, its age at receipt and its pose; the frame
// clock's re-anchoring and the pose gate's resynchronisation. No loop, no LCM transport.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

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
