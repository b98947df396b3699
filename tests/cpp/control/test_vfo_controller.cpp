#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "vfo/control/vfo_controller.hpp"
#include "vfo/plant/kinematic_plant.hpp"
#include "vfo/trajectory/trajectory.hpp"
#include "skid_fixtures.hpp"

namespace vfo {
namespace {

// The exact skid-slip of the issue: v_s* = (0.05, −0.08) m/s, ω_s = 0.3 rad/s, constant.
const Eigen::Vector3d kSlip = test::kConstantSkidSlip;

struct ClosedLoopRun {
  double e_a0 = 0.0;                 // e_a at t = 0 [rad]
  double max_late_u2_sign = -1e300;  // max of sgn(u2t)·(−u2) over t > 2 s: < 0 when u2 keeps sgn(u2t)
  double max_late_e_theta = 0.0;     // max |e_θ| over the last 5 s [rad]
  double worst_e_a_deviation = 0.0;  // max |e_a(t) − e_a(0) e^{−k1 t}| over the first 2 s [rad]
  double residual = 0.0;             // max ‖e*‖ over the last 5 s [m]
  double final_error = 0.0;          // ‖e*‖ at the end [m]
};

// Controller sampled every `period` with zero-order hold on the kinematic plant (RK4, step =
// period / 4) tracking `traj`, with the skid-slip fed forward when `compensate`.
ClosedLoopRun run_closed_loop(const Trajectory& traj, double period, bool compensate,
                              double duration = 20.0) {
  VfoController controller;  // paper gains k1 = 2, kp = 1
  KinematicPlantParams plant_params;
  plant_params.step = period / 4.0;
  KinematicPlant plant(plant_params, kSlip);
  const ReferenceSample start = traj.sample(0.0);
  // Start 0.1 m off the reference and turned by 0.8 rad, so that e_a(0) is large.
  plant.reset(Eigen::Vector3d(start.theta + 0.8, start.x + 0.1, start.y - 0.1));
  SkidSlip slip;
  if (compensate) {
    slip.omega_s = kSlip[0];
    slip.v_s = kSlip.tail<2>();
  }
  ClosedLoopRun run;
  const int steps = static_cast<int>(std::lround(duration / period));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * period;
    const VfoOutput out = controller.compute(traj.sample(t), plant.pose(), slip);
    if (k == 0) run.e_a0 = out.e_a;
    if (t <= 2.0) {
      const double expected = run.e_a0 * std::exp(-controller.params().k1 * t);
      run.worst_e_a_deviation = std::max(run.worst_e_a_deviation, std::abs(out.e_a - expected));
    }
    const double error = out.e.tail<2>().norm();
    if (t >= duration - 5.0) {
      run.residual = std::max(run.residual, error);
      run.max_late_e_theta = std::max(run.max_late_e_theta, std::abs(out.e[0]));
    }
    if (t > 2.0) {
      const double sign = traj.sample(t).u2 < 0.0 ? -1.0 : 1.0;
      run.max_late_u2_sign = std::max(run.max_late_u2_sign, -sign * out.u2);
    }
    run.final_error = error;
    plant.set_input(out.u1, out.u2);
    plant.advance(period);
  }
  return run;
}

TEST(VfoController, CompensatedLoopFollowsTheoryOnKinematicPlant) {
  const CircleTrajectory circle;  // the paper's circle
  const ClosedLoopRun run = run_closed_loop(circle, 1e-3, true);
  ASSERT_GT(std::abs(run.e_a0), 0.3);  // a real transient to follow
  // (21): ė_a = −k1 e_a, so e_a(t) = e_a(0) e^{−k1 t}, to within 2 % of e_a(0).
  EXPECT_LT(run.worst_e_a_deviation, 0.02 * std::abs(run.e_a0));
  EXPECT_LT(run.final_error, 1e-3);
  EXPECT_LT(run.residual, 1e-3);
}

TEST(VfoController, ResidualShrinksWithSamplingPeriod) {
  const CircleTrajectory circle;
  const double coarse = run_closed_loop(circle, 1e-3, true).residual;
  const double fine = run_closed_loop(circle, 0.5e-3, true).residual;
  // The residual comes from the zero-order hold, O(T): halving T must at least nearly halve it.
  EXPECT_LE(fine, 0.6 * coarse) << "coarse " << coarse << " fine " << fine;
}

TEST(VfoController, UncompensatedLoopKeepsAnError) {
  const CircleTrajectory circle;
  const ClosedLoopRun run = run_closed_loop(circle, 1e-3, false);
  EXPECT_GT(run.residual, 1e-2);
  EXPECT_GT(run.final_error, 1e-2);
}

TEST(VfoController, BackwardCircleConverges) {
  CircleParams params;
  params.backward = true;
  const CircleTrajectory circle(params);
  const ClosedLoopRun run = run_closed_loop(circle, 1e-3, true);
  EXPECT_LT(run.final_error, 1e-3);
  EXPECT_LT(run.worst_e_a_deviation, 0.02 * std::abs(run.e_a0));
  // sgn(u2t) in (13): the robot drives in reverse gear, facing against the path tangent, so the
  // heading error settles to the skid-slip angle (small here), not to π.
  EXPECT_LT(run.max_late_u2_sign, 0.0);
  EXPECT_LT(run.max_late_e_theta, 0.2);
}

TEST(VfoController, BackwardLemniscateConverges) {
  LemniscateParams params;
  params.backward = true;
  const LemniscateTrajectory eight(params);
  EXPECT_LT(run_closed_loop(eight, 1e-3, true, 30.0).final_error, 1e-3);
}

// Zero skid-slip gives the nominal VFO law, written out here independently.
TEST(VfoController, ZeroSlipIsNominalLaw) {
  const CircleTrajectory circle;
  VfoController with_slip_arg;
  VfoController without_slip_arg;
  const VfoParams p;
  double theta_a_prev = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double tau = 0.01 * k;
    const ReferenceSample r = circle.sample(tau);
    const Eigen::Vector3d q(r.theta + 0.3 * std::sin(tau), r.x + 0.05, r.y - 0.02 * tau);
    const VfoOutput a = with_slip_arg.compute(r, q, SkidSlip{});
    const VfoOutput b = without_slip_arg.compute(r, q);
    // Nominal VFO (Michałek and Kozłowski, 2009): h* = kp e* + q̇_t*, u2 = h*ᵀ g2(θ),
    // θ_a = Atan2c(h3, h2), θ̇_a = (ḣ3 h2 − h3 ḣ2)/‖h*‖², u1 = k1 (θ_a − θ) + θ̇_a.
    const double ex = r.x - q[1], ey = r.y - q[2];
    const double h2 = p.kp * ex + r.dx, h3 = p.kp * ey + r.dy;
    const double u2 = h2 * std::cos(q[0]) + h3 * std::sin(q[0]);
    const double dh2 = p.kp * (r.dx - u2 * std::cos(q[0])) + r.ddx;
    const double dh3 = p.kp * (r.dy - u2 * std::sin(q[0])) + r.ddy;
    const double theta_a = atan2c(h3, h2, k == 0 ? q[0] : theta_a_prev);
    theta_a_prev = theta_a;
    const double u1 = p.k1 * (theta_a - q[0]) + (dh3 * h2 - h3 * dh2) / (h2 * h2 + h3 * h3);
    EXPECT_NEAR(a.u1, u1, 1e-12);
    EXPECT_NEAR(a.u2, u2, 1e-12);
    EXPECT_EQ(a.u1, b.u1);
    EXPECT_EQ(a.u2, b.u2);
  }
}

