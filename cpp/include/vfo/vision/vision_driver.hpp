#pragma once
/// @file
/// The LCM side of vfo-vision: frames from a FrameSource (V4L2, video file, image folder) or
/// rendered by the synthetic camera from the true poses that `vfo-robot-sim --camera synthetic`
/// publishes on the truth channel; each frame through VisionCore; vision_pose_t out on the
/// vision channel (the station's input, unchanged). This class moves bytes and reads clocks;
/// the decisions are VisionCore's. Frame-in → VISION_POSE-out latencies are recorded.

#include <csignal>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vfo/config/experiment_config.hpp"
#include "vfo/lcm/auth.hpp"
#include "vfo/vision/frame_source.hpp"
#include "vfo/vision/synthetic_camera.hpp"
#include "vfo/vision/vision_core.hpp"

struct _lcm_t;
struct _lcm_recv_buf_t;

namespace vfo::vision {

struct VisionDriverOptions {
  LcmConfig lcm{};
  std::string source = "synthetic";            ///< synthetic | v4l2 | video | images
  FrameSourceOptions frames{};                 ///< v4l2 | video | images
  std::string truth_channel = "VISION_TRUTH";  ///< synthetic: true poses from vfo-robot-sim
  SyntheticCameraParams synthetic{};           ///< synthetic: the rendering
  double pace = 0.0;          ///< video/images: frames per second of wall time (0: unpaced)
  std::int64_t start_utime = 0;  ///< video/images: utime of frame 0 [us]
  double print_period = 1.0;  ///< status line on stderr [s]; ≤ 0: none
  std::string latency_report; ///< JSON latency statistics written here on exit ("" : none)
  std::size_t latency_capacity = 1u << 20;
};

class VisionDriver {
 public:
  /// @throws std::invalid_argument on a bad option, std::runtime_error if LCM cannot open.
  VisionDriver(VisionCore& core, const VisionDriverOptions& options);
  ~VisionDriver();
  VisionDriver(const VisionDriver&) = delete;
  VisionDriver& operator=(const VisionDriver&) = delete;

  /// Runs until `stop_flag` is set (or a file source ends). Returns the exit code (1: LCM error,
  /// 2: the latency report could not be written).
  int run(const volatile std::sig_atomic_t& stop_flag);

  /// Frame available → message published [s].
  const std::vector<double>& latencies() const { return latencies_; }
  std::int64_t dropped() const { return dropped_; }

 private:
  static void on_truth(const _lcm_recv_buf_t* rbuf, const char* channel, void* user);
  void render_truth(const vfo_lcm::vision_pose_t& truth);
  void publish(const ImageView& image, std::int64_t utime, std::int64_t sequence, double t_in);
  void print_line() const;
  bool write_latency_report() const;

  VisionCore& core_;
  VisionDriverOptions options_;
  _lcm_t* lcm_ = nullptr;
  std::optional<LcmSigner> signer_;
  std::unique_ptr<FrameSource> frames_;
  std::unique_ptr<SyntheticCamera> synthetic_;
  SyntheticFrame rendered_;
  CapturedFrame captured_;
  std::optional<vfo_lcm::vision_pose_t> last_truth_;
  std::vector<std::uint8_t> buffer_;
  std::vector<double> latencies_;
  std::int64_t dropped_ = 0;
  std::int64_t truths_ = 0;
};

}  // namespace vfo::vision
