#include "vfo/vision/calibration.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "vfo/vision/apriltag_detector.hpp"

namespace vfo::vision {
namespace {

void validate(const Checkerboard& b) {
  if (b.columns < 2 || b.rows < 2) {
    throw std::invalid_argument("checkerboard needs >= 2 inner corners each way, got " + std::to_string(b.columns) +
                                "x" + std::to_string(b.rows));
  }
  if (!(b.square > 0.0) || !std::isfinite(b.square)) {
    throw std::invalid_argument("checkerboard square must be > 0, got " + std::to_string(b.square));
  }
}

cv::Mat as_mat(const ImageView& im) {
  return cv::Mat(im.height, im.width, CV_8UC1, const_cast<std::uint8_t*>(im.data), static_cast<std::size_t>(im.stride));
}

double reprojection_rms(const std::vector<cv::Point3d>& obj, const std::vector<cv::Point2d>& img, const cv::Matx33d& K,
                        const cv::Vec<double, 5>& D, const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  std::vector<cv::Point2d> re;
  cv::projectPoints(obj, rvec, tvec, K, D, re);
  double sq = 0.0;
  for (std::size_t i = 0; i < re.size(); ++i) {
    const cv::Point2d d = re[i] - img[i];
    sq += d.dot(d);
  }
  return std::sqrt(sq / static_cast<double>(re.size()));
}

// Every candidate of IPPE (planar: both of its solutions) and SQPnP, each refined by
// Levenberg–Marquardt; the lowest reprojection error wins. (A single solve can end at the wrong
// one: LM on a Rodrigues vector of angle π — a camera looking straight down — can diverge, and a
// symmetric point set has two plausible planar poses.)
FloorCalibration solve(const CameraIntrinsics& k, const std::vector<cv::Point3d>& obj,
                       const std::vector<cv::Point2d>& img, bool planar) {
  const cv::Matx33d K(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const cv::Vec<double, 5> D(k.distortion[0], k.distortion[1], k.distortion[2], k.distortion[3], k.distortion[4]);
  std::vector<std::pair<cv::Vec3d, cv::Vec3d>> candidates;
  for (const int method : {planar ? cv::SOLVEPNP_IPPE : cv::SOLVEPNP_ITERATIVE, cv::SOLVEPNP_SQPNP}) {
    std::vector<cv::Mat> rvecs, tvecs;
    try {
      cv::solvePnPGeneric(obj, img, K, D, rvecs, tvecs, false, static_cast<cv::SolvePnPMethod>(method));
    } catch (const cv::Exception&) {
      continue;
    }
    for (std::size_t i = 0; i < rvecs.size(); ++i) {
      candidates.emplace_back(cv::Vec3d(rvecs[i].reshape(1, 3)), cv::Vec3d(tvecs[i].reshape(1, 3)));
    }
  }
  if (candidates.empty()) throw std::invalid_argument("calibrate_floor: solvePnP found no pose");
  FloorCalibration best;
  best.rms = std::numeric_limits<double>::infinity();
  for (auto [rvec, tvec] : candidates) {
    for (int refine = 0; refine < 2; ++refine) {
      if (refine == 1) cv::solvePnPRefineLM(obj, img, K, D, rvec, tvec);
      const double rms = reprojection_rms(obj, img, K, D, rvec, tvec);
      if (rms < best.rms) {
        best.rms = rms;
        best.pose.rvec = {rvec[0], rvec[1], rvec[2]};
        best.pose.tvec = {tvec[0], tvec[1], tvec[2]};
      }
    }
  }
  return best;
}

}  // namespace

IntrinsicsCalibration calibrate_intrinsics(const std::vector<ImageView>& images, const Checkerboard& board) {
  validate(board);
  if (images.empty()) throw std::invalid_argument("calibrate_intrinsics: no images");
  const int w = images[0].width, h = images[0].height;
  std::vector<cv::Point3f> model;
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c < board.columns; ++c)
      model.emplace_back(static_cast<float>(c * board.square), static_cast<float>(r * board.square), 0.0f);
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<std::vector<cv::Point2f>> img;
  IntrinsicsCalibration out;
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (images[i].width != w || images[i].height != h || images[i].data == nullptr) {
      throw std::invalid_argument("calibrate_intrinsics: image " + std::to_string(i) + " is not " +
                                  std::to_string(w) + "x" + std::to_string(h));
    }
    const cv::Mat m = as_mat(images[i]);
    std::vector<cv::Point2f> corners;
    if (!cv::findChessboardCorners(m, cv::Size(board.columns, board.rows), corners,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      continue;
    }
    cv::cornerSubPix(m, corners, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 100, 1e-4));
    obj.push_back(model);
    img.push_back(corners);
    out.used.push_back(static_cast<int>(i));
  }
  out.images_used = static_cast<int>(img.size());
  if (out.images_used < 3) {
    throw std::invalid_argument("calibrate_intrinsics: the board was found in " + std::to_string(out.images_used) +
                                " images, 3 needed");
  }
  cv::Mat K, D;
  std::vector<cv::Mat> rv, tv;
  out.rms = cv::calibrateCamera(obj, img, cv::Size(w, h), K, D, rv, tv, 0,
                                cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  out.intrinsics.width = w;
  out.intrinsics.height = h;
  out.intrinsics.fx = K.at<double>(0, 0);
  out.intrinsics.fy = K.at<double>(1, 1);
  out.intrinsics.cx = K.at<double>(0, 2);
  out.intrinsics.cy = K.at<double>(1, 2);
  for (int i = 0; i < 5; ++i) out.intrinsics.distortion[i] = D.at<double>(0, i);
  return out;
}

FloorCalibration calibrate_floor_points(const CameraIntrinsics& k, const std::vector<Eigen::Vector3d>& floor_points,
                                        const std::vector<Eigen::Vector2d>& pixels) {
  vfo::vision::validate(k);
  if (floor_points.size() < 4 || floor_points.size() != pixels.size()) {
    throw std::invalid_argument("calibrate_floor: need >= 4 floor points with one pixel each, got " +
                                std::to_string(floor_points.size()) + " points and " + std::to_string(pixels.size()) +
                                " pixels");
  }
  std::vector<cv::Point3d> obj;
  std::vector<cv::Point2d> img;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    obj.emplace_back(floor_points[i].x(), floor_points[i].y(), floor_points[i].z());
    img.emplace_back(pixels[i].x(), pixels[i].y());
  }
  bool planar = true;
  for (const auto& p : floor_points) planar = planar && std::abs(p.z()) < 1e-12;
  return solve(k, obj, img, planar);
}

