#pragma once
/// @file
/// RAMSETE on the skid-corrected reference (corrected_reference.hpp).

#include <Eigen/Core>

#include "vfo/control/corrected_reference.hpp"

namespace vfo {

/// RAMSETE gains (WPILib RamseteController defaults, b = 2 rad²/m², ζ = 0.7).
struct RamseteParams {
  double b = 2.0;     ///< aggressiveness b > 0 [rad²/m²]
  double zeta = 0.7;  ///< damping ζ ∈ (0, 1) [-]
};

/// RAMSETE (Samson's law as WPILib's RamseteController documents it):
///   k = 2ζ √(θ̇_c² + b v_c²),  u2 = v_c cos e_θ + k e_x,  u1 = ω_c + k e_θ + b v_c sinc(e_θ) e_y.
/// The gain k uses the corrected reference's yaw rate θ̇_c (θ̇_t without skid). Converges forward
/// and backward (v_c < 0): V = e_x² + e_y² + e_θ²/b decreases for either sign.
class RamseteController {
 public:
  /// @throws std::invalid_argument if b is not finite and > 0 or ζ not in (0, 1).
  explicit RamseteController(const RamseteParams& params = {});
  TrackerOutput compute(const ReferenceSample& ref, const Eigen::Vector3d& q,
                        const SkidSlip& slip = {}) noexcept;
  void reset() noexcept {}
  const RamseteParams& params() const { return params_; }

 private:
  RamseteParams params_;
};

}  // namespace vfo
