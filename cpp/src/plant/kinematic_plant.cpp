#include "vfo/plant/kinematic_plant.hpp"

#include <cmath>
#include <stdexcept>

#include "vfo/math/rk4.hpp"
#include "vfo/util/validate.hpp"

namespace vfo {

KinematicPlant::KinematicPlant(const KinematicPlantParams& params,
                               Eigen::Vector3d constant_skid_slip)
    : KinematicPlant(params, [constant_skid_slip](double, const Eigen::Vector3d&,
                                                  const Eigen::Vector2d&) {
        return constant_skid_slip;
      }) {}

KinematicPlant::KinematicPlant(const KinematicPlantParams& params, SkidSlipField skid_slip)
    : params_(params), skid_slip_(std::move(skid_slip)) {
  require_positive("KinematicPlantParams.step", params.step);
  if (!skid_slip_) throw std::invalid_argument("KinematicPlant: skid_slip field must not be empty");
}

void KinematicPlant::reset(const Eigen::Vector3d& q0, double t0) {
  q_ = q0;
  t_ = t0;
}

Eigen::Vector3d KinematicPlant::derivative(double t, const Eigen::Vector3d& q) const {
  const Eigen::Vector3d nominal(u_[0], u_[1] * std::cos(q[0]), u_[1] * std::sin(q[0]));  // (1)
  return nominal + skid_slip_(t, q, u_);                                                 // (2)
}

void KinematicPlant::advance(double duration) {
  const double t_end = t_ + duration;
  const auto f = [this](double t, const Eigen::Vector3d& q) { return derivative(t, q); };
  // Tolerance so that rounding of t does not leave a vanishing last step.
  while (t_end - t_ > 1e-12 * std::max(1.0, std::abs(t_end))) {
    const double h = std::min(params_.step, t_end - t_);
    q_ = rk4_step(f, t_, q_, h);
    t_ += h;
  }
  t_ = t_end;
}

}  // namespace vfo
