// Floors for the speed targets: the VFO law (10)–(20) written with plain doubles (no
// Eigen, no status struct), benchmarked beside VfoController::compute on the same inputs. The
// ratio compute / floor is the figure bench/run_all.py reports (target ≤ 1.2×); both are timed in
// the same run, so the machine's load cancels out of it.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_common.hpp"
#include "vfo/control/vfo_controller.hpp"
#include "vfo/loop/tracking_loop.hpp"

namespace vfo::bench {
namespace {

// Angles are wrapped with vfo::wrap_angle itself (inline fast path, exact remainder otherwise):
// the floor measures what Eigen types, the status struct and the call cost, not the wrapping.
inline double floor_wrap(double a) noexcept { return wrap_angle(a); }

// The plain-doubles VFO law: the state is the last unwrapped θ and θ_a; the result is u1, u2.
struct PlainVfo {
  double k1, kp, epsilon;
  bool has_theta = false, has_theta_a = false;
  double theta_last = 0.0, theta_a = 0.0;

  void compute(const ReferenceSample& r, double theta_m, double x, double y, double omega_s, double vsx,
               double vsy, double dvsx, double dvsy, double dvdx, double dvdy, double& u1, double& u2) noexcept {
    if (!has_theta) {
      has_theta = true;
      theta_last = theta_m;
    } else {
      theta_last += floor_wrap(theta_m - theta_last);
    }
    const double th = theta_last;
    const double c = std::cos(th), s = std::sin(th);
    const double ex = r.x - x, ey = r.y - y;
    const double hx = kp * ex + r.dx - vsx, hy = kp * ey + r.dy - vsy;
    u2 = hx * c + hy * s;
    const double dex = r.dx - (c * u2 + vsx), dey = r.dy - (s * u2 + vsy);
    const double dhx = kp * dex + r.ddx - (dvsx + u2 * dvdx);
    const double dhy = kp * dey + r.ddy - (dvsy + u2 * dvdy);
    const double sigma = r.u2 < 0.0 ? -1.0 : 1.0;
    const double n2 = hx * hx + hy * hy;
    double dtheta_a = 0.0;
    if (std::sqrt(n2) > epsilon) {
      const double prev = has_theta_a ? theta_a : th;
      theta_a = prev + floor_wrap(std::atan2(sigma * hy, sigma * hx) - prev);
      dtheta_a = (dhy * hx - hy * dhx) / n2;
    } else if (!has_theta_a) {
      theta_a = th;
    }
    has_theta_a = true;
    u1 = k1 * (theta_a - th) + dtheta_a - omega_s;
  }
};

struct LawInputs {
  std::vector<ReferenceSample> refs;
  SkidSlip slip;
};

const LawInputs& law_inputs() {
  static const LawInputs in = [] {
    LawInputs li;
    const auto& frames = paper_frames();
    auto trajectory = make_trajectory(paper_config().trajectory);
    li.refs.reserve(frames.size());
    for (const Frame& f : frames) li.refs.push_back(trajectory->sample(f.t + 10.0));
    li.slip.omega_s = 0.09;
    li.slip.v_s << 0.03, -0.02;
    li.slip.dv_s << 0.05, 0.08;
    li.slip.dv_s_du2 << 0.01, -0.02;
    // Both implementations over every frame: u1, u2 must agree to 1e-12, else the floor is wrong.
    const VfoParams& p = paper_config().experiment.loop.vfo;
    VfoController controller(p);
    PlainVfo plain{p.k1, p.kp, p.epsilon};
    double worst = 0.0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const Frame& f = frames[i];
      const VfoOutput out = controller.compute(li.refs[i], Eigen::Vector3d(f.theta, f.x, f.y), li.slip);
      double u1, u2;
      plain.compute(li.refs[i], f.theta, f.x, f.y, li.slip.omega_s, li.slip.v_s.x(), li.slip.v_s.y(), li.slip.dv_s.x(),
                    li.slip.dv_s.y(), li.slip.dv_s_du2.x(), li.slip.dv_s_du2.y(), u1, u2);
      worst = std::max({worst, std::abs(u1 - out.u1), std::abs(u2 - out.u2)});
    }
    if (!(worst <= 1e-12)) {
      std::fprintf(stderr, "bench_floors: plain VFO law differs from VfoController::compute by %g\n", worst);
      std::abort();
    }
    return li;
  }();
  return in;
}

// The same loop as BM_VfoController_compute (bench_components.cpp), with dv_s_du2 set too.
void BM_VfoLaw_controller(benchmark::State& state) {
  const auto& frames = paper_frames();
  const LawInputs& in = law_inputs();
  VfoController controller(paper_config().experiment.loop.vfo);
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& f = frames[i];
    VfoOutput out = controller.compute(in.refs[i], Eigen::Vector3d(f.theta, f.x, f.y), in.slip);
    benchmark::DoNotOptimize(out);  // every output, not only u1 and u2: the status is part of its cost
    if (++i == frames.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VfoLaw_controller);

void BM_VfoLaw_floor(benchmark::State& state) {
  const auto& frames = paper_frames();
  const LawInputs& in = law_inputs();
  const VfoParams& p = paper_config().experiment.loop.vfo;
  PlainVfo plain{p.k1, p.kp, p.epsilon};
  const SkidSlip& sl = in.slip;
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& f = frames[i];
    double u1, u2;
    plain.compute(in.refs[i], f.theta, f.x, f.y, sl.omega_s, sl.v_s.x(), sl.v_s.y(), sl.dv_s.x(), sl.dv_s.y(),
                  sl.dv_s_du2.x(), sl.dv_s_du2.y(), u1, u2);
    benchmark::DoNotOptimize(u1);
    benchmark::DoNotOptimize(u2);
    if (++i == frames.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VfoLaw_floor);

}  // namespace
}  // namespace vfo::bench

// ----------------------------------------------------------------------------------------------
// The tracking-loop floor: one step of TrackingLoop (paper configuration with the default
// `observer` estimator) as the sum of plain-doubles implementations of its parts: the reference
// (circle), three Kalman axes (27)–(28), the extended-state observer (skid_slip_observer.cpp, its
// covariance products written for the sparsity of F and H), the VFO law (PlainVfo above) and the
// wheel mapping. No Eigen, no status, no command history, no second estimator. Its commands must
// agree with TrackingLoop's to 1e-9 on every frame (it solves the 2 × 2 innovation covariance by
// Cramer's rule, not LDLT), else the floor is wrong and the bench aborts.

namespace vfo::bench {
namespace {

struct PlainCircle {
  double radius, center_x, center_y, start_phase, rate, u2, theta_offset;
  explicit PlainCircle(const CircleParams& p)
      : radius(p.radius), center_x(p.center_x), center_y(p.center_y), start_phase(p.start_phase),
        rate((p.counterclockwise ? 1.0 : -1.0) * p.speed / p.radius), u2(p.backward ? -p.speed : p.speed),
        theta_offset((p.counterclockwise ? 1.0 : -1.0) * kPi / 2.0 + (p.backward ? kPi : 0.0)) {}
  ReferenceSample sample(double tau) const noexcept {
    const double phase = start_phase + rate * tau;
    const double c = std::cos(phase), s = std::sin(phase);
    ReferenceSample r;
    r.x = center_x + radius * c;
    r.y = center_y + radius * s;
    r.dx = -radius * rate * s;
    r.dy = radius * rate * c;
    r.ddx = -radius * rate * rate * c;
    r.ddy = -radius * rate * rate * s;
    r.u1 = rate;
    r.u2 = u2;
    r.theta = phase + theta_offset;
    return r;
  }
};

// One axis of (27)–(28): z = [q, q̇, q̈], F = [[1,T,0],[0,1,T],[0,0,1]], c = [1,0,0].
struct PlainAxis {
  double w0, w1, w2, r, p0v, p0a;
  double z[3] = {0.0, 0.0, 0.0};
  double P[3][3] = {};
  explicit PlainAxis(const KalmanAxisParams& p)
      : w0(p.sigma_q * p.sigma_q), w1(p.sigma_v * p.sigma_v), w2(p.sigma_a * p.sigma_a), r(p.sigma_y * p.sigma_y),
        p0v(p.initial_sigma_v * p.initial_sigma_v), p0a(p.initial_sigma_a * p.initial_sigma_a) {}
  void initialise(double y) noexcept {
    z[0] = y;
    z[1] = z[2] = 0.0;
    for (auto& row : P) row[0] = row[1] = row[2] = 0.0;
    P[0][0] = r;
    P[1][1] = p0v;
    P[2][2] = p0a;
  }
  void predict(double T) noexcept {
    z[0] += T * z[1];
    z[1] += T * z[2];
    double A[3][3];
    for (int j = 0; j < 3; ++j) {
      A[0][j] = P[0][j] + T * P[1][j];
      A[1][j] = P[1][j] + T * P[2][j];
      A[2][j] = P[2][j];
    }
    for (int i = 0; i < 3; ++i) {
      P[i][0] = A[i][0] + T * A[i][1] + (i == 0 ? w0 : 0.0);
      P[i][1] = A[i][1] + T * A[i][2] + (i == 1 ? w1 : 0.0);
      P[i][2] = A[i][2] + (i == 2 ? w2 : 0.0);
    }
  }
  void correct(double y) noexcept {
    const double S = P[0][0] + r;
    const double K[3] = {P[0][0] / S, P[1][0] / S, P[2][0] / S};
    const double innovation = y - z[0];
    for (int i = 0; i < 3; ++i) z[i] += K[i] * innovation;
    const double a0 = 1.0 - K[0];
    double A[3][3];
    for (int j = 0; j < 3; ++j) {
      A[0][j] = a0 * P[0][j];
      A[1][j] = P[1][j] - K[1] * P[0][j];
      A[2][j] = P[2][j] - K[2] * P[0][j];
    }
    for (int i = 0; i < 3; ++i) {
      const double Kr = K[i] * r;
      P[i][0] = A[i][0] * a0 + Kr * K[0];
      P[i][1] = (A[i][1] - A[i][0] * K[1]) + Kr * K[1];
      P[i][2] = (A[i][2] - A[i][0] * K[2]) + Kr * K[2];
    }
  }
};

// The extended-state observer: heading [θ, Θ_ω] (4) and position [x, y, Θ_x, Θ_y, g] (10).
struct PlainObserver {
  double r_theta, r_pos, q_heading_given, q_pos_given, q_yaw, q_yaw_coef, q_skid, q_coef, q_drift, tan_max, ff;
  bool initialised = false;
  double t_last = 0.0, speed = 0.0, heading_rate = 0.0;
  double phi_last[3] = {}, phi_rate[3] = {};
  double xh[4] = {}, ph[4][4] = {}, xp[10] = {}, pp[10][10] = {};
  double u_applied[2] = {};
  double out_omega_s = 0.0, out_vs[2] = {}, out_dvs[2] = {};

