#pragma once
// The constant skid-slip of the theory checks (the demo's kinematic check, vfo_py.kinematic):
// ω_s = 0.3 rad/s, v_s* = (0.05, −0.08) m/s in the world frame.

#include <Eigen/Core>

namespace vfo::test {

/// [ω_s, v_sx*, v_sy*] [rad/s, m/s, m/s], the layout of KinematicPlant's skid-slip vector.
inline const Eigen::Vector3d kConstantSkidSlip(0.3, 0.05, -0.08);

}  // namespace vfo::test
