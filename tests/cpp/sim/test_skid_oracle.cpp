// How far can a skid feed-forward go on ground C? Oracle bounds for the skid memory.
//
// The Table 1 experiment of ClosedLoopSim with the loop's skid estimate replaced or completed by
// what only the simulation knows. OracleLoop below runs the same filter, half-step prediction, law,
// wheel mapping and command history as TrackingLoop; fed the observer's estimate it reproduces
// run_experiment() bit for bit (first test), so an oracle differs from the product in the skid it
// feeds and nothing else. No oracle hook is in the production loop.
//
// Found (vision seed 1, recommended config, steady-state RMS ON with settle 2 s; product 10.23 mm
// without learning, 7.05 mm with):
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

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "vfo/config/experiment_config.hpp"
#include "vfo/loop/command_history.hpp"
#include "vfo/sim/closed_loop.hpp"
#include "vfo/sim/experiment.hpp"

namespace vfo {
namespace {

ExperimentConfig config_c() {
  ExperimentConfig c = default_experiment_config();
  c.experiment.ground = ground_preset("C");
  return c;
}

struct Rms {
  double on_steady = 0.0, on = 0.0, off = 0.0;  // [m], as rms_of() of test_skid_learning.cpp
  double ratio() const { return on / off; }
};

// Steady-state RMS ‖e*‖ ON (settle s after each switch left out), ON and OFF over t ≥ 0.
Rms rms_of(const std::vector<double>& t, const std::vector<double>& e, const std::vector<char>& on,
           double settle = 2.0) {
  double s_on = 0.0, s_off = 0.0, s_steady = 0.0;
  int n_on = 0, n_off = 0, n_steady = 0;
  double last_switch = -1e9;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0 && on[i] != on[i - 1]) last_switch = t[i];
    if (t[i] < 0.0) continue;
    const double sq = e[i] * e[i];
    if (on[i]) {
      s_on += sq, ++n_on;
      if (t[i] - last_switch >= settle) s_steady += sq, ++n_steady;
    } else {
      s_off += sq, ++n_off;
    }
  }
  return {std::sqrt(s_steady / n_steady), std::sqrt(s_on / n_on), std::sqrt(s_off / n_off)};
}

// TrackingLoop's step for valid frames with latency 0 and learning off, the skid estimate given.
class OracleLoop {
 public:
  OracleLoop(std::shared_ptr<const Trajectory> trajectory, const TrackingLoopParams& p, double t0)
      : trajectory_(std::move(trajectory)), p_(p), filter_(p.filter), observer_(p.observer, p.filter),
        tracker_(VfoController(p.vfo)), wheels_(p.wheels), t0_(t0) {}

  // The loop's measured pose of frame (t, θ wrapped, x, y) and its reference, before the feed is chosen.
  void take_frame(double t, double theta, double x, double y) {
    filter_.update(t, theta, x, y);
    t_ = t;
    measured_ = {filter_.last_theta_measurement(), x, y};
    reference_ = trajectory_->sample(t - t0_);
  }
  const SkidSlipEstimate& observer_estimate() { return observer_.update(t_, true, measured_, reference_); }
  const Eigen::Vector3d& measured() const { return measured_; }

  // The rest of TrackingLoop::run_control with `estimate` fed while `on`.
  WheelCommand command(bool on, const SkidSlipEstimate& estimate) {
    SkidSlip slip = on ? estimate.slip : SkidSlip{};
    const double horizon = p_.predict_half_step ? 0.5 * filter_.last_interval() : 0.0;
    Eigen::Vector3d pose = measured_;
    ReferenceSample ref = reference_;
    if (horizon > 0.0) {
      pose = predict_pose(history_, t_, measured_, horizon, estimate, on, slip);
      ref = trajectory_->sample(t_ - t0_ + horizon);
    }
    const VfoOutput u = tracker_.compute(ref, pose, slip);
    const WheelCommand cmd = wheels_.to_wheels(u.u1, u.u2);
    tracker_.limit(cmd.scale, wheels_.params().wheel_radius * wheels_.params().omega_max);
    history_.push(t_, cmd.u_applied);
    const Eigen::Vector2d applied = history_.at(t_);
    observer_.record_control(t_, applied[0], applied[1]);
    return cmd;
  }

