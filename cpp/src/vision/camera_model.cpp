#include "vfo/vision/camera_model.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/persistence.hpp>

#include "vfo/util/validate.hpp"

namespace vfo::vision {

void validate(const CameraIntrinsics& k) {
  if (k.width < 1 || k.width > 100000) {
    throw std::invalid_argument("camera image_width must be in [1, 100000], got " + std::to_string(k.width));
  }
  if (k.height < 1 || k.height > 100000) {
    throw std::invalid_argument("camera image_height must be in [1, 100000], got " + std::to_string(k.height));
  }
  require_positive("camera fx", k.fx);
  require_positive("camera fy", k.fy);
  require_finite("camera cx", k.cx);
  require_finite("camera cy", k.cy);
  for (int i = 0; i < 5; ++i) require_finite("camera distortion[" + std::to_string(i) + "]", k.distortion[i]);
}

namespace {

std::vector<double> read_matrix(const cv::FileNode& root, const char* key, int rows, int cols) {
  const cv::FileNode node = root[key];
  if (node.empty() || !node.isMap()) throw std::invalid_argument(std::string("camera_info: missing mapping ") + key);
  const cv::FileNode r = node["rows"], c = node["cols"], data = node["data"];
  if (r.empty() || c.empty() || data.empty() || !data.isSeq()) {
    throw std::invalid_argument(std::string("camera_info: ") + key + " needs rows, cols and data");
  }
  const int nr = static_cast<int>(r), nc = static_cast<int>(c);
  if (nr != rows || nc != cols || static_cast<int>(data.size()) != rows * cols) {
    std::ostringstream os;
    os << "camera_info: " << key << " must be " << rows << "x" << cols << " with " << rows * cols
       << " data, got " << nr << "x" << nc << " with " << data.size();
    throw std::invalid_argument(os.str());
  }
  std::vector<double> out;
  for (const auto& e : data) {
    if (!e.isReal() && !e.isInt()) throw std::invalid_argument(std::string("camera_info: ") + key + " data must be numbers");
    out.push_back(static_cast<double>(e));
  }
  return out;
}

int read_int(const cv::FileNode& root, const char* key) {
  const cv::FileNode n = root[key];
  if (n.empty() || !n.isInt()) throw std::invalid_argument(std::string("camera_info: missing integer ") + key);
  return static_cast<int>(n);
}

}  // namespace

CameraIntrinsics parse_camera_info(const std::string& yaml_text) {
  // OpenCV's YAML reader wants its "%YAML:1.0" directive; ROS files have none (or "%YAML 1.2"
  // style directives it cannot read): drop any directive line and give it its own.
  std::istringstream in(yaml_text);
  std::string line, body = "%YAML:1.0\n---\n";
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '%') continue;
    if (line == "---") continue;
    body += line + "\n";
  }
  cv::FileStorage fs;
  try {
    fs.open(body, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception& e) {
    throw std::invalid_argument(std::string("camera_info: YAML parse error: ") + e.what());
  }
  if (!fs.isOpened()) throw std::invalid_argument("camera_info: YAML parse error");
  const cv::FileNode root = fs.root();
  CameraIntrinsics k;
  k.width = read_int(root, "image_width");
  k.height = read_int(root, "image_height");
  const auto K = read_matrix(root, "camera_matrix", 3, 3);
  if (K[1] != 0.0 || K[3] != 0.0 || K[6] != 0.0 || K[7] != 0.0 || K[8] != 1.0) {
    throw std::invalid_argument("camera_info: camera_matrix must be [fx 0 cx; 0 fy cy; 0 0 1]");
  }
  k.fx = K[0];
  k.cx = K[2];
  k.fy = K[4];
  k.cy = K[5];
  const cv::FileNode model = root["distortion_model"];
  if (model.empty() || !model.isString()) throw std::invalid_argument("camera_info: missing distortion_model");
  const std::string name = static_cast<std::string>(model);
  if (name != "plumb_bob") {
    throw std::invalid_argument("camera_info: distortion_model must be plumb_bob, got '" + name + "'");
  }
  const auto D = read_matrix(root, "distortion_coefficients", 1, 5);
  for (int i = 0; i < 5; ++i) k.distortion[i] = D[i];
  validate(k);
  return k;
}