  PlainObserver(const SkidSlipObserverParams& p, const PoseFilterParams& noise)
      : r_theta(noise.theta.sigma_y * noise.theta.sigma_y), r_pos(noise.position.sigma_y * noise.position.sigma_y) {
    ff = p.feedforward ? 1.0 : 0.0;
    const double ycr = p.coefficient_rate * p.yaw_skid_rate / p.skid_rate;
    q_heading_given = p.heading_noise * p.heading_noise;
    q_pos_given = p.position_noise * p.position_noise;
    q_yaw = p.yaw_skid_rate * p.yaw_skid_rate;
    q_yaw_coef = ff * ycr * ycr;
    q_skid = p.skid_rate * p.skid_rate;
    q_coef = ff * p.coefficient_rate * p.coefficient_rate;
    q_drift = p.drift_rate * p.drift_rate;
    tan_max = std::tan(p.max_skid_angle);
    const double c = ff;
    ph[0][0] = r_theta;
    ph[1][1] = 0.5 * 0.5;
    ph[2][2] = ph[3][3] = c * 0.2 * 0.2;
    const double d[10] = {r_pos, r_pos, 0.2 * 0.2, c * 0.05 * 0.05, c * 0.05 * 0.05, 0.2 * 0.2, c * 0.05 * 0.05,
                          c * 0.05 * 0.05, 0.2 * 0.2, 0.2 * 0.2};
    for (int i = 0; i < 10; ++i) pp[i][i] = d[i];
  }

