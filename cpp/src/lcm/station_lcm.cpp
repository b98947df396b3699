#include "vfo/lcm/station_lcm.hpp"

#include <cmath>
#include <limits>

#include "decode.hpp"

namespace vfo {

namespace {

template <int N>
void copy(double (&dst)[N], const double* src) noexcept {
  for (int i = 0; i < N; ++i) dst[i] = src[i];
}

}  // namespace

PoseFrame to_pose_frame(const vfo_lcm::vision_pose_t& m) noexcept {
  PoseFrame f;
  f.utime = m.utime;
  f.sequence = m.sequence;
  f.theta = m.theta;
  f.x = m.x;
  f.y = m.y;
  f.valid = m.valid != 0;
  return f;
}

bool decode_message(const void* data, int size, vfo_lcm::vision_pose_t& message) noexcept {
  return detail::decode_exactly(data, size, message);
}

bool decode_message(const void* data, int size, vfo_lcm::station_command_t& message) noexcept {
  return detail::decode_exactly(data, size, message);
}

void write_loop_status(const TrackingStatus& s, vfo_lcm::vfo_status_t& status) noexcept {
  status.frame_status = static_cast<std::int8_t>(s.frame);
  status.tau = s.tau;
  const ReferenceSample& r = s.reference;
  status.reference[0] = r.theta;
  status.reference[1] = r.x;
  status.reference[2] = r.y;
  status.reference_u[0] = r.u1;
  status.reference_u[1] = r.u2;
  copy(status.pose_used, s.pose_used.data());
  copy(status.pose_estimate, s.pose_estimate.data());
  copy(status.velocity_estimate, s.velocity_estimate.data());
  copy(status.error, s.control.e.data());
  status.error_norm = std::hypot(s.control.e[1], s.control.e[2]);
  if (!std::isfinite(status.error_norm)) status.error_norm = std::numeric_limits<double>::max();
  status.u1 = s.control.u1;
  status.u2 = s.control.u2;
  copy(status.u_applied, s.command.u_applied.data());
  status.wheel_scale = s.command.scale;
  status.theta_a = s.control.theta_a;
  status.dtheta_a = s.control.dtheta_a;
  status.e_a = s.control.e_a;
  copy(status.H, s.control.H.data());
  status.omega_s_est = s.skid_slip.slip.omega_s;
  copy(status.v_s_est, s.skid_slip.slip.v_s.data());
  copy(status.dv_s_est, s.skid_slip.slip.dv_s.data());
  copy(status.v_s_local_est, s.skid_slip.v_s_local.data());
  status.du2_filtered = s.skid_slip.du2_filtered;
  status.memory_confidence = s.memory_confidence;
}

void write_auth_counters(const AuthCounters& c, vfo_lcm::vfo_status_t& status) noexcept {
  status.authenticated = 1;
  status.auth_accepted = c.accepted;
  status.auth_unauthenticated = c.unauthenticated;
  status.auth_truncated = c.truncated;
  status.auth_wrong_key = c.wrong_key;
  status.auth_bad_tag = c.bad_tag;
  status.auth_replayed = c.replayed;
}

void write_command(std::int64_t utime, std::int64_t frame_sequence, double omega_left,
                   double omega_right, std::int8_t source,
                   vfo_lcm::mtv3_wheel_cmd_t& command) noexcept {
  command.utime = utime;
  command.frame_sequence = frame_sequence;
  command.omega_left = omega_left;
  command.omega_right = omega_right;
  command.source = source;
}

}  // namespace vfo
