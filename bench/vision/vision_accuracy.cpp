// The vision system's "no wrong pose" figure over many frames: the paper's circle (r = 0.3 m, 0.93 m/s,
// 5 ms exposure, 64 Hz) at places over the field, with reflections, a fourth LED-like blob,
// occluders and dropped frames. Prints the frames delivered, the valid frames more than 5 mm off
// (must be 0), the share of unoccluded frames that are valid (≥ 99.9 %; a reflection spot that
// falls on the marker is no occluder here), the share of clear frames (neither an occluder nor a
// reflection in the frame) that are valid, and the error spread.
//   vfo_vision_accuracy [frames=100000] [marker=led3] [seed=1] [decimate] [max_hamming] [first=0]
// decimate and max_hamming: the apriltag detector's (default: the library's defaults); first: the
// first frame's index (frames are independent: a long run can be split over processes).

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "vfo/vision/marker_detector.hpp"
#include "vfo/vision/reference_camera.hpp"
#include "vfo/vision/synthetic_camera.hpp"

int main(int argc, char** argv) {
  using namespace vfo::vision;
  const long n = argc > 1 ? std::atol(argv[1]) : 100000;
  VisionParams v = reference_vision(argc > 2 ? argv[2] : "led3");
  v.apriltag.size = 0.16;
  if (argc > 4) v.apriltag.decimate = std::atof(argv[4]);
  if (argc > 5) v.apriltag.max_hamming = std::atoi(argv[5]);
  const long first = argc > 6 ? std::atol(argv[6]) : 0;  // frames first .. first + frames - 1
  const CameraModel camera = reference_camera();
  SyntheticCameraParams sp;
  sp.seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
  sp.exposure_samples = v.marker == "led3" ? 16 : 4;
  sp.reflection_probability = 0.3;
  sp.distractor_probability = v.marker == "led3" ? 0.3 : 0.0;
  sp.occlusion_probability = 0.2;
  sp.drop_probability = 0.05;
  SyntheticCamera cam(camera, v, sp);
  MarkerDetector det(camera, v);
  SyntheticFrame f;
  long delivered = 0, wrong = 0, unoccluded = 0, unoccluded_valid = 0, valid = 0, clear = 0, clear_valid = 0;
  double sx = 0, sxx = 0, st = 0, stt = 0, worst = 0;
  // The figures so far: one JSON line (on stderr every 5000 frames, so that a long run that is
  // stopped early still has its counts; on stdout at the end).
  const auto report = [&](std::FILE* to, long frames) {
    std::fprintf(to, "{\"marker\": \"%s\", \"decimate\": %g, \"max_hamming\": %d, \"first\": %ld, \"frames\": %ld, \"delivered\": %ld, \"valid\": %ld, "
                 "\"wrong_over_5mm\": %ld, \"worst_error_m\": %.6g, \"unoccluded\": %ld, \"unoccluded_valid_fraction\": %.6f, "
                 "\"clear\": %ld, \"clear_valid_fraction\": %.6f, \"position_rms_m\": %.6g, \"theta_rms_rad\": %.6g}\n",
                 v.marker.c_str(), v.apriltag.decimate, v.apriltag.max_hamming, first, frames, delivered, valid, wrong, worst, unoccluded,
                 unoccluded > 0 ? static_cast<double>(unoccluded_valid) / unoccluded : 0.0, clear,
                 clear > 0 ? static_cast<double>(clear_valid) / clear : 0.0,
                 valid > 0 ? std::sqrt(sxx / (2.0 * valid)) : 0.0, valid > 0 ? std::sqrt(stt / valid) : 0.0);
    std::fflush(to);
  };
  const double w = 0.93 / 0.3;
  for (long i = first; i < first + n; ++i) {
    if (i > first && (i - first) % 5000 == 0) report(stderr, i - first);
    // A new circle centre every 640 frames (10 s), over the field.
    const long lap = i / 640;
    const double cx = -0.6 + 1.2 * std::fmod(0.618034 * lap, 1.0), cy = -0.35 + 0.7 * std::fmod(0.414214 * lap, 1.0);
    const double t = i / 64.0;
    const Pose2 truth{w * t + M_PI / 2, cx + 0.3 * std::cos(w * t), cy + 0.3 * std::sin(w * t)};
    cam.render_moving(truth, w, 0.93, static_cast<std::uint64_t>(i), f);
    if (f.dropped) continue;
    ++delivered;
    const PoseDetection d = det.detect({f.pixels.data(), f.width, f.height, f.width});
    if (!f.occluded && !f.reflection) {  // neither the occluder nor the reflection spot in the frame
      ++clear;
      clear_valid += d.valid;
    }
    if (!f.occluded) {
      ++unoccluded;
      unoccluded_valid += d.valid;
      // The first few unoccluded frames without a pose, for a person to look at (vfo vision render --index).
      if (!d.valid && unoccluded - unoccluded_valid <= 20)
        std::fprintf(stderr, "unoccluded frame %ld invalid: %s (truth %.4f %.4f %.4f)\n", i, to_string(d.status), truth.theta,
                     truth.x, truth.y);
    }
    if (!d.valid) continue;
    ++valid;
    const double ex = d.x - truth.x, ey = d.y - truth.y, e = std::hypot(ex, ey);
    const double eth = std::remainder(d.theta - truth.theta, 2 * M_PI);
    worst = std::max(worst, e);
    wrong += e > 0.005;
    sx += ex + ey;
    sxx += ex * ex + ey * ey;
    st += eth;
    stt += eth * eth;
  }
  report(stdout, n);
  return wrong == 0 ? 0 : 1;
}