  static void regressor(const ReferenceSample& r, double (&phi)[3]) noexcept {
    const double v = std::hypot(r.dx, r.dy);
    phi[0] = 1.0;
    phi[1] = r.u1 * r.u2;
    phi[2] = v > 1e-9 ? (r.u2 < 0.0 ? -1.0 : 1.0) * (r.dx * r.ddx + r.dy * r.ddy) / v : 0.0;
  }
  static double dot3(const double (&a)[3], const double* b) noexcept { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

  void update(double t, bool measured, double theta_m, double x_m, double y_m, const ReferenceSample& ref) noexcept {
    double phi[3];
    regressor(ref, phi);
    if (!initialised) {
      if (!measured) return;
      initialised = true;
      speed = std::abs(ref.u2);
      t_last = t;
      for (int m = 0; m < 3; ++m) phi_last[m] = phi[m];
      xh[0] = theta_m;
      xp[0] = x_m;
      xp[1] = y_m;
      publish(phi);
      return;
    }
    if (!(t > t_last)) return;
    const double T = t - t_last;
    t_last = t;
    double pm[3];
    for (int m = 0; m < 3; ++m) {
      pm[m] = 0.5 * (phi[m] + phi_last[m]);
      phi_rate[m] = (phi[m] - phi_last[m]) / T;
      phi_last[m] = phi[m];
    }
    // Heading prediction.
    const double theta_before = xh[0];
    xh[0] += T * (u_applied[0] + dot3(pm, xh + 1));
    {
      const double f[3] = {T * pm[0], T * pm[1], T * pm[2]};
      for (int j = 0; j < 4; ++j) ph[0][j] += f[0] * ph[1][j] + f[1] * ph[2][j] + f[2] * ph[3][j];
      for (int i = 0; i < 4; ++i) ph[i][0] += ph[i][1] * f[0] + ph[i][2] * f[1] + ph[i][3] * f[2];
      const double qh = q_heading_given > 0.0 ? q_heading_given : r_theta / T;
      ph[0][0] += T * qh;
      ph[1][1] += T * q_yaw;
      ph[2][2] += T * q_yaw_coef;
      ph[3][3] += T * q_yaw_coef;
    }
    // Position prediction.
    const double dtheta = xh[0] - theta_before;
    const double mid = theta_before + 0.5 * dtheta;
    const double c = std::cos(mid), s = std::sin(mid);
    const double half = 0.5 * dtheta;
    const double chord = std::abs(half) < 1e-4 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
    const double lx = dot3(pm, xp + 2), ly = dot3(pm, xp + 5);
    xp[0] += T * u_applied[1] * chord * c + T * (c * lx - s * ly) + T * xp[8];
    xp[1] += T * u_applied[1] * chord * s + T * (s * lx + c * ly) + T * xp[9];
    {
      double f[2][8];
      for (int m = 0; m < 3; ++m) {
        f[0][m] = T * c * pm[m];
        f[0][3 + m] = -T * s * pm[m];
        f[1][m] = T * s * pm[m];
        f[1][3 + m] = T * c * pm[m];
      }
      f[0][6] = T;
      f[0][7] = 0.0;
      f[1][6] = 0.0;
      f[1][7] = T;
      for (int i = 0; i < 2; ++i) {
        double row[10];
        for (int j = 0; j < 10; ++j) {
          double acc = pp[i][j];
          for (int k = 0; k < 8; ++k) acc += f[i][k] * pp[2 + k][j];
          row[j] = acc;
        }
        for (int j = 0; j < 10; ++j) pp[i][j] = row[j];
      }
      for (int i = 0; i < 10; ++i) {
        for (int j = 0; j < 2; ++j) {
          double acc = pp[i][j];
          for (int k = 0; k < 8; ++k) acc += pp[i][2 + k] * f[j][k];
          pp[i][j] = acc;
        }
      }
      const double qp = q_pos_given > 0.0 ? q_pos_given : r_pos / T;
      const double q[10] = {qp, qp, q_skid, q_coef, q_coef, q_skid, q_coef, q_coef, q_drift, q_drift};
      for (int i = 0; i < 10; ++i) pp[i][i] += T * q[i];
    }
    if (measured) {
      {  // heading: scalar measurement, Joseph form
        const double innovation = theta_m - xh[0];
        const double S = ph[0][0] + r_theta;
        const double K[4] = {ph[0][0] / S, ph[1][0] / S, ph[2][0] / S, ph[3][0] / S};
        for (int i = 0; i < 4; ++i) xh[i] += K[i] * innovation;
        const double a[4] = {1.0 - K[0], -K[1], -K[2], -K[3]};
        double A[4][4];
        for (int j = 0; j < 4; ++j) {
          A[0][j] = a[0] * ph[0][j];
          for (int i = 1; i < 4; ++i) A[i][j] = a[i] * ph[0][j] + ph[i][j];
        }
        for (int i = 0; i < 4; ++i) {
          for (int j = 0; j < 4; ++j) {
            ph[i][j] = (j == 0 ? A[i][0] * a[0] : A[i][0] * a[j] + A[i][j]) + r_theta * K[i] * K[j];
          }
        }
      }
      {  // position: (x, y), Joseph form, 2 × 2 solve by Cramer's rule
        const double ix = x_m - xp[0], iy = y_m - xp[1];
        const double s00 = pp[0][0] + r_pos, s01 = pp[0][1], s10 = pp[1][0], s11 = pp[1][1] + r_pos;
        const double det = s00 * s11 - s01 * s10;
        double K[10][2];
        for (int i = 0; i < 10; ++i) {
          K[i][0] = (s11 * pp[i][0] - s10 * pp[i][1]) / det;
          K[i][1] = (s00 * pp[i][1] - s01 * pp[i][0]) / det;
        }
        for (int i = 0; i < 10; ++i) xp[i] += K[i][0] * ix + K[i][1] * iy;
        double A[10][10];
        for (int i = 0; i < 10; ++i) {
          const double a0 = (i == 0 ? 1.0 : 0.0) - K[i][0], a1 = (i == 1 ? 1.0 : 0.0) - K[i][1];
          for (int j = 0; j < 10; ++j) A[i][j] = a0 * pp[0][j] + a1 * pp[1][j] + (i >= 2 ? pp[i][j] : 0.0);
        }
        for (int i = 0; i < 10; ++i) {
          for (int j = 0; j < 10; ++j) {
            const double a0 = (j == 0 ? 1.0 : 0.0) - K[j][0], a1 = (j == 1 ? 1.0 : 0.0) - K[j][1];
            pp[i][j] = A[i][0] * a0 + A[i][1] * a1 + (j >= 2 ? A[i][j] : 0.0) +
                       r_pos * (K[i][0] * K[j][0] + K[i][1] * K[j][1]);
          }
        }
      }
    }
    heading_rate = u_applied[0] + dot3(phi, xh + 1);
    speed = std::abs(ref.u2);
    publish(phi);
  }

  void publish(const double (&phi)[3]) noexcept {
    const double c = std::cos(xh[0]), s = std::sin(xh[0]);
    const double mx = dot3(phi, xp + 2), my = dot3(phi, xp + 5);
    const double wx = c * mx - s * my, wy = s * mx + c * my;
    const double vx = wx + xp[8], vy = wy + xp[9];
    const double limit = tan_max * speed;
    const double norm = std::sqrt(vx * vx + vy * vy);
    const double weight = norm <= limit ? 1.0 : limit > 0.0 ? std::max(0.0, 2.0 - norm / limit) : 0.0;
    const double rx = dot3(phi_rate, xp + 2), ry = dot3(phi_rate, xp + 5);
    out_omega_s = weight * dot3(phi, xh + 1);
    out_vs[0] = weight * vx;
    out_vs[1] = weight * vy;
    out_dvs[0] = weight * (heading_rate * -wy + (c * rx - s * ry));
    out_dvs[1] = weight * (heading_rate * wx + (s * rx + c * ry));
  }
};

// The whole step: filter → observer → law → wheel mapping, on the loop's configuration.
struct PlainLoop {
  PlainCircle circle;
  PlainAxis axes[3];
  PlainObserver observer;
  PlainVfo law;
  double half_track, wheel_radius, track_width, omega_max, t0;
  bool filter_initialised = false;
  double t_filter = 0.0;

