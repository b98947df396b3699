#include "vfo/vision/synthetic_camera.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

extern "C" {
#include <apriltag/apriltag.h>
}

#include "vfo/util/validate.hpp"
#include "vfo/vision/apriltag_family.hpp"

namespace vfo::vision {

void validate(const SyntheticCameraParams& p) {
  require_positive("synthetic.led_sigma", p.led_sigma);
  require_non_negative("synthetic.led_peak", p.led_peak);
  require_positive("synthetic.bloom_sigma", p.bloom_sigma);
  require_non_negative("synthetic.bloom_fraction", p.bloom_fraction);
  require_in_range("synthetic.floor_level", p.floor_level, 0.0, 255.0);
  require_non_negative("synthetic.texture_amplitude", p.texture_amplitude);
  require_in_range("synthetic.plate_level", p.plate_level, 0.0, 255.0);
  require_non_negative("synthetic.plate_length", p.plate_length);
  require_non_negative("synthetic.plate_width", p.plate_width);
  require_in_range("synthetic.tag_white", p.tag_white, 0.0, 255.0);
  require_in_range("synthetic.tag_black", p.tag_black, 0.0, 255.0);
  if (p.tag_supersampling < 1 || p.tag_supersampling > 8) {
    throw std::invalid_argument("synthetic.tag_supersampling must be in [1, 8], got " +
                                std::to_string(p.tag_supersampling));
  }
  require_non_negative("synthetic.read_noise", p.read_noise);
  require_positive("synthetic.shot_gain", p.shot_gain);
  if (p.exposure_samples < 1 || p.exposure_samples > 256) {
    throw std::invalid_argument("synthetic.exposure_samples must be in [1, 256], got " +
                                std::to_string(p.exposure_samples));
  }
  require_in_range("synthetic.reflection_probability", p.reflection_probability, 0.0, 1.0);
  require_in_range("synthetic.distractor_probability", p.distractor_probability, 0.0, 1.0);
  require_in_range("synthetic.occlusion_probability", p.occlusion_probability, 0.0, 1.0);
  require_in_range("synthetic.drop_probability", p.drop_probability, 0.0, 1.0);
  if (!(p.field_x_min < p.field_x_max) || !(p.field_y_min < p.field_y_max)) {
    throw std::invalid_argument("synthetic field: x_min < x_max and y_min < y_max required");
  }
}

std::vector<Pose2> exposure_poses(const Pose2& mid, double omega, double v, double exposure, int n) {
  std::vector<Pose2> out(static_cast<std::size_t>(std::max(n, 1)));
  for (int k = 0; k < static_cast<int>(out.size()); ++k) {
    const double t = (n <= 1) ? 0.0 : ((k + 0.5) / n - 0.5) * exposure;
    Pose2 p;
    p.theta = mid.theta + omega * t;
    if (std::abs(omega) < 1e-9) {
      p.x = mid.x + v * t * std::cos(mid.theta);
      p.y = mid.y + v * t * std::sin(mid.theta);
    } else {
      p.x = mid.x + v / omega * (std::sin(p.theta) - std::sin(mid.theta));
      p.y = mid.y - v / omega * (std::cos(p.theta) - std::cos(mid.theta));
    }
    out[static_cast<std::size_t>(k)] = p;
  }
  return out;
}

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// A fixed speckle value in [-1, 1] for a floor cell.
double speckle(long long i, long long j) {
  const std::uint64_t h = splitmix64(static_cast<std::uint64_t>(i) * 0x100000001B3ull ^ static_cast<std::uint64_t>(j));
  return (static_cast<double>(h >> 11) / 9007199254740992.0) * 2.0 - 1.0;
}

constexpr std::size_t kNoiseTable = 1u << 20;

/// ∫ over [a, b] of the unit-mass Gaussian of σ centred at 0.
inline double gauss_interval(double a, double b, double inv_sigma_sqrt2) {
  return 0.5 * (std::erf(b * inv_sigma_sqrt2) - std::erf(a * inv_sigma_sqrt2));
}

/// Adds a pixel-integrated Gaussian of total `mass` at (u, v).
void add_spot(std::vector<float>& acc, int w, int h, double u, double v, double sigma, double mass) {
  const int r = static_cast<int>(std::ceil(4.0 * sigma)) + 1;
  const int x0 = std::max(0, static_cast<int>(std::floor(u)) - r), x1 = std::min(w - 1, static_cast<int>(std::floor(u)) + r);
  const int y0 = std::max(0, static_cast<int>(std::floor(v)) - r), y1 = std::min(h - 1, static_cast<int>(std::floor(v)) + r);
  if (x0 > x1 || y0 > y1) return;
  const double k = 1.0 / (sigma * std::sqrt(2.0));
  double gx[64], gy[64];
  const int nx = std::min(64, x1 - x0 + 1), ny = std::min(64, y1 - y0 + 1);
  for (int i = 0; i < nx; ++i) gx[i] = gauss_interval(x0 + i - 0.5 - u, x0 + i + 0.5 - u, k);
  for (int j = 0; j < ny; ++j) gy[j] = gauss_interval(y0 + j - 0.5 - v, y0 + j + 0.5 - v, k);
  for (int j = 0; j < ny; ++j) {
    float* row = acc.data() + static_cast<std::size_t>(y0 + j) * w + x0;
    const double m = mass * gy[j];
    for (int i = 0; i < nx; ++i) row[i] += static_cast<float>(m * gx[i]);
  }
}

}  // namespace

