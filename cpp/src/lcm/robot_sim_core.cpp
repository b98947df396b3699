#include "vfo/lcm/robot_sim_core.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "decode.hpp"
#include "vfo/lcm/clock.hpp"
#include "vfo/util/validate.hpp"

namespace vfo {

namespace {

const RobotSimParams& validated(const RobotSimParams& p) {
  require_in_range("RobotSimParams.command_timeout", p.command_timeout, 1e-3, kMaxSimSeconds);
  require_in_range("RobotSimParams.lockstep_wait", p.lockstep_wait, 1e-3, kMaxSimSeconds);
  require_in_range("RobotSimParams.heartbeat_timeout", p.heartbeat_timeout, 1e-3, kMaxSimSeconds);
  require_in_range("RobotSimParams.duration", p.duration, 0.0, kMaxSimSeconds);
  for (std::size_t i = 0; i < p.blackouts.size(); ++i) {
    const std::string name = "RobotSimParams.blackouts[" + std::to_string(i) + "]";
    require_in_range(name + ".start", p.blackouts[i].first, 0.0, kMaxSimSeconds);
    require_in_range(name + ".duration", p.blackouts[i].second, 1e-9, kMaxSimSeconds);
  }
  if (p.start_utime < 0 || p.start_utime > kMaxStartUtime) {
    throw std::invalid_argument("RobotSimParams.start_utime must be in [0, " +
                                std::to_string(kMaxStartUtime) + "] [us], got " +
                                std::to_string(p.start_utime));
  }
  return p;
}

}  // namespace

RobotSimCore::RobotSimCore(const Trajectory& trajectory, const ExperimentParams& experiment,
                           const RobotSimParams& params)
    : params_(validated(params)),
      plant_(experiment.robot, experiment.ground),
      sensor_(experiment.sensor),
      period_(sensor_.period()),
      last_command_now_(std::numeric_limits<double>::quiet_NaN()),
      omega_max_(experiment.loop.wheels.omega_max),
      last_heartbeat_now_(std::numeric_limits<double>::quiet_NaN()) {
  require_positive("wheels.omega_max [rad/s]", omega_max_);
  reset_plant_at_start(plant_, trajectory, experiment.schedule);
  plant_.set_wheel_command(0.0, 0.0);
  publish_sequence_.fill(-1);
  // Touched now (resize, then clear keeps the capacity): resident from the start, flat RSS after.
  latencies_.resize(params_.latency_capacity);
  latencies_.clear();
  vision_pose_.sequence = -1;
  wheel_state_.sequence = -1;
}

bool RobotSimCore::dark(double t) const noexcept {
  for (const auto& [start, length] : params_.blackouts) {
    if (t >= start && t < start + length) return true;
  }
  return false;
}

bool RobotSimCore::capture(double now) noexcept {
  const double t = time();
  const VisionFrame frame = sensor_.capture(t, plant_.pose());
  published_ = !dark(t) && frame.sequence != VisionFrame::kNoSequence;
  if (published_) {
    vision_pose_.utime = params_.start_utime + std::llround(frame.t * 1e6);
    vision_pose_.sequence = static_cast<std::int64_t>(frame.sequence);
    vision_pose_.theta = frame.valid ? frame.theta : 0.0;
    vision_pose_.x = frame.valid ? frame.x : 0.0;
    vision_pose_.y = frame.valid ? frame.y : 0.0;
    vision_pose_.valid = frame.valid ? 1 : 0;
    vision_pose_.quality = frame.valid ? 1.0f : 0.0f;
    const std::size_t slot = static_cast<std::size_t>(vision_pose_.sequence) % kPublishRing;
    publish_sequence_[slot] = vision_pose_.sequence;
    publish_now_[slot] = now;
    awaited_sequence_ = vision_pose_.sequence;
    awaited_arrived_ = false;
    wait_deadline_ = now + params_.lockstep_wait;
    ++counters_.frames_published;
  }
  fill_wheel_state();
  return published_;
}

void RobotSimCore::fill_wheel_state() noexcept {
  wheel_state_.utime = params_.start_utime + std::llround(time() * 1e6);
  wheel_state_.sequence = state_sequence_++;
  const Eigen::Vector2d w = plant_.wheel_speeds();
  const Eigen::Vector2d c = plant_.wheel_command();
  wheel_state_.omega_left = w[0];
  wheel_state_.omega_right = w[1];
  wheel_state_.omega_left_cmd = c[0];
  wheel_state_.omega_right_cmd = c[1];
  wheel_state_.commands_received = counters_.commands_received;
  wheel_state_.command_timeouts = counters_.command_timeouts;
  wheel_state_.watchdog_stopped = watchdog_stopped_ ? 1 : 0;
}

bool RobotSimCore::handle_command(const void* data, int size, double now) noexcept {
  vfo_lcm::mtv3_wheel_cmd_t command{};
  if (!detail::decode_exactly(data, size, command)) {
    ++counters_.bad_commands;
    return false;
  }
  return handle_wheel_command(command, now);
}

bool RobotSimCore::handle_wheel_command(const vfo_lcm::mtv3_wheel_cmd_t& command,
                                        double now) noexcept {
  if (!std::isfinite(command.omega_left) || !std::isfinite(command.omega_right)) {
    ++counters_.bad_commands;
    ++counters_.nonfinite_commands;
    return false;
  }
  if (heartbeat_lost_) {
    ++counters_.commands_without_heartbeat;
    return false;
  }
  const double left = std::clamp(command.omega_left, -omega_max_, omega_max_);
  const double right = std::clamp(command.omega_right, -omega_max_, omega_max_);
  if (left != command.omega_left || right != command.omega_right) ++counters_.clamped_commands;
  plant_.set_wheel_command(left, right);
  last_command_now_ = now;
  watchdog_stopped_ = false;
  ++counters_.commands_received;
  if (command.frame_sequence >= 0) {
    const std::size_t slot = static_cast<std::size_t>(command.frame_sequence) % kPublishRing;
    if (publish_sequence_[slot] == command.frame_sequence) {
      if (latencies_.size() < latencies_.capacity()) latencies_.push_back(now - publish_now_[slot]);
      publish_sequence_[slot] = -1;  // one sample per frame: later commands for it are not timed
    }
    if (command.frame_sequence == awaited_sequence_) awaited_arrived_ = true;
  }
  return true;
}

void RobotSimCore::stop_wheels() noexcept {
  if (!watchdog_stopped_) ++counters_.command_timeouts;
  watchdog_stopped_ = true;
  plant_.set_wheel_command(0.0, 0.0);
}

bool RobotSimCore::handle_status(const void* data, int size, double now) noexcept {
  vfo_lcm::vfo_status_t status{};
  if (!detail::decode_exactly(data, size, status)) return false;
  handle_heartbeat(now);
  return true;
}

void RobotSimCore::handle_heartbeat(double now) noexcept {
  ++counters_.heartbeats;
  last_heartbeat_now_ = now;
  heartbeat_lost_ = false;
}

void RobotSimCore::set_auth_counters(const AuthCounters& counters) noexcept {
  counters_.authenticated = true;
  counters_.auth = counters;
}

void RobotSimCore::check_heartbeat(double now) noexcept {
  if (heartbeat_lost_ || !(now - last_heartbeat_now_ > params_.heartbeat_timeout)) return;  // NaN: none yet
  heartbeat_lost_ = true;
  ++counters_.heartbeat_losses;
  plant_.set_wheel_command(0.0, 0.0);  // not the command watchdog's stop: counted on its own
}

bool RobotSimCore::check_watchdog(double now) noexcept {
  if (std::isnan(last_command_now_)) last_command_now_ = now;  // the timeout counts from start
  if (!watchdog_stopped_ && now - last_command_now_ > params_.command_timeout) stop_wheels();
  check_heartbeat(now);
  return watchdog_stopped_;
}

bool RobotSimCore::waiting(double now) noexcept {
  check_heartbeat(now);
  if (!params_.lockstep || !published_ || awaited_arrived_) return false;
  if (now < wait_deadline_) return true;
  stop_wheels();
  published_ = false;  // give up on this frame once
  return false;
}

void RobotSimCore::advance() noexcept {
  plant_.advance(period_);
  ++step_;
}

bool RobotSimCore::finished() const noexcept {
  return params_.duration > 0.0 && time() >= params_.duration - 1e-9;
}

std::string RobotSimCore::latency_report_json() const {
  const LatencyStats s = latency_stats(latencies_);
  char text[1024];
  std::snprintf(text, sizeof text,
                "{\"what\": \"frame published -> its command received (round trip)\", "
                "\"count\": %zu, \"median_s\": %.9g, \"p99_s\": %.9g, \"max_s\": %.9g, "
                "\"frames\": %lld, \"commands\": %lld, \"command_timeouts\": %lld, "
                "\"nonfinite_commands\": %lld, \"clamped_commands\": %lld, \"heartbeats\": %lld, "
                "\"heartbeat_losses\": %lld, \"commands_without_heartbeat\": %lld, "
                "\"authenticated\": %s, \"auth_accepted\": %lld, \"auth_rejected\": %lld}\n",
                s.count, s.median, s.p99, s.max,
                static_cast<long long>(counters_.frames_published),
                static_cast<long long>(counters_.commands_received),
                static_cast<long long>(counters_.command_timeouts),
                static_cast<long long>(counters_.nonfinite_commands),
                static_cast<long long>(counters_.clamped_commands),
                static_cast<long long>(counters_.heartbeats),
                static_cast<long long>(counters_.heartbeat_losses),
                static_cast<long long>(counters_.commands_without_heartbeat),
                counters_.authenticated ? "true" : "false",
                static_cast<long long>(counters_.auth.accepted),
                static_cast<long long>(counters_.auth.rejected()));
  return text;
}

}  // namespace vfo
