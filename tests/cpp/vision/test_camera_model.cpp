#include "vfo/vision/camera_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "vfo/vision/rigid_fit.hpp"

namespace vfo::vision {
namespace {

// A camera_info file as ROS's camera_calibration writes it (no %YAML directive).
const char* kRosYaml = R"(image_width: 640
image_height: 480
camera_name: narrow_stereo
camera_matrix:
  rows: 3
  cols: 3
  data: [801.5, 0.0, 321.25, 0.0, 799.75, 238.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.21, 0.045, 0.0012, -0.0008, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [801.5, 0.0, 321.25, 0.0, 0.0, 799.75, 238.5, 0.0, 0.0, 0.0, 1.0, 0.0]
)";

TEST(CameraInfo, ParsesRosFileWithoutYamlDirective) {
  const CameraIntrinsics k = parse_camera_info(kRosYaml);
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(k.height, 480);
  EXPECT_DOUBLE_EQ(k.fx, 801.5);
  EXPECT_DOUBLE_EQ(k.fy, 799.75);
  EXPECT_DOUBLE_EQ(k.cx, 321.25);
  EXPECT_DOUBLE_EQ(k.cy, 238.5);
  EXPECT_DOUBLE_EQ(k.distortion[0], -0.21);
  EXPECT_DOUBLE_EQ(k.distortion[1], 0.045);
  EXPECT_DOUBLE_EQ(k.distortion[2], 0.0012);
  EXPECT_DOUBLE_EQ(k.distortion[3], -0.0008);
  EXPECT_DOUBLE_EQ(k.distortion[4], 0.0);
}

TEST(CameraInfo, WrittenYamlReadsBackExactly) {
  CameraIntrinsics k;
  k.fx = 812.123456789012;
  k.cy = 241.0000001;
  k.distortion = {-0.1, 0.02, 1e-4, -2e-4, 0.003};
  const CameraIntrinsics r = parse_camera_info(camera_info_yaml(k));
  EXPECT_EQ(r.fx, k.fx);
  EXPECT_EQ(r.cy, k.cy);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(r.distortion[i], k.distortion[i]);
}

TEST(CameraInfo, RejectsMissingKeysAndOtherModels) {
  std::string no_width = kRosYaml;
  no_width.replace(no_width.find("image_width: 640\n"), 17, "");
  EXPECT_THROW(parse_camera_info(no_width), std::invalid_argument);
  std::string other = kRosYaml;
  other.replace(other.find("plumb_bob"), 9, "equidistant");
  EXPECT_THROW(parse_camera_info(other), std::invalid_argument);
  std::string short_d = kRosYaml;
  short_d.replace(short_d.find("-0.21, "), 7, "");
  EXPECT_THROW(parse_camera_info(short_d), std::invalid_argument);
  EXPECT_THROW(read_camera_info("/nonexistent/camera.yaml"), std::invalid_argument);
}

TEST(CameraModel, DefaultLooksStraightDownFromTwoAndAHalfMetres) {
  const CameraModel cam(CameraIntrinsics{}, FloorPose{});
  EXPECT_NEAR(cam.center().z(), 2.5, 1e-12);
  EXPECT_NEAR(cam.center().x(), 0.0, 1e-12);
  // Floor origin at the principal point; floor +x to the image's right, floor +y up the image.
  const Eigen::Vector2d o = cam.project(Eigen::Vector3d(0, 0, 0));
  EXPECT_NEAR(o.x(), 319.5, 1e-9);
  EXPECT_NEAR(o.y(), 239.5, 1e-9);
  const Eigen::Vector2d px = cam.project(Eigen::Vector3d(1.0, 0.75, 0));
  EXPECT_NEAR(px.x(), 319.5 + 640.0 * 1.0 / 2.5, 1e-9);
  EXPECT_NEAR(px.y(), 239.5 - 640.0 * 0.75 / 2.5, 1e-9);
}

TEST(CameraModel, PixelsBackToThePlaneUnderStrongDistortion) {
  CameraIntrinsics k;
  k.distortion = {-0.25, 0.08, 0.001, -0.0015, -0.01};
  FloorPose pose;
  pose.rvec = {3.05, 0.08, -0.05};  // tilted a few degrees
  pose.tvec = {0.05, -0.03, 2.45};
  const CameraModel cam(k, pose);
  for (double x = -1.0; x <= 1.0; x += 0.25) {
    for (double y = -0.75; y <= 0.75; y += 0.25) {
      for (double h : {0.0, 0.12}) {
        const Eigen::Vector2d px = cam.project(Eigen::Vector3d(x, y, h));
        Eigen::Vector2d q;
        ASSERT_TRUE(cam.pixels_to_plane(&px, 1, h, &q));
        EXPECT_NEAR(q.x(), x, 1e-7) << x << " " << y;
        EXPECT_NEAR(q.y(), y, 1e-7) << x << " " << y;
      }
    }
  }
}

TEST(CameraModel, RejectsBadIntrinsics) {
  CameraIntrinsics k;
  k.fx = 0.0;
  EXPECT_THROW(CameraModel(k, FloorPose{}), std::invalid_argument);
  k = CameraIntrinsics{};
  k.width = 0;
  EXPECT_THROW(CameraModel(k, FloorPose{}), std::invalid_argument);
}

TEST(RigidFit, RecoversAKnownMotionExactly) {
  const Eigen::Vector2d m[3] = {{0.09, 0.0}, {-0.06, 0.06}, {0.0, -0.05}};
  const double th = 2.7, tx = -0.4, ty = 0.3;
  Eigen::Vector2d p[3];
  for (int i = 0; i < 3; ++i)
    p[i] = {std::cos(th) * m[i].x() - std::sin(th) * m[i].y() + tx, std::sin(th) * m[i].x() + std::cos(th) * m[i].y() + ty};
  const RigidFit2 f = fit_rigid_2d(m, p, 3);
  EXPECT_NEAR(f.theta, th, 1e-12);
  EXPECT_NEAR(f.x, tx, 1e-12);
  EXPECT_NEAR(f.y, ty, 1e-12);
  EXPECT_NEAR(f.residual, 0.0, 1e-12);
  // One point moved by d: the translation alone leaves residuals 2d/3, d/3, d/3 (RMS d·√2/3 =
  // 0.47 d); the best rotation lowers that, for this triangle not below 0.3 d.
  p[0].x() += 0.003;
  const RigidFit2 g = fit_rigid_2d(m, p, 3);
  EXPECT_GT(g.residual, 0.3 * 0.003);
  EXPECT_LT(g.residual, 0.5 * 0.003);
}

}  // namespace
}  // namespace vfo::vision
