#pragma once
/// @file
/// The skid-slip estimator kind "observer": an extended-state observer on model (2)
/// (ADRC-style, Han 2009; Łakomy & Madoński for the VFO law) whose disturbance states are a
/// skid-slip model learned online, written as two linear Kalman filters (heading: 1 + 3 states;
/// position: 2 + 6 + 2; Joseph-form update, LDLT solve) measured by the vision pose.
///
/// Why: (29)–(33) charge to skid-slip every difference between the filtered and the commanded
/// velocity (wheel-loop and filter lag too); fed back at full strength that closes a lagging
/// integrator loop, which the cautious δ < 1 only weakens. Here the pose innovations drive the
/// disturbance states (no differentiated signal), and the skid is modelled as growing with the
/// force the ground must supply: in the robot frame [ω_s, v_sx^l, v_sy^l]ᵀ = Θ φ(t),
/// φ = [1, a_lat, a_lon]ᵀ with the reference's accelerations a_lat = u1t u2t, a_lon = u̇2t (known
/// ahead, so the compensation follows the trajectory's demand without lag), Θ slowly varying.
///
/// Model between two frames (interval T, applied u⁻ held, φ̄ the mean of the two frames' φ, θ̄ the
/// midpoint heading; g a world-frame drift, e.g. a sloped floor):
///   θ⁺ = θ + T (u1 + φ̄ᵀ Θ_ω) + w_θ,
///   p⁺ = p + T u2 sinc(Δθ/2) [cos θ̄, sin θ̄]ᵀ + T R(θ̄) [φ̄ᵀΘ_x; φ̄ᵀΘ_y] + T g + w_p,
///   Θ⁺ = Θ + w_Θ,  g⁺ = g + w_g.
/// The noises are physical rates, the same for every robot and ground; position_noise / skid_rate
/// sets the bandwidth (≈ 2–4 rad/s), well below the ≈ 10–30 rad/s at which the error grows on C.
/// Outputs ω̂_s, v̂_s* = R(θ̂) v̂_s^l, v̇_s* ≈ θ̂' J v̂_s*, used without a cautious coefficient.

#include <Eigen/Core>

#include "vfo/estimation/pose_filter.hpp"
#include "vfo/estimation/skid_slip_estimator.hpp"
#include "vfo/trajectory/reference_sample.hpp"

namespace vfo {

struct SkidSlipObserverParams {
  /// σ of the robot's displacement the model does not explain, per √s (transients, lag)
  /// [m/√s]; 0: automatic, one vision-noise σy per frame interval (σy/√T: 8 mm/√s at 1 mm, 64 Hz).
  double position_noise = 0.0;
  /// The same for the heading [rad/√s]; 0: automatic, σy(θ)/√T.
  double heading_noise = 0.0;
  /// Random-walk rate of the constant skid terms (robot-frame velocity, world-frame drift) [m/s per √s].
  double skid_rate = 0.02;
  /// Random-walk rate of the constant yaw-rate skid [rad/s per √s].
  double yaw_skid_rate = 0.1;
  /// Random-walk rate of the coefficients on a_lat, a_lon [(m/s)/(m/s²) per √s; yaw: 1/m per √s]:
  /// half of skid_rate, so that at the ≈ 3 m/s² a small robot's turns demand the acceleration-
  /// dependent skid may drift about as fast as the constant one.
  double coefficient_rate = 0.01;
  /// Random-walk rate of the world-frame drift g [m/s per √s]; 0 keeps g at its prior mean 0
  /// only if its prior is also removed, so 0 here means a constant drift learned once.
  double drift_rate = 0.005;
  /// Learn the dependence on the reference accelerations (false: Θ φ = constant terms only).
  bool feedforward = true;
  /// Skid angle atan(|v_s^l| / |u2t|) beyond which the wheels slide rather than creep [rad]: the
  /// fed-back estimate fades out between this angle and twice it (sliding guard).
  double max_skid_angle = 0.3;
};

/// @throws std::invalid_argument naming the field if a value is out of range.
void validate(const SkidSlipObserverParams& params);

class SkidSlipObserver {
 public:
  static constexpr int kTerms = 3;  ///< φ = [1, a_lat, a_lon]

