#pragma once
// What the four baseline laws share (private to src/control): the posture error, sinc, and the
// frame of a law on the skid-corrected reference.

#include <cmath>

#include <Eigen/Core>

#include "vfo/control/corrected_reference.hpp"
#include "vfo/math/angles.hpp"

namespace vfo::corrected_law {

inline bool is_zero(const SkidSlip& s) {
  return s.omega_s == 0.0 && s.v_s.isZero(0.0) && s.dv_s.isZero(0.0) && s.dv_s_du2.isZero(0.0);
}

inline double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a[0] * b[1] - a[1] * b[0]; }

inline double sinc(double x) { return std::abs(x) < 1e-9 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

inline Eigen::Vector3d posture_error(const ReferenceSample& ref, const Eigen::Vector3d& q) {
  return {wrap_angle(ref.theta - q[0]), ref.x - q[1], ref.y - q[2]};
}

// The frame every law on the skid-corrected reference shares: `law(c, e)` gives [u1, u2] from the
// corrected reference c and the robot-frame error e = [e_x, e_y, e_θ].
template <typename Law>
TrackerOutput on_corrected_reference(const ReferenceSample& ref, const Eigen::Vector3d& q,
                                     const SkidSlip& slip, Law&& law) {
  const CorrectedReference c = skid_corrected_reference(ref, slip);
  const Eigen::Vector2d u = law(c, robot_frame_error(ref, c.theta, q));
  TrackerOutput out;
  out.u1 = u[0];
  out.u2 = u[1];
  out.e = posture_error(ref, q);
  out.singular = c.singular;
  return out;
}

}  // namespace vfo::corrected_law
