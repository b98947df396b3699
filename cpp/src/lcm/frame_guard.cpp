#include "vfo/lcm/frame_guard.hpp"

#include <algorithm>
#include <cmath>

#include "saturate.hpp"
#include "vfo/math/angles.hpp"

namespace vfo {

using detail::sat_add;
using detail::sat_sub;

FrameGuard::FrameGuard(const StationGuardParams& params) : params_(params), max_step_us_(0) {
  validate(params);
  max_step_us_ = detail::to_us(params.max_utime_step);
}

FrameCheck FrameGuard::check(const PoseFrame& frame, double now) noexcept {
  FrameCheck c;
  const bool finite =
      std::isfinite(frame.theta) && std::isfinite(frame.x) && std::isfinite(frame.y);
  if ((frame.valid && !finite) || frame.sequence < 0) return c;
  if (have_frame_) {
    const std::int64_t step = sat_sub(frame.utime, last_utime_);
    if (!plausible_step(step)) {
      c.verdict = FrameVerdict::kBadTime;
      if (extend(time_run_, frame) < params_.resync_frames) return c;
      reanchor(frame, step);
      c.reanchored = true;
    }
  }
  time_run_.length = 0;
  if (!have_frame_) {
    utime_base_ = frame.utime;
    have_frame_ = true;
  } else if (frame.sequence > last_sequence_ + 1) {
    c.missed = sat_sub(frame.sequence, last_sequence_) - 1;
  }
  last_utime_ = frame.utime;
  last_sequence_ = frame.sequence;
  last_frame_now_ = now;
  if (is_backlog(frame.utime, now)) {
    c.verdict = FrameVerdict::kBacklog;
    return c;
  }
  update_clock_mapping(frame.utime, now);
  c.verdict = check_pose(frame, c.pose_resync);
  // Divided (not multiplied by 1e-6): a period of whole microseconds that is a binary fraction
  // (kFramePeriodUs) then gives t = k T bit for bit, as in the simulation (ClosedLoopSim).
  c.t = static_cast<double>(sat_sub(frame.utime, utime_base_)) / 1e6;
  return c;
}

FrameVerdict FrameGuard::check_pose(const PoseFrame& frame, bool& resync) noexcept {
  if (!frame.valid) return FrameVerdict::kDropped;
  if (!in_workspace(frame)) return FrameVerdict::kGated;
  if (have_pose_ && !within_gate(pose_theta_, pose_x_, pose_y_, pose_utime_, frame)) {
    resync = extend(pose_run_, frame) >= params_.resync_frames;
    if (!resync) return FrameVerdict::kGated;
  }
  pose_run_.length = 0;
  have_pose_ = true;
  pose_utime_ = frame.utime;
  pose_theta_ = frame.theta;
  pose_x_ = frame.x;
  pose_y_ = frame.y;
  return FrameVerdict::kAccepted;
}

bool FrameGuard::plausible_step(std::int64_t step_us) const noexcept {
  return step_us > 0 && step_us <= max_step_us_;
}

bool FrameGuard::in_workspace(const PoseFrame& f) const noexcept {
  const StationGuardParams& g = params_;
  return std::abs(f.x) <= g.workspace_bound && std::abs(f.y) <= g.workspace_bound &&
         std::abs(f.theta) <= g.theta_bound;
}

bool FrameGuard::within_gate(double theta, double x, double y, std::int64_t utime,
                             const PoseFrame& f) const noexcept {
  const StationGuardParams& g = params_;
  const double dt = static_cast<double>(sat_sub(f.utime, utime)) / 1e6;  // [s]
  if (!(dt >= 0.0)) return false;
  return std::hypot(f.x - x, f.y - y) <= g.max_speed * dt + g.gate_margin_position &&
         std::abs(wrap_angle(f.theta - theta)) <= g.max_yaw_rate * dt + g.gate_margin_theta;
}

int FrameGuard::extend(FrameRun& run, const PoseFrame& f) const noexcept {
  const bool consistent =
      run.length > 0 && plausible_step(sat_sub(f.utime, run.utime)) &&
      (!f.valid || !run.has_pose || within_gate(run.theta, run.x, run.y, run.pose_utime, f));
  if (!consistent) {
    run.length = 0;
    run.first_utime = f.utime;
    run.has_pose = false;
  }
  ++run.length;
  run.utime = f.utime;
  if (f.valid) {
    run.has_pose = true;
    run.pose_utime = f.utime;
    run.theta = f.theta;
    run.x = f.x;
    run.y = f.y;
  }
  return run.length;
}

void FrameGuard::reanchor(const PoseFrame& f, std::int64_t step_us) noexcept {
  // The station's time continues from the last accepted frame by the run's extent plus one of
  // its mean steps (the unknown gap before the run): t stays increasing and bounded.
  const std::int64_t span = sat_sub(f.utime, time_run_.first_utime);  // (0, (N − 1) max_step]
  const std::int64_t t_last = sat_sub(last_utime_, utime_base_);
  const std::int64_t t_new = sat_add(t_last, sat_add(span, span / (time_run_.length - 1)));
  utime_base_ = sat_sub(f.utime, t_new);
  // A clock that went back invalidates the utime ↔ monotonic mapping; one that jumped ahead
  // keeps it (a backlog after a long stall must still look old).
  if (step_us <= 0) have_mapping_ = false;
  have_pose_ = false;
  time_run_.length = 0;
}

bool FrameGuard::is_backlog(std::int64_t utime, double now) const noexcept {
  if (!have_mapping_) return false;
  const double offset =
      static_cast<double>(sat_sub(utime, map_utime0_)) / 1e6 - (now - map_now0_);
  const double best = best_offset_ - params_.frame_clock_drift * (now - best_now_);
  const double age = std::min(last_offset_, best) - offset;  // [s] both predictions must call it old
  return age > params_.max_frame_age;
}

void FrameGuard::update_clock_mapping(std::int64_t utime, double now) noexcept {
  if (!have_mapping_ || !std::isfinite(now)) {
    have_mapping_ = std::isfinite(now);
    map_utime0_ = utime;
    map_now0_ = now;
    last_offset_ = best_offset_ = 0.0;
    best_now_ = now;
    return;
  }
  last_offset_ = static_cast<double>(sat_sub(utime, map_utime0_)) / 1e6 - (now - map_now0_);
  const double best = best_offset_ - params_.frame_clock_drift * (now - best_now_);
  best_offset_ = std::max(last_offset_, best);
  best_now_ = now;
}

std::int64_t FrameGuard::utime_at(double now) const noexcept {
  if (!have_frame_) return 0;
  return sat_add(last_utime_, detail::to_us(now - last_frame_now_));
}

}  // namespace vfo
