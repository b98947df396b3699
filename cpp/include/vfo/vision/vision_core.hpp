#pragma once
/// @file
/// vfo-vision's core, transport-free: one camera frame in, one vision_pose_t out (utime = the
/// middle of the exposure, the frame's sequence, the pose or valid = 0, quality from the fit
/// residual), and the counters of what the detector made of the frames. No clock, no socket.

#include <array>
#include <cstdint>

#include "vfo/vision/detection.hpp"
#include "vfo/vision/marker_detector.hpp"
#include "vfo_lcm/vision_pose_t.hpp"

namespace vfo::vision {

struct VisionCounters {
  std::int64_t frames = 0;   ///< frames processed
  std::int64_t valid = 0;    ///< published with a pose
  std::int64_t invalid = 0;  ///< published with valid = 0
  std::array<std::int64_t, 8> by_status{};  ///< frames per DetectionStatus
};

class VisionCore {
 public:
  /// @throws std::invalid_argument naming the bad field.
  VisionCore(const CameraModel& camera, const VisionParams& params);

  /// The message for a frame captured at `capture_utime` [us] (its timestamp; the exposure's
  /// middle is capture_utime − exposure_latency). Never throws; allocates nothing but what the
  /// AprilTag library does.
  const vfo_lcm::vision_pose_t& process(const ImageView& image, std::int64_t capture_utime,
                                        std::int64_t sequence) noexcept;

  const vfo_lcm::vision_pose_t& message() const { return msg_; }
  const PoseDetection& detection() const { return detection_; }
  const VisionCounters& counters() const { return counters_; }
  MarkerDetector& detector() { return detector_; }

 private:
  MarkerDetector detector_;
  std::int64_t latency_us_;
  vfo_lcm::vision_pose_t msg_{};
  PoseDetection detection_{};
  VisionCounters counters_{};
};

}  // namespace vfo::vision
