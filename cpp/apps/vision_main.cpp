// vfo-vision: the overhead camera of the paper's Fig. 3 on LCM. Frames from a V4L2 camera, a
// video file, a folder of images, or rendered by the synthetic camera from the true poses of
// `vfo-robot-sim --camera synthetic`; the [vision] marker located in each; vision_pose_t out on
// VISION_POSE, so vfo-station runs unchanged. This program parses options and wires.

#include <csignal>
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "vfo/config/experiment_config.hpp"
#include "vfo/vision/marker_detector.hpp"
#include "vfo/vision/vision_driver.hpp"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vfo-vision: overhead camera → marker pose → VISION_POSE on LCM"};
  app.set_version_flag("--version", "vfo-vision " VFO_VERSION);
  std::string config_path, url, vision_channel;
  vfo::vision::VisionDriverOptions o;
  std::int64_t seed = -1;
  bool quiet = false;
  app.add_option("--config", config_path, "TOML configuration ([vision], [lcm])");
  app.add_option("--url", url, "LCM URL (default [lcm] url)");
  app.add_option("--vision-channel", vision_channel, "channel of the poses (default [lcm] vision_channel)");
  app.add_option("--source", o.source, "synthetic | v4l2 | video | images")
      ->check(CLI::IsMember({"synthetic", "v4l2", "video", "images"}))->capture_default_str();
  app.add_option("--path,--device", o.frames.path, "v4l2: device or index; video: file; images: folder");
  app.add_option("--width", o.frames.width, "v4l2: frame width [px]");
  app.add_option("--height", o.frames.height, "v4l2: frame height [px]");
  app.add_option("--fps", o.frames.fps, "v4l2: frame rate; video/images: timestamp rate [Hz]");
  app.add_option("--exposure", o.frames.exposure, "v4l2: manual exposure (driver units; < 0 automatic)");
  app.add_option("--pace", o.pace, "video/images: frames per second of wall time (0: unpaced)");
  app.add_option("--start-utime", o.start_utime, "video/images: utime of frame 0 [us]");
  app.add_option("--truth-channel", o.truth_channel, "synthetic: true poses of vfo-robot-sim --camera synthetic")
      ->capture_default_str();
  app.add_option("--seed", seed, "synthetic: seed of the rendering noise (default [experiment] seed)");
  app.add_option("--reflection-probability", o.synthetic.reflection_probability, "synthetic: per frame");
  app.add_option("--distractor-probability", o.synthetic.distractor_probability, "synthetic: per frame");
  app.add_option("--occlusion-probability", o.synthetic.occlusion_probability, "synthetic: per frame");
  app.add_option("--drop-probability", o.synthetic.drop_probability, "synthetic: per frame");
  app.add_option("--latency-report", o.latency_report, "JSON latency statistics written here on exit");
  app.add_flag("-q,--quiet", quiet, "no status line");
  CLI11_PARSE(app, argc, argv);
  try {
    const vfo::ExperimentConfig config =
        config_path.empty() ? vfo::default_experiment_config() : vfo::load_experiment_config_file(config_path);
    o.lcm = config.lcm;
    if (!url.empty()) o.lcm.url = url;
    if (!vision_channel.empty()) o.lcm.vision_channel = vision_channel;
    o.synthetic.seed = seed >= 0 ? static_cast<std::uint64_t>(seed) : config.seed;
    o.print_period = quiet ? 0.0 : 1.0;
    vfo::vision::VisionCore core(vfo::vision::make_camera_model(config.vision), config.vision);
    vfo::vision::VisionDriver driver(core, o);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    if (!quiet) {
      std::fprintf(stderr, "[vfo-vision] %s: %s -> %s, marker %s\n", o.lcm.url.c_str(),
                   o.source == "synthetic" ? o.truth_channel.c_str() : o.source.c_str(),
                   o.lcm.vision_channel.c_str(), config.vision.marker.c_str());
    }
    return driver.run(g_stop);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vfo-vision: %s\n", e.what());
    return 2;
  }
}