 private:
  std::shared_ptr<const Trajectory> trajectory_;
  TrackingLoopParams p_;
  PoseFilter filter_;
  SkidSlipObserver observer_;
  Tracker tracker_;
  WheelMapping wheels_;
  CommandHistory history_;
  double t0_;
  double t_ = 0.0;
  Eigen::Vector3d measured_ = Eigen::Vector3d::Zero();
  ReferenceSample reference_{};
};

// kObserverPlusFeed: the observer's estimate plus a given world-frame feed per frame (an ideal
// time-indexed ILC: what the memory learns by place, learned by time from the exact error).
// kTruthAhead / kObserverAhead: the previous run's truth / observer estimate at t + lead, in the
// robot frame, turned to the current measured heading (as the skid memory reads its value ahead).
enum class Feed { kObserver, kTruthNow, kTruthAhead, kObserverPlusFeed, kObserverAhead };

// What truth is fed, and how.
struct TruthFeed {
  /// The skid relative to the measured wheel speeds (the ground contact's own slip) instead of the
  /// wheel command (model (2)'s definition, which also holds the wheels' lag behind the command).
  bool wheels = false;
  /// The observer's sliding guard: the feed fades out between max_skid_angle and twice it.
  bool guard = false;
  double lead = 0.0;  ///< kTruthAhead: the truth this far ahead [s]
  double share = 1.0;     ///< fraction of the truth fed [-]
  double low_pass = 0.0;  ///< kTruthNow: time constant of a first-order low-pass on the truth (0: none) [s]
};

// One run of the Table 1 experiment, frame by frame as ClosedLoopSim::step().
struct OracleRun {
  std::vector<double> t, e_norm, omega_s;  // per frame [s, m, rad/s]
  std::vector<Eigen::Vector2d> v_s;        // true skid-slip, global [m/s]
  std::vector<Eigen::Vector2d> v_s_local;  // the same in the robot frame [m/s]
  std::vector<Eigen::Vector3d> q;          // true pose
  std::vector<Eigen::Vector2d> e;          // reference − pose, global [m]
  std::vector<Eigen::Vector2d> e_measured; // reference − the frame's measured pose [m]
  std::vector<Eigen::Vector2d> feed;       // kObserverPlusFeed: added to the estimate [m/s]
  std::vector<Eigen::Vector2d> fed_local;  // the skid fed, robot frame [m/s]
  std::vector<double> fed_omega_s;         // [rad/s]
  std::vector<char> on;
  Rms rms() const { return rms_of(t, e_norm, on); }
};

