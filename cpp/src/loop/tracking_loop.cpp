#include "vfo/loop/tracking_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vfo {
namespace {

// What the controller is fed while the compensator is OFF: the nominal law.
const SkidSlip kNoSlip{};

// "'a', 'b' or 'c'" of a kind list, for the messages.
template <std::size_t N>
std::string one_of(const std::array<const char*, N>& kinds) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    out += std::string(i == 0 ? "" : i + 1 == N ? " or " : ", ") + "'" + kinds[i] + "'";
  }
  return out;
}

template <std::size_t N>
bool is_one_of(const std::string& kind, const std::array<const char*, N>& kinds) {
  return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
}

// The law of `controller_kind`, built from the member of the same name.
Tracker::Law make_law(const TrackingLoopParams& p) {
  const std::string& kind = p.controller_kind;
  if (kind == "vfo") return VfoController(p.vfo);
  if (kind == "ramsete") return RamseteController(p.ramsete);
  if (kind == "ltv") return LtvUnicycleController(p.ltv);
  if (kind == "kanayama") return KanayamaController(p.kanayama);
  if (kind == "dfl") return DflController(p.dfl);
  throw std::invalid_argument("TrackingLoopParams.controller_kind must be " + one_of(kTrackerKinds) + ", got '" +
                              kind + "'");
}

// The centre of the reference's bounding box over its first 200 s: where the skid memory's grid
// is centred (a map file brings its own grid).
Eigen::Vector2d reference_centre(const Trajectory& trajectory) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (int k = 0; k <= 2000; ++k) {
    const ReferenceSample r = trajectory.sample(0.1 * k);
    if (!(std::isfinite(r.x) && std::isfinite(r.y))) continue;
    lo = lo.cwiseMin(Eigen::Vector2d(r.x, r.y));
    hi = hi.cwiseMax(Eigen::Vector2d(r.x, r.y));
  }
  return lo.allFinite() && hi.allFinite() ? Eigen::Vector2d(0.5 * (lo + hi)) : Eigen::Vector2d::Zero();
}

// The memory of params.learning, or a minimal empty one while learning is off (no map read).
SkidMemory make_memory(const Trajectory* trajectory, const LearningParams& learning) {
  if (!learning.enabled || trajectory == nullptr) {
    validate(learning);
    LearningParams off = learning;
    off.extent = off.cell_size;
    off.heading_bins = 1;
    off.map_file.clear();
    return SkidMemory(off, 0.0, 0.0);
  }
  const Eigen::Vector2d c = reference_centre(*trajectory);
  return SkidMemory(learning, c[0], c[1]);
}

}  // namespace

TrackingLoop::TrackingLoop(std::shared_ptr<const Trajectory> trajectory,
                           const TrackingLoopParams& params)
    : trajectory_(std::move(trajectory)),
      params_(params),
      filter_(params.filter),
      estimator_(params.paper),
      observer_(params.observer, params.filter),
      use_observer_(params.estimator_kind == "observer"),
      tracker_(make_law(params)),
      wheels_(params.wheels),
      memory_(make_memory(trajectory_.get(), params.learning)),
      learning_(params.learning.enabled),
      tan_sliding_(std::tan(params.learning.sliding_angle)),
      tan_max_skid_(std::tan(params.observer.max_skid_angle)),
      compensation_(params.compensation) {
  if (!trajectory_) throw std::invalid_argument("TrackingLoop: trajectory must not be null");
  if (!(std::isfinite(params.vision_latency) && params.vision_latency >= 0.0 && params.vision_latency <= 1.0)) {
    throw std::invalid_argument("TrackingLoopParams.vision_latency must be in [0, 1] s, got " +
                                std::to_string(params.vision_latency));
  }
  if (!is_one_of(params.estimator_kind, kEstimatorKinds)) {
    throw std::invalid_argument("TrackingLoopParams.estimator_kind must be " + one_of(kEstimatorKinds) + ", got '" +
                                params.estimator_kind + "'");
  }
}

void TrackingLoop::set_reference_start(double t0) noexcept {
  t0_ = t0;
  t0_fixed_ = true;
  t0_set_ = true;
}

void TrackingLoop::reset() noexcept {
  filter_.reset();
  estimator_.reset();
  observer_.reset();
  tracker_.reset();
  history_.clear();
  frames_end_ = 0;
  start_window();  // compensating_since_ too
  odometer_ = 0.0;
  memory_.commit_all();
  t0_set_ = t0_fixed_;
  status_ = TrackingStatus{};
}

