#pragma once
/// @file
/// Angle helpers: wrapping, the continuous Atan2c of eq. (13), and an unwrapper for measured θ.

namespace vfo {

/// π to double precision.
inline constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle to (−π, π].
double wrap_angle(double angle);  // [rad]

/// Continuous four-quadrant arctangent, Atan2c of eq. (13): the branch of atan2(y, x)
/// nearest to `previous`, so that a stream of calls returns a continuous angle in ℝ.
/// For x = y = 0 it returns `previous` (the direction is undefined there).
double atan2c(double y, double x, double previous);  // [rad]

/// Turns a stream of wrapped angles (each in (−π, π]) into a continuous one by assuming
/// that consecutive samples differ by less than π.
class AngleUnwrapper {
 public:
  /// Returns the continuous angle nearest to the previous output; the first call returns
  /// `wrapped` itself. A non-finite input is returned unchanged and leaves the state alone.
  double unwrap(double wrapped);  // [rad]
  /// Forgets the history: the next call starts a new stream.
  void reset() { initialised_ = false; }
  bool initialised() const { return initialised_; }
  double last() const { return last_; }  // [rad]

 private:
  bool initialised_ = false;
  double last_ = 0.0;  // [rad]
};

}  // namespace vfo
