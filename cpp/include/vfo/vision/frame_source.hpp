#pragma once
/// @file
/// Where vfo-vision's frames come from: a V4L2 camera or a video file (one cv::VideoCapture
/// path: a file exercises the camera's code), or a folder of images. Frames are converted to
/// 8-bit gray. (The synthetic camera is driven by the truth channel: VisionDriver.)

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace vfo::vision {

struct FrameSourceOptions {
  std::string kind = "v4l2";  ///< v4l2 | video | images
  std::string path;           ///< v4l2: device (/dev/video0) or index ("0"); video: file; images: folder
  int width = 0;              ///< v4l2: requested size [px] (0: the device's)
  int height = 0;             ///< [px]
  double fps = 0.0;           ///< v4l2: requested rate; video/images: frame rate of the timestamps (0: file's, else 64) [Hz]
  double exposure = -1.0;     ///< v4l2: manual exposure in the driver's units (< 0: automatic)
};

/// One frame: gray pixels and its capture time.
struct CapturedFrame {
  cv::Mat gray;                 ///< CV_8UC1
  std::int64_t utime = 0;       ///< [us] capture timestamp (v4l2: wall clock; files: index / fps)
  std::int64_t sequence = 0;    ///< frame number from 0
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// The next frame; false at the end (files) or on a read error.
  virtual bool next(CapturedFrame& out) = 0;
};

/// cv::VideoCapture: a V4L2 device (kind v4l2) or a video file (kind video).
class VideoCaptureSource final : public FrameSource {
 public:
  /// @throws std::invalid_argument if the device or file cannot be opened.
  explicit VideoCaptureSource(const FrameSourceOptions& options, std::int64_t start_utime = 0);
  bool next(CapturedFrame& out) override;

 private:
  FrameSourceOptions options_;
  cv::VideoCapture cap_;
  cv::Mat raw_;
  std::int64_t start_utime_;
  std::int64_t sequence_ = 0;
  double fps_ = 64.0;
};

/// The images of a folder (png, pgm, jpg, bmp, tif), in name order.
class ImageFolderSource final : public FrameSource {
 public:
  /// @throws std::invalid_argument if the folder has no image.
  explicit ImageFolderSource(const FrameSourceOptions& options, std::int64_t start_utime = 0);
  bool next(CapturedFrame& out) override;
  const std::vector<std::string>& files() const { return files_; }

 private:
  std::vector<std::string> files_;
  std::size_t index_ = 0;
  std::int64_t start_utime_;
  double fps_;
};

/// @throws std::invalid_argument for an unknown kind or a source that cannot be opened.
std::unique_ptr<FrameSource> make_frame_source(const FrameSourceOptions& options, std::int64_t start_utime = 0);

/// Reads an image file as 8-bit gray. @throws std::invalid_argument if it cannot.
cv::Mat read_gray_image(const std::string& path);

}  // namespace vfo::vision
