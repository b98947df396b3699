#include "vfo/trajectory/trajectory.hpp"

#include <cmath>
#include <sstream>

#include "vfo/math/angles.hpp"
#include "vfo/util/validate.hpp"

namespace vfo {
namespace {

// Completes a sample from position derivatives: θ_t = arg(q̇_t*) (+π backwards),
// u1t = (ẋÿ − ẏẍ)/‖q̇‖², u2t = ±‖q̇‖.
ReferenceSample from_derivatives(double x, double y, double dx, double dy, double ddx, double ddy,
                                 bool backward) {
  ReferenceSample s;
  s.x = x;
  s.y = y;
  s.dx = dx;
  s.dy = dy;
  s.ddx = ddx;
  s.ddy = ddy;
  const double speed_sq = dx * dx + dy * dy;
  s.u2 = backward ? -std::sqrt(speed_sq) : std::sqrt(speed_sq);
  s.u1 = (dx * ddy - dy * ddx) / speed_sq;
  s.theta = wrap_angle(std::atan2(dy, dx) + (backward ? kPi : 0.0));
  return s;
}

const char* gear(bool backward) { return backward ? "backward" : "forward"; }

}  // namespace

CircleTrajectory::CircleTrajectory(const CircleParams& params) : params_(params) {
  require_positive("CircleParams.radius", params.radius);
  require_positive("CircleParams.speed", params.speed);
  require_finite("CircleParams.center_x", params.center_x);
  require_finite("CircleParams.center_y", params.center_y);
  require_finite("CircleParams.start_phase", params.start_phase);
}

ReferenceSample CircleTrajectory::sample(double tau) const noexcept {
  const double turn = params_.counterclockwise ? 1.0 : -1.0;
  const double rate = turn * params_.speed / params_.radius;  // φ̇ [rad/s]
  const double phase = params_.start_phase + rate * tau;
  const double c = std::cos(phase);
  const double s = std::sin(phase);
  const double r = params_.radius;
  ReferenceSample out;
  out.x = params_.center_x + r * c;
  out.y = params_.center_y + r * s;
  out.dx = -r * rate * s;
  out.dy = r * rate * c;
  out.ddx = -r * rate * rate * c;
  out.ddy = -r * rate * rate * s;
  out.u1 = rate;
  out.u2 = params_.backward ? -params_.speed : params_.speed;
  // Continuous heading: tangent direction φ ± π/2, plus π in reverse gear.
  out.theta = phase + turn * kPi / 2.0 + (params_.backward ? kPi : 0.0);
  return out;
}

std::string CircleTrajectory::describe() const {
  std::ostringstream os;
  os << "circle r=" << params_.radius << " m, v=" << params_.speed << " m/s, "
     << (params_.counterclockwise ? "ccw" : "cw") << ", " << gear(params_.backward);
  return os.str();
}

LineTrajectory::LineTrajectory(const LineParams& params) : params_(params) {
  require_positive("LineParams.speed", params.speed);
  require_finite("LineParams.start_x", params.start_x);
  require_finite("LineParams.start_y", params.start_y);
  require_finite("LineParams.heading", params.heading);
}

ReferenceSample LineTrajectory::sample(double tau) const noexcept {
  const double c = std::cos(params_.heading);
  const double s = std::sin(params_.heading);
  ReferenceSample out;
  out.x = params_.start_x + params_.speed * c * tau;
  out.y = params_.start_y + params_.speed * s * tau;
  out.dx = params_.speed * c;
  out.dy = params_.speed * s;
  out.u2 = params_.backward ? -params_.speed : params_.speed;
  out.theta = params_.heading + (params_.backward ? kPi : 0.0);
  return out;
}

std::string LineTrajectory::describe() const {
  std::ostringstream os;
  os << "line heading=" << params_.heading << " rad, v=" << params_.speed << " m/s, "
     << gear(params_.backward);
  return os.str();
}

SinusoidTrajectory::SinusoidTrajectory(const SinusoidParams& params) : params_(params) {
  require_positive("SinusoidParams.axis_speed", params.axis_speed);
  require_non_negative("SinusoidParams.amplitude", params.amplitude);
  require_non_negative("SinusoidParams.angular_frequency", params.angular_frequency);
  require_finite("SinusoidParams.start_x", params.start_x);
  require_finite("SinusoidParams.start_y", params.start_y);
  require_finite("SinusoidParams.heading", params.heading);
}

ReferenceSample SinusoidTrajectory::sample(double tau) const noexcept {
  const double w = params_.angular_frequency;
  const double a = params_.amplitude;
  // Axis frame: along = v τ, across = a sin(ωτ).
  const double along = params_.axis_speed * tau;
  const double d_along = params_.axis_speed;
  const double across = a * std::sin(w * tau);
  const double d_across = a * w * std::cos(w * tau);
  const double dd_across = -a * w * w * std::sin(w * tau);
  const double c = std::cos(params_.heading);
  const double s = std::sin(params_.heading);
  return from_derivatives(params_.start_x + c * along - s * across,
                          params_.start_y + s * along + c * across, c * d_along - s * d_across,
                          s * d_along + c * d_across, -s * dd_across, c * dd_across,
                          params_.backward);
}

std::string SinusoidTrajectory::describe() const {
  std::ostringstream os;
  os << "sinusoid v=" << params_.axis_speed << " m/s, a=" << params_.amplitude
     << " m, w=" << params_.angular_frequency << " rad/s, " << gear(params_.backward);
  return os.str();
}

LemniscateTrajectory::LemniscateTrajectory(const LemniscateParams& params) : params_(params) {
  require_positive("LemniscateParams.size", params.size);
  require_positive("LemniscateParams.angular_frequency", params.angular_frequency);
  require_finite("LemniscateParams.center_x", params.center_x);
  require_finite("LemniscateParams.center_y", params.center_y);
}

ReferenceSample LemniscateTrajectory::sample(double tau) const noexcept {
  const double a = params_.size;
  const double w = params_.angular_frequency;
  const double s1 = std::sin(w * tau);
  const double c1 = std::cos(w * tau);
  const double s2 = std::sin(2.0 * w * tau);
  const double c2 = std::cos(2.0 * w * tau);
  return from_derivatives(params_.center_x + a * s1, params_.center_y + 0.5 * a * s2,
                          a * w * c1, a * w * c2, -a * w * w * s1, -2.0 * a * w * w * s2,
                          params_.backward);
}

std::string LemniscateTrajectory::describe() const {
  std::ostringstream os;
  os << "lemniscate a=" << params_.size << " m, w=" << params_.angular_frequency << " rad/s, "
     << gear(params_.backward);
  return os.str();
}

}  // namespace vfo