SyntheticCamera::SyntheticCamera(const CameraModel& camera, const VisionParams& vision,
                                 const SyntheticCameraParams& params)
    : camera_(camera), vision_(vision), params_(params) {
  validate(vision_);
  validate(params_);
  w_ = camera_.intrinsics().width;
  h_ = camera_.intrinsics().height;
  const std::size_t n = static_cast<std::size_t>(w_) * h_;
  // The ray of every pixel centre, once: the floor, the plate and the tag are drawn through them.
  std::vector<Eigen::Vector2d> px(n), xn(n);
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x) px[static_cast<std::size_t>(y) * w_ + x] = {double(x), double(y)};
  camera_.undistort(px.data(), static_cast<int>(n), xn.data());
  rays_.resize(n);
  floor_.resize(n);
  const Eigen::Matrix3d Rt = camera_.rotation().transpose();
  const Eigen::Vector3d c = camera_.center();
  const double amp = params_.texture_amplitude;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = Rt * Eigen::Vector3d(xn[i].x(), xn[i].y(), 1.0);
    rays_[i] = d.cast<float>();
    double value = params_.floor_level;
    const double s = -c.z() / d.z();
    if (s > 0.0 && std::isfinite(s)) {
      const double X = c.x() + s * d.x(), Y = c.y() + s * d.y();
      // Boards 0.15 m wide with grain, and 5 mm speckle.
      value += amp * (0.4 * std::sin(2.0 * M_PI * X / 0.15) * std::sin(2.0 * M_PI * Y / 0.6 + 1.0) +
                      0.2 * std::sin(2.0 * M_PI * (X + 0.3 * Y) / 0.011) +
                      0.4 * speckle(static_cast<long long>(std::floor(X / 0.005)),
                                    static_cast<long long>(std::floor(Y / 0.005))));
    }
    floor_[i] = static_cast<float>(value);
  }
  acc_.resize(n);
  noise_table_.resize(kNoiseTable);
  std::mt19937_64 rng(splitmix64(params_.seed ^ 0xA5A5A5A5ull));
  std::normal_distribution<double> normal(0.0, 1.0);
  for (auto& z : noise_table_) z = static_cast<float>(normal(rng));

  if (vision_.marker == "apriltag") {
    const AprilTagFamilyPtr fam = make_apriltag_family(vision_.apriltag.family);
    tag_cells_ = vision::tag_cells(*fam, vision_.apriltag.id);
    const TagLayout l = tag_layout(*fam);
    tag_total_width_ = l.total_width;
    tag_border_start_ = l.border_start;
    tag_width_at_border_ = l.width_at_border;
  }
}

