#include "vfo/lcm/station_core.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "decode.hpp"
#include "vfo/math/angles.hpp"
#include "vfo/util/validate.hpp"

namespace vfo {

namespace {

using vfo_lcm::mtv3_wheel_cmd_t;
using vfo_lcm::station_command_t;
using vfo_lcm::vfo_status_t;

template <int N>
void copy(double (&dst)[N], const double* src) noexcept {
  for (int i = 0; i < N; ++i) dst[i] = src[i];
}

constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();

// Saturating int64 arithmetic: utimes come from the network and may be anything.
std::int64_t sat_sub(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t r;
  return __builtin_sub_overflow(a, b, &r) ? (b < 0 ? kMax : kMin) : r;
}

std::int64_t sat_add(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t r;
  return __builtin_add_overflow(a, b, &r) ? (b < 0 ? kMin : kMax) : r;
}

/// `seconds` in whole microseconds, saturated (NaN → 0).
std::int64_t to_us(double seconds) noexcept {
  const double us = std::round(seconds * 1e6);
  if (!(us == us)) return 0;
  if (us >= 9.2e18) return kMax;
  if (us <= -9.2e18) return kMin;
  return static_cast<std::int64_t>(us);
}

}  // namespace

std::int64_t fnv1a64(const char* data, std::size_t size) noexcept {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return static_cast<std::int64_t>(h);
}

StationCore::StationCore(std::shared_ptr<const Trajectory> trajectory,
                         const TrackingLoopParams& loop_params, const StationParams& params)
    : loop_(std::move(trajectory), loop_params),
      params_(params),
      timeout_us_(0),
      max_step_us_(0),
      running_(params.autostart),
      last_valid_now_(std::numeric_limits<double>::quiet_NaN()) {
  require_positive("StationParams.watchdog_timeout [s]", params.watchdog_timeout);
  require_in_range("StationParams.watchdog_timeout [s]", params.watchdog_timeout, 0.0, 3600.0);
  validate(params.guard);
  timeout_us_ = to_us(params.watchdog_timeout);
  max_step_us_ = to_us(params.guard.max_utime_step);
  status_.frame_sequence = -1;
  status_.command_sequence = -1;
  status_.state = current_state();
  status_.compensation = loop_.compensation() ? 1 : 0;
  status_.frame_status = static_cast<std::int8_t>(FrameStatus::kRejectedTimestamp);
  status_.wheel_scale = 1.0;
  status_.watchdog_timeout = params.watchdog_timeout;
  status_.autostart = params.autostart ? 1 : 0;
  status_.config_hash = params.config_hash;
  command_.frame_sequence = -1;
  command_.source = mtv3_wheel_cmd_t::SOURCE_IDLE;
}

bool StationCore::handle_vision(const void* data, int size, double now) noexcept {
  vfo_lcm::vision_pose_t frame{};
  if (!detail::decode_exactly(data, size, frame)) {
    ++status_.frames_received;
    ++status_.decode_errors;
    return false;
  }
  return handle_frame(frame, now);
}

bool StationCore::handle_frame(const vfo_lcm::vision_pose_t& frame, double now) noexcept {
  ++status_.frames_received;
  const bool valid = frame.valid != 0;
  const bool finite =
      std::isfinite(frame.theta) && std::isfinite(frame.x) && std::isfinite(frame.y);
  if ((valid && !finite) || frame.sequence < 0) {
    ++status_.frames_rejected;
    return false;
  }
  // 1. The frame clock.
  if (have_frame_) {
    const std::int64_t step = sat_sub(frame.utime, last_utime_);
    if (!plausible_step(step)) {
      ++status_.frames_rejected;
      ++status_.utime_rejected;
      if (extend(time_run_, frame) < params_.guard.resync_frames) return false;
      reanchor(frame, step);
    }
  }
  time_run_.length = 0;
  if (!have_frame_) {
    utime_base_ = frame.utime;
    have_frame_ = true;
  } else if (frame.sequence > last_sequence_ + 1) {
    status_.sequence_gaps = sat_add(status_.sequence_gaps, sat_sub(frame.sequence, last_sequence_) - 1);
  }
  last_utime_ = frame.utime;
  last_sequence_ = frame.sequence;
  last_frame_now_ = now;
  status_.utime = frame.utime;
  status_.frame_sequence = frame.sequence;
  // 2. The frame's age at receipt.
  if (is_backlog(frame.utime, now)) {
    ++status_.stale_frames;
    enter_fault();
    zero_command(mtv3_wheel_cmd_t::SOURCE_WATCHDOG, frame.sequence, frame.utime);
    status_.state = static_cast<std::int8_t>(StationState::kFault);
    publish_command();
    return true;
  }
  update_clock_mapping(frame.utime, now);
  // 3. The pose.
  bool gated = false;
  bool reinit = false;
  if (valid) {
    if (!in_workspace(frame)) {
      gated = true;
    } else if (have_pose_ && !within_gate(pose_theta_, pose_x_, pose_y_, pose_utime_, frame)) {
      reinit = extend(pose_run_, frame) >= params_.guard.resync_frames;
      gated = !reinit;
      if (reinit) ++status_.pose_reinits;
    }
    if (gated) ++status_.pose_rejected;
    if (!gated) pose_run_.length = 0;
  }


  // Divided (not multiplied by 1e-6): a period of whole microseconds that is a binary fraction
  // (1/64 s = 15625 us) then gives t = k T bit for bit, as in the simulation (ClosedLoopSim).
  const double t = static_cast<double>(sat_sub(frame.utime, utime_base_)) / 1e6;
  const bool stale = have_valid_ && sat_sub(frame.utime, last_valid_utime_) > timeout_us_;
  const bool use = valid && !gated;
  if (use) {
    have_valid_ = true;
    seen_valid_ = true;
    last_valid_utime_ = frame.utime;
    last_valid_now_ = now;
    fault_ = false;
    have_pose_ = true;
    pose_utime_ = frame.utime;
    pose_theta_ = frame.theta;
    pose_x_ = frame.x;
    pose_y_ = frame.y;
  }

  if (!running_) {
    if (use) ++status_.frames_accepted;
    if (!valid) ++status_.frames_dropped;
    zero_command(mtv3_wheel_cmd_t::SOURCE_IDLE, frame.sequence, frame.utime);
  } else if (use) {
    ++status_.frames_accepted;
    track(frame, t, stale || reinit);
  } else {
    if (!valid) ++status_.frames_dropped;
    answer_without_loop(frame, stale);
  }
  fill_status_from_loop();
  status_.t = t;
  publish_command();
  return true;
}

bool StationCore::plausible_step(std::int64_t step_us) const noexcept {
  return step_us > 0 && step_us <= max_step_us_;
}

bool StationCore::in_workspace(const vfo_lcm::vision_pose_t& f) const noexcept {
  const StationGuardParams& g = params_.guard;
  return std::abs(f.x) <= g.workspace_bound && std::abs(f.y) <= g.workspace_bound &&
         std::abs(f.theta) <= g.theta_bound;
}

bool StationCore::within_gate(double theta, double x, double y, std::int64_t utime,
                              const vfo_lcm::vision_pose_t& f) const noexcept {
  const StationGuardParams& g = params_.guard;
  const double dt = static_cast<double>(sat_sub(f.utime, utime)) / 1e6;  // [s]
  if (!(dt >= 0.0)) return false;
  return std::hypot(f.x - x, f.y - y) <= g.max_speed * dt + g.gate_margin_position &&
         std::abs(wrap_angle(f.theta - theta)) <= g.max_yaw_rate * dt + g.gate_margin_theta;
}

int StationCore::extend(FrameRun& run, const vfo_lcm::vision_pose_t& f) const noexcept {
  const bool valid = f.valid != 0;
  const bool consistent =
      run.length > 0 && plausible_step(sat_sub(f.utime, run.utime)) &&
      (!valid || !run.has_pose || within_gate(run.theta, run.x, run.y, run.pose_utime, f));
  if (!consistent) {
    run.length = 0;
    run.first_utime = f.utime;
    run.has_pose = false;
  }
  ++run.length;
  run.utime = f.utime;
  if (valid) {
    run.has_pose = true;
    run.pose_utime = f.utime;
    run.theta = f.theta;
    run.x = f.x;
    run.y = f.y;
  }
  return run.length;
}

void StationCore::reanchor(const vfo_lcm::vision_pose_t& f, std::int64_t step_us) noexcept {
  // The station's time continues from the last accepted frame by the run's extent plus one of
  // its mean steps (the unknown gap before the run): t stays increasing and bounded.
  const std::int64_t span = sat_sub(f.utime, time_run_.first_utime);  // (0, (N − 1) max_step]
  const std::int64_t t_last = sat_sub(last_utime_, utime_base_);
  const std::int64_t t_new = sat_add(t_last, sat_add(span, span / (time_run_.length - 1)));
  utime_base_ = sat_sub(f.utime, t_new);
  // A clock that went back invalidates the utime ↔ monotonic mapping; one that jumped ahead
  // keeps it (a backlog after a long stall must still look old).
  if (step_us <= 0) have_mapping_ = false;
  have_valid_ = false;
  have_pose_ = false;
  reinit_pending_ = true;
  time_run_.length = 0;
  ++status_.clock_reanchors;
}

bool StationCore::is_backlog(std::int64_t utime, double now) const noexcept {
  if (!have_mapping_) return false;
  const double offset =
      static_cast<double>(sat_sub(utime, map_utime0_)) / 1e6 - (now - map_now0_);
  const double best = best_offset_ - params_.guard.frame_clock_drift * (now - best_now_);
  const double age = std::min(last_offset_, best) - offset;  // [s] both predictions must call it old
  return age > params_.guard.max_frame_age;
}

void StationCore::update_clock_mapping(std::int64_t utime, double now) noexcept {
  if (!have_mapping_ || !std::isfinite(now)) {
    have_mapping_ = std::isfinite(now);
    map_utime0_ = utime;
    map_now0_ = now;
    last_offset_ = best_offset_ = 0.0;
    best_now_ = now;
    return;
  }
  last_offset_ = static_cast<double>(sat_sub(utime, map_utime0_)) / 1e6 - (now - map_now0_);
  const double best = best_offset_ - params_.guard.frame_clock_drift * (now - best_now_);
  best_offset_ = std::max(last_offset_, best);
  best_now_ = now;
}

void StationCore::track(const vfo_lcm::vision_pose_t& frame, double t, bool reinit) noexcept {
  if (!reference_started_) {
    // First frame after (re)start: the reference starts here.
    loop_.reset();
    loop_.set_reference_start(t);
    reference_started_ = true;
  } else if (reinit || reinit_pending_) {
    // Vision came back after the timeout, the clock was re-anchored or the robot was moved:
    // the filter's history is meaningless now.
    loop_.reset();
    ++status_.recoveries;
  }
  reinit_pending_ = false;
  const TrackingStatus& s = loop_.step(t, frame.theta, frame.x, frame.y);
  if (!std::isfinite(s.command.omega_left) || !std::isfinite(s.command.omega_right) ||
      !std::isfinite(s.control.e[1]) || !std::isfinite(s.control.e[2])) {
    // Never seen with gated input, but a NaN must not reach the wheels or the operator.
    ++status_.nonfinite_commands;
    loop_.reset();
    enter_fault();
    zero_command(mtv3_wheel_cmd_t::SOURCE_WATCHDOG, frame.sequence, frame.utime);
    return;
  }
  command_.utime = frame.utime;
  command_.frame_sequence = frame.sequence;
  command_.omega_left = s.command.omega_left;
  command_.omega_right = s.command.omega_right;
  command_.source = mtv3_wheel_cmd_t::SOURCE_TRACKING;
}

void StationCore::answer_without_loop(const vfo_lcm::vision_pose_t& frame, bool stale) noexcept {
  if (!reference_started_ || stale || !have_valid_ || fault_) {
    if (stale) enter_fault();
    zero_command(mtv3_wheel_cmd_t::SOURCE_WATCHDOG, frame.sequence, frame.utime);
    return;
  }
  // Hold: the set-points stay those of the last command (the loop's command history assumes
  // just that), answering this frame so that a lock-step robot is not left waiting.
  command_.utime = frame.utime;
  command_.frame_sequence = frame.sequence;
  command_.source = mtv3_wheel_cmd_t::SOURCE_HOLD;
}

void StationCore::set_auth_counters(const AuthCounters& c) noexcept {
  status_.authenticated = 1;
  status_.auth_accepted = c.accepted;
  status_.auth_unauthenticated = c.unauthenticated;
  status_.auth_truncated = c.truncated;
  status_.auth_wrong_key = c.wrong_key;
  status_.auth_bad_tag = c.bad_tag;
  status_.auth_replayed = c.replayed;
}

void StationCore::enter_fault() noexcept {
  if (!fault_) ++status_.watchdog_trips;
  fault_ = true;
}

bool StationCore::handle_station_command(const void* data, int size, double now) noexcept {
  vfo_lcm::station_command_t command{};
  if (!detail::decode_exactly(data, size, command)) {
    ++status_.decode_errors;
    return false;
  }
  return handle_command(command, now);
}

bool StationCore::handle_command(const vfo_lcm::station_command_t& command, double now) noexcept {
  switch (command.command) {
    case station_command_t::START:
      running_ = true;
      reference_started_ = false;
      break;
    case station_command_t::STOP:
      stop(now);
      return true;
    case station_command_t::COMPENSATION_ON:
      loop_.set_compensation(true);
      break;
    case station_command_t::COMPENSATION_OFF:
      loop_.set_compensation(false);
      break;
    default:
      ++status_.decode_errors;
      return false;
  }
  status_.compensation = loop_.compensation() ? 1 : 0;
  status_.state = current_state();
  return false;
}

bool StationCore::check_watchdog(double now) noexcept {
  if (std::isnan(last_valid_now_)) last_valid_now_ = now;  // the timeout counts from start
  if (!(now >= watchdog_deadline())) return false;
  if (seen_valid_) enter_fault();  // before the first frame the station waits: not a trip
  status_.state = current_state();
  return true;
}

std::int8_t StationCore::current_state() const noexcept {
  const StationState s = fault_      ? StationState::kFault
                         : !running_ ? StationState::kIdle
                         : seen_valid_ ? StationState::kRunning
                                       : StationState::kWaiting;
  return static_cast<std::int8_t>(s);
}

const vfo_lcm::mtv3_wheel_cmd_t& StationCore::watchdog_command(double now) noexcept {
  zero_command(mtv3_wheel_cmd_t::SOURCE_WATCHDOG, -1, clock_utime(now));
  status_.utime = command_.utime;
  publish_command();
  return command_;
}

const vfo_lcm::mtv3_wheel_cmd_t& StationCore::stop(double now) noexcept {
  running_ = false;
  reference_started_ = false;
  zero_command(mtv3_wheel_cmd_t::SOURCE_STOP, -1, clock_utime(now));
  status_.state = current_state();
  publish_command();
  return command_;
}

void StationCore::zero_command(std::int8_t source, std::int64_t frame_sequence,
                               std::int64_t utime) noexcept {
  command_.utime = utime;
  command_.frame_sequence = frame_sequence;
  command_.omega_left = 0.0;
  command_.omega_right = 0.0;
  command_.source = source;
}

void StationCore::publish_command() noexcept {
  if (!std::isfinite(command_.omega_left) || !std::isfinite(command_.omega_right)) {
    ++status_.nonfinite_commands;  // the last guard: no path may publish a NaN set-point
    command_.omega_left = 0.0;
    command_.omega_right = 0.0;
  }
  command_.sequence = next_command_sequence_++;
  status_.command_sequence = command_.sequence;
  ++status_.commands_sent;
  status_.omega_left = command_.omega_left;
  status_.omega_right = command_.omega_right;
}

void StationCore::fill_status_from_loop() noexcept {
  const TrackingStatus& s = loop_.status();
  status_.state = current_state();
  status_.compensation = loop_.compensation() ? 1 : 0;
  status_.frame_status = static_cast<std::int8_t>(s.frame);
  status_.tau = s.tau;
  const ReferenceSample& r = s.reference;
  status_.reference[0] = r.theta;
  status_.reference[1] = r.x;
  status_.reference[2] = r.y;
  status_.reference_u[0] = r.u1;
  status_.reference_u[1] = r.u2;
  copy(status_.pose_used, s.pose_used.data());
  copy(status_.pose_estimate, s.pose_estimate.data());
  copy(status_.velocity_estimate, s.velocity_estimate.data());
  copy(status_.error, s.control.e.data());
  status_.error_norm = std::hypot(s.control.e[1], s.control.e[2]);
  if (!std::isfinite(status_.error_norm)) status_.error_norm = std::numeric_limits<double>::max();
  status_.u1 = s.control.u1;
  status_.u2 = s.control.u2;
  copy(status_.u_applied, s.command.u_applied.data());
  status_.wheel_scale = s.command.scale;
  status_.theta_a = s.control.theta_a;
  status_.dtheta_a = s.control.dtheta_a;
  status_.e_a = s.control.e_a;
  copy(status_.H, s.control.H.data());
  status_.omega_s_est = s.skid_slip.slip.omega_s;
  copy(status_.v_s_est, s.skid_slip.slip.v_s.data());
  copy(status_.dv_s_est, s.skid_slip.slip.dv_s.data());
  copy(status_.v_s_local_est, s.skid_slip.v_s_local.data());
  status_.du2_filtered = s.skid_slip.du2_filtered;
}

std::int64_t StationCore::clock_utime(double now) const noexcept {
  if (!have_frame_) return 0;
  return sat_add(last_utime_, to_us(now - last_frame_now_));
}

}  // namespace vfo