const TrackingStatus& TrackingLoop::step(double t, double theta, double x, double y) noexcept {
  ++status_.counters.received;
  const FrameStatus frame = filter_.update(t, theta, x, y);
  status_.frame = frame;
  switch (frame) {
    case FrameStatus::kRejectedTimestamp:
      ++status_.counters.rejected_timestamp;
      return status_;  // previous command held
    case FrameStatus::kPredictedOnly:
      ++status_.counters.predicted_only;
      if (!filter_.initialised()) return status_;  // nothing known yet: zero command stands
      run_control(t, filter_.pose(), nullptr);
      return status_;
    case FrameStatus::kInitialised:
    case FrameStatus::kAccepted:
      ++status_.counters.accepted;
      break;
  }
  const Eigen::Vector3d measured(filter_.last_theta_measurement(), x, y);
  run_control(t, params_.use_filtered_pose ? filter_.pose() : measured, &measured);
  return status_;
}

const TrackingStatus& TrackingLoop::step_missing(double t) noexcept {
  return step(t, std::nan(""), std::nan(""), std::nan(""));
}

namespace {

Eigen::Vector2d rotated(double angle, const Eigen::Vector2d& v) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
}

}  // namespace

Eigen::Vector3d predict_pose(const CommandHistory& history, double t, const Eigen::Vector3d& pose, double horizon,
                             const SkidSlipEstimate& estimate, bool on, SkidSlip& slip) noexcept {
  // slip holds the estimate fed to the law (zero while compensation is OFF).
  const Eigen::Vector2d fixed = on ? estimate.v_s_world_fixed : Eigen::Vector2d::Zero();
  const Eigen::Vector2d turning = on ? Eigen::Vector2d(estimate.slip.v_s - fixed) : Eigen::Vector2d::Zero();
  const double omega_s = on ? estimate.slip.omega_s : 0.0;
  Eigen::Vector3d q = pose;
  history.for_each_piece(t, t + horizon, [&](double from, double to, const Eigen::Vector2d& u) {
    const double h = to - from;
    const double dtheta = h * (u[0] + omega_s);
    const double mid = q[0] + 0.5 * dtheta;
    const double half = 0.5 * dtheta;
    const double chord = std::abs(half) < 1e-6 ? 1.0 : std::sin(half) / half;
    const Eigen::Vector2d v_s = rotated(mid - pose[0], turning) + fixed;
    q[0] += dtheta;
    q[1] += h * (u[1] * chord * std::cos(mid) + v_s[0]);
    q[2] += h * (u[1] * chord * std::sin(mid) + v_s[1]);
  });
  if (on) {
    const double turn = q[0] - pose[0];
    slip.v_s = rotated(turn, turning) + fixed;
    slip.dv_s = rotated(turn, estimate.slip.dv_s);
    slip.dv_s_du2 = rotated(turn, estimate.slip.dv_s_du2);
  }
  return q;
}

namespace {

// cos and sin of an angle, by their Taylor series below 0.1 rad (error < 1e-12: the arcs of one
// frame interval), by libm above.
void small_angle_cos_sin(double x, double& c, double& s) noexcept {
  if (std::abs(x) < 0.1) {
    const double x2 = x * x;
    s = x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0)));
    c = 1.0 - x2 / 2.0 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0));
  } else {
    s = std::sin(x);
    c = std::cos(x);
  }
}

}  // namespace

