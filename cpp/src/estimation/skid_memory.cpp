#include "vfo/estimation/skid_memory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "vfo/util/validate.hpp"

namespace vfo {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr int kMaxCellsPerSide = 4096;
constexpr int kMaxHeadingBins = 64;
constexpr double kNegligibleWeight = 1e-12;  // [passes]

}  // namespace

void validate(const LearningParams& p) {
  require_in_range("LearningParams.cell_size", p.cell_size, 1e-3, 10.0);
  require_in_range("LearningParams.extent", p.extent, p.cell_size, 1e3);
  if (p.extent / p.cell_size > kMaxCellsPerSide - 1) {
    throw std::invalid_argument("LearningParams.extent / cell_size must be at most " +
                                std::to_string(kMaxCellsPerSide - 1) + " cells, got " +
                                std::to_string(p.extent / p.cell_size));
  }
  if (p.heading_bins < 1 || p.heading_bins > kMaxHeadingBins) {
    throw std::invalid_argument("LearningParams.heading_bins must be in [1, 64], got " +
                                std::to_string(p.heading_bins));
  }
  require_in_range("LearningParams.lead", p.lead, 0.0, 10.0);
  require_in_range("LearningParams.learning_gain", p.learning_gain, 0.0, 10.0);
  require_in_range("LearningParams.q_length", p.q_length, 0.0, 10.0);
  require_in_range("LearningParams.forgetting", p.forgetting, 0.0, 0.999);
  require_in_range("LearningParams.smoothing_window", p.smoothing_window, 1e-3, 1.0);
  require_in_range("LearningParams.sliding_angle", p.sliding_angle, 1e-3, 1.5);
  require_in_range("LearningParams.slide_weight", p.slide_weight, 0.0, 1.0);
  require_in_range("LearningParams.pass_gap", p.pass_gap, 0.0, 1e3);
  require_in_range("LearningParams.settle", p.settle, 0.0, 1e3);
  require_in_range("LearningParams.distrust", p.distrust, 0.0, 1e3);
  require_in_range("LearningParams.memory_passes", p.memory_passes, 1e-3, 1e6);
  require_in_range("LearningParams.confident_passes", p.confident_passes, 1e-3, p.memory_passes);
  require_in_range("LearningParams.max_share", p.max_share, 0.0, 1.0);
  require_in_range("LearningParams.max_correction", p.max_correction, 0.0, 100.0);
}

SkidMemory::SkidMemory(const LearningParams& params, double centre_x, double centre_y) : params_(params) {
  validate(params);
  require_finite("SkidMemory centre_x", centre_x);
  require_finite("SkidMemory centre_y", centre_y);
  const int n = static_cast<int>(std::lround(params.extent / params.cell_size)) + 1;
  resize_grid(centre_x, centre_y, params.cell_size, n, params.heading_bins);
  if (!params.map_file.empty()) load(params.map_file);
}

void SkidMemory::set_grid(double cx, double cy, double cell, int n, int nh) noexcept {
  cx_ = cx;
  cy_ = cy;
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  n_ = n;
  nh_ = nh;
  bins_per_radian_ = nh / kTwoPi;
  inv_bins_ = 1.0 / nh;
  inv_confident_ = 1.0 / params_.confident_passes;
}

void SkidMemory::resize_grid(double cx, double cy, double cell, int n, int nh) {
  set_grid(cx, cy, cell, n, nh);
  cells_.assign(static_cast<std::size_t>(n) * n * nh, Cell{});
}

void SkidMemory::clear() noexcept {
  std::fill(cells_.begin(), cells_.end(), Cell{});
  epoch_ = 0;
}

