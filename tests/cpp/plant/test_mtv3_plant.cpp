#include "vfo/plant/mtv3_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace vfo {
namespace {

// The paper's circle (Sec. 4.3): u2 = 0.93 m/s, u1 = 3.1 rad/s (radius 0.3 m).
constexpr double kU1 = 3.1;        // [rad/s]
constexpr double kU2 = 0.93;       // [m/s]
constexpr double kFrame = 1.0 / 64.0;  // [s] vision period

Eigen::Vector2d wheels_for(const Mtv3Params& p, double u1, double u2) {
  const double half_b = p.track_width / 2.0;
  return {(u2 - u1 * half_b) / p.wheel_radius, (u2 + u1 * half_b) / p.wheel_radius};
}

// The preset with its friction field switched off (the base μ0 of the ground).
GroundParams uniform_preset(const std::string& ground) {
  GroundParams g = ground_preset(ground);
  g.mu_variation = 0.0;
  return g;
}

Mtv3Plant circle_plant(const GroundParams& ground) {
  Mtv3Plant plant({}, ground);
  plant.reset(Eigen::Vector3d::Zero(), kU2, kU1);
  const Eigen::Vector2d w = wheels_for(plant.params(), kU1, kU2);
  plant.set_wheel_command(w[0], w[1]);
  return plant;
}

struct CircleStats {
  double mean_lateral = 0.0;       // [m/s] mean v_s_local.y over 5–10 s
  double mean_longitudinal = 0.0;  // [m/s] mean v_s_local.x over 5–10 s
  double min_radius = 1e9;         // [m] min of ‖q̇*‖/θ̇ over 5–10 s
  double max_radius = 0.0;         // [m]
};

CircleStats run_open_loop_circle(const std::string& ground) {
  Mtv3Plant plant = circle_plant(uniform_preset(ground));
  CircleStats st;
  int n = 0;
  for (int k = 1; k <= 64 * 10; ++k) {
    plant.advance(kFrame);
    if (k <= 64 * 5) continue;
    const TrueSkidSlip s = plant.skid_slip();
    st.mean_lateral += s.v_s_local.y();
    st.mean_longitudinal += s.v_s_local.x();
    const Eigen::Vector3d qd = plant.pose_rate();
    const double radius = qd.tail<2>().norm() / qd[0];
    st.min_radius = std::min(st.min_radius, radius);
    st.max_radius = std::max(st.max_radius, radius);
    ++n;
  }
  st.mean_lateral /= n;
  st.mean_longitudinal /= n;
  return st;
}

TEST(Mtv3Plant, ResetRollsWithoutSkid) {
  Mtv3Plant plant;
  plant.reset(Eigen::Vector3d(0.4, 1.0, -2.0), kU2, kU1);
  const TrueSkidSlip s = plant.skid_slip();
  EXPECT_NEAR(s.omega_s, 0.0, 1e-12);
  EXPECT_NEAR(s.v_s.norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.v_s_wheels.norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.delta_s, 0.0, 1e-12);
  EXPECT_TRUE(plant.pose().isApprox(Eigen::Vector3d(0.4, 1.0, -2.0), 1e-14));
  EXPECT_NEAR(plant.pose_rate()[1], kU2 * std::cos(0.4), 1e-12);
}

// On the adhesive ground the plant must reproduce the nominal model (1). For constant u the
// unicycle has the closed form θ = u1 t, x = (u2/u1) sin θ, y = (u2/u1)(1 − cos θ).
// Measured: skid 0.8 mm/s, position error ≤ 6.3 mm, from a yaw creep ω_s ≈ 0.002 rad/s (the
// wheels' lateral force acts 6 mm off the CoM) plus the start-up transient of the PI loops.
TEST(Mtv3Plant, AdhesiveGroundFollowsKinematicUnicycle) {
  Mtv3Plant plant = circle_plant(ground_preset("adhesive"));
  double max_skid = 0.0;
  double max_position_error = 0.0;
  for (int k = 1; k <= 64 * 5; ++k) {
    plant.advance(kFrame);
    const double t = plant.time();
    const double th = kU1 * t;
    const Eigen::Vector2d nominal(kU2 / kU1 * std::sin(th), kU2 / kU1 * (1.0 - std::cos(th)));
    max_position_error = std::max(max_position_error, (plant.pose().tail<2>() - nominal).norm());
    if (t > 0.2) max_skid = std::max(max_skid, plant.skid_slip().v_s.norm());
  }
  EXPECT_LT(max_skid, 2e-3);
  EXPECT_LT(max_position_error, 8e-3);
  EXPECT_NEAR(plant.pose()[0], kU1 * 5.0, 0.02);
}

// Calibration of ground.cpp, base friction μ0 (field off): lateral skid of the open-loop paper
// circle, paper Sec. 4.3 reports about 0.1 m/s in the mean (outwards, i.e. −y for a left turn),
// more on C. With the field on, the open-loop robot (no position feedback) drifts over other
// patches; the closed-loop figures are checked in tests/cpp/sim/test_experiment_calibration.cpp.
TEST(Mtv3Plant, OpenLoopCircleLateralSkidMatchesCalibration) {
  const CircleStats a = run_open_loop_circle("A");
  const CircleStats b = run_open_loop_circle("B");
  const CircleStats c = run_open_loop_circle("C");
  EXPECT_GT(-a.mean_lateral, 0.08);
  EXPECT_LT(-a.mean_lateral, 0.12);
  EXPECT_GT(-b.mean_lateral, 0.10);
  EXPECT_LT(-b.mean_lateral, 0.14);
  EXPECT_GT(-c.mean_lateral, 0.15);
  EXPECT_LT(-c.mean_lateral, 0.21);
  EXPECT_GT(-c.mean_lateral, -a.mean_lateral + 0.04);
  for (const CircleStats& s : {a, b, c}) {
    EXPECT_LT(std::abs(s.mean_longitudinal), 0.04);
    // Still circling near the 0.3 m circle, not spinning out or running straight.
    EXPECT_GT(s.min_radius, 0.2);
    EXPECT_LT(s.max_radius, 0.4);
  }
}

// A 5 rad/s step while rolling at 20 rad/s (0.4 m/s): the needed 2 m/s² is within the grip, so
// the response is the loop's own (bandwidth ≈ 100 rad/s) and settles within 50 ms.
TEST(Mtv3Plant, WheelPiTracksStepWithin50ms) {
  Mtv3Plant plant;
  plant.reset(Eigen::Vector3d::Zero(), 0.4, 0.0);
  plant.advance(0.5);
  plant.set_wheel_command(25.0, 25.0);
  plant.advance(0.05);
  EXPECT_NEAR(plant.wheel_speeds()[0], 25.0, 0.5);
  EXPECT_NEAR(plant.wheel_speeds()[1], 25.0, 0.5);
  plant.advance(1.0);
  EXPECT_NEAR(plant.wheel_speeds()[0], 25.0, 0.02);
  EXPECT_NEAR(plant.wheel_speeds()[1], 25.0, 0.02);
}

TEST(Mtv3Plant, TorqueAndSpeedLimitsRespected) {
  Mtv3Plant plant;
  const Mtv3Params& p = plant.params();
  double max_torque = 0.0;
  double max_speed = 0.0;
  plant.set_wheel_command(500.0, -500.0);  // far beyond the free speed
  for (int k = 0; k < 2000; ++k) {
    if (k == 1000) plant.set_wheel_command(-500.0, 500.0);  // full reversal
    plant.advance(1e-3);
    max_torque = std::max(max_torque, plant.motor_torques().cwiseAbs().maxCoeff());
    max_speed = std::max(max_speed, plant.wheel_speeds().cwiseAbs().maxCoeff());
  }
  EXPECT_LE(max_torque, p.stall_torque * (1.0 + 1e-9));
  EXPECT_GT(max_torque, 0.9 * p.stall_torque);  // the limit is actually reached
  EXPECT_LE(max_speed, p.free_speed);
}

TEST(Mtv3Plant, ZeroCommandFromRestStaysAtRest) {
  Mtv3Plant plant;
  plant.reset(Eigen::Vector3d(1.0, 0.5, -0.5));
  plant.set_wheel_command(0.0, 0.0);
  plant.advance(2.0);
  EXPECT_EQ(plant.pose(), Eigen::Vector3d(1.0, 0.5, -0.5));
  EXPECT_EQ(plant.pose_rate().norm(), 0.0);
  EXPECT_DOUBLE_EQ(plant.time(), 2.0);
}

// Coasting with the motors off: once the motor torque has decayed (τ = 2 ms) only dissipative
// forces act, so the kinetic energy of body and wheels never grows and the robot slows down
// (support drag ≈ 0.3 · 0.2 mg ≈ 0.2 N).
TEST(Mtv3Plant, CoastingWithZeroTorqueDecelerates) {
  Mtv3Plant plant;
  plant.reset(Eigen::Vector3d::Zero(), 0.5, 1.0);
  plant.set_wheel_command(40.0, 45.0);  // accelerating: torques well away from zero
  plant.advance(0.05);
  ASSERT_GT(plant.motor_torques().minCoeff(), 0.005);
  plant.set_drive_enabled(false);
  plant.advance(0.02);
  EXPECT_LT(plant.motor_torques().cwiseAbs().maxCoeff(), 1e-5);
  const Mtv3Params& p = plant.params();
  const auto energy = [&p](const Mtv3Plant& pl) {
    const Mtv3Plant::State& s = pl.state();
    return 0.5 * p.mass * (s[3] * s[3] + s[4] * s[4]) + 0.5 * p.yaw_inertia * s[5] * s[5] +
           0.5 * p.wheel_inertia * (s[6] * s[6] + s[7] * s[7]);
  };
  double previous = energy(plant);
  const double initial = previous;
  const double initial_speed = plant.pose_rate().tail<2>().norm();
  for (int k = 0; k < 64; ++k) {
    plant.advance(kFrame);
    const double e = energy(plant);
    EXPECT_LE(e, previous * (1.0 + 1e-9)) << "at t = " << plant.time();
    previous = e;
  }
  EXPECT_LT(previous, 0.5 * initial);
  EXPECT_LT(plant.pose_rate().tail<2>().norm(), initial_speed - 0.2);
}

TEST(Mtv3Plant, DeterministicBitIdentical) {
  Mtv3Plant a({}, ground_preset("C"));
  Mtv3Plant b({}, ground_preset("C"));
  for (int k = 0; k < 200; ++k) {
    const double wl = 30.0 + 20.0 * std::sin(0.1 * k);
    const double wr = 45.0 * std::cos(0.07 * k);
    a.set_wheel_command(wl, wr);
    b.set_wheel_command(wl, wr);
    a.advance(kFrame);
    b.advance(kFrame);
  }
  EXPECT_TRUE(a.state() == b.state());
  EXPECT_EQ(a.time(), b.time());
}

// mu_variation = 0 must reproduce the uniform ground bit for bit, whatever the other field
// parameters; a non-zero variation must change the motion.
TEST(Mtv3Plant, FrictionFieldOffIsUniformAndOnChangesTheMotion) {
  GroundParams uniform = uniform_preset("C");
  GroundParams other_field = uniform;
  other_field.patch_size = 0.5;
  other_field.field_seed = 1234;
  GroundParams patchy = ground_preset("C");
  ASSERT_GT(patchy.mu_variation, 0.0);
  Mtv3Plant a = circle_plant(uniform);
  Mtv3Plant b = circle_plant(other_field);
  Mtv3Plant c = circle_plant(patchy);
  EXPECT_TRUE(a.friction_field().uniform());
  EXPECT_FALSE(c.friction_field().uniform());
  for (int k = 0; k < 64 * 3; ++k) {
    a.advance(kFrame);
    b.advance(kFrame);
    c.advance(kFrame);
  }
  EXPECT_TRUE(a.state() == b.state());
  EXPECT_GT((a.pose() - c.pose()).norm(), 1e-3);
}

TEST(Mtv3Plant, AdvanceCoversNonMultipleDurationExactly) {
  Mtv3Plant plant;
  plant.set_wheel_command(10.0, 10.0);
  for (int k = 0; k < 64; ++k) plant.advance(kFrame);  // 15.625 ms = 15.625 default dt
  EXPECT_NEAR(plant.time(), 1.0, 1e-12);
  Mtv3Plant once;
  once.set_wheel_command(10.0, 10.0);
  once.advance(1.0);
  EXPECT_NEAR((plant.pose() - once.pose()).norm(), 0.0, 1e-6);
}

TEST(Mtv3Plant, StiffGroundIsSubStepped) {
  const Mtv3Plant a({}, ground_preset("A"));
  const Mtv3Plant adhesive({}, ground_preset("adhesive"));
  EXPECT_LE(a.integration_step(), a.params().dt);
  EXPECT_LT(adhesive.integration_step(), 0.1 * adhesive.params().dt);
}

TEST(Mtv3Plant, NormalLoadsFromStatics) {
  const Mtv3Plant plant;
  const Mtv3Params& p = plant.params();
  const Eigen::Vector3d n = plant.normal_loads();
  EXPECT_NEAR(n.sum(), p.mass * p.gravity, 1e-12);
  // Moment balance about the axle: N_support · x_s = m g d.
  EXPECT_NEAR(n[2] * p.support_x, p.mass * p.gravity * p.com_offset, 1e-12);
  EXPECT_DOUBLE_EQ(n[0], n[1]);
}

void expect_invalid(const std::function<void(Mtv3Params&)>& edit, const std::string& field) {
  Mtv3Params p;
  edit(p);
  try {
    Mtv3Plant plant(p);
    ADD_FAILURE() << "no exception for " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(Mtv3Plant, InvalidParamsThrow) {
  expect_invalid([](Mtv3Params& p) { p.mass = -1.0; }, "mass");
  expect_invalid([](Mtv3Params& p) { p.yaw_inertia = 0.0; }, "yaw_inertia");
  expect_invalid([](Mtv3Params& p) { p.com_offset = NAN; }, "com_offset");
  expect_invalid([](Mtv3Params& p) { p.com_offset = 0.01; }, "com_offset");  // opposite side to the support
  expect_invalid([](Mtv3Params& p) { p.support_x = 0.0; }, "support_x");
  expect_invalid([](Mtv3Params& p) { p.gravity = 0.0; }, "gravity");
  expect_invalid([](Mtv3Params& p) { p.wheel_radius = 0.0; }, "wheel_radius");
  expect_invalid([](Mtv3Params& p) { p.track_width = -0.066; }, "track_width");
  expect_invalid([](Mtv3Params& p) { p.wheel_inertia = 0.0; }, "wheel_inertia");
  expect_invalid([](Mtv3Params& p) { p.wheel_damping = -1e-6; }, "wheel_damping");
  expect_invalid([](Mtv3Params& p) { p.stall_torque = 0.0; }, "stall_torque");
  expect_invalid([](Mtv3Params& p) { p.free_speed = -1.0; }, "free_speed");
  expect_invalid([](Mtv3Params& p) { p.motor_time_constant = 0.0; }, "motor_time_constant");
  expect_invalid([](Mtv3Params& p) { p.pi_kp = 0.0; }, "pi_kp");
  expect_invalid([](Mtv3Params& p) { p.pi_ki = -0.1; }, "pi_ki");
  expect_invalid([](Mtv3Params& p) { p.pi_antiwindup = -1.0; }, "pi_antiwindup");
  expect_invalid([](Mtv3Params& p) { p.dt = 0.0; }, "dt");
  expect_invalid([](Mtv3Params& p) { p.dt = 2e-3; }, "dt");  // below 1 kHz
}

TEST(Mtv3Plant, InvalidGroundThrows) {
  const auto expect_bad = [](const std::function<void(GroundParams&)>& edit, const std::string& field) {
    GroundParams g = ground_preset("A");
    edit(g);
    EXPECT_THROW(Mtv3Plant({}, g), std::invalid_argument) << field;
    Mtv3Plant plant;
    try {
      plant.set_ground(g);
      ADD_FAILURE() << "no exception for " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expect_bad([](GroundParams& g) { g.mu = 0.0; }, "mu");
  expect_bad([](GroundParams& g) { g.creep_longitudinal = 0.0; }, "creep_longitudinal");
  expect_bad([](GroundParams& g) { g.creep_lateral = -0.1; }, "creep_lateral");
  expect_bad([](GroundParams& g) { g.support_mu = -0.1; }, "support_mu");
  expect_bad([](GroundParams& g) { g.support_creep = 0.0; }, "support_creep");
  expect_bad([](GroundParams& g) { g.mu_variation = -0.1; }, "mu_variation");
  expect_bad([](GroundParams& g) { g.mu_variation = 2.0; }, "mu_variation");
  expect_bad([](GroundParams& g) { g.patch_size = 0.0; }, "patch_size");
}

TEST(GroundPreset, UnknownNameThrowsNamingIt) {
  try {
    ground_preset("ice");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ice"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ground_preset("B").name, "B");
  EXPECT_LT(ground_preset("C").mu, ground_preset("A").mu);  // C is the most slippery
  EXPECT_EQ(ground_preset("adhesive").mu_variation, 0.0);   // the nominal model stays uniform
}

TEST(Mtv3Plant, NonFiniteSetPointIsRefusedCountedAndTheStateStaysFinite) {
  // set_wheel_command(nan) once made the pose NaN for good.
  Mtv3Plant plant;
  plant.reset(Eigen::Vector3d::Zero());
  ASSERT_TRUE(plant.set_wheel_command(10.0, 12.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(plant.set_wheel_command(nan, 0.0));
  EXPECT_FALSE(plant.set_wheel_command(0.0, -inf));
  EXPECT_EQ(plant.rejected_commands(), 2);
  EXPECT_TRUE(plant.wheel_command() == Eigen::Vector2d(10.0, 12.0));  // the previous command stays
  // Same motion as a plant that never saw the bad set-points.
  Mtv3Plant clean;
  clean.reset(Eigen::Vector3d::Zero());
  clean.set_wheel_command(10.0, 12.0);
  plant.advance(0.5);
  clean.advance(0.5);
  EXPECT_TRUE(plant.state().allFinite());
  EXPECT_TRUE(plant.state() == clean.state());
  EXPECT_EQ(clean.rejected_commands(), 0);
}

}  // namespace
}  // namespace vfo