void TrackingLoop::learn(const Eigen::Vector3d& measured) noexcept {
  const LearningParams& p = params_.learning;
  // The memory learns only while its correction is fed (ILC: the error it sees is the one its
  // own correction left); a window never spans a switch of the compensator.
  if (!compensation_) {
    start_window();
    return;
  }
  if (!std::isfinite(compensating_since_)) compensating_since_ = status_.t;
  const Eigen::Vector2d position_error(status_.reference.x - measured[1], status_.reference.y - measured[2]);
  // A wheel at its speed limit (the last command rescaled) cannot follow a larger correction.
  const double wheels_free = status_.command.scale < 1.0 ? 0.0 : 1.0;
  const double distance = std::abs(history_.at(status_.t)[1]) * filter_.last_interval();
  const std::int64_t newest = frames_end_;
  LearnedFrame& frame = learned_frame(newest);
  // Running sums from the window's start: a sum over frames (i, j] is sums(j) − sums(i). Over a
  // run of 10 km they keep a relative error below 1e-11 of a 0.5 m window's.
  const bool first_of_window = newest == window_begin_;
  const double path = (first_of_window ? 0.0 : learned_frame(newest - 1).path) + distance;
  const Eigen::Vector2d error_sum =
      (first_of_window ? Eigen::Vector2d::Zero() : learned_frame(newest - 1).error_sum) + distance * position_error;
  frame = LearnedFrame{status_.t, measured, position_error, distance, wheels_free, path, error_sum,
                       std::cos(measured[0]), std::sin(measured[0])};
  ++frames_end_;
  odometer_ += distance;
  const std::int64_t begin = std::max(window_begin_, frames_end_ - static_cast<std::int64_t>(kLearnedFrames));
  const auto at = [&](std::int64_t i) -> LearnedFrame& { return learned_frame(i); };
  // Where the wheels slide: the skid the robot really had over the smoothing window ending at
  // this frame (measured displacement minus the commanded one), attributed to the window's centre.
  // (Frame times increase: the window's first frame only moves forward.)
  learn_a_ = std::max(learn_a_, begin);
  while (learn_a_ < newest && at(learn_a_).t < status_.t - p.smoothing_window) ++learn_a_;
  const std::int64_t first = learn_a_;
  const LearnedFrame& a = at(first);
  const std::int64_t centre = (first + newest) / 2;
  const double span = status_.t - a.t;
  if (span >= 0.5 * p.smoothing_window && a.t >= history_.oldest_start()) {
    // The commanded arcs from a's pose; the heading is carried as (cos, sin), turned by each arc.
    Eigen::Vector2d q = a.pose.tail<2>();
    double cos_q = a.cos_theta, sin_q = a.sin_theta;
    double speed = 0.0;
    history_.for_each_piece(a.t, status_.t, [&](double from, double to, const Eigen::Vector2d& u) {
      const double h = to - from;
      const double half = 0.5 * h * u[0];
      double cos_half, sin_half;
      small_angle_cos_sin(half, cos_half, sin_half);
      const double chord = std::abs(half) < 1e-6 ? 1.0 : sin_half / half;
      const double cos_mid = cos_q * cos_half - sin_q * sin_half, sin_mid = sin_q * cos_half + cos_q * sin_half;
      q[0] += h * u[1] * chord * cos_mid;
      q[1] += h * u[1] * chord * sin_mid;
      cos_q = cos_mid * cos_half - sin_mid * sin_half;
      sin_q = sin_mid * cos_half + cos_mid * sin_half;
      speed += h * std::abs(u[1]);
    });
    const double dx = measured[1] - q[0], dy = measured[2] - q[1];
    const double skid = std::sqrt(dx * dx + dy * dy) / span;  // [m/s]
    speed /= span;
    const double ratio = speed > 0.0 ? skid / (tan_sliding_ * speed) : 2.0;  // 1 at the sliding angle
    at(centre).grip *= std::clamp(3.0 - 2.0 * ratio, 0.0, 1.0);  // 1 → 0 from 1 to 1.5 times the angle
  } else {
    at(centre).grip = 0.0;  // not measured: learn nothing there
  }
  // The latest frame up to the centre (whose sliding is known) where the wheels slid.
  for (std::int64_t i = std::max(grip_scanned_, begin); i <= centre; ++i) {
    if (at(i).grip < 1.0) last_slide_ = i;
  }
  grip_scanned_ = centre;
  // The Q-filter: the error averaged over q_length of path about the frame learned, which lies
  // at least half that length and the smoothing window's centre behind the newest frame: c is the
  // latest frame up to the centre with at least half_q of path after it, b the latest frame with
  // at least half_q of path between it and c (both only move forward).
  const double half_q = 0.5 * p.q_length;
  const double path_now = at(newest).path;
  learn_c_ = std::max(learn_c_, begin);
  while (learn_c_ + 1 <= centre && path_now - at(learn_c_ + 1).path >= half_q) ++learn_c_;
  const std::int64_t c = learn_c_;
  if (c > centre || path_now - at(c).path < half_q) return;
  learn_b_ = std::max(learn_b_, begin);
  while (learn_b_ + 1 <= c && at(c).path - at(learn_b_ + 1).path >= half_q) ++learn_b_;
  const std::int64_t b = learn_b_;
  if (at(c).path - at(b).path < half_q) return;
  // ILC's identical initial condition: a pass teaches what repeats only once the loop's own
  // transient after the compensator was switched on (or the loop started) has died out.
  if (at(b).t < compensating_since_ + p.settle) return;
  // Learning at c needs grip there (its weight) and no slide at all from c up to the centre: the
  // slide's error ahead of c within the window would be charged to c.
  const bool slid_ahead = last_slide_ > c;
  const Eigen::Vector2d sum = at(newest).error_sum - at(b).error_sum;
  const double length = path_now - at(b).path;
  const LearnedFrame& learned = at(c);
  const double dt = status_.t - at(b).t;
  if (!(length > 0.0) || !(dt > 0.0)) return;
  // The skid the compensation missed over the window: with e = reference − pose and the loop's
  // error dynamics ė = −K e + (fed skid − true skid), it is −(ė + K e) (the inverse of the loop's
  // first-order model: ILC's learning operator L), in the robot frame at the frame learned.
  const Eigen::Vector2d missed_world =
      -((at(newest).error - at(b).error) / dt + params_.vfo.kp * (sum / length));
  const Eigen::Vector2d missed(learned.cos_theta * missed_world[0] + learned.sin_theta * missed_world[1],
                               -learned.sin_theta * missed_world[0] + learned.cos_theta * missed_world[1]);
  SkidMemory::Place place;
  if (!memory_.locate(learned.pose, place)) return;
  const SkidMemorySample m = memory_.settle(place, odometer_);
  const Eigen::Vector2d previous = m.confidence > 0.0 ? m.value : Eigen::Vector2d::Zero();
  // A place whose miss runs against what it learned (the correction fed there makes the error
  // worse) loses the weight of its earlier passes: its share fades, the next pass relearns it.
  const double stored = previous.squaredNorm();
  double factor = 1.0;
  if (p.distrust > 0.0 && stored > 1e-8) {
    const double opposition = -missed.dot(previous) / stored;  // 1: the miss undoes all it stored
    if (opposition > 0.0) {
      factor = std::exp(-p.distrust * std::min(opposition, 2.0) * learned.distance / memory_.cell_size());
    }
  }
  // Where the wheels slide, or a slide lies ahead within the window, a frame learns with
  // slide_weight at most (0 by default: nothing).
  const double weight = std::max(slid_ahead ? 0.0 : learned.grip, p.slide_weight);
  // u_{k+1} = Q (u_k + L e_k): the memory's value here, leaked, plus the gain times the miss.
  // u_k is the memory's own value at this place times its confidence (the law reads it `lead`
  // further on: the phase lead of the input, not of the update; a faded place relearns from what
  // it fed, not from the value it no longer trusts). Not the value the law's query got at this
  // frame: that was read at the predicted pose, a horizon further along, and learning from it
  // would move the learned pattern back along the path by that much every pass.
  const Eigen::Vector2d target = (1.0 - p.forgetting) * m.confidence * previous + p.learning_gain * missed;
  memory_.discount_update(place, factor, target, learned.distance, odometer_, weight);
}