CameraIntrinsics read_camera_info(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument("camera_info: cannot read file '" + path + "'");
  std::ostringstream ss;
  ss << f.rdbuf();
  try {
    return parse_camera_info(ss.str());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

std::string camera_info_yaml(const CameraIntrinsics& k, const std::string& camera_name) {
  std::ostringstream os;
  os << std::setprecision(17);
  const auto row = [&](std::initializer_list<double> v) {
    os << "[";
    bool first = true;
    for (double x : v) {
      os << (first ? "" : ", ") << x;
      first = false;
    }
    os << "]\n";
  };
  os << "image_width: " << k.width << "\nimage_height: " << k.height << "\ncamera_name: " << camera_name
     << "\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: ";
  row({k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0});
  os << "distortion_model: plumb_bob\ndistortion_coefficients:\n  rows: 1\n  cols: 5\n  data: ";
  row({k.distortion[0], k.distortion[1], k.distortion[2], k.distortion[3], k.distortion[4]});
  os << "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: ";
  row({1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0});
  os << "projection_matrix:\n  rows: 3\n  cols: 4\n  data: ";
  row({k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0});
  return os.str();
}

CameraModel::CameraModel(const CameraIntrinsics& intrinsics, const FloorPose& pose)
    : k_(intrinsics), pose_(pose) {
  validate(k_);
  for (int i = 0; i < 3; ++i) {
    require_finite("camera rvec[" + std::to_string(i) + "]", pose.rvec[i]);
    require_finite("camera tvec[" + std::to_string(i) + "]", pose.tvec[i]);
  }
  cv::Matx33d R;
  cv::Rodrigues(cv::Vec3d(pose.rvec[0], pose.rvec[1], pose.rvec[2]), R);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_(r, c) = R(r, c);
  center_ = -R_.transpose() * pose.tvec;
  K_ = cv::Matx33d(k_.fx, 0.0, k_.cx, 0.0, k_.fy, k_.cy, 0.0, 0.0, 1.0);
  D_ = cv::Vec<double, 5>(k_.distortion[0], k_.distortion[1], k_.distortion[2], k_.distortion[3],
                          k_.distortion[4]);
}

std::vector<Eigen::Vector2d> CameraModel::project(const std::vector<Eigen::Vector3d>& points_floor) const {
  std::vector<Eigen::Vector2d> out(points_floor.size());
  if (points_floor.empty()) return out;
  std::vector<cv::Point3d> obj(points_floor.size());
  for (std::size_t i = 0; i < obj.size(); ++i) obj[i] = {points_floor[i].x(), points_floor[i].y(), points_floor[i].z()};
  std::vector<cv::Point2d> img;
  cv::projectPoints(obj, cv::Vec3d(pose_.rvec[0], pose_.rvec[1], pose_.rvec[2]),
                    cv::Vec3d(pose_.tvec[0], pose_.tvec[1], pose_.tvec[2]), K_, D_, img);
  for (std::size_t i = 0; i < img.size(); ++i) out[i] = {img[i].x, img[i].y};
  return out;
}

Eigen::Vector2d CameraModel::project(const Eigen::Vector3d& point_floor) const {
  return project(std::vector<Eigen::Vector3d>{point_floor})[0];
}

void CameraModel::undistort(const Eigen::Vector2d* pixels, int n, Eigen::Vector2d* normalised) const {
  if (n <= 0) return;
  // Eigen::Vector2d is two packed doubles: the buffers are CV_64FC2 matrices in place.
  static_assert(sizeof(Eigen::Vector2d) == 2 * sizeof(double));
  const cv::Mat src(n, 1, CV_64FC2, const_cast<Eigen::Vector2d*>(pixels));
  cv::Mat dst(n, 1, CV_64FC2, normalised);
  cv::undistortPoints(src, dst, K_, D_, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
}

bool CameraModel::normalised_to_plane(const Eigen::Vector2d& normalised, double height, Eigen::Vector2d& out) const {
  const Eigen::Vector3d d = R_.transpose() * Eigen::Vector3d(normalised.x(), normalised.y(), 1.0);
  const double s = (height - center_.z()) / d.z();
  if (!(std::abs(d.z()) > 1e-12) || !(s > 0.0) || !std::isfinite(s)) {
    out.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  out = center_.head<2>() + s * d.head<2>();
  return true;
}

bool CameraModel::pixels_to_plane(const Eigen::Vector2d* pixels, int n, double height, Eigen::Vector2d* out) const {
  undistort(pixels, n, out);
  bool all = true;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d xn = out[i];
    all = normalised_to_plane(xn, height, out[i]) && all;
  }
  return all;
}

}  // namespace vfo::vision
