#pragma once
/// @file
/// Kalman filter of one pose coordinate, the model (27)–(28) of section 4.2:
/// z = [q, v, a], z(n+1) = F(T) z(n) + w, F = [[1,T,0],[0,1,T],[0,0,1]], y = cᵀz + ε, c = [1,0,0],
/// w ~ N(0, diag(σq², σv², σa²)), ε ~ N(0, σy²). T comes from the measurement timestamps.

#include <Eigen/Core>

namespace vfo {

/// Noise model of one axis; the defaults suit a 64 Hz camera with millimetre noise.
struct KalmanAxisParams {
  double sigma_q = 1e-4;   ///< σq, process noise on the displacement per step [m or rad]
  double sigma_v = 5e-3;   ///< σv, process noise on the velocity per step [m/s or rad/s]
  double sigma_a = 0.5;    ///< σa, process noise on the acceleration per step [m/s² or rad/s²]
  double sigma_y = 1e-3;   ///< σy, measurement noise [m or rad]
  /// Initial covariance P0 = diag(σy², σv0², σa0²): the first measurement fixes q to within the
  /// sensor noise; velocity and acceleration are unknown, so their spread covers the robot's range.
  double initial_sigma_v = 1.0;  ///< σv0 [m/s or rad/s]
  double initial_sigma_a = 5.0;  ///< σa0 [m/s² or rad/s²]
};

/// Discrete Kalman filter of one axis (prediction and Joseph-form correction, Bar-Shalom 2001).
class KalmanAxis {
 public:
  using State = Eigen::Vector3d;
  using Covariance = Eigen::Matrix3d;

  /// @throws std::invalid_argument if a σ is negative or not finite, or σy or an initial σ is 0.
  explicit KalmanAxis(const KalmanAxisParams& params = {});

  /// Back to the uninitialised state (allocation-free; the station calls it on recovery).
  void reset() noexcept;
  /// Starts the filter at z = [y, 0, 0] with P = P0.
  void initialise(double y) noexcept;
  /// Prediction over T > 0 seconds: z ← F z, P ← F P Fᵀ + W. A missing frame is a predict only.
  void predict(double T) noexcept;
  /// Correction with the measurement y (Joseph form, which keeps P symmetric positive definite).
  void correct(double y) noexcept;
  /// The prediction z(n+1|n) at T seconds ahead without changing the filter.
  State predicted(double T) const noexcept;

  bool initialised() const { return initialised_; }
  const State& state() const { return z_; }
  const Covariance& covariance() const { return P_; }
  double position() const { return z_[0]; }
  double velocity() const { return z_[1]; }
  double acceleration() const { return z_[2]; }
  const KalmanAxisParams& params() const { return params_; }

  /// Transition matrix F(T) of (27).
  static Eigen::Matrix3d transition(double T) noexcept;

 private:
  KalmanAxisParams params_;
  Eigen::Matrix3d W_;  // process noise covariance
  bool initialised_ = false;
  State z_ = State::Zero();
  Covariance P_ = Covariance::Identity();
};

}  // namespace vfo