FloorCalibration calibrate_floor_apriltag(const CameraIntrinsics& k, const ImageView& image, const AprilTagParams& tag) {
  // The detector's own camera pose is irrelevant: only its corners are used.
  AprilTagParams p = tag;
  p.height = 0.0;
  p.max_residual = 1e9;
  AprilTagDetector det(CameraModel(k, FloorPose{}), p);
  const PoseDetection d = det.detect(image);
  if (d.status == DetectionStatus::kAmbiguous) throw std::invalid_argument("calibrate_floor: the tag was found twice");
  if (d.status != DetectionStatus::kOk && d.status != DetectionStatus::kRayMissed) {
    throw std::invalid_argument(std::string("calibrate_floor: tag not found (") + to_string(d.status) + ")");
  }
  const double h = 0.5 * tag.size;
  const double c = std::cos(tag.offset_yaw), s = std::sin(tag.offset_yaw);
  const Eigen::Vector2d t[4] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  std::vector<cv::Point3d> obj;
  std::vector<cv::Point2d> img;
  for (int i = 0; i < 4; ++i) {
    obj.emplace_back(tag.offset_x + c * t[i].x() - s * t[i].y(), tag.offset_y + s * t[i].x() + c * t[i].y(), 0.0);
    img.emplace_back(det.corners()[i].x(), det.corners()[i].y());
  }
  return solve(k, obj, img, true);
}

std::vector<std::uint8_t> render_checkerboard(const CameraIntrinsics& k, const FloorPose& board_pose,
                                              const Checkerboard& board, double noise, unsigned seed) {
  validate(board);
  const CameraModel cam(k, board_pose);
  const int w = k.width, h = k.height, ss = 4;
  // Sub-pixel rays: undistort the pixel grid once, interpolate inside each pixel.
  std::vector<Eigen::Vector2d> px(static_cast<std::size_t>(w + 1) * (h + 1)), xn(px.size());
  for (int y = 0; y <= h; ++y)
    for (int x = 0; x <= w; ++x) px[static_cast<std::size_t>(y) * (w + 1) + x] = {x - 0.5, y - 0.5};
  cam.undistort(px.data(), static_cast<int>(px.size()), xn.data());
  std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * h);
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, noise > 0.0 ? noise : 1.0);
  const double x_lo = -board.square, x_hi = board.columns * board.square;
  const double y_lo = -board.square, y_hi = board.rows * board.square;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const auto at = [&](int dx, int dy) { return xn[static_cast<std::size_t>(y + dy) * (w + 1) + x + dx]; };
      double sum = 0.0;
      for (int j = 0; j < ss; ++j) {
        for (int i = 0; i < ss; ++i) {
          const double a = (i + 0.5) / ss, b = (j + 0.5) / ss;
          const Eigen::Vector2d n = (1 - b) * ((1 - a) * at(0, 0) + a * at(1, 0)) + b * ((1 - a) * at(0, 1) + a * at(1, 1));
          Eigen::Vector2d q;
          double v = 40.0;  // beyond the board: a dark room
          if (cam.normalised_to_plane(n, 0.0, q)) {
            if (q.x() >= x_lo - board.square && q.x() <= x_hi + board.square && q.y() >= y_lo - board.square &&
                q.y() <= y_hi + board.square) {
              v = 230.0;  // white margin
              if (q.x() >= x_lo && q.x() < x_hi && q.y() >= y_lo && q.y() < y_hi) {
                const long cx = static_cast<long>(std::floor(q.x() / board.square));
                const long cy = static_cast<long>(std::floor(q.y() / board.square));
                if (((cx + cy) & 1) == 0) v = 20.0;
              }
            }
          }
          sum += v;
        }
      }
      const double value = sum / (ss * ss) + (noise > 0.0 ? normal(rng) : 0.0);
      out[static_cast<std::size_t>(y) * w + x] = static_cast<std::uint8_t>(std::clamp(std::lround(value), 0L, 255L));
    }
  }
  return out;
}

}  // namespace vfo::vision
