#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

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

// wrap_angle's exact remainder (angles.cpp) against the libm definition it replaces, bit for bit
// (zeros' signs included): magnitudes from 2⁻³⁰ to 2⁴⁰ rad, and the ties and near-ties around
// multiples of π where the quotient's rounding is decided.
TEST(WrapAngle, BitIdenticalToRemainderDefinition) {
  const auto reference = [](double a) {
    if (!std::isfinite(a)) return a;
    double w = std::remainder(a, 2.0 * kPi);
    if (w <= -kPi) w += 2.0 * kPi;
    return w;
  };
  const auto bits = [](double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  };
  int mismatches = 0;
  const auto check = [&](double a) {
    if (bits(wrap_angle(a)) != bits(reference(a)) && !(std::isnan(a))) ++mismatches;
  };
  std::mt19937_64 rng(11);
  for (int e = -30; e <= 40; ++e) {
    std::uniform_real_distribution<double> u(-std::ldexp(1.0, e), std::ldexp(1.0, e));
    for (int k = 0; k < 2000; ++k) check(u(rng));
  }
  for (long m = -3000; m <= 3000; ++m) {
    double x = static_cast<double>(m) * kPi;
    for (int s = 0; s < 3; ++s, x = std::nextafter(x, 1e300)) {
      check(x);
      check(std::nextafter(x, -1e300));
    }
    check(static_cast<double>(m) * (2.0 * kPi));
  }
  for (double a : {0.0, -0.0, 4.2e8, -4.3e8, 1e300, std::numeric_limits<double>::denorm_min()}) check(a);
  EXPECT_EQ(mismatches, 0);
  EXPECT_TRUE(std::isnan(wrap_angle(std::nan(""))));
  EXPECT_EQ(wrap_angle(std::numeric_limits<double>::infinity()), std::numeric_limits<double>::infinity());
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