// `previous`: the run whose truth at t + lead is fed (Feed::kTruthAhead), or whose `feed` is
// added to the observer's estimate (Feed::kObserverPlusFeed).
OracleRun run_oracle(const ExperimentConfig& c, Feed feed, TruthFeed how = {}, const OracleRun* previous = nullptr,
                     std::uint64_t seed = 1) {
  const ExperimentParams& p = c.experiment;
  auto trajectory = make_trajectory(c.trajectory);
  VisionSensorParams sp = p.sensor;
  sp.seed = seed;
  VisionSensor sensor(sp);
  sensor.reset(seed);
  Mtv3Plant plant(p.robot, p.ground);
  reset_plant_at_start(plant, *trajectory, p.schedule);
  const double warmup = p.schedule.warmup;
  OracleLoop loop(trajectory, p.loop, -warmup);
  const double T = sensor.period();
  const auto frames = static_cast<std::size_t>(std::llround((warmup + p.schedule.duration) / T));
  OracleRun out;
  Eigen::Vector2d v_s_before = Eigen::Vector2d::Zero(), filtered_v_s = Eigen::Vector2d::Zero();
  double filtered_omega_s = 0.0;
  // The previous run's truth at time s: linear interpolation between frames, and its rate.
  // The previous run's skid (truth or what was fed) at time s, robot frame, turned to heading θ.
  const auto recorded = [&](double s, double theta, double heading_rate, bool fed, SkidSlipEstimate& est) {
    const double x = std::clamp((s + warmup) / T, 0.0, static_cast<double>(frames - 2));
    const auto k = static_cast<std::size_t>(x);
    const double w = x - static_cast<double>(k);
    const std::vector<Eigen::Vector2d>& local = fed ? previous->fed_local : previous->v_s_local;
    const std::vector<double>& omega = fed ? previous->fed_omega_s : previous->omega_s;
    const Eigen::Vector2d v = (1 - w) * local[k] + w * local[k + 1];
    const Eigen::Vector2d rate = (local[k + 1] - local[k]) / T;
    const double c = std::cos(theta), sn = std::sin(theta);
    const auto world = [&](const Eigen::Vector2d& l) { return Eigen::Vector2d(c * l[0] - sn * l[1], sn * l[0] + c * l[1]); };
    est.slip.omega_s = (1 - w) * omega[k] + w * omega[k + 1];
    est.slip.v_s = world(v);
    est.slip.dv_s = heading_rate * Eigen::Vector2d(-est.slip.v_s[1], est.slip.v_s[0]) + world(rate);
  };
  for (std::size_t k = 0; k < frames; ++k) {
    const double t = -warmup + static_cast<double>(k) * T;
    const Eigen::Vector3d q = plant.pose();
    const ReferenceSample ref = trajectory->sample(t + warmup);
    const bool on = compensation_at(p.schedule, t);
    const TrueSkidSlip truth = plant.skid_slip();
    const VisionFrame frame = sensor.capture(t, q);
    loop.take_frame(frame.t, frame.theta, frame.x, frame.y);
    const double omega_s = how.wheels ? truth.omega_s_wheels : truth.omega_s;
    const Eigen::Vector2d v_s = how.wheels ? truth.v_s_wheels : truth.v_s;
    SkidSlipEstimate est;
    switch (feed) {
      case Feed::kObserver:
        est = loop.observer_estimate();
        break;
      case Feed::kTruthNow:
        loop.observer_estimate();
        if (how.low_pass > 0.0 && k > 0) {
          const double a = T / (how.low_pass + T);
          const Eigen::Vector2d before = filtered_v_s;
          filtered_omega_s += a * (omega_s - filtered_omega_s);
          filtered_v_s += a * (v_s - filtered_v_s);
          est.slip.omega_s = filtered_omega_s;
          est.slip.v_s = filtered_v_s;
          est.slip.dv_s = (filtered_v_s - before) / T;
        } else {
          filtered_omega_s = est.slip.omega_s = omega_s;
          filtered_v_s = est.slip.v_s = v_s;
          est.slip.dv_s = k == 0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d((v_s - v_s_before) / T);
        }
        break;
      case Feed::kTruthAhead:
        loop.observer_estimate();
        recorded(t + how.lead, loop.measured()[0], ref.u1, false, est);
        break;
      case Feed::kObserverAhead:
        loop.observer_estimate();
        recorded(t + how.lead, loop.measured()[0], ref.u1, true, est);
        break;
      case Feed::kObserverPlusFeed:
        est = loop.observer_estimate();
        if (on) {
          // The skid memory's sliding guard on the sum (TrackingLoop::apply_memory).
          const double limit = std::tan(p.loop.observer.max_skid_angle) * std::abs(ref.u2);
          const double norm = (est.slip.v_s + previous->feed[k]).norm();
          const double w = !how.guard || norm <= limit ? 1.0 : limit > 0.0 ? std::max(0.0, 2.0 - norm / limit) : 0.0;
          est.slip.v_s += w * previous->feed[k];
          if (k + 1 < frames) est.slip.dv_s += w * (previous->feed[k + 1] - previous->feed[k]) / T;
        }
        break;
    }
    v_s_before = v_s;
    if (feed == Feed::kTruthNow || feed == Feed::kTruthAhead) {
      est.slip.omega_s *= how.share;
      est.slip.v_s *= how.share;
      est.slip.dv_s *= how.share;
    }
    if (how.guard && (feed == Feed::kTruthNow || feed == Feed::kTruthAhead)) {
      const double limit = std::tan(p.loop.observer.max_skid_angle) * std::abs(ref.u2);
      const double norm = est.slip.v_s.norm();
      const double w = norm <= limit ? 1.0 : limit > 0.0 ? std::max(0.0, 2.0 - norm / limit) : 0.0;
      est.slip.omega_s *= w;
      est.slip.v_s *= w;
      est.slip.dv_s *= w;
    }
    const WheelCommand cmd = loop.command(on, est);
    plant.set_wheel_command(cmd.omega_left, cmd.omega_right);
    out.t.push_back(t);
    out.e_norm.push_back(std::hypot(ref.x - q[1], ref.y - q[2]));
    out.omega_s.push_back(omega_s);
    out.v_s.push_back(v_s);
    const double cq = std::cos(q[0]), sq = std::sin(q[0]);
    out.v_s_local.emplace_back(cq * v_s[0] + sq * v_s[1], -sq * v_s[0] + cq * v_s[1]);
    const double cm = std::cos(loop.measured()[0]), sm = std::sin(loop.measured()[0]);
    out.fed_local.emplace_back(cm * est.slip.v_s[0] + sm * est.slip.v_s[1], -sm * est.slip.v_s[0] + cm * est.slip.v_s[1]);
    out.fed_omega_s.push_back(est.slip.omega_s);
    out.q.push_back(q);
    out.e.emplace_back(ref.x - q[1], ref.y - q[2]);
    out.e_measured.emplace_back(ref.x - frame.x, ref.y - frame.y);
    out.feed.push_back(feed == Feed::kObserverPlusFeed ? previous->feed[k] : Eigen::Vector2d::Zero());
    out.on.push_back(on);
    plant.advance(T);
  }
  return out;
}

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

