#pragma once
/// @file
/// The paper's "robot velocity estimation" block: three Kalman filters (27)–(28), one per pose
/// coordinate q1 = θ, q2 = x, q3 = y, fed by vision frames with wrapped θ.

#include <cstdint>

#include <Eigen/Core>

#include "vfo/estimation/kalman_axis.hpp"

namespace vfo {

struct PoseFilterParams {
  /// θ axis; σy = 5 mrad, a typical three-LED-marker heading noise [rad].
  KalmanAxisParams theta{1e-4, 2e-2, 2.0, 5e-3, 5.0, 20.0};
  /// x and y axes; σy = 1 mm [m].
  KalmanAxisParams position{};
};

/// What happened to one frame.
enum class FrameStatus : std::uint8_t {
  kInitialised,       ///< first valid frame: filter started from it
  kAccepted,          ///< predicted and corrected
  kPredictedOnly,     ///< missing or invalid pose: predicted to the frame time only
  kRejectedTimestamp, ///< time not finite or not after the previous frame: ignored
};

const char* to_string(FrameStatus status);

/// Pose filter; θ is unwrapped against the predicted θ before each correction, so a wrapped
/// measurement stream yields a continuous θ estimate even across missed frames.
class PoseFilter {
 public:
  /// @throws std::invalid_argument on an invalid axis parameter (named).
  explicit PoseFilter(const PoseFilterParams& params = {});

  /// Processes a frame taken at t [s] with pose (θ wrapped or not, x, y). A non-finite pose is a
  /// missing frame (predict only); a non-finite or non-increasing t is rejected.
  FrameStatus update(double t, double theta, double x, double y) noexcept;
  /// A frame known to be missing at time t: predict only (rejected if t is not increasing).
  FrameStatus predict_to(double t) noexcept;
  void reset() noexcept;

  bool initialised() const { return initialised_; }
  double time() const { return t_; }  ///< time of the last processed frame [s]
  /// Interval T between the last two processed frames (0 before the second) [s].
  double last_interval() const { return last_interval_; }
  /// Estimated pose [θ (continuous), x, y].
  Eigen::Vector3d pose() const;
  /// Estimated velocity [θ̇, ẋ, ẏ] (ẑ_iv).
  Eigen::Vector3d velocity() const;
  /// Estimated acceleration [θ̈, ẍ, ÿ] (ẑ_ia).
  Eigen::Vector3d acceleration() const;
  /// θ of the last correction, unwrapped (the continuous measured heading) [rad].
  double last_theta_measurement() const { return theta_measured_; }
  const KalmanAxis& axis(int i) const { return axes_[i]; }
  const PoseFilterParams& params() const { return params_; }

 private:
  PoseFilterParams params_;
  KalmanAxis axes_[3];
  bool initialised_ = false;
  double t_ = 0.0;               // [s]
  double last_interval_ = 0.0;   // [s]
  double theta_measured_ = 0.0;  // [rad]
};

}  // namespace vfo
