#include "vfo/control/vfo_controller.hpp"

#include <cmath>

#include "vfo/util/validate.hpp"

namespace vfo {

VfoController::VfoController(const VfoParams& params) : params_(params) {
  require_positive("VfoParams.k1", params.k1);
  require_positive("VfoParams.kp", params.kp);
  require_positive("VfoParams.epsilon", params.epsilon);
}

void VfoController::reset() noexcept {
  theta_unwrapper_.reset();
  has_theta_a_ = false;
  theta_a_ = 0.0;
}

VfoOutput VfoController::compute(const ReferenceSample& ref, const Eigen::Vector3d& q,
                                 const SkidSlip& slip) noexcept {
  VfoOutput out;
  const double theta = theta_unwrapper_.unwrap(q[0]);
  const Eigen::Vector2d g2(std::cos(theta), std::sin(theta));
  const Eigen::Vector2d e_pos = ref.position() - q.tail<2>();

  // (22) and (20): u2 needs only H*, so it is computed before Ḣ* (no algebraic loop).
  out.H = params_.kp * e_pos + ref.velocity() - slip.v_s;
  out.u2 = out.H.dot(g2);
  const Eigen::Vector2d de_pos = ref.velocity() - (g2 * out.u2 + slip.v_s);
  out.dH = params_.kp * de_pos + ref.acceleration() - slip.acceleration(out.u2);

  const double sigma = ref.u2 < 0.0 ? -1.0 : 1.0;  // sgn(u2t), footnote 4
  const double h_norm_sq = out.H.squaredNorm();
  out.in_vicinity = !(std::sqrt(h_norm_sq) > params_.epsilon);
  if (!out.in_vicinity) {
    // The first θ_a is taken on the branch nearest θ, so that |e_a(0)| ≤ π.
    const double previous = has_theta_a_ ? theta_a_ : theta;
    theta_a_ = atan2c(sigma * out.H[1], sigma * out.H[0], previous);
    out.dtheta_a = (out.dH[1] * out.H[0] - out.H[1] * out.dH[0]) / h_norm_sq;  // (17)
  } else {
    if (!has_theta_a_) theta_a_ = theta;  // nothing to hold yet: keep the current heading
    out.dtheta_a = 0.0;
  }
  has_theta_a_ = true;
  out.theta_a = theta_a_;
  out.e_a = theta_a_ - theta;                                         // (14)
  out.u1 = params_.k1 * out.e_a + out.dtheta_a - slip.omega_s;        // (19)
  out.e << wrap_angle(ref.theta - theta), e_pos;                      // (3)
  return out;
}

}  // namespace vfo
