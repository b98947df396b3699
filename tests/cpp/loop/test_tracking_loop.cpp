#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "vfo/loop/tracking_loop.hpp"
#include "vfo/plant/kinematic_plant.hpp"
#include "skid_fixtures.hpp"

namespace vfo {
namespace {

// Paper's circle at 64 Hz on the kinematic plant with a constant skid-slip, the paper's gains and
// cautious coefficients; returns the RMS of ‖e*‖ over the last 10 of 30 s.
double rms_error_on_kinematic_plant(bool compensation, const std::string& kind = "paper") {
  auto circle = std::make_shared<CircleTrajectory>();
  TrackingLoopParams params;
  params.estimator_kind = kind;
  params.predict_half_step = kind != "paper";
  params.compensation = compensation;
  TrackingLoop loop(circle, params);
  KinematicPlant plant(KinematicPlantParams{}, test::kConstantSkidSlip);
  const ReferenceSample start = circle->sample(0.0);
  plant.reset(Eigen::Vector3d(start.theta, start.x, start.y));
  const double T = 1.0 / 64.0;
  double sum_sq = 0.0;
  int count = 0;
  for (int n = 0; n < 64 * 30; ++n) {
    const Eigen::Vector3d q = plant.pose();
    const TrackingStatus& s = loop.step(n * T, q[0], q[1], q[2]);
    if (n >= 64 * 20) {
      sum_sq += s.control.e.tail<2>().squaredNorm();
      ++count;
    }
    plant.set_input(s.command.u_applied[0], s.command.u_applied[1]);
    plant.advance(T);
  }
  return std::sqrt(sum_sq / count);
}

// Without compensation (23) settles at ‖e*‖ ≈ ‖v_s*‖/kp = 0.094 m. The cautious estimate
// v̂_s* = δ v_s* removes the fraction δ = 0.4 of the disturbance, so ON/OFF ≈ 1 − δ = 0.6.
TEST(TrackingLoop, CompensationLowersErrorOnKinematicPlant) {
  const double on = rms_error_on_kinematic_plant(true);
  const double off = rms_error_on_kinematic_plant(false);
  EXPECT_NEAR(off, 0.094, 0.02);
  EXPECT_NEAR(on / off, 0.6, 0.1) << "on " << on << " off " << off;
}

TEST(TrackingLoop, CompensationOffFeedsZeroSlipButKeepsEstimating) {
  auto circle = std::make_shared<CircleTrajectory>();
  TrackingLoopParams params;
  params.compensation = false;
  params.predict_half_step = false;  // the law at the frame, as `nominal` evaluates it
  TrackingLoop loop(circle, params);
  VfoController nominal;
  for (int n = 0; n < 50; ++n) {
    const double t = n / 64.0;
    const ReferenceSample r = circle->sample(t);
    const TrackingStatus& s = loop.step(t, wrap_angle(r.theta + 0.1), r.x + 0.1 * t, r.y);
    const VfoOutput expected = nominal.compute(r, Eigen::Vector3d(r.theta + 0.1, r.x + 0.1 * t, r.y));
    EXPECT_NEAR(s.control.u1, expected.u1, 1e-9);
    EXPECT_NEAR(s.control.u2, expected.u2, 1e-12);
    if (n > 5) {
      EXPECT_NE(s.skid_slip.slip.v_s.norm(), 0.0);  // the estimator keeps running
    }
  }
}

TEST(TrackingLoop, BadFramesAreCountedAndNeverProduceNaN) {
  TrackingLoop loop(std::make_shared<CircleTrajectory>());
  const ReferenceSample r = CircleTrajectory().sample(0.0);
  loop.step(0.0, r.theta, r.x, r.y);
  const WheelCommand first = loop.status().command;
  loop.step(1.0 / 64, std::nan(""), r.x, r.y);  // NaN pose: run on the prediction
  EXPECT_EQ(loop.status().frame, FrameStatus::kPredictedOnly);
  EXPECT_TRUE(std::isfinite(loop.status().command.omega_left));
  const WheelCommand held = loop.status().command;
  loop.step(1.0 / 64, r.theta, r.x, r.y);  // repeated timestamp: command held
  EXPECT_EQ(loop.status().frame, FrameStatus::kRejectedTimestamp);
  EXPECT_EQ(loop.status().command.omega_left, held.omega_left);
  loop.step(std::nan(""), r.theta, r.x, r.y);
  loop.step_missing(2.0 / 64);
  loop.step(3.0 / 64, r.theta, r.x, r.y);
  const FrameCounters& c = loop.counters();
  EXPECT_EQ(c.received, 6u);
  EXPECT_EQ(c.accepted, 2u);
  EXPECT_EQ(c.predicted_only, 2u);
  EXPECT_EQ(c.rejected_timestamp, 2u);
  EXPECT_TRUE(std::isfinite(first.omega_right));
}

TEST(TrackingLoop, FirstFramesBeforeAnyValidPoseGiveZeroCommand) {
  TrackingLoop loop(std::make_shared<CircleTrajectory>());
  const TrackingStatus& s = loop.step(0.0, std::nan(""), 0.0, 0.0);
  EXPECT_EQ(s.command.omega_left, 0.0);
  EXPECT_EQ(s.command.omega_right, 0.0);
}

TEST(TrackingLoop, SameInputGivesBitIdenticalCommands) {
  auto circle = std::make_shared<CircleTrajectory>();
  TrackingLoop a(circle), b(circle);
  for (int n = 0; n < 500; ++n) {
    const double t = 100.0 + n / 64.0;  // absolute timestamps: reference time is t − t0
    const double th = 0.01 * n, x = 0.3 * std::cos(0.05 * n), y = 0.3 * std::sin(0.05 * n);
    const WheelCommand ca = a.step(t, th, x, y).command;
    const WheelCommand cb = b.step(t, th, x, y).command;
    ASSERT_EQ(ca.omega_left, cb.omega_left);
    ASSERT_EQ(ca.omega_right, cb.omega_right);
  }
  EXPECT_NEAR(a.status().tau, 499.0 / 64.0, 1e-12);
}

// The estimator's u⁻ is the input the robot really got: the rescaled one. With a low wheel limit
// every command is rescaled, and ω̂_s (δω = 1) must equal ẑ1v − u1 of the previous applied command.
TEST(TrackingLoop, EstimatorUsesTheRescaledCommand) {
  TrackingLoopParams params;
  params.estimator_kind = "paper";
  params.predict_half_step = false;
  params.wheels.omega_max = 20.0;  // the circle needs ≈ 52 rad/s on the outer wheel
  TrackingLoop loop(std::make_shared<CircleTrajectory>(), params);
  const CircleTrajectory circle;
  Eigen::Vector2d applied_before = Eigen::Vector2d::Zero();
  for (int n = 0; n < 20; ++n) {
    const ReferenceSample r = circle.sample(n / 64.0);
    const TrackingStatus& s = loop.step(n / 64.0, wrap_angle(r.theta), r.x, r.y);
    ASSERT_LT(s.command.scale, 1.0);
    if (n > 0) {
      EXPECT_DOUBLE_EQ(s.skid_slip.raw.omega_s, s.velocity_estimate[0] - applied_before[0]);
    }
    applied_before = s.command.u_applied;
  }
}

TEST(TrackingLoop, NullTrajectoryThrows) {
  EXPECT_THROW(TrackingLoop(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace vfo