void TrackingLoop::apply_memory(const Eigen::Vector3d* measured, const Eigen::Vector3d& pose_used,
                                const ReferenceSample& now, SkidSlip& slip) noexcept {
  const LearningParams& p = params_.learning;
  if (measured != nullptr) learn(*measured);
  // The correction at the pose where the law's command will act, `lead` further along the
  // reference (its second-order expansion at `now`), and its rate along the reference's motion
  // there (fed as v̇_s with the estimator's own).
  const double lead = p.lead;
  const Eigen::Vector3d at =
      lead > 0.0 ? Eigen::Vector3d(pose_used + Eigen::Vector3d(lead * now.u1, lead * (now.dx + 0.5 * lead * now.ddx),
                                                               lead * (now.dy + 0.5 * lead * now.ddy)))
                 : pose_used;
  const Eigen::Vector3d motion(now.u1, now.dx + lead * now.ddx, now.dy + lead * now.ddy);
  SkidMemory::Place place;
  const SkidMemorySample m = memory_.locate(at, place) ? memory_.query(place, odometer_, compensation_ ? &motion : nullptr) : SkidMemorySample{};
  status_.memory_confidence = m.confidence;
  if (!(m.confidence > 0.0)) {
    status_.memory_correction.setZero();
    return;
  }
  const auto clamped = [&](const Eigen::Vector2d& v) {
    return Eigen::Vector2d(std::clamp(v[0], -p.max_correction, p.max_correction),
                           std::clamp(v[1], -p.max_correction, p.max_correction));
  };
  const Eigen::Vector2d value = clamped(m.value);
  status_.memory_correction = m.confidence * value;
  if (!compensation_) return;
  // cos and sin of the law's heading: the newest frame's (learn() wrote it, compensating) turned by
  // the prediction's small step to the law's instant, or libm's without a frame.
  double cos_t, sin_t;
  const double step = measured != nullptr ? pose_used[0] - (*measured)[0] : 0.0;
  if (measured != nullptr && std::abs(step) < 0.1) {
    const LearnedFrame& f = learned_frame(frames_end_ - 1);
    double c, s;
    small_angle_cos_sin(step, c, s);
    cos_t = f.cos_theta * c - f.sin_theta * s;
    sin_t = f.sin_theta * c + f.cos_theta * s;
  } else {
    cos_t = std::cos(pose_used[0]);
    sin_t = std::sin(pose_used[0]);
  }
  const auto to_world = [&](const Eigen::Vector2d& v) {
    return Eigen::Vector2d(cos_t * v[0] - sin_t * v[1], sin_t * v[0] + cos_t * v[1]);
  };
  // The estimator's sliding guard on the sum: past max_skid_angle the contacts slide and a
  // compensation would only demand grip the ground does not have, so the correction fades out
  // between one and two times that angle.
  const double limit = tan_max_skid_ * std::abs(now.u2);
  const Eigen::Vector2d corrected = slip.v_s + to_world(status_.memory_correction);
  const double norm = corrected.norm();
  const double guard = norm <= limit ? 1.0 : limit > 0.0 ? std::max(0.0, 2.0 - norm / limit) : 0.0;
  status_.memory_correction *= guard;
  const Eigen::Vector2d world = to_world(status_.memory_correction);
  slip.v_s += world;
  // d/dt R(θ) c·M = θ' J R(θ) c·M + R(θ) d(c·M)/dt along the path (a clamped axis does not change).
  const Eigen::Vector2d value_rate(std::abs(m.value[0]) < p.max_correction ? m.value_rate[0] : 0.0,
                                   std::abs(m.value[1]) < p.max_correction ? m.value_rate[1] : 0.0);
  const double heading_rate = now.u1 + slip.omega_s;
  const Eigen::Vector2d rate_local = guard * (m.confidence_rate * value + m.confidence * value_rate);
  slip.dv_s += heading_rate * Eigen::Vector2d(-world[1], world[0]) + to_world(rate_local);
}

