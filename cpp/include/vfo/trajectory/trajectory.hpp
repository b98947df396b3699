#pragma once
/// @file
/// Reference trajectories with analytic derivatives.
///
/// Every trajectory satisfies the nominal model (1) with u2t(τ) ≠ 0 of constant sign for all τ
/// (the persistent-excitation assumption of section 2); their parameters are checked so that this
/// holds, and a parameter that would break it throws std::invalid_argument.
/// With `backward = true` the same path is driven in reverse gear: the robot faces against the
/// path tangent (θ_t = arg(q̇_t*) + π) and u2t < 0.

#include <memory>
#include <string>

#include "vfo/trajectory/reference_sample.hpp"

namespace vfo {

/// A reference trajectory q_t(τ), τ ≥ 0 [s].
class Trajectory {
 public:
  virtual ~Trajectory() = default;
  /// Reference at time τ [s]; allocation-free and noexcept.
  virtual ReferenceSample sample(double tau) const noexcept = 0;
  /// Short human-readable description.
  virtual std::string describe() const = 0;
};

/// Circle parameters; the defaults are the paper's (r = 0.3 m, u2t = 0.93 m/s, u1t = 3.1 rad/s).
struct CircleParams {
  double radius = 0.3;          ///< [m]
  double speed = 0.93;          ///< |u2t| > 0 [m/s]
  double center_x = 0.0;        ///< [m]
  double center_y = 0.0;        ///< [m]
  double start_phase = 0.0;     ///< polar angle of the start point about the centre [rad]
  bool counterclockwise = true; ///< turning direction
  bool backward = false;        ///< driven in reverse gear (u2t < 0)
};

/// Circle x = c_x + r cos φ, y = c_y + r sin φ, φ = φ0 ± (v/r) τ.
class CircleTrajectory final : public Trajectory {
 public:
  /// @throws std::invalid_argument if radius or speed is not positive and finite.
  explicit CircleTrajectory(const CircleParams& params = {});
  ReferenceSample sample(double tau) const noexcept override;
  std::string describe() const override;
  const CircleParams& params() const { return params_; }

 private:
  CircleParams params_;
};

/// Straight line through a start point at a fixed heading.
struct LineParams {
  double start_x = 0.0;  ///< [m]
  double start_y = 0.0;  ///< [m]
  double heading = 0.0;  ///< direction of travel along the path [rad]
  double speed = 0.5;    ///< |u2t| > 0 [m/s]
  bool backward = false; ///< driven in reverse gear (u2t < 0)
};

class LineTrajectory final : public Trajectory {
 public:
  /// @throws std::invalid_argument if speed is not positive and finite.
  explicit LineTrajectory(const LineParams& params = {});
  ReferenceSample sample(double tau) const noexcept override;
  std::string describe() const override;
  const LineParams& params() const { return params_; }

 private:
  LineParams params_;
};

/// Sinusoid about a straight axis: along-axis s = v τ, across-axis a sin(ω τ), rotated by `heading`.
struct SinusoidParams {
  double start_x = 0.0;       ///< [m]
  double start_y = 0.0;       ///< [m]
  double heading = 0.0;       ///< direction of the axis [rad]
  double axis_speed = 0.4;    ///< v > 0, speed along the axis [m/s]
  double amplitude = 0.3;     ///< a ≥ 0 [m]
  double angular_frequency = 1.5;  ///< ω ≥ 0 [rad/s]
  bool backward = false;      ///< driven in reverse gear (u2t < 0)
};

class SinusoidTrajectory final : public Trajectory {
 public:
  /// @throws std::invalid_argument if axis_speed ≤ 0 or amplitude/angular_frequency < 0.
  explicit SinusoidTrajectory(const SinusoidParams& params = {});
  ReferenceSample sample(double tau) const noexcept override;
  std::string describe() const override;
  const SinusoidParams& params() const { return params_; }

 private:
  SinusoidParams params_;
};

/// Figure eight (lemniscate of Gerono): x = c_x + a sin(ωτ), y = c_y + (a/2) sin(2ωτ).
/// Its speed aω·sqrt(cos²(ωτ) + cos²(2ωτ)) never vanishes, so u2t keeps its sign.
struct LemniscateParams {
  double center_x = 0.0;   ///< [m]
  double center_y = 0.0;   ///< [m]
  double size = 0.6;       ///< a > 0, half-width [m]
  double angular_frequency = 0.8;  ///< ω > 0 [rad/s]
  bool backward = false;   ///< driven in reverse gear (u2t < 0)
};

class LemniscateTrajectory final : public Trajectory {
 public:
  /// @throws std::invalid_argument if size or angular_frequency is not positive and finite.
  explicit LemniscateTrajectory(const LemniscateParams& params = {});
  ReferenceSample sample(double tau) const noexcept override;
  std::string describe() const override;
  const LemniscateParams& params() const { return params_; }

 private:
  LemniscateParams params_;
};

}  // namespace vfo
