#include <cmath>

#include <gtest/gtest.h>

#include "vfo/math/angles.hpp"

namespace vfo {
namespace {

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);  // −π belongs to the other end
  EXPECT_NEAR(wrap_angle(3.0 * kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2.0 * kPi, 1e-12);
  for (double a = -50.0; a < 50.0; a += 0.37) {
    const double w = wrap_angle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(a - w, 2.0 * kPi), 0.0, 1e-9);
  }
}

// A direction turning steadily through many revolutions: Atan2c must follow it without the
// 2π jumps of atan2, in both directions.
TEST(Atan2c, ContinuousOverManyTurnsBothDirections) {
  for (double direction : {1.0, -1.0}) {
    double previous = 0.0;
    for (int k = 0; k <= 10000; ++k) {
      const double angle = direction * 0.01 * k;  // 100 rad ≈ 16 turns
      const double got = atan2c(std::sin(angle), std::cos(angle), previous);
      ASSERT_NEAR(got, angle, 1e-9) << "step " << k;
      previous = got;
    }
  }
}

TEST(Atan2c, ReturnsBranchNearestPrevious) {
  EXPECT_NEAR(atan2c(0.1, -1.0, 10.0 * kPi), 10.0 * kPi + std::atan2(0.1, -1.0), 1e-12);
  EXPECT_NEAR(atan2c(-0.1, -1.0, 10.0 * kPi), 10.0 * kPi + std::atan2(-0.1, -1.0), 1e-12);
  EXPECT_NEAR(atan2c(1.0, 0.0, -4.0 * kPi), -4.0 * kPi + kPi / 2.0, 1e-12);
  EXPECT_EQ(atan2c(0.0, 0.0, 1.234), 1.234);  // undefined direction: keep the previous value
}

TEST(AngleUnwrapper, RecoversContinuousStream) {
  AngleUnwrapper unwrapper;
  for (int k = 0; k < 5000; ++k) {
    const double truth = 3.0 - 0.05 * k;  // −247 rad at the end
    ASSERT_NEAR(unwrapper.unwrap(wrap_angle(truth)), truth, 1e-9);
  }
  unwrapper.reset();
  EXPECT_DOUBLE_EQ(unwrapper.unwrap(0.5), 0.5);
  EXPECT_TRUE(std::isnan(unwrapper.unwrap(std::nan(""))));
  EXPECT_DOUBLE_EQ(unwrapper.last(), 0.5);  // NaN left the state alone
}

}  // namespace
}  // namespace vfo
