#include "vfo/vision/rigid_fit.hpp"

#include <cassert>
#include <cmath>

namespace vfo::vision {

RigidFit2 fit_rigid_2d(const Eigen::Vector2d* model, const Eigen::Vector2d* observed, int n) noexcept {
  assert(n >= 2);
  Eigen::Vector2d mbar = Eigen::Vector2d::Zero(), pbar = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    mbar += model[i];
    pbar += observed[i];
  }
  mbar /= n;
  pbar /= n;
  double dot = 0.0, cross = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d m = model[i] - mbar, p = observed[i] - pbar;
    dot += m.x() * p.x() + m.y() * p.y();
    cross += m.x() * p.y() - m.y() * p.x();
  }
  RigidFit2 f;
  f.theta = std::atan2(cross, dot);
  const double c = std::cos(f.theta), s = std::sin(f.theta);
  const Eigen::Vector2d t(pbar.x() - (c * mbar.x() - s * mbar.y()), pbar.y() - (s * mbar.x() + c * mbar.y()));
  f.x = t.x();
  f.y = t.y();
  double sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d r(c * model[i].x() - s * model[i].y() + t.x() - observed[i].x(),
                            s * model[i].x() + c * model[i].y() + t.y() - observed[i].y());
    sq += r.squaredNorm();
  }
  f.residual = std::sqrt(sq / n);
  return f;
}

}  // namespace vfo::vision