// Diagnostic: steady-state RMS ON and ON/OFF on C with the true skid fed now and ahead.
TEST(SkidOracle, DiagnosticTrueSkidFeedOnGroundC) {
  const ExperimentConfig c = config_c();
  const Rms observer = run_oracle(c, Feed::kObserver).rms();
  std::printf("C observer (product, no learning): steady RMS ON %.2f mm, ON/OFF %.3f\n", 1e3 * observer.on_steady,
              observer.ratio());
  for (bool wheels : {false, true}) {
    for (bool guard : {false, true}) {
      const char* name = wheels ? "wheels" : "command";
      const OracleRun now = run_oracle(c, Feed::kTruthNow, {wheels, guard, 0.0});
      std::printf("C true skid (vs %s%s) now: steady RMS ON %.2f mm, ON/OFF %.3f\n", name, guard ? ", guarded" : "",
                  1e3 * now.rms().on_steady, now.rms().ratio());
      for (double lead : {0.05, 0.1, 0.2}) {
        OracleRun run = now;
        for (int i = 1; i <= 3; ++i) {
          run = run_oracle(c, Feed::kTruthAhead, {wheels, guard, lead}, &run);
          std::printf("C true skid (vs %s%s) %.3f s ahead, iteration %d: steady RMS ON %.2f mm, ON/OFF %.3f\n", name,
                      guard ? ", guarded" : "", lead, i, 1e3 * run.rms().on_steady, run.rms().ratio());
        }
      }
    }
  }
}

