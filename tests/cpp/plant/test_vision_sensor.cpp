#include "vfo/plant/vision_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "vfo/math/angles.hpp"

namespace vfo {
namespace {

TEST(VisionSensor, NoiseHasConfiguredSigmaAndZeroMean) {
  VisionSensorParams p;
  p.sigma_position = 0.002;
  p.sigma_theta = 0.01;
  VisionSensor sensor(p);
  const Eigen::Vector3d truth(0.3, 1.0, -0.5);
  constexpr int kSamples = 20000;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  for (int k = 0; k < kSamples; ++k) {
    const VisionFrame f = sensor.capture(k * sensor.period(), truth);
    ASSERT_TRUE(f.valid);
    const Eigen::Vector3d e(wrap_angle(f.theta - truth[0]), f.x - truth[1], f.y - truth[2]);
    sum += e;
    sum_sq += e.cwiseProduct(e);
  }
  const Eigen::Vector3d mean = sum / kSamples;
  const Eigen::Vector3d sigma = (sum_sq / kSamples - mean.cwiseProduct(mean)).cwiseSqrt();
  const Eigen::Vector3d expected(p.sigma_theta, p.sigma_position, p.sigma_position);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(sigma[i], expected[i], 0.05 * expected[i]) << "component " << i;
    // Standard error of the mean is σ/√20000 ≈ 0.007σ; 0.03σ is > 4 standard errors.
    EXPECT_NEAR(mean[i], 0.0, 0.03 * expected[i]) << "component " << i;
  }
}

TEST(VisionSensor, ThetaWrappedWhileTrueThetaRunsManyTurns) {
  VisionSensor sensor;
  for (int k = 0; k < 2000; ++k) {
    const double theta = 0.2 * k;  // 400 rad ≈ 64 turns
    const VisionFrame f = sensor.capture(k * sensor.period(), Eigen::Vector3d(theta, 0.0, 0.0));
    ASSERT_GT(f.theta, -kPi);
    ASSERT_LE(f.theta, kPi);
    EXPECT_NEAR(wrap_angle(f.theta - theta), 0.0, 0.05);
  }
}

TEST(VisionSensor, LatencyDeliversThePoseExposedLFramesAgo) {
  VisionSensorParams p;
  p.sigma_position = 0.0;
  p.sigma_theta = 0.0;
  p.latency_frames = 3;
  VisionSensor sensor(p);
  const double period = sensor.period();
  EXPECT_DOUBLE_EQ(period, 1.0 / 64.0);
  for (int k = 0; k < 100; ++k) {
    const VisionFrame f = sensor.capture(k * period, Eigen::Vector3d(0.0, 0.01 * k, -0.02 * k));
    if (k < 3) {
      EXPECT_FALSE(f.valid);
      EXPECT_EQ(f.sequence, VisionFrame::kNoSequence);
      EXPECT_TRUE(std::isnan(f.t));
      continue;
    }
    ASSERT_TRUE(f.valid);
    EXPECT_EQ(f.sequence, static_cast<std::uint64_t>(k - 3));
    EXPECT_DOUBLE_EQ(f.t, (k - 3) * period);
    EXPECT_DOUBLE_EQ(f.x, 0.01 * (k - 3));
    EXPECT_DOUBLE_EQ(f.y, -0.02 * (k - 3));
  }
}

TEST(VisionSensor, MaximumLatencyUsesWholeRing) {
  VisionSensorParams p;
  p.sigma_position = 0.0;
  p.latency_frames = VisionSensor::kMaxLatencyFrames;
  VisionSensor sensor(p);
  for (int k = 0; k < 200; ++k) {
    const VisionFrame f = sensor.capture(k * sensor.period(), Eigen::Vector3d(0.0, k, 0.0));
    if (k >= p.latency_frames) {
      ASSERT_TRUE(f.valid);
      EXPECT_DOUBLE_EQ(f.x, k - p.latency_frames);
    }
  }
}

// Renewal argument: outside a burst each frame is a trial that yields one good frame with
// probability 1 − p or a burst of B dropped frames with probability p, so the dropped fraction
// is pB / ((1 − p) + pB) = pB / (1 + p(B − 1)). For p = 0.05, B = 4: 0.2 / 1.15 = 0.1739.
TEST(VisionSensor, DropFractionAndBurstLength) {
  VisionSensorParams p;
  p.drop_probability = 0.05;
  p.drop_burst_length = 4;
  VisionSensor sensor(p);
  constexpr int kFrames = 200000;
  int dropped = 0;
  int run = 0;
  int bursts_total = 0;  // bursts of B back-to-back can merge into runs of 2B, 3B, ...
  bool bad_run = false;
  for (int k = 0; k < kFrames; ++k) {
    const VisionFrame f = sensor.capture(k * sensor.period(), Eigen::Vector3d(0.0, 1.0, 2.0));
    EXPECT_EQ(f.sequence, static_cast<std::uint64_t>(k));
    if (!f.valid) {
      EXPECT_TRUE(std::isnan(f.x) && std::isnan(f.y) && std::isnan(f.theta));
      ++dropped;
      ++run;
    } else if (run > 0) {
      if (run % p.drop_burst_length != 0) bad_run = true;
      bursts_total += run / p.drop_burst_length;
      run = 0;
    }
  }
  const double expected = 0.05 * 4 / (1.0 + 0.05 * 3);
  // About n = N/1.15 trials, burst count std √(n p (1−p)) ≈ 91, i.e. a fraction std of
  // 4·91/N ≈ 0.0018; 0.01 is > 5σ.
  EXPECT_NEAR(static_cast<double>(dropped) / kFrames, expected, 0.01);
  EXPECT_FALSE(bad_run) << "a run of drops that is not a whole number of bursts";
  EXPECT_GT(bursts_total, 0);
}

TEST(VisionSensor, NoDropsByDefaultAndAllDropsAtProbabilityOne) {
  VisionSensor clean;
  VisionSensorParams p;
  p.drop_probability = 1.0;
  VisionSensor blind(p);
  for (int k = 0; k < 500; ++k) {
    EXPECT_TRUE(clean.capture(k * clean.period(), Eigen::Vector3d::Zero()).valid);
    EXPECT_FALSE(blind.capture(k * blind.period(), Eigen::Vector3d::Zero()).valid);
  }
}

TEST(VisionSensor, SameSeedSameStreamDifferentSeedDifferent) {
  VisionSensorParams p;
  p.drop_probability = 0.1;
  p.drop_burst_length = 2;
  VisionSensor a(p);
  VisionSensor b(p);
  p.seed = 2;
  VisionSensor c(p);
  int differing = 0;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d truth(0.01 * k, 0.5, 0.5);
    const VisionFrame fa = a.capture(k * a.period(), truth);
    const VisionFrame fb = b.capture(k * b.period(), truth);
    const VisionFrame fc = c.capture(k * c.period(), truth);
    ASSERT_EQ(fa.valid, fb.valid);
    if (fa.valid) {
      EXPECT_EQ(fa.x, fb.x);
      EXPECT_EQ(fa.y, fb.y);
      EXPECT_EQ(fa.theta, fb.theta);
    }
    if (fa.valid != fc.valid || (fa.valid && fa.x != fc.x)) ++differing;
  }
  EXPECT_GT(differing, 900);
  a.reset(1);
  VisionSensor fresh;
  EXPECT_EQ(a.capture(0.0, Eigen::Vector3d::Zero()).x, fresh.capture(0.0, Eigen::Vector3d::Zero()).x);
}

TEST(VisionSensor, InvalidParamsThrowNamingTheField) {
  const auto expect_bad = [](VisionSensorParams p, const std::string& field) {
    try {
      VisionSensor sensor(p);
      ADD_FAILURE() << "no exception for " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  VisionSensorParams p;
  p.rate = 0.0;
  expect_bad(p, "rate");
  p = {};
  p.sigma_position = -0.001;
  expect_bad(p, "sigma_position");
  p = {};
  p.sigma_theta = NAN;
  expect_bad(p, "sigma_theta");
  p = {};
  p.latency_frames = 32;
  expect_bad(p, "latency_frames");
  p = {};
  p.latency_frames = -1;
  expect_bad(p, "latency_frames");
  p = {};
  p.drop_probability = 1.5;
  expect_bad(p, "drop_probability");
  p = {};
  p.drop_burst_length = 0;
  expect_bad(p, "drop_burst_length");
}

}  // namespace
}  // namespace vfo
