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
  if (have_frame_ && !on_line(last_utime_, last_sequence_, period_, frame)) {
    c.verdict = FrameVerdict::kBadTime;
    if (extend(time_run_, frame) < params_.resync_frames) return c;
    reanchor(frame);
    c.reanchored = true;
  }
  time_run_.length = 0;
  if (!have_frame_) {
    utime_base_ = anchor_utime_ = frame.utime;
    anchor_sequence_ = frame.sequence;
    period_ = 0.0;
    line_frames_ = 0;
    have_frame_ = true;
  } else if (frame.sequence > last_sequence_ + 1) {
    c.missed = sat_sub(frame.sequence, last_sequence_) - 1;
  }
  accept_time(frame, now);
  if (is_backlog(frame.utime, now)) {
    const double offset =
        static_cast<double>(sat_sub(frame.utime, map_utime0_)) / 1e6 - (now - map_now0_);
    if (!extend_offset_run(offset, frame.utime, now)) {
      c.verdict = FrameVerdict::kBacklog;
      return c;
    }
    have_mapping_ = false;  // the camera side's new latency is the truth from here on
  }
  offset_run_length_ = 0;
  update_clock_mapping(frame.utime, now);
  c.verdict = check_pose(frame, c.pose_resync);
  // Divided (not multiplied by 1e-6): a period of whole microseconds that is a binary fraction
  // (kFramePeriodUs) then gives t = k T bit for bit, as in the simulation (ClosedLoopSim).
  c.t = static_cast<double>(sat_sub(frame.utime, utime_base_)) / 1e6;
  return c;
}

void FrameGuard::accept_time(const PoseFrame& frame, double now) noexcept {
  last_utime_ = frame.utime;
  last_sequence_ = frame.sequence;
  last_frame_now_ = now;
  if (line_frames_ < params_.resync_frames) ++line_frames_;
  if (frame.sequence > anchor_sequence_) {
    // Over the whole span since the anchor: a stamp's jitter fades as the span grows.
    period_ = static_cast<double>(sat_sub(frame.utime, anchor_utime_)) /
              static_cast<double>(sat_sub(frame.sequence, anchor_sequence_));
  }
}

bool FrameGuard::on_line(std::int64_t from_utime, std::int64_t from_sequence, double period,
                         const PoseFrame& f) const noexcept {
  const std::int64_t step = sat_sub(f.utime, from_utime);
  const std::int64_t frames = sat_sub(f.sequence, from_sequence);
  if (!plausible_step(step) || frames <= 0) return false;
  if (!(period > 0.0)) return true;
  const double predicted = static_cast<double>(frames) * period;  // [us]
  return std::abs(static_cast<double>(step) - predicted) <= kClockTolerance * period;
}

bool FrameGuard::extend_offset_run(double offset, std::int64_t utime, double now) noexcept {
  // One latency within half the age limit, and receipts that keep pace with the stamps: a
  // backlog drained from the kernel queue arrives in a burst, its latency falling frame by frame.
  if (offset_run_length_ > 0 &&
      std::abs(offset - offset_run_offset_) <= 0.5 * params_.max_frame_age) {
    ++offset_run_length_;
  } else {
    offset_run_length_ = 1;
    offset_run_offset_ = offset;
    offset_run_now_ = now;
    offset_run_utime_ = utime;
  }
  if (offset_run_length_ < params_.resync_frames) return false;
  const double stamped = static_cast<double>(sat_sub(utime, offset_run_utime_)) / 1e6;  // [s]
  if (now - offset_run_now_ >= 0.5 * stamped) return true;
  offset_run_length_ = 0;
  return false;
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
  // The run's own clock: forward steps on its own line (its period once it has two frames).
  const double period =
      run.sequence > run.first_sequence
          ? static_cast<double>(sat_sub(run.utime, run.first_utime)) /
                static_cast<double>(sat_sub(run.sequence, run.first_sequence))
          : 0.0;
  const bool consistent =
      run.length > 0 && on_line(run.utime, run.sequence, period, f) &&
      (!f.valid || !run.has_pose || within_gate(run.theta, run.x, run.y, run.pose_utime, f));
  if (!consistent) {
    run.length = 0;
    run.first_utime = f.utime;
    run.first_sequence = f.sequence;
    run.has_pose = false;
  }
  ++run.length;
  run.utime = f.utime;
  run.sequence = f.sequence;
  if (f.valid) {
    run.has_pose = true;
    run.pose_utime = f.utime;
    run.theta = f.theta;
    run.x = f.x;
    run.y = f.y;
  }
  return run.length;
}

void FrameGuard::reanchor(const PoseFrame& f) noexcept {
  // The station's time continues from the last frame of a confirmed line (else from the
  // unconfirmed line's anchor: its later frames may be the strays) by the sequence numbers at
  // the run's period, or by one mean step of the run when the numbers say nothing; at most
  // max_utime_step, so t stays increasing and bounded.
  const bool confirmed = line_frames_ >= params_.resync_frames;
  const std::int64_t ref_utime = confirmed ? last_utime_ : anchor_utime_;
  const std::int64_t ref_sequence = confirmed ? last_sequence_ : anchor_sequence_;
  const std::int64_t span = sat_sub(f.utime, time_run_.first_utime);  // (0, (N − 1) max_step]
  const std::int64_t run_frames = sat_sub(f.sequence, time_run_.first_sequence);  // ≥ N − 1
  const std::int64_t step = span / run_frames;
  const std::int64_t gap_frames = sat_sub(time_run_.first_sequence, ref_sequence);
  std::int64_t gap = span / (time_run_.length - 1);
  if (gap_frames > 0 && gap_frames <= max_step_us_ / std::max<std::int64_t>(step, 1)) {
    gap = gap_frames * step;
  }
  gap = std::clamp<std::int64_t>(gap, 1, max_step_us_);
  const std::int64_t t_new = sat_add(sat_sub(ref_utime, utime_base_), sat_add(gap, span));
  // A clock that went back invalidates the utime ↔ monotonic mapping; one that jumped ahead
  // keeps it (a backlog after a long stall must still look old).
  if (sat_sub(f.utime, last_utime_) <= 0) have_mapping_ = false;
  utime_base_ = sat_sub(f.utime, t_new);
  anchor_utime_ = time_run_.first_utime;
  anchor_sequence_ = time_run_.first_sequence;
  period_ = static_cast<double>(step);
  line_frames_ = time_run_.length - 1;  // accept_time() adds this frame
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