// Diagnostic: the observer's own estimate read ahead (a perfect memory of what the observer
// learns, read `lead` ahead), fixed point over repeated runs.
TEST(SkidOracle, DiagnosticObserverReadAheadOnGroundC) {
  const ExperimentConfig c = config_c();
  for (double lead : {0.0, 0.05, 0.2}) {
    OracleRun run = run_oracle(c, Feed::kObserver);
    for (int i = 1; i <= 3; ++i) {
      run = run_oracle(c, Feed::kObserverAhead, {false, false, lead}, &run);
      std::printf("C observer's estimate read %.3f s ahead, iteration %d: steady RMS ON %.2f mm, ON/OFF %.3f\n", lead,
                  i, 1e3 * run.rms().on_steady, run.rms().ratio());
    }
  }
}

// Diagnostic: which true-skid feed is stable at all (uniform floors, A, B, C)?
TEST(SkidOracle, DiagnosticTrueSkidFeedShareAndLowPass) {
  for (const char* g : {"A", "B", "C", "uniform C"}) {
    ExperimentConfig c = config_c();
    c.experiment.ground = ground_preset(std::string(g) == "uniform C" ? "C" : g);
    if (std::string(g) == "uniform C") c.experiment.ground.mu_variation = 0.0;
    const Rms observer = run_oracle(c, Feed::kObserver).rms();
    std::printf("%s observer: steady RMS ON %.2f mm, ON/OFF %.3f\n", g, 1e3 * observer.on_steady, observer.ratio());
    for (bool wheels : {false}) {
      for (double share : {0.7, 1.0}) {
        for (double low_pass : {0.0, 0.05}) {
          const Rms r = run_oracle(c, Feed::kTruthNow, {wheels, true, 0.0, share, low_pass}).rms();
          std::printf("%s true skid vs %s, guarded, share %.1f, low-pass %.2f s: steady RMS ON %.2f mm, ON/OFF %.3f\n",
                      g, wheels ? "wheels" : "command", share, low_pass, 1e3 * r.on_steady, r.ratio());
        }
      }
    }
  }
}

