// How far can a skid feed-forward go on ground C? Oracle bounds for the skid memory.
//
// The Table 1 experiment of ClosedLoopSim with the loop's skid estimate replaced or completed by
// what only the simulation knows. OracleLoop below runs the same filter, half-step prediction, law,
// wheel mapping and command history as TrackingLoop; fed the observer's estimate it reproduces
// run_experiment() bit for bit (first test), so an oracle differs from the product in the skid it
// feeds and nothing else. No oracle hook is in the production loop.
//
// Found (vision seed 1, recommended config, steady-state RMS ON with settle 2 s; product 10.23 mm
// without learning, 7.05 mm with, before this session's last change: 7.03):
//  - The plant's TRUE skid-slip fed to the law (now, or read ahead as a fixed point over runs) is
//    worse than the observer on every floor (C 87–239 mm, uniform C 1.8 vs 0.9 mm): model (2)'s
//    skid is q̇ − G(q)u, so it holds the plant's answer to the command itself — fed back it is a
//    feedback on u (an integrator), not an exogenous disturbance.
//  - Learning from the exact error by time (an ideal memory: exact, no spatial blur, a fresh vision
//    seed each run) reaches 3.73 mm on C (ON/OFF 0.140) when it learns through the slide (gain 1,
//    lead 0.05 s, Q 0.5 s, leak 0.2); skipping the frames where the wheels slide, as the product
//    does, it stays at 7.9 mm — the product's figure. It is fragile: Q 0.4 s diverges.
//  - The product's memory set the same way (sliding_angle 1.5, lead 0.05, learning_gain 1.0) gets
//    C 6.59 mm, ON/OFF 0.204, but uniform B 0.78 mm (0.72 with the defaults): not a default.
//  - C's patch cannot give the circle's centripetal force (demand/grip up to 1.63 over 42° of the
//    lap), but a command that pre-positions the robot would need only ≥ 1.6 mm of error there.
// Figures are printed (diagnostics); the assertions are the properties found sure.
//
// This file asserts the properties found sure; the diagnostics that print the figures above are
// the study program `build/cpp/bench/vfo_skid_oracle_study` (bench/oracle/skid_oracle_study.cpp).

#include <gtest/gtest.h>

#include <cstdio>

#include "skid_oracle.hpp"

