#include "vfo/vision/vision_params.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "vfo/util/validate.hpp"

namespace vfo::vision {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

template <std::size_t N>
bool one_of(const std::string& s, const std::array<const char*, N>& choices) {
  return std::any_of(choices.begin(), choices.end(), [&](const char* c) { return s == c; });
}

}  // namespace

void validate(const Led3Params& p) {
  if (p.leds.size() != 3) {
    std::ostringstream os;
    os << "vision.leds must hold 3 LED positions, got " << p.leds.size();
    fail(os.str());
  }
  for (const auto& [x, y] : p.leds) {
    require_finite("vision.leds x", x);
    require_finite("vision.leds y", y);
  }
  const auto side = [&](int i, int j) {
    return std::hypot(p.leds[i].first - p.leds[j].first, p.leds[i].second - p.leds[j].second);
  };
  const double s[3] = {side(1, 2), side(0, 2), side(0, 1)};
  require_finite("vision.side_tolerance", p.side_tolerance);
  require_positive("vision.side_tolerance", p.side_tolerance);
  const double smallest = std::min({s[0], s[1], s[2]});
  if (!(smallest > 4.0 * p.side_tolerance)) {
    std::ostringstream os;
    os << "vision.leds: shortest side " << smallest << " m must exceed 4 side_tolerance ("
       << 4.0 * p.side_tolerance << " m)";
    fail(os.str());
  }
  // The LEDs are told apart by their side lengths: any two must differ by more than twice the
  // tolerance, or a triangle would match the model in two ways.
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      if (!(std::abs(s[i] - s[j]) > 2.0 * p.side_tolerance)) {
        std::ostringstream os;
        os << "vision.leds: sides " << s[i] << " m and " << s[j]
           << " m differ by less than 2 side_tolerance (" << 2.0 * p.side_tolerance
           << " m): the triangle must be asymmetric";
        fail(os.str());
      }
    }
  }
  require_in_range("vision.height", p.height, -10.0, 10.0);
  require_in_range("vision.threshold", p.threshold, 1.0, 255.0);
  if (p.min_area < 1) fail("vision.min_area must be >= 1, got " + std::to_string(p.min_area));
  if (p.max_area < p.min_area) {
    fail("vision.max_area must be >= min_area (" + std::to_string(p.min_area) + "), got " +
         std::to_string(p.max_area));
  }
  require_positive("vision.max_residual", p.max_residual);
}

void validate(const AprilTagParams& p) {
  if (!one_of(p.family, kAprilTagFamilies)) fail("vision.family: unknown AprilTag family '" + p.family + "'");
  if (p.id < 0) fail("vision.id must be >= 0, got " + std::to_string(p.id));
  require_positive("vision.size", p.size);
  require_in_range("vision.height", p.height, -10.0, 10.0);
  require_finite("vision.offset_x", p.offset_x);
  require_finite("vision.offset_y", p.offset_y);
  require_finite("vision.offset_yaw", p.offset_yaw);
  if (p.max_hamming < 0 || p.max_hamming > 3) {
    fail("vision.max_hamming must be in [0, 3], got " + std::to_string(p.max_hamming));
  }
  require_in_range("vision.decimate", p.decimate, 1.0, 8.0);
  require_positive("vision.max_residual", p.max_residual);
}

void validate(const VisionParams& p) {
  for (int i = 0; i < 3; ++i) {
    require_finite("vision.rvec[" + std::to_string(i) + "]", p.rvec[i]);
    require_finite("vision.tvec[" + std::to_string(i) + "]", p.tvec[i]);
  }
  if (!one_of(p.marker, kMarkerKinds)) fail("vision.marker: unknown marker kind '" + p.marker + "'");
  if (p.marker == "led3") validate(p.led3);
  if (p.marker == "apriltag") validate(p.apriltag);
  require_in_range("vision.exposure_time", p.exposure_time, 0.0, 1.0);
  require_in_range("vision.exposure_latency", p.exposure_latency, -1.0, 1.0);
}

}  // namespace vfo::vision
