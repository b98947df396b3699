// The vision system's end-to-end figure without the transport: the paper's Table 1 experiment (ground A,
// the circle, compensator ON/OFF every 20 s) with the pose of every frame taken from a rendered
// 640×480 image by the led3 detector, against the same experiment on the noise model
// (VisionSensor). Prints both runs' ratio_on_off (RMS true ‖e*‖ ON / OFF over t ≥ 0, lower is
// better) for both estimator kinds; the same through the programs over LCM (vfo-robot-sim --camera
// synthetic → vfo-vision → vfo-station): tools/vision_table1_lcm.py. The target: rendered within 10 % of the noise model.
//   vfo_vision_table1 [duration=80] [ground=A] [marker=led3]

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "vfo/config/experiment_config.hpp"
#include "vfo/sim/closed_loop.hpp"
#include "vfo/vision/marker_detector.hpp"
#include "vfo/vision/synthetic_camera.hpp"

namespace {

using namespace vfo;

/// Replaces each frame's pose by what the camera sees: render at the true pose, detect.
class RenderedCamera final : public FrameHook {
 public:
  RenderedCamera(const vision::VisionParams& v, std::uint64_t seed)
      : camera_(vision::make_camera_model(v)), detector_(camera_, v), synth_(camera_, v, params(seed)) {}
  void before_loop(VisionFrame& frame, const ClosedLoopStep& s) override {
    double omega = 0.0, speed = 0.0;
    if (s.index > 0) {
      const double T = 1.0 / 64.0, dth = s.q[0] - prev_[0], mid = prev_[0] + 0.5 * dth;
      omega = dth / T;
      speed = ((s.q[1] - prev_[1]) * std::cos(mid) + (s.q[2] - prev_[2]) * std::sin(mid)) / T;
    }
    prev_ = s.q;
    synth_.render_moving({s.q[0], s.q[1], s.q[2]}, omega, speed, static_cast<std::uint64_t>(s.index), image_);
    const vision::PoseDetection d = detector_.detect({image_.pixels.data(), image_.width, image_.height, image_.width});
    frame.t = s.t;
    frame.sequence = static_cast<std::uint64_t>(s.index);
    frame.valid = d.valid;
    frame.theta = d.valid ? d.theta : std::nan("");
    frame.x = d.valid ? d.x : std::nan("");
    frame.y = d.valid ? d.y : std::nan("");
    invalid_ += !d.valid;
    if (d.valid) worst_ = std::max(worst_, std::hypot(d.x - s.q[1], d.y - s.q[2]));
  }
  void after_loop(const ClosedLoopStep& s) override {
    if (s.t < 0.0) return;
    const double e = std::hypot(s.reference.x - s.q[1], s.reference.y - s.q[2]);
    (s.compensation ? on_ : off_) += e * e;
    (s.compensation ? n_on_ : n_off_) += 1;
  }
  double ratio_on_off() const { return std::sqrt(on_ / n_on_) / std::sqrt(off_ / n_off_); }
  double rms_on() const { return std::sqrt(on_ / n_on_); }
  double rms_off() const { return std::sqrt(off_ / n_off_); }
  long invalid_ = 0;
  double worst_ = 0.0;
  double on_ = 0, off_ = 0;
  long n_on_ = 0, n_off_ = 0;

 private:
  static vision::SyntheticCameraParams params(std::uint64_t seed) {
    vision::SyntheticCameraParams p;
    p.seed = seed;
    p.exposure_samples = 8;
    return p;
  }
  vision::CameraModel camera_;
  vision::MarkerDetector detector_;
  vision::SyntheticCamera synth_;
  vision::SyntheticFrame image_;
  Eigen::Vector3d prev_ = Eigen::Vector3d::Zero();
};

/// Only the ON and OFF sums (the noise-model run).
class Recorder final : public FrameHook {
 public:
  void after_loop(const ClosedLoopStep& s) override {
    if (s.t < 0.0) return;
    const double e = std::hypot(s.reference.x - s.q[1], s.reference.y - s.q[2]);
    (s.compensation ? on_ : off_) += e * e;
    (s.compensation ? n_on_ : n_off_) += 1;
  }
  double ratio_on_off() const { return std::sqrt(on_ / n_on_) / std::sqrt(off_ / n_off_); }
  double on_ = 0, off_ = 0;
  long n_on_ = 0, n_off_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 80.0;
  const std::string ground = argc > 2 ? argv[2] : "A";
  const std::string marker = argc > 3 ? argv[3] : "led3";
  int rc = 0;
  for (const char* kind : {"paper", "observer"}) {
    ExperimentConfig c = std::string(kind) == "paper" ? paper_experiment_config() : default_experiment_config();
    c.experiment.ground = ground_preset(ground);
    c.vision.marker = marker;
    c.vision.apriltag.size = 0.16;
    c.experiment.schedule.duration = duration;
    if (duration < 80.0) c.experiment.schedule.compensation_on = {{duration / 4, duration / 2}, {3 * duration / 4, duration}};
    const auto traj = make_trajectory(c.trajectory);
    Recorder noise;
    ClosedLoopSim a(traj, c.experiment, c.seed);
    a.run(&noise);
    RenderedCamera cam(c.vision, c.seed);
    ClosedLoopSim b(traj, c.experiment, c.seed);
    b.run(&cam);
    const double rel = cam.ratio_on_off() / noise.ratio_on_off() - 1.0;
    std::printf("{\"marker\": \"%s\", \"estimator\": \"%s\", \"ground\": \"%s\", \"duration\": %g, \"noise_model_ratio_on_off\": %.4f, "
                "\"rendered_ratio_on_off\": %.4f, \"relative_difference\": %.4f, \"rendered_rms_on\": %.5f, "
                "\"rendered_rms_off\": %.5f, \"rendered_invalid_frames\": %ld, \"rendered_worst_pose_error_m\": %.5f}\n",
                marker.c_str(), kind, ground.c_str(), duration, noise.ratio_on_off(), cam.ratio_on_off(), rel, cam.rms_on(), cam.rms_off(),
                cam.invalid_, cam.worst_);
    std::fflush(stdout);
    rc |= std::abs(rel) <= 0.10 ? 0 : 1;
  }
  return rc;
}
