#include "vfo/control/ltv_unicycle_controller.hpp"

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


LtvUnicycleController::LtvUnicycleController(const LtvUnicycleParams& params) : params_(params) {
  require_positive("LtvUnicycleParams.q_x", params.q_x);
  require_positive("LtvUnicycleParams.q_y", params.q_y);
  require_positive("LtvUnicycleParams.q_theta", params.q_theta);
  require_positive("LtvUnicycleParams.r_v", params.r_v);
  require_positive("LtvUnicycleParams.r_omega", params.r_omega);
  require_positive("LtvUnicycleParams.period", params.period);
  Q_ = Eigen::Vector3d(1.0 / (params.q_x * params.q_x), 1.0 / (params.q_y * params.q_y),
                       1.0 / (params.q_theta * params.q_theta)).asDiagonal();
  R_ = Eigen::Vector2d(1.0 / (params.r_v * params.r_v), 1.0 / (params.r_omega * params.r_omega)).asDiagonal();
}

Eigen::Matrix<double, 2, 3> LtvUnicycleController::gain(double v) const noexcept {
  const double T = params_.period;
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  A(1, 2) = v * T;
  Eigen::Matrix<double, 3, 2> B = Eigen::Matrix<double, 3, 2>::Zero();
  B(0, 0) = T;
  B(2, 1) = T;
  B(1, 1) = v * T * T / 2.0;  // (A T²/2) B: the turn reaches e_y within the period
  // Structure-preserving doubling (Chu, Fan, Lin 2005): A_k, G_k, H_k → H_k = P.
  Eigen::Matrix3d Ak = A;
  Eigen::Matrix3d Gk = B * R_.inverse() * B.transpose();
  Eigen::Matrix3d Hk = Q_;
  for (int i = 0; i < 64; ++i) {
    const Eigen::PartialPivLU<Eigen::Matrix3d> W(Eigen::Matrix3d::Identity() + Gk * Hk);
    const Eigen::Matrix3d V1 = W.solve(Ak);
    const Eigen::Matrix3d V2 = W.solve(Gk);
    const Eigen::Matrix3d H_next = Hk + Ak.transpose() * Hk * V1;
    Gk = Gk + Ak * V2 * Ak.transpose();
    Ak = Ak * V1;
    const double change = (H_next - Hk).norm();
    Hk = 0.5 * (H_next + H_next.transpose());
    if (change <= 1e-15 * Hk.norm()) break;
  }
  const Eigen::Matrix2d S = B.transpose() * Hk * B + R_;
  return S.ldlt().solve(B.transpose() * Hk * A);
}

TrackerOutput LtvUnicycleController::compute(const ReferenceSample& ref, const Eigen::Vector3d& q,
                                             const SkidSlip& slip) noexcept {
  bool slow = false;
  TrackerOutput out = on_corrected_reference(ref, q, slip, [&](const CorrectedReference& c, const Eigen::Vector3d& e) {
    slow = std::abs(c.v) < kLtvMinSpeed;
    const double v = slow ? kLtvMinSpeed : c.v;
    if (!(has_cache_ && v == cached_v_)) {
      cached_K_ = gain(v);
      cached_v_ = v;
      has_cache_ = true;
    }
    const Eigen::Vector2d du = cached_K_ * e;
    return Eigen::Vector2d(c.omega + du[1], c.v + du[0]);
  });
  out.singular = out.singular || slow;
  return out;
}

}  // namespace vfo