// ε-vicinity rule: at H* = 0 θ_a is held and θ̇_a = 0, and nothing is NaN.
TEST(VfoController, EpsilonVicinityGivesFiniteOutputsAtZeroH) {
  const LineTrajectory line;  // q̇_t* = (0.5, 0)
  VfoController controller;
  const ReferenceSample r = line.sample(0.0);
  // Outside the vicinity first, so there is a θ_a to hold.
  const VfoOutput before = controller.compute(r, Eigen::Vector3d(0.2, 0.0, 0.0));
  ASSERT_FALSE(before.in_vicinity);
  // v_s* = q̇_t* and e* = 0: case C2, H* = 0 exactly.
  SkidSlip slip;
  slip.v_s = r.velocity();
  const VfoOutput at = controller.compute(r, Eigen::Vector3d(0.2, r.x, r.y), slip);
  EXPECT_TRUE(at.in_vicinity);
  EXPECT_EQ(at.H.norm(), 0.0);
  EXPECT_EQ(at.dtheta_a, 0.0);
  EXPECT_EQ(at.theta_a, before.theta_a);
  EXPECT_TRUE(std::isfinite(at.u1));
  EXPECT_TRUE(std::isfinite(at.u2));
  // A fresh controller that starts at H* = 0 holds the robot's own heading: e_a = 0.
  VfoController fresh;
  const VfoOutput first = fresh.compute(r, Eigen::Vector3d(0.2, r.x, r.y), slip);
  EXPECT_EQ(first.e_a, 0.0);
  EXPECT_TRUE(std::isfinite(first.u1));
}

TEST(VfoController, FirstThetaAIsNearestBranchToRobotHeading) {
  const LineTrajectory line;  // θ_t = 0
  VfoController controller;
  // Robot heading 20.1 rad (≈ 3.2 turns): θ_a must be chosen near it, |e_a| ≤ π.
  const VfoOutput out = controller.compute(line.sample(0.0), Eigen::Vector3d(20.1, 0.0, 0.0));
  EXPECT_LE(std::abs(out.e_a), kPi);
  EXPECT_NEAR(out.theta_a, 6.0 * kPi, 1e-9);
}

// θ_a follows H* continuously (13): with the heading held fixed while the reference goes round
// the circle, θ_a grows without 2π jumps and e_a leaves (−π, π].
TEST(VfoController, ThetaAStaysOnOneContinuousBranch) {
  const CircleTrajectory circle;
  VfoController controller;
  double previous = 0.0;
  double largest_step = 0.0;
  double largest_e_a = 0.0;
  for (int k = 0; k < 4000; ++k) {
    const ReferenceSample r = circle.sample(1e-3 * k);  // 4 s: two turns of q̇_t*
    const VfoOutput out = controller.compute(r, Eigen::Vector3d(0.0, r.x, r.y));  // θ held at 0
    if (k > 0) largest_step = std::max(largest_step, std::abs(out.theta_a - previous));
    largest_e_a = std::max(largest_e_a, std::abs(out.e_a));
    previous = out.theta_a;
  }
  EXPECT_LT(largest_step, 0.1);
  EXPECT_GT(largest_e_a, 3.0 * kPi);
}

TEST(VfoController, InvalidGainsThrow) {
  for (double bad : {0.0, -1.0, std::nan("")}) {
    VfoParams p;
    p.k1 = bad;
    EXPECT_THROW(VfoController{p}, std::invalid_argument);
    p = VfoParams{};
    p.kp = bad;
    EXPECT_THROW(VfoController{p}, std::invalid_argument);
    p = VfoParams{};
    p.epsilon = bad;
    EXPECT_THROW(VfoController{p}, std::invalid_argument);
  }
}

}  // namespace
}  // namespace vfo
