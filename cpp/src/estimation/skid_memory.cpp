#include "vfo/estimation/skid_memory.hpp"

#include <algorithm>
#include <cmath>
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

void SkidMemory::resize_grid(double cx, double cy, double cell, int n, int nh) {
  cx_ = cx;
  cy_ = cy;
  cell_ = cell;
  n_ = n;
  nh_ = nh;
  cells_.assign(static_cast<std::size_t>(n) * n * nh, Cell{});
}

void SkidMemory::clear() noexcept { std::fill(cells_.begin(), cells_.end(), Cell{}); }

bool SkidMemory::corners(const Eigen::Vector3d& pose, Corners& c) const noexcept {
  if (!pose.allFinite()) return false;
  const double half = 0.5 * (n_ - 1);
  const double fx = (pose[1] - cx_) / cell_ + half;
  const double fy = (pose[2] - cy_) / cell_ + half;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < n_ - 1 && fy < n_ - 1)) return false;
  double th = std::fmod(pose[0], kTwoPi);
  if (th < 0.0) th += kTwoPi;
  const double fh = th / kTwoPi * nh_;
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  int ih0 = static_cast<int>(fh);
  const double ax = fx - ix, ay = fy - iy, ah = fh - ih0;
  ih0 %= nh_;
  const int ih1 = (ih0 + 1) % nh_;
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

void SkidMemory::commit_all() noexcept {
  for (Cell& c : cells_) {
    if (c.wp > 0.0) commit(c);
  }
}

void SkidMemory::update(const Eigen::Vector3d& pose, const Eigen::Vector2d& value, double distance, double odometer,
                        double weight) noexcept {
  if (!(value.allFinite() && std::isfinite(distance) && distance > 0.0 && std::isfinite(odometer) && weight > 0.0 &&
        weight <= 1.0)) {
    return;
  }
  const double dt = std::min(distance / cell_, 1.0) * weight;  // passes; a jump of more than a cell counts one
  Corners c;
  if (!corners(pose, c)) return;
  for (int k = 0; k < 8; ++k) {
    const double w = c.weight[k] * dt;
    if (w <= 0.0) continue;
    Cell& cell = cells_[static_cast<std::size_t>(c.index[k])];
    if (cell.wp > 0.0 && !(odometer - cell.mark <= params_.pass_gap)) commit(cell);  // an earlier pass
    cell.wp += w;
    cell.sp[0] += w * value[0];
    cell.sp[1] += w * value[1];
    cell.mark = odometer;
  }
}

void SkidMemory::discount(const Eigen::Vector3d& pose, double factor) noexcept {
  if (!(factor >= 0.0 && factor < 1.0)) return;
  Corners c;
  if (!corners(pose, c)) return;
  for (int k = 0; k < 8; ++k) {
    Cell& cell = cells_[static_cast<std::size_t>(c.index[k])];
    const double scale = 1.0 - (1.0 - factor) * c.weight[k];
    cell.w *= scale;
    cell.s[0] *= scale;
    cell.s[1] *= scale;
  }
}

SkidMemorySample SkidMemory::query(const Eigen::Vector3d& pose, double odometer) const noexcept {
  SkidMemorySample out;
  Corners c;
  if (!corners(pose, c)) return out;
  double w = 0.0, s0 = 0.0, s1 = 0.0;
  for (int k = 0; k < 8; ++k) {
    Cell cell = cells_[static_cast<std::size_t>(c.index[k])];
    // What this pass is learning here is not used before the pass is over.
    if (cell.wp > 0.0 && !(odometer - cell.mark <= params_.pass_gap)) commit(cell);
    w += c.weight[k] * cell.w;
    s0 += c.weight[k] * cell.s[0];
    s1 += c.weight[k] * cell.s[1];
  }
  if (!(w > 1e-9)) return out;
  out.value = Eigen::Vector2d(s0 / w, s1 / w);
  out.confidence = params_.max_share * std::min(1.0, w / params_.confident_passes);
  return out;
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
  cx_ = cx;
  cy_ = cy;
  cell_ = cell;
  n_ = n;
  nh_ = nh;
  cells_ = std::move(cells);
}

}  // namespace vfo