void TrackingLoop::run_control(double t, const Eigen::Vector3d& pose,
                               const Eigen::Vector3d* measured) noexcept {
  if (!t0_set_) {
    t0_ = t;
    t0_set_ = true;
  }
  status_.t = t;
  status_.tau = t - t0_;
  status_.compensation = compensation_;
  status_.reference = trajectory_->sample(status_.tau);
  status_.pose_estimate = filter_.pose();
  status_.velocity_estimate = filter_.velocity();
  status_.acceleration_estimate = filter_.acceleration();
  status_.skid_slip =
      use_observer_ ? observer_.update(t, measured != nullptr,
                                       measured != nullptr ? *measured : Eigen::Vector3d::Zero(),
                                       status_.reference)
                    : estimator_.estimate(filter_);
  SkidSlip slip = compensation_ ? status_.skid_slip.slip : kNoSlip;
  // The law acts now (exposure + latency) and its command holds over the coming interval.
  const double horizon =
      params_.vision_latency + (params_.predict_half_step ? 0.5 * filter_.last_interval() : 0.0);
  if (horizon > 0.0) {
    status_.pose_used = predict_pose(history_, t, pose, horizon, status_.skid_slip, compensation_, slip);
    const ReferenceSample ahead = trajectory_->sample(status_.tau + horizon);
    if (learning_) apply_memory(measured, status_.pose_used, ahead, slip);
    status_.control = tracker_.compute(ahead, status_.pose_used, slip);
  } else {
    status_.pose_used = pose;
    if (learning_) apply_memory(measured, pose, status_.reference, slip);
    status_.control = tracker_.compute(status_.reference, pose, slip);
  }
  status_.command = wheels_.to_wheels(status_.control.u1, status_.control.u2);
  tracker_.limit(status_.command.scale, wheels_.params().wheel_radius * wheels_.params().omega_max);
  // The robot applies the command from now on; the estimators take the input (the rescaled one)
  // applied over the exposure interval that starts at this frame.
  history_.push(t + params_.vision_latency, status_.command.u_applied);
  const Eigen::Vector2d u = history_.at(t);
  // Only the estimator in use (its kind is fixed at construction; the other one is never read).
  if (use_observer_) {
    observer_.record_control(t, u[0], u[1]);
  } else {
    estimator_.record_control(t, u[0], u[1]);
  }
}

}  // namespace vfo