Eigen::Vector3d SyntheticCamera::ray(double u, double v) const {
  u = std::clamp(u, 0.0, double(w_ - 1));
  v = std::clamp(v, 0.0, double(h_ - 1));
  const int x0 = std::min(static_cast<int>(u), w_ - 2), y0 = std::min(static_cast<int>(v), h_ - 2);
  const double a = u - x0, b = v - y0;
  const auto at = [&](int x, int y) { return rays_[static_cast<std::size_t>(y) * w_ + x].cast<double>(); };
  return (1 - b) * ((1 - a) * at(x0, y0) + a * at(x0 + 1, y0)) + b * ((1 - a) * at(x0, y0 + 1) + a * at(x0 + 1, y0 + 1));
}

double SyntheticCamera::scene_on_marker_plane(const Eigen::Vector2d& q) const {
  // q in the robot frame. -1: neither tag nor plate (the floor shows).
  if (tag_total_width_ > 0) {
    // The tag (its white quiet zone included) lies on the plate and may overhang it.
    const AprilTagParams& t = vision_.apriltag;
    const double c = std::cos(t.offset_yaw), s = std::sin(t.offset_yaw);
    const double dx = q.x() - t.offset_x, dy = q.y() - t.offset_y;
    const double tx = c * dx + s * dy, ty = -s * dx + c * dy;  // tag frame: x right, y up
    const double cell = t.size / tag_width_at_border_;
    const double col = tx / cell + 0.5 * tag_total_width_, row = -ty / cell + 0.5 * tag_total_width_;
    if (col >= 0.0 && row >= 0.0 && col < tag_total_width_ && row < tag_total_width_) {
      const int ci = static_cast<int>(col), ri = static_cast<int>(row);
      return tag_cells_[static_cast<std::size_t>(ri) * tag_total_width_ + ci] ? params_.tag_white : params_.tag_black;
    }
  }
  if (std::abs(q.x()) > 0.5 * params_.plate_length || std::abs(q.y()) > 0.5 * params_.plate_width) return -1.0;
  return params_.plate_level;
}

void SyntheticCamera::render_moving(const Pose2& mid, double omega, double v, std::uint64_t index, SyntheticFrame& out) {
  const int n = vision_.exposure_time > 0.0 ? params_.exposure_samples : 1;
  const auto poses = exposure_poses(mid, omega, v, vision_.exposure_time, n);
  render(poses.data(), static_cast<int>(poses.size()), index, out);
}