  PlainLoop(const ExperimentConfig& cfg, const TrackingLoopParams& p)
      : circle(cfg.trajectory.circle),
        axes{PlainAxis(p.filter.theta), PlainAxis(p.filter.position), PlainAxis(p.filter.position)},
        observer(p.observer, p.filter),
        law{p.vfo.k1, p.vfo.kp, p.vfo.epsilon},
        half_track(0.5 * p.wheels.track_width), wheel_radius(p.wheels.wheel_radius), track_width(p.wheels.track_width),
        omega_max(p.wheels.omega_max), t0(-cfg.experiment.schedule.warmup) {}

  // Returns false when the frame is dropped without a command (the loop's rejected/uninitialised cases).
  bool step(double t, double theta, double x, double y, bool compensation, double& omega_l, double& omega_r) noexcept {
    const bool valid = std::isfinite(theta) && std::isfinite(x) && std::isfinite(y);
    if (!std::isfinite(t) || (filter_initialised && !(t > t_filter))) return false;
    double theta_m = theta;
    if (!filter_initialised) {
      if (!valid) return false;
      axes[0].initialise(theta);
      axes[1].initialise(x);
      axes[2].initialise(y);
      filter_initialised = true;
    } else {
      const double T = t - t_filter;
      for (auto& a : axes) a.predict(T);
      if (valid) {
        theta_m = axes[0].z[0] + floor_wrap(theta - axes[0].z[0]);
        axes[0].correct(theta_m);
        axes[1].correct(x);
        axes[2].correct(y);
      }
    }
    t_filter = t;
    const ReferenceSample ref = circle.sample(t - t0);
    observer.update(t, valid, theta_m, x, y, ref);
    double u1, u2;
    const double qt = valid ? theta_m : axes[0].z[0], qx = valid ? x : axes[1].z[0], qy = valid ? y : axes[2].z[0];
    if (compensation) {
      law.compute(ref, qt, qx, qy, observer.out_omega_s, observer.out_vs[0], observer.out_vs[1], observer.out_dvs[0],
                  observer.out_dvs[1], 0.0, 0.0, u1, u2);
    } else {
      law.compute(ref, qt, qx, qy, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, u1, u2);
    }
    double left = (u2 - u1 * half_track) / wheel_radius;
    double right = (u2 + u1 * half_track) / wheel_radius;
    const double largest = std::max(std::abs(left), std::abs(right));
    if (largest > omega_max) {
      const double scale = omega_max / largest;
      left *= scale;
      right *= scale;
    }
    omega_l = left;
    omega_r = right;
    observer.u_applied[0] = wheel_radius * (right - left) / track_width;
    observer.u_applied[1] = 0.5 * wheel_radius * (right + left);
    return true;
  }
};

TrackingLoopParams observer_loop_params() {
  TrackingLoopParams p = paper_config().experiment.loop;
  p.estimator_kind = "observer";
  return p;
}

const std::vector<char>& compensation_schedule() {
  static const std::vector<char> comp = [] {
    const auto& frames = paper_frames();
    std::vector<char> c = paper_compensation();
    // The floor against the loop over every frame: the commands must agree, else the floor is wrong.
    const TrackingLoopParams p = observer_loop_params();
    TrackingLoop loop(make_trajectory(paper_config().trajectory), p);
    loop.set_reference_start(-paper_config().experiment.schedule.warmup);
    PlainLoop plain(paper_config(), p);
    double worst = 0.0;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const Frame& f = frames[k];
      loop.set_compensation(c[k] != 0);
      const TrackingStatus& s = loop.step(f.t, f.theta, f.x, f.y);
      double l = 0.0, r = 0.0;
      if (plain.step(f.t, f.theta, f.x, f.y, c[k] != 0, l, r)) {
        worst = std::max({worst, std::abs(l - s.command.omega_left), std::abs(r - s.command.omega_right)});
      }
    }
    if (!(worst <= 1e-9)) {
      std::fprintf(stderr, "bench_floors: plain tracking loop differs from TrackingLoop by %g rad/s\n", worst);
      std::abort();
    }
    return c;
  }();
  return comp;
}

// BM_TrackingLoop_step (bench_loop.cpp) with the observer: the figure the floor is set against.
void BM_TrackingLoop_observer(benchmark::State& state) {
  run_tracking_loop(state, observer_loop_params(), compensation_schedule());
}
BENCHMARK(BM_TrackingLoop_observer);

void BM_TrackingLoop_floor(benchmark::State& state) {
  const auto& frames = paper_frames();
  const auto& comp = compensation_schedule();
  const TrackingLoopParams p = observer_loop_params();
  PlainLoop fresh(paper_config(), p);
  PlainLoop plain = fresh;
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& f = frames[i];
    double l, r;
    benchmark::DoNotOptimize(plain.step(f.t, f.theta, f.x, f.y, comp[i] != 0, l, r));
    benchmark::DoNotOptimize(l);
    benchmark::DoNotOptimize(r);
    if (++i == frames.size()) {
      i = 0;
      plain = fresh;  // the loop's reset()
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrackingLoop_floor);

}  // namespace
}  // namespace vfo::bench