  /// `noise` gives the measurement σy of the θ and position axes (PoseFilterParams).
  /// @throws std::invalid_argument on an invalid parameter (named).
  explicit SkidSlipObserver(const SkidSlipObserverParams& params = {},
                            const PoseFilterParams& noise = {});

  void reset() noexcept;
  /// One frame at t with the reference sample of this frame: `measured` pose [θ continuous, x, y],
  /// or measured = false for a missing frame (predicted only). A non-increasing t is ignored.
  /// Never allocates or throws.
  const SkidSlipEstimate& update(double t, bool measured, const Eigen::Vector3d& pose,
                                 const ReferenceSample& reference) noexcept;
  /// The command applied from t until the next frame (the rescaled one), as for (29)–(33).
  void record_control(double t, double u1, double u2) noexcept;

  /// The regressor φ of a reference sample.
  static Eigen::Vector3d regressor(const ReferenceSample& reference) noexcept;

  const SkidSlipEstimate& estimate() const { return estimate_; }
  /// Observer pose [θ̂, x̂, ŷ].
  Eigen::Vector3d pose() const;
  /// Share of the learned skid fed back at the last frame: 1 while the contacts creep, fading to
  /// 0 as the skid angle goes from max_skid_angle to twice that (sliding).
  double feedback_weight() const { return weight_; }
  const SkidSlipObserverParams& params() const { return params_; }

 private:
  using Mat4 = Eigen::Matrix<double, 4, 4>;
  using Mat10 = Eigen::Matrix<double, 10, 10>;
  using Vec4 = Eigen::Matrix<double, 4, 1>;
  using Vec10 = Eigen::Matrix<double, 10, 1>;

  void publish(const Eigen::Vector3d& phi) noexcept;
  // ph_ ← F ph_ Fᵀ for F = I with row 0 = [1, fᵀ].
  void predict_heading_covariance(const Eigen::Vector3d& f) noexcept;
  // ph_ ← (I − K e0ᵀ) ph_ (I − K e0ᵀ)ᵀ + r_theta_ K Kᵀ.
  void correct_heading_covariance(const Vec4& K) noexcept;
  // pp_ ← F pp_ Fᵀ for F = I with rows 0, 1 replaced (f: their columns 2–9).
  void predict_position_covariance(const double (&f)[2][8]) noexcept;
  // pp_ ← (I − K H) pp_ (I − K H)ᵀ + r_position_ K Kᵀ, H = [I2 0].
  void correct_position_covariance(const Eigen::Matrix<double, 10, 2>& K) noexcept;

  SkidSlipObserverParams params_;
  double r_theta_;     // σy² of the heading [rad²]
  double r_position_;  // σy² per position axis [m²]
  double tan_max_skid_angle_ = 0.0;  // tan(max_skid_angle), for the sliding guard [-]
  bool initialised_ = false;
  double t_ = 0.0;                                  // [s] last frame
  Eigen::Vector3d phi_ = Eigen::Vector3d::Zero();   // φ of the last frame
  Eigen::Vector3d phi_rate_ = Eigen::Vector3d::Zero();  // φ̇ over the last interval
  Vec4 xh_ = Vec4::Zero();   // θ, Θ_ω
  Mat4 ph_ = Mat4::Zero();
  Vec10 xp_ = Vec10::Zero();  // x, y, Θ_x, Θ_y, g (world-frame drift)
  Mat10 pp_ = Mat10::Zero();
  Eigen::Vector2d u_applied_ = Eigen::Vector2d::Zero();  // u⁻ [rad/s, m/s]
  double heading_rate_ = 0.0;  // θ̂' [rad/s]
  double speed_ = 0.0;         // |u2t| of the last frame [m/s]
  double weight_ = 1.0;        // share of the estimate fed back (sliding guard)
  SkidSlipEstimate estimate_{};
};

}  // namespace vfo