void SyntheticCamera::render(const Pose2* poses, int np, std::uint64_t index, SyntheticFrame& out) {
  const std::size_t n = static_cast<std::size_t>(w_) * h_;
  out.width = w_;
  out.height = h_;
  out.index = index;
  out.pixels.resize(n);
  std::mt19937_64 rng(splitmix64(params_.seed * 0x9E3779B97F4A7C15ull + index));
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  out.dropped = uni(rng) < params_.drop_probability;
  out.reflection = uni(rng) < params_.reflection_probability;
  out.distractor = uni(rng) < params_.distractor_probability;
  const bool cover = uni(rng) < params_.occlusion_probability;
  out.occluded = cover;
  if (out.dropped || np < 1) return;

  std::copy(floor_.begin(), floor_.end(), acc_.begin());
  const bool led = tag_total_width_ == 0;
  const double plate_h = led ? vision_.led3.height : vision_.apriltag.height;
  const Eigen::Vector3d c = camera_.center();

  // The plate (and the tag on it), averaged over the exposure's poses and sub-pixels.
  double r_plate = 0.5 * std::hypot(params_.plate_length, params_.plate_width);
  if (!led) {
    const auto& t = vision_.apriltag;
    const double tag_r = 0.5 * std::sqrt(2.0) * t.size * tag_total_width_ / tag_width_at_border_;
    r_plate = std::max(r_plate, std::hypot(t.offset_x, t.offset_y) + tag_r);
  }
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < np; ++k) {
    for (int sx = -1; sx <= 1; sx += 2)
      for (int sy = -1; sy <= 1; sy += 2) {
        const double a = poses[k].theta;
        const double qx = sx * r_plate, qy = sy * r_plate;
        corners.emplace_back(poses[k].x + std::cos(a) * qx - std::sin(a) * qy,
                             poses[k].y + std::sin(a) * qx + std::cos(a) * qy, plate_h);
      }
  }
  const auto cpx = camera_.project(corners);
  double u0 = 1e18, u1 = -1e18, v0 = 1e18, v1 = -1e18;
  for (const auto& p : cpx) {
    u0 = std::min(u0, p.x());
    u1 = std::max(u1, p.x());
    v0 = std::min(v0, p.y());
    v1 = std::max(v1, p.y());
  }
  const int bx0 = std::max(0, static_cast<int>(std::floor(u0)) - 2), bx1 = std::min(w_ - 1, static_cast<int>(std::ceil(u1)) + 2);
  const int by0 = std::max(0, static_cast<int>(std::floor(v0)) - 2), by1 = std::min(h_ - 1, static_cast<int>(std::ceil(v1)) + 2);
  const int ss = led ? 1 : params_.tag_supersampling;
  std::vector<double> cs(np), sn(np);
  for (int k = 0; k < np; ++k) {
    cs[k] = std::cos(poses[k].theta);
    sn[k] = std::sin(poses[k].theta);
  }
  for (int y = by0; y <= by1; ++y) {
    for (int x = bx0; x <= bx1; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w_ + x;
      double sum = 0.0;
      int count = 0;
      for (int jy = 0; jy < ss; ++jy) {
        for (int jx = 0; jx < ss; ++jx) {
          const Eigen::Vector3d d = ss == 1 ? rays_[i].cast<double>()
                                            : ray(x - 0.5 + (jx + 0.5) / ss, y - 0.5 + (jy + 0.5) / ss);
          const double s = (plate_h - c.z()) / d.z();
          const double X = c.x() + s * d.x(), Y = c.y() + s * d.y();
          for (int k = 0; k < np; ++k) {
            const double dx = X - poses[k].x, dy = Y - poses[k].y;
            const double value = scene_on_marker_plane({cs[k] * dx + sn[k] * dy, -sn[k] * dx + cs[k] * dy});
            sum += value < 0.0 ? floor_[i] : value;
            ++count;
          }
        }
      }
      acc_[i] = static_cast<float>(sum / count);
    }
  }

  // LEDs: every LED at every pose through cv::projectPoints, a spot of 1/np of the light each.
  std::vector<Eigen::Vector2d> led_px;
  if (led) {
    std::vector<Eigen::Vector3d> pts;
    for (int k = 0; k < np; ++k)
      for (const auto& [lx, ly] : vision_.led3.leds)
        pts.emplace_back(poses[k].x + cs[k] * lx - sn[k] * ly, poses[k].y + sn[k] * lx + cs[k] * ly, vision_.led3.height);
    led_px = camera_.project(pts);
    const double mass = params_.led_peak * 2.0 * M_PI * params_.led_sigma * params_.led_sigma / np;
    const double bloom = params_.led_peak * params_.bloom_fraction * 2.0 * M_PI * params_.bloom_sigma *
                         params_.bloom_sigma / np;
    for (const auto& p : led_px) {
      add_spot(acc_, w_, h_, p.x(), p.y(), params_.led_sigma, mass);
      if (bloom > 0.0) add_spot(acc_, w_, h_, p.x(), p.y(), params_.bloom_sigma, bloom);
    }
  }

  const auto field_point = [&]() {
    return Eigen::Vector3d(params_.field_x_min + uni(rng) * (params_.field_x_max - params_.field_x_min),
                           params_.field_y_min + uni(rng) * (params_.field_y_max - params_.field_y_min), 0.0);
  };
  // Where extra light fell: a frame with extra light over a marker feature counts as occluded.
  std::vector<Eigen::Vector2d> extra_spots;
  double extra_radius = 0.0;
  if (out.reflection) {
    // A ceiling light's reflection: wide and bright enough to cross the threshold at its core.
    const Eigen::Vector2d p = camera_.project(field_point());
    const double sigma = 2.0 + 2.0 * uni(rng);
    add_spot(acc_, w_, h_, p.x(), p.y(), sigma, (150.0 + 150.0 * uni(rng)) * 2.0 * M_PI * sigma * sigma);
    extra_spots.push_back(p);
    extra_radius = std::max(extra_radius, 4.0 * sigma);
  }
  if (out.distractor) {
    // An LED-like blob on the floor: anywhere on the field, or (half the time) close to the
    // robot, where it can stand in for a hidden LED.
    Eigen::Vector3d q = field_point();
    if (uni(rng) < 0.5) {
      const double a = 2.0 * M_PI * uni(rng), r = 0.12 + 0.23 * uni(rng);
      q = {poses[np / 2].x + r * std::cos(a), poses[np / 2].y + r * std::sin(a), 0.0};
    }
    const Eigen::Vector2d p = camera_.project(q);
    add_spot(acc_, w_, h_, p.x(), p.y(), params_.led_sigma,
             params_.led_peak * 2.0 * M_PI * params_.led_sigma * params_.led_sigma);
    extra_spots.push_back(p);
  }
  if (led) {
    const double clear = std::max(extra_radius, 4.0 * params_.led_sigma) + 4.0 * params_.led_sigma + 3.0;
    for (const auto& e : extra_spots)
      for (const auto& p : led_px) out.occluded = out.occluded || (e - p).norm() < clear;
  }
  if (cover) {
    // A dark disc (a cable, a hand) over one LED or over a part of the tag, partly or fully.
    Eigen::Vector2d centre;
    double radius;
    if (led) {
      const int which = static_cast<int>(uni(rng) * 3.0) % 3;
      centre = led_px[static_cast<std::size_t>((np / 2) * 3 + which)];
      radius = 1.0 + 5.0 * uni(rng);
      const double a = 2.0 * M_PI * uni(rng), r = radius * 1.2 * uni(rng);
      centre += Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
    } else {
      const auto& t = vision_.apriltag;
      const double a = 2.0 * M_PI * uni(rng), r = 0.7 * t.size * uni(rng);
      const Pose2& m = poses[np / 2];
      const double qx = t.offset_x + r * std::cos(a), qy = t.offset_y + r * std::sin(a);
      centre = camera_.project(Eigen::Vector3d(m.x + std::cos(m.theta) * qx - std::sin(m.theta) * qy,
                                               m.y + std::sin(m.theta) * qx + std::cos(m.theta) * qy, plate_h));
      radius = 2.0 + 8.0 * uni(rng);
    }
    const int x0 = std::max(0, static_cast<int>(centre.x() - radius) - 1), x1 = std::min(w_ - 1, static_cast<int>(centre.x() + radius) + 1);
    const int y0 = std::max(0, static_cast<int>(centre.y() - radius) - 1), y1 = std::min(h_ - 1, static_cast<int>(centre.y() + radius) + 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (std::hypot(x - centre.x(), y - centre.y()) <= radius) acc_[static_cast<std::size_t>(y) * w_ + x] = 15.0f;
  }

  // Shot + read noise from a table of standard normals read at a per-frame offset and stride.
  const std::size_t offset = rng() % kNoiseTable;
  const std::size_t stride = (rng() % 1000) * 2 + 1;
  std::size_t j = offset;
  const double read2 = params_.read_noise * params_.read_noise, inv_gain = 1.0 / params_.shot_gain;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = std::max(0.0, static_cast<double>(acc_[i]));
    const double noisy = s + std::sqrt(s * inv_gain + read2) * noise_table_[j];
    j = (j + stride) & (kNoiseTable - 1);
    out.pixels[i] = static_cast<std::uint8_t>(std::clamp(std::lround(noisy), 0L, 255L));
  }
}

}  // namespace vfo::vision
