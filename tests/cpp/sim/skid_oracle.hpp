#pragma once
// The skid-feed oracles of tests/cpp/sim/test_skid_oracle.cpp and bench/oracle/skid_oracle_study.cpp:
// OracleLoop (the production loop's filter, prediction, law, wheel mapping and command history,
// fed any skid), run_oracle() (the Table 1 experiment of ClosedLoopSim with it) and the ideal
// time-indexed learning rules. Test and study code only: nothing here is in the product.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "vfo/config/experiment_config.hpp"
#include "vfo/loop/command_history.hpp"
#include "vfo/sim/closed_loop.hpp"
#include "vfo/sim/experiment.hpp"

namespace vfo::oracle {


inline ExperimentConfig config_c() {
  ExperimentConfig c = default_experiment_config();
  c.experiment.ground = ground_preset("C");
  return c;
}

struct Rms {
  double on_steady = 0.0, on = 0.0, off = 0.0;  // [m], as rms_of() of test_skid_learning.cpp
  double ratio() const { return on / off; }
};

// Steady-state RMS ‖e*‖ ON (settle s after each switch left out), ON and OFF over t ≥ 0.
inline Rms rms_of(const std::vector<double>& t, const std::vector<double>& e, const std::vector<char>& on,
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
inline OracleRun run_oracle(const ExperimentConfig& c, Feed feed, TruthFeed how = {}, const OracleRun* previous = nullptr,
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

// The next feed of the ideal time-indexed ILC: feed + gain · missed(t + lead), missed = −(ė + kp e)
// (the inverse of the loop's first-order error model, as TrackingLoop::learn) from the TRUE error,
// averaged over `window` s (the Q-filter).
// `sliding`: nothing is learned at frames whose Q-window holds a true skid angle above it (the
// product's rule: the memory learns only where the wheels grip), the feed there only leaks.
inline OracleRun next_ilc_feed(const OracleRun& run, double kp, double gain, double lead, double window, double forgetting,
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
inline OracleRun next_missed_skid_feed(const OracleRun& run, double gain, double lead, double forgetting) {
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

}  // namespace vfo::oracle