bool SkidMemory::locate(const Eigen::Vector3d& pose, Place& c) const noexcept {
  // A heading beyond 1e9 rad (≈ 1.6e8 turns) is no heading: its wrap below would lose the bins.
  if (!pose.allFinite() || !(std::abs(pose[0]) < 1e9)) return false;
  const double half = 0.5 * (n_ - 1);
  const double fx = (pose[1] - cx_) * inv_cell_ + half;
  const double fy = (pose[2] - cy_) * inv_cell_ + half;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < n_ - 1 && fy < n_ - 1)) return false;
  // The heading in bins, wrapped to [0, bins) (a rounding to exactly `bins` wraps to bin 0 below).
  double fh = pose[0] * bins_per_radian_;
  // floor() by truncation (exact below 2^53 turns; |turns| < 1.6e8 here): cheaper than the libm call
  // without SSE4.1.
  const double turns = fh * inv_bins_;
  double whole = static_cast<double>(static_cast<std::int64_t>(turns));
  if (whole > turns) whole -= 1.0;
  fh -= nh_ * whole;
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  int ih0 = static_cast<int>(fh);
  const double ax = fx - ix, ay = fy - iy, ah = fh - ih0;
  if (ih0 >= nh_) ih0 -= nh_;  // fh rounded to exactly nh_
  const int ih1 = ih0 + 1 == nh_ ? 0 : ih0 + 1;
  c.ax = ax;
  c.ay = ay;
  c.ah = ah;
  int k = 0;
  for (int dh = 0; dh < 2; ++dh) {
    const int ih = dh == 0 ? ih0 : ih1;
    const double wh = dh == 0 ? 1.0 - ah : ah;
    for (int dy = 0; dy < 2; ++dy) {
      const double wy = dy == 0 ? 1.0 - ay : ay;
      for (int dx = 0; dx < 2; ++dx) {
        const double wx = dx == 0 ? 1.0 - ax : ax;
        c.index[k] = (ih * n_ + iy + dy) * n_ + ix + dx;
        c.weight[k] = wx * wy * wh;
        ++k;
      }
    }
  }
  return true;
}

void SkidMemory::commit(Cell& cell) const noexcept {
  cell.w += cell.wp;
  cell.s[0] += cell.sp[0];
  cell.s[1] += cell.sp[1];
  cell.wp = cell.sp[0] = cell.sp[1] = 0.0;
  if (cell.w > params_.memory_passes) {
    const double scale = params_.memory_passes / cell.w;
    cell.w = params_.memory_passes;
    cell.s[0] *= scale;
    cell.s[1] *= scale;
  }
}

void SkidMemory::commit_all() noexcept { ++epoch_; }

void SkidMemory::update(const Eigen::Vector3d& pose, const Eigen::Vector2d& value, double distance, double odometer,
                        double weight) noexcept {
  Place c;
  if (locate(pose, c)) update(c, value, distance, odometer, weight);
}

void SkidMemory::update(const Place& c, const Eigen::Vector2d& value, double distance, double odometer,
                        double weight) noexcept {
  if (!(value.allFinite() && std::isfinite(distance) && distance > 0.0 && std::isfinite(odometer) && weight > 0.0 &&
        weight <= 1.0)) {
    return;
  }
  const double dt = std::min(distance / cell_, 1.0) * weight;  // passes; a jump of more than a cell counts one
  for (int k = 0; k < 8; ++k) {
    const double w = c.weight[k] * dt;
    if (w <= 0.0) continue;
    Cell& cell = cells_[static_cast<std::size_t>(c.index[k])];
    if (earlier_pass(cell, odometer)) commit(cell);
    cell.wp += w;
    cell.sp[0] += w * value[0];
    cell.sp[1] += w * value[1];
    cell.mark = odometer;
    cell.epoch = epoch_;
  }
}

void SkidMemory::discount(const Eigen::Vector3d& pose, double factor) noexcept {
  Place c;
  if (locate(pose, c)) discount(c, factor);
}

void SkidMemory::discount(const Place& c, double factor) noexcept {
  if (!(factor >= 0.0 && factor < 1.0)) return;
  for (int k = 0; k < 8; ++k) {
    Cell& cell = cells_[static_cast<std::size_t>(c.index[k])];
    if (cell.wp > 0.0 && cell.epoch != epoch_) commit(cell);
    const double scale = 1.0 - (1.0 - factor) * c.weight[k];
    cell.w *= scale;
    cell.s[0] *= scale;
    cell.s[1] *= scale;
    // A weight this small is nothing (query() needs 1e-9): cleared, so that repeated discounts
    // never leave subnormal numbers behind (each costs ~100 cycles in every later sum).
    if (cell.w < kNegligibleWeight) cell.w = cell.s[0] = cell.s[1] = 0.0;
  }
}

SkidMemorySample SkidMemory::query(const Eigen::Vector3d& pose, double odometer) const noexcept {
  Place c;
  if (!locate(pose, c)) return {};
  return query(c, odometer);
}

