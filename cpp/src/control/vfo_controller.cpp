#include "vfo/control/vfo_controller.hpp"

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

}  // namespace vfo
