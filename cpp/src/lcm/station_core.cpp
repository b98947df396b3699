#include "vfo/lcm/station_core.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "saturate.hpp"
#include "vfo/config/range_check.hpp"
#include "vfo/estimation/skid_map_file.hpp"
#include "vfo/lcm/station_lcm.hpp"
#include "vfo/util/validate.hpp"
#include "vfo/util/fnv1a.hpp"

namespace vfo {

namespace {

using vfo_lcm::mtv3_wheel_cmd_t;
using vfo_lcm::station_command_ack_t;
using vfo_lcm::station_command_t;

const StationParams& validated(const StationParams& p) {
  require_positive("StationParams.watchdog_timeout [s]", p.watchdog_timeout);
  require_positive("StationParams.frame_period [s]", p.frame_period);
  if (std::isnan(p.run_end)) throw std::invalid_argument("StationParams.run_end [s] must not be NaN");
  // The range of [lcm] watchdog_timeout, from the field list (its one home).
  LcmConfig lcm;
  lcm.watchdog_timeout = p.watchdog_timeout;
  check_plausible(lcm, "StationParams");
  return p;
}

}  // namespace

std::int64_t fnv1a64(const char* data, std::size_t size) noexcept {
  Fnv1a64 h;
  h.add(data, size);
  return static_cast<std::int64_t>(h.value());
}

std::int64_t config_hash(const ExperimentConfig& config) {
  const std::string text = to_toml(config);
  return fnv1a64(text.data(), text.size());
}

StationCore::StationCore(std::shared_ptr<const Trajectory> trajectory,
                         const TrackingLoopParams& loop_params, const StationParams& params)
    : loop_(std::move(trajectory), loop_params),
      params_(validated(params)),
      guard_(params.guard),
      timeout_us_(detail::to_us(params.watchdog_timeout)),
      running_(params.autostart),
      last_valid_now_(std::numeric_limits<double>::quiet_NaN()) {
  status_.frame_sequence = -1;
  status_.command_sequence = -1;
  status_.state = current_state();
  status_.compensation = loop_.compensation() ? 1 : 0;
  status_.frame_status = static_cast<std::int8_t>(FrameStatus::kRejectedTimestamp);
  status_.wheel_scale = 1.0;
  status_.watchdog_timeout = params.watchdog_timeout;
  status_.autostart = params.autostart ? 1 : 0;
  status_.config_hash = params.config_hash;
  status_.map_hash = memory_hash(loop_.memory());  // once: hashing reads the whole grid
  command_.frame_sequence = -1;
  command_.source = mtv3_wheel_cmd_t::SOURCE_IDLE;
  ack_.command_sequence = -1;
}

bool StationCore::handle_vision(const void* data, int size, double now) noexcept {
  vfo_lcm::vision_pose_t frame{};
  if (!decode_message(data, size, frame)) {
    ++status_.frames_received;
    ++status_.decode_errors;
    return false;
  }
  return handle_frame(frame, now);
}

bool StationCore::handle_frame(const vfo_lcm::vision_pose_t& frame, double now) noexcept {
  return handle_frame(to_pose_frame(frame), now);
}

bool StationCore::handle_frame(const PoseFrame& frame, double now) noexcept {
  ++status_.frames_received;
  const FrameCheck check = guard_.check(frame, now);
  if (check.verdict == FrameVerdict::kMalformed) {
    ++status_.frames_rejected;
    return false;
  }
  if (check.verdict == FrameVerdict::kBadTime || check.reanchored) {
    ++status_.frames_rejected;
    ++status_.utime_rejected;
  }
  if (check.verdict == FrameVerdict::kBadTime) return false;
  if (check.reanchored) {
    have_valid_ = false;
    reinit_pending_ = true;
    ++status_.clock_reanchors;
  }
  status_.sequence_gaps = detail::sat_add(status_.sequence_gaps, check.missed);
  status_.utime = frame.utime;
  status_.frame_sequence = frame.sequence;
  if (check.verdict == FrameVerdict::kBacklog) {
    ++status_.stale_frames;
    enter_fault();
    zero_command(mtv3_wheel_cmd_t::SOURCE_WATCHDOG, frame.sequence, frame.utime);
    status_.state = static_cast<std::int8_t>(StationState::kFault);
    publish_command();
    return true;
  }
  if (check.pose_resync) ++status_.pose_reinits;
  if (check.verdict == FrameVerdict::kGated) ++status_.pose_rejected;

  const bool stale =
      have_valid_ && detail::sat_sub(frame.utime, last_valid_utime_) > timeout_us_;
  const bool use = check.verdict == FrameVerdict::kAccepted;
  if (use) {
    have_valid_ = true;
    seen_valid_ = true;
    last_valid_utime_ = frame.utime;
    last_valid_now_ = now;
    fault_ = false;
  }

  if (!running_) {
    if (use) ++status_.frames_accepted;
    if (!frame.valid) ++status_.frames_dropped;
    zero_command(mtv3_wheel_cmd_t::SOURCE_IDLE, frame.sequence, frame.utime);
  } else if (use) {
    ++status_.frames_accepted;
    track(frame, check.t, stale || check.pose_resync);
    last_valid_tau_ = loop_.status().tau;
  } else {
    if (!frame.valid) ++status_.frames_dropped;
    answer_without_loop(frame, stale);
  }
  fill_status_from_loop();
  status_.t = check.t;
  publish_command();
  return true;
}

void StationCore::track(const PoseFrame& frame, double t, bool reinit) noexcept {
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
  tracked_since_end_ = true;
  if (!std::isfinite(s.command.omega_left) || !std::isfinite(s.command.omega_right) ||
      !std::isfinite(s.control.e[1]) || !std::isfinite(s.control.e[2])) {
    // Never seen with gated input, but a NaN must not reach the wheels or the operator.
    ++status_.nonfinite_commands;
    loop_.reset();
    enter_fault();
    zero_command(mtv3_wheel_cmd_t::SOURCE_WATCHDOG, frame.sequence, frame.utime);
    return;
  }
  write_command(frame.utime, frame.sequence, s.command.omega_left, s.command.omega_right,
                mtv3_wheel_cmd_t::SOURCE_TRACKING, command_);
}

void StationCore::answer_without_loop(const PoseFrame& frame, bool stale) noexcept {
  if (!reference_started_ || stale || !have_valid_ || fault_) {
    if (stale) enter_fault();
    zero_command(mtv3_wheel_cmd_t::SOURCE_WATCHDOG, frame.sequence, frame.utime);
    return;
  }
  // Hold: the set-points stay those of the last command (the loop's command history assumes
  // just that), answering this frame so that a lock-step robot is not left waiting.
  write_command(frame.utime, frame.sequence, command_.omega_left, command_.omega_right,
                mtv3_wheel_cmd_t::SOURCE_HOLD, command_);
}

void StationCore::set_auth_counters(const AuthCounters& c) noexcept {
  write_auth_counters(c, status_);
}

void StationCore::enter_fault() noexcept {
  if (!fault_) {
    ++status_.watchdog_trips;
    end_run();
  }
  fault_ = true;
}

void StationCore::end_run() noexcept {
  if (tracked_since_end_) ++run_ends_;
  tracked_since_end_ = false;
}

bool StationCore::handle_station_command(const void* data, int size, double now) noexcept {
  vfo_lcm::station_command_t command{};
  if (!decode_message(data, size, command)) {
    ++status_.decode_errors;
    answer(nullptr, station_command_ack_t::REASON_UNDECODABLE);
    return false;
  }
  return handle_command(command, now);
}

bool StationCore::handle_command(const vfo_lcm::station_command_t& command, double now) noexcept {
  bool publish = false;
  switch (command.command) {
    case station_command_t::START:
      running_ = true;
      reference_started_ = false;
      break;
    case station_command_t::STOP:
      stop(now);
      publish = true;
      break;
    case station_command_t::COMPENSATION_ON:
      loop_.set_compensation(true);
      break;
    case station_command_t::COMPENSATION_OFF:
      loop_.set_compensation(false);
      break;
    default:
      ++status_.decode_errors;
      answer(&command, station_command_ack_t::REASON_UNKNOWN_COMMAND);
      return false;
  }
  status_.compensation = loop_.compensation() ? 1 : 0;
  status_.state = current_state();
  answer(&command, station_command_ack_t::REASON_OK);
  return publish;
}

void StationCore::refuse_command(AuthResult why, const void* data, int size) noexcept {
  std::int8_t reason = station_command_ack_t::REASON_UNDECODABLE;
  switch (why) {
    case AuthResult::kUnauthenticated: reason = station_command_ack_t::REASON_UNAUTHENTICATED; break;
    case AuthResult::kTruncated: reason = station_command_ack_t::REASON_TRUNCATED; break;
    case AuthResult::kWrongKey: reason = station_command_ack_t::REASON_WRONG_KEY; break;
    case AuthResult::kBadTag: reason = station_command_ack_t::REASON_BAD_TAG; break;
    case AuthResult::kReplayed: reason = station_command_ack_t::REASON_REPLAYED; break;
    case AuthResult::kOk: break;
  }
  // Which command it was, if the bytes say (not trusted: only to name it in the refusal).
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  const bool sealed = size >= kAuthOverhead && bytes != nullptr &&
                      std::equal(kAuthMagic.begin(), kAuthMagic.end(), bytes);
  vfo_lcm::station_command_t command{};
  const bool named = sealed ? decode_message(bytes + kAuthHeaderSize, size - kAuthOverhead, command)
                            : decode_message(data, size, command);
  answer(named ? &command : nullptr, reason);
}

void StationCore::answer(const vfo_lcm::station_command_t* command, std::int8_t reason) noexcept {
  ack_.utime = status_.utime;  // the frame clock: the same in a replay
  ack_.command_sequence = command != nullptr ? command->sequence : -1;
  ack_.command = command != nullptr ? command->command : 0;
  ack_.accepted = reason == station_command_ack_t::REASON_OK ? 1 : 0;
  ack_.reason = reason;
  ack_.state = current_state();
}

bool StationCore::check_watchdog(double now) noexcept {
  if (std::isnan(last_valid_now_)) last_valid_now_ = now;  // the timeout counts from start
  if (!(now >= watchdog_deadline())) return false;
  // Before the first frame the station waits, and a stopped one expects nothing: not a trip.
  if (seen_valid_ && running_ && reference_started_ && !fault_ &&
      last_valid_tau_ >= params_.run_end - 1.5 * params_.frame_period) {
    // The vision ended with the run: complete, ready for the next one (a new reference).
    ++runs_completed_;
    end_run();
    running_ = params_.autostart;
    reference_started_ = false;
    seen_valid_ = false;
    have_valid_ = false;
    last_valid_tau_ = -std::numeric_limits<double>::infinity();
  } else if (seen_valid_ && running_) {
    enter_fault();
  }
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
  zero_command(mtv3_wheel_cmd_t::SOURCE_WATCHDOG, -1, guard_.utime_at(now));
  status_.utime = command_.utime;
  publish_command();
  return command_;
}

const vfo_lcm::mtv3_wheel_cmd_t& StationCore::stop(double now) noexcept {
  end_run();
  running_ = false;
  reference_started_ = false;
  last_valid_tau_ = -std::numeric_limits<double>::infinity();
  zero_command(mtv3_wheel_cmd_t::SOURCE_STOP, -1, guard_.utime_at(now));
  status_.state = current_state();
  publish_command();
  return command_;
}

void StationCore::zero_command(std::int8_t source, std::int64_t frame_sequence,
                               std::int64_t utime) noexcept {
  write_command(utime, frame_sequence, 0.0, 0.0, source, command_);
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
  status_.state = current_state();
  status_.compensation = loop_.compensation() ? 1 : 0;
  write_loop_status(loop_.status(), status_);
}

}  // namespace vfo