SkidMemorySample SkidMemory::query(const Place& c, double odometer, const Eigen::Vector3d* motion) const noexcept {
  SkidMemorySample out;
  // Each corner's weight and sum with what an earlier pass under way taught it (as commit()
  // would add it, the cap included); what this pass is learning is not used before it is over.
  double wk[8], s0k[8], s1k[8];
  double w = 0.0, s0 = 0.0, s1 = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Cell& cell = cells_[static_cast<std::size_t>(c.index[k])];
    double cw = cell.w, cs0 = cell.s[0], cs1 = cell.s[1];
    if (earlier_pass(cell, odometer)) {
      cw += cell.wp;
      cs0 += cell.sp[0];
      cs1 += cell.sp[1];
      if (cw > params_.memory_passes) {
        const double scale = params_.memory_passes / cw;
        cw = params_.memory_passes;
        cs0 *= scale;
        cs1 *= scale;
      }
    }
    wk[k] = cw;
    s0k[k] = cs0;
    s1k[k] = cs1;
    w += c.weight[k] * cw;
    s0 += c.weight[k] * cs0;
    s1 += c.weight[k] * cs1;
  }
  if (!(w > 1e-9)) return out;
  const double inv_w = 1.0 / w;
  out.value = Eigen::Vector2d(s0 * inv_w, s1 * inv_w);
  out.confidence = params_.max_share * std::min(1.0, w * inv_confident_);
  if (motion == nullptr) return out;
  // d/dt of the trilinear weights along the motion: ∂w_k/∂a = ±(product of the other two factors),
  // a = x/cell, y/cell, θ·bins/2π.
  const double rx = (*motion)[1] * inv_cell_, ry = (*motion)[2] * inv_cell_, rh = (*motion)[0] * bins_per_radian_;
  double dw = 0.0, ds0 = 0.0, ds1 = 0.0;
  int k = 0;
  for (int dh = 0; dh < 2; ++dh) {
    const double wh = dh == 0 ? 1.0 - c.ah : c.ah, sh = dh == 0 ? -1.0 : 1.0;
    for (int dy = 0; dy < 2; ++dy) {
      const double wy = dy == 0 ? 1.0 - c.ay : c.ay, sy = dy == 0 ? -1.0 : 1.0;
      for (int dx = 0; dx < 2; ++dx) {
        const double wx = dx == 0 ? 1.0 - c.ax : c.ax, sx = dx == 0 ? -1.0 : 1.0;
        const double rate = sx * wy * wh * rx + wx * sy * wh * ry + wx * wy * sh * rh;
        dw += rate * wk[k];
        ds0 += rate * s0k[k];
        ds1 += rate * s1k[k];
        ++k;
      }
    }
  }
  out.value_rate = Eigen::Vector2d((ds0 - out.value[0] * dw) * inv_w, (ds1 - out.value[1] * dw) * inv_w);
  out.confidence_rate = w < params_.confident_passes ? params_.max_share * dw * inv_confident_ : 0.0;
  return out;
}

SkidMemorySample SkidMemory::settle(const Place& c, double odometer) noexcept {
  SkidMemorySample out;
  double w = 0.0, s0 = 0.0, s1 = 0.0;
  for (int k = 0; k < 8; ++k) {
    Cell& cell = cells_[static_cast<std::size_t>(c.index[k])];
    if (earlier_pass(cell, odometer)) commit(cell);
    w += c.weight[k] * cell.w;
    s0 += c.weight[k] * cell.s[0];
    s1 += c.weight[k] * cell.s[1];
  }
  if (!(w > 1e-9)) return out;
  const double inv_w = 1.0 / w;
  out.value = Eigen::Vector2d(s0 * inv_w, s1 * inv_w);
  out.confidence = params_.max_share * std::min(1.0, w * inv_confident_);
  return out;
}

void SkidMemory::discount_update(const Place& c, double factor, const Eigen::Vector2d& value, double distance,
                                 double odometer, double weight) noexcept {
  const bool scaled = factor >= 0.0 && factor < 1.0;
  const bool added = value.allFinite() && std::isfinite(distance) && distance > 0.0 && std::isfinite(odometer) &&
                     weight > 0.0 && weight <= 1.0;
  if (!scaled && !added) return;
  const double dt = added ? std::min(distance / cell_, 1.0) * weight : 0.0;
  for (int k = 0; k < 8; ++k) {
    Cell& cell = cells_[static_cast<std::size_t>(c.index[k])];
    if (earlier_pass(cell, odometer)) commit(cell);  // none after settle() at the same odometer
    if (scaled) {
      const double scale = 1.0 - (1.0 - factor) * c.weight[k];
      cell.w *= scale;
      cell.s[0] *= scale;
      cell.s[1] *= scale;
      if (cell.w < kNegligibleWeight) cell.w = cell.s[0] = cell.s[1] = 0.0;  // as discount()
    }
    const double w = c.weight[k] * dt;
    if (w <= 0.0) continue;
    cell.wp += w;
    cell.sp[0] += w * value[0];
    cell.sp[1] += w * value[1];
    cell.mark = odometer;
    cell.epoch = epoch_;
  }
}