// Diagnostic: where along the lap the product's steady-state error is (C, without / with learning):
// the RMS ‖e*‖ per 30° of reference phase, and the share of the squared error on 0–150°.
TEST(SkidOracle, DiagnosticProductErrorByPhaseOnGroundC) {
  for (bool learning : {false, true}) {
    ExperimentConfig c = config_c();
    c.experiment.loop.learning.enabled = learning;
    const ExperimentTrace tr = run_experiment(make_trajectory(c.trajectory), c.experiment, 1);
    double sq[12] = {0}, total = 0.0;
    int count[12] = {0}, n = 0;
    double last_switch = -1e9;
    for (Eigen::Index i = 0; i < tr.t.size(); ++i) {
      if (i > 0 && tr.compensation[i] != tr.compensation[i - 1]) last_switch = tr.t[i];
      if (tr.t[i] < 0.0 || !tr.compensation[i] || tr.t[i] - last_switch < 2.0) continue;
      double phase = std::atan2(tr.q_ref(i, 2), tr.q_ref(i, 1)) * 180.0 / M_PI;
      if (phase < 0) phase += 360.0;
      const int b = std::min(11, static_cast<int>(phase / 30.0));
      sq[b] += tr.e_norm[i] * tr.e_norm[i], ++count[b];
      total += tr.e_norm[i] * tr.e_norm[i], ++n;
    }
    std::printf("C %s learning: steady RMS ON %.2f mm; by phase [deg: mm]", learning ? "with" : "without",
                1e3 * std::sqrt(total / n));
    double patch = 0.0;
    for (int b = 0; b < 12; ++b) {
      std::printf(" %d: %.1f", 30 * b, 1e3 * std::sqrt(sq[b] / std::max(count[b], 1)));
      if (b < 5) patch += sq[b];
    }
    double rest = 0.0;
    int n_rest = 0;
    for (int b = 5; b < 12; ++b) rest += sq[b], n_rest += count[b];
    std::printf("; share of the squared error on 0-150 deg %.0f %%, RMS elsewhere %.2f mm\n", 100.0 * patch / total,
                1e3 * std::sqrt(rest / n_rest));
    // Frames where the wheels slide (true skid angle above the observer's max_skid_angle).
    const double limit = std::tan(c.experiment.loop.observer.max_skid_angle) * CircleParams{}.speed;
    double sq_slide = 0.0, sq_grip = 0.0;
    int n_slide = 0, n_grip = 0;
    last_switch = -1e9;
    for (Eigen::Index i = 0; i < tr.t.size(); ++i) {
      if (i > 0 && tr.compensation[i] != tr.compensation[i - 1]) last_switch = tr.t[i];
      if (tr.t[i] < 0.0 || !tr.compensation[i] || tr.t[i] - last_switch < 2.0) continue;
      const bool slides = tr.v_s_local_true.row(i).norm() > limit;
      (slides ? sq_slide : sq_grip) += tr.e_norm[i] * tr.e_norm[i];
      ++(slides ? n_slide : n_grip);
    }
    std::printf("C %s learning: sliding on %.1f %% of the steady ON frames, RMS there %.2f mm, elsewhere %.2f mm\n",
                learning ? "with" : "without", 100.0 * n_slide / (n_slide + n_grip), 1e3 * std::sqrt(sq_slide / std::max(n_slide, 1)),
                1e3 * std::sqrt(sq_grip / n_grip));
  }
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

// The next feed of the ideal time-indexed ILC: feed + gain · missed(t + lead), missed = −(ė + kp e)
// (the inverse of the loop's first-order error model, as TrackingLoop::learn) from the TRUE error,
// averaged over `window` s (the Q-filter).
// `sliding`: nothing is learned at frames whose Q-window holds a true skid angle above it (the
// product's rule: the memory learns only where the wheels grip), the feed there only leaks.
OracleRun next_ilc_feed(const OracleRun& run, double kp, double gain, double lead, double window, double forgetting,
                        double sliding = 10.0, double speed = 0.93, bool slide_at_fed_place = false) {
  OracleRun next = run;
  const std::size_t n = run.t.size();
  const double T = run.t[1] - run.t[0];
  const auto half = static_cast<std::ptrdiff_t>(std::lround(0.5 * window / T));
  const auto shift = static_cast<std::ptrdiff_t>(std::lround(lead / T));
  for (std::size_t k = 0; k < n; ++k) {
    const auto c = static_cast<std::ptrdiff_t>(k) + shift;
    const std::ptrdiff_t a = std::max<std::ptrdiff_t>(c - half, 0);
    const std::ptrdiff_t b = std::min<std::ptrdiff_t>(c + half, static_cast<std::ptrdiff_t>(n) - 1);
    if (!(a < b) || !run.on[k]) continue;
    bool slid = false;
    const std::ptrdiff_t sa = slide_at_fed_place ? std::max<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(k) - half, 0) : a;
    const std::ptrdiff_t sb = slide_at_fed_place ? std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(k) + half, static_cast<std::ptrdiff_t>(n) - 1) : b;
    for (std::ptrdiff_t i = sa; i <= sb; ++i) slid = slid || run.v_s_local[static_cast<std::size_t>(i)].norm() > std::tan(sliding) * speed;
    if (slid) {
      next.feed[k] = (1.0 - forgetting) * run.feed[k];
      continue;
    }
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (std::ptrdiff_t i = a; i <= b; ++i) mean += run.e[static_cast<std::size_t>(i)];
    mean /= static_cast<double>(b - a + 1);
    const Eigen::Vector2d rate = (run.e[static_cast<std::size_t>(b)] - run.e[static_cast<std::size_t>(a)]) /
                                 (static_cast<double>(b - a) * T);
    next.feed[k] = (1.0 - forgetting) * run.feed[k] + gain * (-(rate + kp * mean));
  }
  return next;
}

