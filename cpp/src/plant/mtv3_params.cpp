#include "vfo/plant/mtv3_params.hpp"

#include <sstream>
#include <stdexcept>

#include "vfo/util/validate.hpp"

namespace vfo {

void validate(const Mtv3Params& p) {
  require_positive("Mtv3Params.mass", p.mass);
  require_positive("Mtv3Params.yaw_inertia", p.yaw_inertia);
  require_finite("Mtv3Params.com_offset", p.com_offset);
  require_finite("Mtv3Params.support_x", p.support_x);
  if (p.support_x == 0.0) throw std::invalid_argument("Mtv3Params.support_x must be non-zero, got 0");
  // Statics: the support carries m g d / x_s, which must lie in [0, m g) for all three
  // contacts to push on the ground, i.e. the CoM lies between the axle and the support.
  const double support_share = p.com_offset / p.support_x;
  if (!(support_share >= 0.0 && support_share < 1.0)) {
    std::ostringstream msg;
    msg << "Mtv3Params.com_offset must lie between the axle and support_x (0 <= com_offset/support_x < 1), got "
        << "com_offset=" << p.com_offset << ", support_x=" << p.support_x;
    throw std::invalid_argument(msg.str());
  }
  require_positive("Mtv3Params.gravity", p.gravity);
  require_positive("Mtv3Params.wheel_radius", p.wheel_radius);
  require_positive("Mtv3Params.track_width", p.track_width);
  require_positive("Mtv3Params.wheel_inertia", p.wheel_inertia);
  require_non_negative("Mtv3Params.wheel_damping", p.wheel_damping);
  require_positive("Mtv3Params.stall_torque", p.stall_torque);
  require_positive("Mtv3Params.free_speed", p.free_speed);
  require_positive("Mtv3Params.motor_time_constant", p.motor_time_constant);
  require_positive("Mtv3Params.pi_kp", p.pi_kp);
  require_non_negative("Mtv3Params.pi_ki", p.pi_ki);
  require_non_negative("Mtv3Params.pi_antiwindup", p.pi_antiwindup);
  // At least 1 kHz; at most 100 kHz, beyond which a real-time run could not keep up.
  require_in_range("Mtv3Params.dt [s]", p.dt, 1e-5, 1e-3);
}

}  // namespace vfo