double SkidMemory::weight(int ix, int iy, int ih) const {
  Cell c = cell(ix, iy, ih);
  if (c.wp > 0.0) commit(c);
  return c.w;
}

Eigen::Vector2d SkidMemory::mean(int ix, int iy, int ih) const {
  Cell c = cell(ix, iy, ih);
  if (c.wp > 0.0) commit(c);
  if (!(c.w > 0.0)) return Eigen::Vector2d::Zero();
  return Eigen::Vector2d(c.s[0], c.s[1]) / c.w;
}

void SkidMemory::save(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("SkidMemory::save: cannot write '" + path + "'");
  char line[512];
  out << "vfo-skid-memory 2\n";
  out << "# grid <centre_x> <centre_y> <cell_size> <cells per side> <heading_bins>\n";
  std::snprintf(line, sizeof line, "grid %.17g %.17g %.17g %d %d\n", cx_, cy_, cell_, n_, nh_);
  out << line;
  out << "# <ix> <iy> <ih> <W> <S_vx> <S_vy>\n";
  for (int ih = 0; ih < nh_; ++ih) {
    for (int iy = 0; iy < n_; ++iy) {
      for (int ix = 0; ix < n_; ++ix) {
        Cell c = cell(ix, iy, ih);
        if (c.wp > 0.0) commit(c);
        if (!(c.w > 0.0)) continue;
        std::snprintf(line, sizeof line, "%d %d %d %.17g %.17g %.17g\n", ix, iy, ih, c.w, c.s[0], c.s[1]);
        out << line;
      }
    }
  }
  if (!out) throw std::runtime_error("SkidMemory::save: writing '" + path + "' failed");
}

void SkidMemory::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("LearningParams.map_file: cannot read '" + path + "'");
  const auto bad = [&](int line_no, const std::string& why) {
    return std::invalid_argument("LearningParams.map_file '" + path + "' line " + std::to_string(line_no) + ": " +
                                 why);
  };
  std::string line;
  int line_no = 0;
  bool header = false, grid = false;
  std::vector<Cell> cells;
  int n = 0, nh = 0;
  double cx = 0.0, cy = 0.0, cell = 0.0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    if (!header) {
      std::string magic;
      int version = 0;
      if (!(is >> magic >> version) || magic != "vfo-skid-memory" || version != 2) {
        throw bad(line_no, "expected 'vfo-skid-memory 2'");
      }
      header = true;
      continue;
    }
    if (!grid) {
      std::string word;
      if (!(is >> word >> cx >> cy >> cell >> n >> nh) || word != "grid" || !std::isfinite(cx) ||
          !std::isfinite(cy) || !(cell >= 1e-3 && cell <= 10.0) || n < 2 || n > kMaxCellsPerSide || nh < 1 ||
          nh > kMaxHeadingBins) {
        throw bad(line_no, "expected 'grid <centre_x> <centre_y> <cell_size in [1e-3, 10]> <cells in [2, 4096]> "
                           "<heading_bins in [1, 64]>'");
      }
      cells.assign(static_cast<std::size_t>(n) * n * nh, Cell{});
      grid = true;
      continue;
    }
    int ix = 0, iy = 0, ih = 0;
    Cell c;
    if (!(is >> ix >> iy >> ih >> c.w >> c.s[0] >> c.s[1])) {
      throw bad(line_no, "expected '<ix> <iy> <ih> <W> <S_vx> <S_vy>'");
    }
    if (ix < 0 || iy < 0 || ih < 0 || ix >= n || iy >= n || ih >= nh) throw bad(line_no, "cell index off the grid");
    if (!(std::isfinite(c.w) && c.w >= 0.0 && std::isfinite(c.s[0]) && std::isfinite(c.s[1]))) {
      throw bad(line_no, "weights must be finite and >= 0, sums finite");
    }
    if (c.w > params_.memory_passes) {  // the same cap as update()
      const double scale = params_.memory_passes / c.w;
      c.w = params_.memory_passes;
      c.s[0] *= scale;
      c.s[1] *= scale;
    }
    cells[(static_cast<std::size_t>(ih) * n + iy) * n + ix] = c;
  }
  if (!grid) throw bad(line_no, header ? "no 'grid' line" : "empty file");
  set_grid(cx, cy, cell, n, nh);
  cells_ = std::move(cells);
}

}  // namespace vfo