// The next feed of an ideal skid memory learning by time: (1 − forgetting) feed + gain · the true
// skid the last run missed (truth − what was fed) at t + lead, world frame.
OracleRun next_missed_skid_feed(const OracleRun& run, double gain, double lead, double forgetting) {
  OracleRun next = run;
  const std::size_t n = run.t.size();
  const double T = run.t[1] - run.t[0];
  const auto shift = static_cast<std::size_t>(std::lround(lead / T));
  for (std::size_t k = 0; k < n; ++k) {
    if (!run.on[k]) continue;
    const std::size_t j = std::min(k + shift, n - 1);
    const Eigen::Vector2d missed_local = run.v_s_local[j] - run.fed_local[j];
    const double th = run.q[k][0];
    const Eigen::Vector2d missed(std::cos(th) * missed_local[0] - std::sin(th) * missed_local[1],
                                 std::sin(th) * missed_local[0] + std::cos(th) * missed_local[1]);
    next.feed[k] = (1.0 - forgetting) * run.feed[k] + gain * missed;
  }
  return next;
}

// Diagnostic: the observer plus an ideal skid memory that learns the TRUE missed skid by time
// (exact, no spatial blur, the same instants every run), with the memory's sliding guard.
TEST(SkidOracle, DiagnosticObserverPlusTrueMissedSkidOnGroundC) {
  const ExperimentConfig c = config_c();
  for (bool wheels : {false}) {
    for (double gain : {0.3}) {
      for (double lead : {0.0, 0.1}) {
        OracleRun run = run_oracle(c, Feed::kObserver, {wheels});
        for (int i = 1; i <= 4; ++i) {
          run = next_missed_skid_feed(run, gain, lead, 0.2);
          run = run_oracle(c, Feed::kObserverPlusFeed, {wheels, true}, &run);
          std::printf("C observer + true missed skid (vs %s) gain %.1f lead %.2f s, run %d: steady RMS ON %.2f mm, "
                      "ON/OFF %.3f\n", wheels ? "wheels" : "command", gain, lead, i, 1e3 * run.rms().on_steady,
                      run.rms().ratio());
        }
      }
    }
  }
}

// Diagnostic: the observer plus an ideal time-indexed ILC on C (exact error, no noise in what it
// learns, the same instants every run): how far can learning from the error go?
TEST(SkidOracle, DiagnosticIdealTimeIndexedLearningOnGroundC) {
  const ExperimentConfig c = config_c();
  const double kp = c.experiment.loop.vfo.kp;
  for (double sliding : {10.0, 0.3}) {
    for (double gain : {0.3, 0.7}) {
      for (double lead : {0.1}) {
        for (double window : {0.5}) {
          OracleRun run = run_oracle(c, Feed::kObserver);
          for (int i = 1; i <= 6; ++i) {
            run = next_ilc_feed(run, kp, gain, lead, window, 0.2, sliding);
            run = run_oracle(c, Feed::kObserverPlusFeed, {false, true}, &run);
            std::printf("C observer + ideal ILC%s gain %.1f lead %.2f s Q %.1f s, run %d: steady RMS ON %.2f mm, "
                        "ON/OFF %.3f\n", sliding < 1.0 ? " (not where sliding)" : "", gain, lead, window, i,
                        1e3 * run.rms().on_steady, run.rms().ratio());
          }
        }
      }
    }
  }
}

// Diagnostic: the ideal ILC that feeds what the slide missed at the places BEFORE it (learning
// from t + lead, fed only where the wheels grip): pre-positioning ahead of the patch.
TEST(SkidOracle, DiagnosticIdealLearningFedAheadOfTheSlideOnGroundC) {
  const ExperimentConfig c = config_c();
  const double kp = c.experiment.loop.vfo.kp;
  for (double gain : {0.3, 0.7}) {
    for (double lead : {0.1, 0.2}) {
      OracleRun run = run_oracle(c, Feed::kObserver);
      for (int i = 1; i <= 6; ++i) {
        run = next_ilc_feed(run, kp, gain, lead, 0.5, 0.2, 0.3, 0.93, true);
        run = run_oracle(c, Feed::kObserverPlusFeed, {false, true}, &run);
        std::printf("C observer + ideal ILC fed ahead of the slide gain %.1f lead %.2f s, run %d: steady RMS ON %.2f mm, "
                    "ON/OFF %.3f\n", gain, lead, i, 1e3 * run.rms().on_steady, run.rms().ratio());
      }
    }
  }
}

