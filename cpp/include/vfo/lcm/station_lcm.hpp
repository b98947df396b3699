#pragma once
/// @file
/// The station's LCM conversion layer: vfo_lcm messages into the values StationCore and
/// FrameGuard decide on, and the tracking loop's and the verifier's values back into the status
/// message. No decisions, no transport.

#include "vfo/lcm/auth.hpp"
#include "vfo/lcm/frame_guard.hpp"
#include "vfo/loop/tracking_loop.hpp"
#include "vfo_lcm/mtv3_wheel_cmd_t.hpp"
#include "vfo_lcm/station_command_t.hpp"
#include "vfo_lcm/vfo_status_t.hpp"
#include "vfo_lcm/vision_pose_t.hpp"

namespace vfo {

/// The fields of a vision message the station uses.
PoseFrame to_pose_frame(const vfo_lcm::vision_pose_t& message) noexcept;

/// Decodes `size` bytes at `data`; true only when they are exactly one message of the type
/// (fingerprint, nothing missing, nothing left over). Never throws or allocates.
bool decode_message(const void* data, int size, vfo_lcm::vision_pose_t& message) noexcept;
bool decode_message(const void* data, int size, vfo_lcm::station_command_t& message) noexcept;

/// The loop's telemetry (frame status, reference, estimates, errors, law, wheel mapping,
/// skid-slip estimates) into `status`; the station's own fields are left alone.
void write_loop_status(const TrackingStatus& loop, vfo_lcm::vfo_status_t& status) noexcept;

/// A verifier's counters into `status` (authenticated = 1).
void write_auth_counters(const AuthCounters& counters, vfo_lcm::vfo_status_t& status) noexcept;

/// Answers the frame (`utime` [us], `frame_sequence`) with set-points [rad/s] from `source`.
void write_command(std::int64_t utime, std::int64_t frame_sequence, double omega_left,
                   double omega_right, std::int8_t source,
                   vfo_lcm::mtv3_wheel_cmd_t& command) noexcept;

}  // namespace vfo
