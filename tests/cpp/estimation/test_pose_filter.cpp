#include <cmath>

#include <gtest/gtest.h>

#include "vfo/estimation/pose_filter.hpp"
#include "vfo/math/angles.hpp"

namespace vfo {
namespace {

TEST(PoseFilter, UnwrapsThetaAcrossManyTurnsAndMissedFrames) {
  PoseFilter filter;
  const double T = 1.0 / 64.0;
  const double rate = 3.1;  // the paper's yaw rate [rad/s]
  for (int n = 0; n < 64 * 20; ++n) {
    const double t = n * T;
    const double theta = 0.5 + rate * t;  // ≈ 10 turns in 20 s
    const FrameStatus status = (n % 10 == 5) ? filter.predict_to(t)
                                             : filter.update(t, wrap_angle(theta), 0.0, 0.0);
    if (n == 0) {
      EXPECT_EQ(status, FrameStatus::kInitialised);
    }
    if (n > 2 * 64) {
      EXPECT_NEAR(filter.pose()[0], theta, 2e-3);
      EXPECT_NEAR(filter.velocity()[0], rate, 2e-2);
    }
  }
}

// 80 missing frames at 3.1 rad/s: θ turns 3.9 rad (> π) unseen. Unwrapping against the
// filter's prediction still lands on the right branch; against the last measurement it would not.
TEST(PoseFilter, UnwrapsAcrossABurstLongerThanHalfATurn) {
  PoseFilter filter;
  const double T = 1.0 / 64.0, rate = 3.1;
  int n = 0;
  for (; n < 64 * 5; ++n) filter.update(n * T, wrap_angle(rate * n * T), 0.0, 0.0);
  for (int k = 0; k < 80; ++k, ++n) filter.predict_to(n * T);
  for (int k = 0; k < 10; ++k, ++n) filter.update(n * T, wrap_angle(rate * n * T), 0.0, 0.0);
  EXPECT_NEAR(filter.pose()[0], rate * (n - 1) * T, 0.05);
}

TEST(PoseFilter, NonFinitePoseIsPredictOnlyAndBadTimeIsRejected) {
  PoseFilter filter;
  EXPECT_EQ(filter.update(0.0, 0.1, 1.0, 2.0), FrameStatus::kInitialised);
  EXPECT_EQ(filter.update(1.0 / 64, std::nan(""), 1.0, 2.0), FrameStatus::kPredictedOnly);
  EXPECT_DOUBLE_EQ(filter.time(), 1.0 / 64);
  EXPECT_EQ(filter.update(1.0 / 64, 0.1, 1.0, 2.0), FrameStatus::kRejectedTimestamp);  // repeat
  EXPECT_EQ(filter.update(0.0, 0.1, 1.0, 2.0), FrameStatus::kRejectedTimestamp);       // older
  EXPECT_EQ(filter.update(INFINITY, 0.1, 1.0, 2.0), FrameStatus::kRejectedTimestamp);
  EXPECT_EQ(filter.update(2.0 / 64, 0.1, 1.0, 2.0), FrameStatus::kAccepted);
  EXPECT_TRUE(filter.pose().allFinite());
  EXPECT_NEAR(filter.pose()[1], 1.0, 1e-6);
}

}  // namespace
}  // namespace vfo