// Diagnostic: the oracle of LearningThroughTheSlideBeatsSkippingItOnGroundC (ideal time-indexed
// learning through the slide, fresh vision seeds) on every paper ground and on uniform C: the mean
// of runs 5-8 against the observer alone.
TEST(SkidOracle, DiagnosticIdealLearningOnEveryGround) {
  for (const char* g : {"A", "B", "C", "uniform C"}) {
    ExperimentConfig c = config_c();
    c.experiment.ground = ground_preset(std::string(g) == "uniform C" ? "C" : g);
    if (std::string(g) == "uniform C") c.experiment.ground.mu_variation = 0.0;
    OracleRun run = run_oracle(c, Feed::kObserver);
    const Rms observer = run.rms();
    double mean = 0.0, ratio = 0.0;
    for (int i = 1; i <= 8; ++i) {
      run = next_ilc_feed(run, c.experiment.loop.vfo.kp, 1.0, 0.05, 0.5, 0.2);
      run = run_oracle(c, Feed::kObserverPlusFeed, {false, true}, &run, 1 + static_cast<std::uint64_t>(i));
      if (i > 4) mean += run.rms().on_steady / 4.0, ratio += run.rms().ratio() / 4.0;
    }
    std::printf("%s: observer %.2f mm, ON/OFF %.3f; + ideal learning through the slide (runs 5-8) %.2f mm, ON/OFF %.3f\n",
                g, 1e3 * observer.on_steady, observer.ratio(), 1e3 * mean, ratio);
  }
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

// Diagnostic: the product's memory made to learn through the slide as the oracle above
// (sliding_angle 1.5 rad: no frame left out; lead 0.05 s; learning_gain 1.0), across floors,
// against the defaults (vision seed 1): steady-state RMS ON [mm] / ON/OFF without learning, with
// the defaults, with these settings.
TEST(SkidOracle, DiagnosticMemoryLearningThroughTheSlideAcrossFloors) {
  struct Case {
    const char* name;
    const char* ground;
    double variation;  // mu_variation (< 0: the preset's)
    double patch;      // patch_size [m] (< 0: the preset's)
  };
  const Case cases[] = {{"A", "A", -1, -1},         {"B", "B", -1, -1},           {"C", "C", -1, -1},
                        {"uniform B", "B", 0.0, -1}, {"uniform C", "C", 0.0, -1},  {"C patch 0.06", "C", -1, 0.06},
                        {"C patch 0.25", "C", -1, 0.25}, {"B patch 0.06", "B", -1, 0.06}};
  for (const Case& k : cases) {
    std::printf("%-13s", k.name);
    for (int variant = 0; variant < 3; ++variant) {
      ExperimentConfig c = default_experiment_config();
      c.experiment.ground = ground_preset(k.ground);
      if (k.variation >= 0) c.experiment.ground.mu_variation = k.variation;
      if (k.patch > 0) c.experiment.ground.patch_size = k.patch;
      LearningParams& l = c.experiment.loop.learning;
      l.enabled = variant > 0;
      if (variant == 2) l.sliding_angle = 1.5, l.lead = 0.05, l.learning_gain = 1.0;
      const ExperimentTrace tr = run_experiment(make_trajectory(c.trajectory), c.experiment, 1);
      const std::vector<double> t(tr.t.data(), tr.t.data() + tr.t.size());
      const std::vector<double> e(tr.e_norm.data(), tr.e_norm.data() + tr.t.size());
      const std::vector<char> on(tr.compensation.data(), tr.compensation.data() + tr.t.size());
      const Rms r = rms_of(t, e, on);
      std::printf("  %5.2f / %.3f", 1e3 * r.on_steady, r.ratio());
    }
    std::printf("   (off, defaults, through the slide)\n");
  }
}

}  // namespace
}  // namespace vfo
