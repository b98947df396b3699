#include "vfo/control/ramsete_controller.hpp"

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


RamseteController::RamseteController(const RamseteParams& params) : params_(params) {
  require_positive("RamseteParams.b", params.b);
  if (!(std::isfinite(params.zeta) && params.zeta > 0.0 && params.zeta < 1.0)) {
    throw std::invalid_argument("RamseteParams.zeta must be in (0, 1), got " + std::to_string(params.zeta));
  }
}

TrackerOutput RamseteController::compute(const ReferenceSample& ref, const Eigen::Vector3d& q,
                                         const SkidSlip& slip) noexcept {
  return on_corrected_reference(ref, q, slip, [this](const CorrectedReference& c, const Eigen::Vector3d& e) {
    const double b = params_.b;
    const double k = 2.0 * params_.zeta * std::sqrt(c.dtheta * c.dtheta + b * c.v * c.v);
    return Eigen::Vector2d(c.omega + k * e[2] + b * c.v * sinc(e[2]) * e[1], c.v * std::cos(e[2]) + k * e[0]);
  });
}

}  // namespace vfo