namespace vfo::oracle {
namespace {

// The oracle loop fed the observer's estimate is the production loop, bit for bit: the oracle
// changes the skid fed and nothing else.
TEST(SkidOracle, LoopFedTheObserverIsTheProductionLoopBitForBit) {
  const ExperimentConfig c = config_c();
  const ExperimentTrace product = run_experiment(make_trajectory(c.trajectory), c.experiment, 1);
  const OracleRun mimic = run_oracle(c, Feed::kObserver);
  ASSERT_EQ(static_cast<Eigen::Index>(mimic.q.size()), product.q.rows());
  double worst = 0.0;
  for (std::size_t k = 0; k < mimic.q.size(); ++k) {
    worst = std::max(worst, (mimic.q[k] - product.q.row(static_cast<Eigen::Index>(k)).transpose()).cwiseAbs().maxCoeff());
  }
  EXPECT_EQ(worst, 0.0);
}

// Is the patch physically followable? On the reference circle at the reference pose: the force
// the wheels must give, m a_c sideways (a_c = v²/R) and the support's Coulomb drag μ_s N_s along
// the path, against their friction circles μ0 f(p_L) N_L + μ0 f(p_R) N_R (the support slides
// along its motion and gives no centripetal force). Demand / grip > 1: no feed-forward can hold
// the circle there; the wheels slide whatever is commanded.
//
// A lower bound on the error of ANY command (same point-mass friction-circle model): where the
// wheels' grip left for the centripetal force, sqrt(grip² − drag²)/m, is below a_c, the robot's
// outward deviation r grows with r'' ≥ D = a_c − that. Over a stretch with D > 0, whatever r and r'
// the robot brings in (spare grip elsewhere can pre-position it), r ≥ r0 + r0' t + Y(t), Y = ∬D:
// the least error there is that of the best line against Y (its least-squares residual for the
// RMS, half the chord's largest gap for the peak, Y being convex).
TEST(SkidOracle, GroundCHasAPatchWhereTheCircleNeedsMoreThanTheWheelsGrip) {
  const ExperimentConfig c = config_c();
  auto trajectory = make_trajectory(c.trajectory);
  const Mtv3Params& robot = c.experiment.robot;
  Mtv3Plant plant(robot, c.experiment.ground);
  const FrictionField& field = plant.friction_field();
  const Eigen::Vector3d loads = plant.normal_loads();
  const GroundParams& g = c.experiment.ground;
  const CircleParams circle{};
  const double a_c = circle.speed * circle.speed / circle.radius;  // [m/s²]
  double worst = 0.0, worst_phase = 0.0, worst_grip = 0.0, lowest_grip = 1e9, lowest_phase = 0.0;
  double above_deg = 0.0;  // [deg] of the lap where demand > grip
  const int n = 3600;
  const double lap = 2.0 * M_PI * circle.radius / circle.speed;  // [s]
  std::vector<double> deficit(n, 0.0);  // D [m/s²]
  for (int i = 0; i < n; ++i) {
    const double tau = lap * i / n;
    const ReferenceSample r = trajectory->sample(tau);
    const double cth = std::cos(r.theta), sth = std::sin(r.theta), h = 0.5 * robot.track_width;
    const double f_left = field.factor(r.x - sth * h, r.y + cth * h);
    const double f_right = field.factor(r.x + sth * h, r.y - cth * h);
    const double f_support = field.factor(r.x + cth * robot.support_x, r.y + sth * robot.support_x);
    const double grip = g.mu * (f_left * loads[0] + f_right * loads[1]);                     // [N]
    const double demand = std::hypot(robot.mass * a_c, g.support_mu * f_support * loads[2]);  // [N]
    const double phase = std::atan2(r.y - circle.center_y, r.x - circle.center_x) * 180.0 / M_PI;
    if (demand / grip > worst) worst = demand / grip, worst_phase = phase, worst_grip = grip / robot.mass;
    if (grip < lowest_grip) lowest_grip = grip, lowest_phase = phase;
    if (demand > grip) above_deg += 360.0 / n;
    const double drag = g.support_mu * f_support * loads[2];
    const double sideways = std::sqrt(std::max(grip * grip - drag * drag, 0.0)) / robot.mass;
    deficit[i] = std::max(a_c - sideways, 0.0);
  }
  // The stretches with D > 0 (starting the scan where D = 0, so none wraps around the lap's end).
  int start = 0;
  while (start < n && deficit[start] > 0.0) ++start;
  const double h = lap / n;
  double sum_sq = 0.0, peak = 0.0;
  for (int j = 0; j < n;) {
    if (deficit[(start + j) % n] == 0.0) {
      ++j;
      continue;
    }
    std::vector<double> y{0.0}, ts{0.0};  // Y = ∬D over the stretch
    double rate = 0.0;
    for (; j < n && deficit[(start + j) % n] > 0.0; ++j) {
      rate += h * deficit[(start + j) % n];
      y.push_back(y.back() + h * rate);
      ts.push_back(ts.back() + h);
    }
    // Least-squares line through (ts, y): the residual is the least RMS over the stretch.
    const double m = static_cast<double>(y.size());
    double st = 0, sy = 0, stt = 0, sty = 0;
    for (std::size_t k = 0; k < y.size(); ++k) st += ts[k], sy += y[k], stt += ts[k] * ts[k], sty += ts[k] * y[k];
    const double slope = (m * sty - st * sy) / (m * stt - st * st), icpt = (sy - slope * st) / m;
    double gap = 0.0;
    for (std::size_t k = 0; k < y.size(); ++k) {
      sum_sq += (y[k] - slope * ts[k] - icpt) * (y[k] - slope * ts[k] - icpt);
      gap = std::max(gap, y.back() * ts[k] / ts.back() - y[k]);
    }
    peak = std::max(peak, 0.5 * gap);
  }
  const double rms_bound = std::sqrt(sum_sq / n);  // over a whole lap [m]
  std::printf("C: any command's error on the patch is at least %.2f mm at its peak; its RMS over a lap at least "
              "%.2f mm (the stretches where the grip is short, nothing counted elsewhere)\n",
              1e3 * peak, 1e3 * rms_bound);
  std::printf("C: a_c = v^2/R = %.2f m/s^2 (%.3f g), mu0 g (wheels) = %.2f m/s^2; worst demand/grip %.2f at phase "
              "%.0f deg (wheels' grip there %.2f m/s^2 of the robot's mass, lowest at phase %.0f deg); demand > grip "
              "over %.0f deg of the lap\n",
              a_c, a_c / robot.gravity, g.mu * robot.gravity, worst, worst_phase, worst_grip, lowest_phase, above_deg);
  EXPECT_GT(worst, 1.0) << "the circle is within the wheels' grip everywhere on C";
}

// The oracle bound of a skid memory on C: the observer plus the ideal time-indexed ILC learning
// THROUGH the slide (every frame, the exact error, Q 0.5 s, lead 0.05 s, leak 0.2, gain 1), each run
// with a fresh vision seed (so it cannot learn one noise realisation), against the same learning
// that skips the frames where the wheels slide (the product's rule). Runs 7–12 are averaged: the
// converged regime (run 1 overshoots).
TEST(SkidOracle, LearningThroughTheSlideBeatsSkippingItOnGroundC) {
  const ExperimentConfig c = config_c();
  const double kp = c.experiment.loop.vfo.kp;
  double converged[2] = {0.0, 0.0}, ratio[2] = {0.0, 0.0};
  for (int skip = 0; skip < 2; ++skip) {
    OracleRun run = run_oracle(c, Feed::kObserver);
    std::printf("C observer + ideal ILC %s the slide, steady RMS ON by run [mm]:", skip ? "skipping" : "through");
    for (int i = 1; i <= 12; ++i) {
      run = next_ilc_feed(run, kp, 1.0, 0.05, 0.5, 0.2, skip ? 0.3 : 10.0);
      run = run_oracle(c, Feed::kObserverPlusFeed, {false, true}, &run, 1 + static_cast<std::uint64_t>(i));
      std::printf(" %.2f", 1e3 * run.rms().on_steady);
      if (i > 6) converged[skip] += run.rms().on_steady / 6.0, ratio[skip] += run.rms().ratio() / 6.0;
    }
    std::printf("; runs 7-12: %.2f mm, ON/OFF %.3f\n", 1e3 * converged[skip], ratio[skip]);
  }
  EXPECT_LT(converged[0], 0.75 * converged[1]) << "learning through the slide vs skipping it";
}

}  // namespace
}  // namespace vfo::oracle
