#include "vfo/control/kanayama_controller.hpp"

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


KanayamaController::KanayamaController(const KanayamaParams& params) : params_(params) {
  require_positive("KanayamaParams.kx", params.kx);
  require_positive("KanayamaParams.ky", params.ky);
  require_positive("KanayamaParams.ktheta", params.ktheta);
}

TrackerOutput KanayamaController::compute(const ReferenceSample& ref, const Eigen::Vector3d& q,
                                          const SkidSlip& slip) noexcept {
  return on_corrected_reference(ref, q, slip, [this](const CorrectedReference& c, const Eigen::Vector3d& e) {
    return Eigen::Vector2d(c.omega + c.v * (params_.ky * e[1] + params_.ktheta * std::sin(e[2])),
                           c.v * std::cos(e[2]) + params_.kx * e[0]);
  });
}

}  // namespace vfo
