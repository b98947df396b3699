#include "vfo/control/corrected_reference.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>
#include <Eigen/Cholesky>

#include "vfo/math/angles.hpp"
#include "vfo/util/validate.hpp"
#include "corrected_law.hpp"

namespace vfo {

using namespace corrected_law;

CorrectedReference skid_corrected_reference(const ReferenceSample& ref, const SkidSlip& slip) noexcept {
  CorrectedReference c;
  if (is_zero(slip)) {
    c.theta = ref.theta;
    c.v = ref.u2;
    c.dtheta = c.omega = ref.u1;
    c.velocity = ref.velocity();
    c.acceleration = ref.acceleration();
    return c;
  }
  const double sigma = ref.u2 < 0.0 ? -1.0 : 1.0;
  const Eigen::Vector2d g(std::cos(ref.theta), std::sin(ref.theta));
  c.velocity = ref.velocity() - slip.v_s;
  const double speed = c.velocity.norm();
  c.singular = !(speed > kMinCorrectedSpeed);
  if (c.singular) {
    c.theta = ref.theta;
    c.v = c.velocity.dot(g);
    c.acceleration = ref.acceleration() - slip.acceleration(c.v);
    c.dtheta = ref.u1;
  } else {
    const Eigen::Vector2d s = sigma * c.velocity;
    c.theta = ref.theta + std::atan2(cross(g, s), g.dot(s));
    c.v = sigma * speed;
    c.acceleration = ref.acceleration() - slip.acceleration(c.v);
    c.dtheta = cross(c.velocity, c.acceleration) / (speed * speed);
  }
  c.omega = c.dtheta - slip.omega_s;
  return c;
}

Eigen::Vector3d robot_frame_error(const ReferenceSample& ref, double theta_ref,
                                  const Eigen::Vector3d& q) noexcept {
  const double c = std::cos(q[0]), s = std::sin(q[0]);
  const double dx = ref.x - q[1], dy = ref.y - q[2];
  return {c * dx + s * dy, -s * dx + c * dy, wrap_angle(theta_ref - q[0])};
}

}  // namespace vfo
