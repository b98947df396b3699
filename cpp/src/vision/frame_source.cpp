#include "vfo/vision/frame_source.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace vfo::vision {
namespace {

std::int64_t wall_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void to_gray(const cv::Mat& raw, cv::Mat& gray) {
  if (raw.channels() == 3) {
    cv::cvtColor(raw, gray, cv::COLOR_BGR2GRAY);
  } else if (raw.channels() == 4) {
    cv::cvtColor(raw, gray, cv::COLOR_BGRA2GRAY);
  } else if (raw.depth() != CV_8U) {
    raw.convertTo(gray, CV_8U);
  } else {
    raw.copyTo(gray);
  }
}

}  // namespace

VideoCaptureSource::VideoCaptureSource(const FrameSourceOptions& o, std::int64_t start_utime)
    : options_(o), start_utime_(start_utime) {
  if (o.kind == "v4l2") {
    const bool index = !o.path.empty() && std::all_of(o.path.begin(), o.path.end(), ::isdigit);
    if (index) {
      cap_.open(std::stoi(o.path), cv::CAP_V4L2);
    } else {
      cap_.open(o.path.empty() ? std::string("/dev/video0") : o.path, cv::CAP_V4L2);
    }
    if (!cap_.isOpened()) throw std::invalid_argument("v4l2: cannot open camera '" + o.path + "'");
    if (o.width > 0) cap_.set(cv::CAP_PROP_FRAME_WIDTH, o.width);
    if (o.height > 0) cap_.set(cv::CAP_PROP_FRAME_HEIGHT, o.height);
    if (o.fps > 0.0) cap_.set(cv::CAP_PROP_FPS, o.fps);
    if (o.exposure >= 0.0) {
      cap_.set(cv::CAP_PROP_AUTO_EXPOSURE, 1);  // V4L2: 1 = manual
      cap_.set(cv::CAP_PROP_EXPOSURE, o.exposure);
    }
  } else {
    if (!std::filesystem::is_regular_file(o.path)) throw std::invalid_argument("video: no file '" + o.path + "'");
    cap_.open(o.path);
    if (!cap_.isOpened()) throw std::invalid_argument("video: cannot open file '" + o.path + "'");
    const double file_fps = cap_.get(cv::CAP_PROP_FPS);
    fps_ = o.fps > 0.0 ? o.fps : (file_fps > 0.0 ? file_fps : 64.0);
  }
}

bool VideoCaptureSource::next(CapturedFrame& out) {
  if (!cap_.read(raw_) || raw_.empty()) return false;
  out.utime = options_.kind == "v4l2" ? wall_utime() : start_utime_ + std::llround(sequence_ * 1e6 / fps_);
  to_gray(raw_, out.gray);
  out.sequence = sequence_++;
  return true;
}

ImageFolderSource::ImageFolderSource(const FrameSourceOptions& o, std::int64_t start_utime)
    : start_utime_(start_utime), fps_(o.fps > 0.0 ? o.fps : 64.0) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(o.path, ec)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext == ".png" || ext == ".pgm" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" ||
        ext == ".tiff") {
      files_.push_back(e.path().string());
    }
  }
  if (ec || files_.empty()) throw std::invalid_argument("images: no image in folder '" + o.path + "'");
  std::sort(files_.begin(), files_.end());
}

bool ImageFolderSource::next(CapturedFrame& out) {
  if (index_ >= files_.size()) return false;
  out.gray = read_gray_image(files_[index_]);
  out.utime = start_utime_ + std::llround(static_cast<double>(index_) * 1e6 / fps_);
  out.sequence = static_cast<std::int64_t>(index_++);
  return true;
}

std::unique_ptr<FrameSource> make_frame_source(const FrameSourceOptions& o, std::int64_t start_utime) {
  if (o.kind == "v4l2" || o.kind == "video") return std::make_unique<VideoCaptureSource>(o, start_utime);
  if (o.kind == "images") return std::make_unique<ImageFolderSource>(o, start_utime);
  throw std::invalid_argument("frame source: unknown kind '" + o.kind + "' (v4l2 | video | images | synthetic)");
}

cv::Mat read_gray_image(const std::string& path) {
  cv::Mat m = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (m.empty()) throw std::invalid_argument("cannot read image '" + path + "'");
  return m;
}

}  // namespace vfo::vision
