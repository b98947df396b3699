#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "vfo/estimation/skid_slip_estimator.hpp"
#include "vfo/plant/kinematic_plant.hpp"
#include "skid_fixtures.hpp"

namespace vfo {
namespace {

// Noise-free synthetic data: a kinematic robot under constant input u and constant skid-slip
// v_s. With all δ = 1 the estimator must return v_s (and v̇_s* = 0) once the filters converge.
TEST(SkidSlipEstimator, RecoversConstantSkidSlipFromNoiseFreeData) {
  const Eigen::Vector3d slip = test::kConstantSkidSlip;
  KinematicPlantParams plant_params;
  plant_params.step = 1e-4;
  KinematicPlant plant(plant_params, slip);
  plant.reset(Eigen::Vector3d(0.2, 0.0, 0.0));
  // Noise-free measurements: trust them (tiny σy) so that the constant-acceleration model's lag on
  // this circular motion (jerk u2·ω³ ≈ 7 m/s³) is negligible.
  PoseFilterParams fp;
  fp.theta.sigma_y = 1e-7;
  fp.position.sigma_y = 1e-7;
  PoseFilter filter(fp);
  SkidSlipEstimatorParams ep;
  ep.delta_omega = ep.delta_x = ep.delta_y = 1.0;
  SkidSlipEstimator estimator(ep);
  const double T = 1.0 / 64.0, u1 = 2.0, u2 = 0.6;
  SkidSlipEstimate est;
  for (int n = 0; n < 64 * 15; ++n) {
    const double t = n * T;
    const Eigen::Vector3d q = plant.pose();
    filter.update(t, q[0], q[1], q[2]);
    est = estimator.estimate(filter);
    estimator.record_control(t, u1, u2);
    plant.set_input(u1, u2);
    plant.advance(T);
  }
  EXPECT_NEAR(est.slip.omega_s, slip[0], 1e-3);
  EXPECT_NEAR(est.slip.v_s[0], slip[1], 2e-3);
  EXPECT_NEAR(est.slip.v_s[1], slip[2], 2e-3);
  // v̇_s* = 0 truly; the residual is the acceleration filter's lag (≈ 1.75 samples at these noise
  // settings) on an acceleration of u2·θ̇ = 1.38 m/s² turning at 2.3 rad/s: 1.38·2.3·1.75/64 ≈ 0.09.
  EXPECT_LT(est.slip.acceleration(u2).norm(), 0.1);
  // Local frame: R(θ)ᵀ v_s with θ the filter heading.
  const double th = filter.pose()[0];
  EXPECT_NEAR(est.v_s_local[0], std::cos(th) * est.slip.v_s[0] + std::sin(th) * est.slip.v_s[1],
              1e-12);
  EXPECT_NEAR(est.v_s_local.norm(), est.slip.v_s.norm(), 1e-12);
}

TEST(SkidSlipEstimator, CautiousCoefficientsScaleTheEstimate) {
  PoseFilter filter;
  filter.update(0.0, 0.0, 0.0, 0.0);
  filter.update(0.1, 0.2, 0.05, 0.01);
  SkidSlipEstimatorParams full;
  full.delta_omega = full.delta_x = full.delta_y = 1.0;
  SkidSlipEstimator a(full), b{SkidSlipEstimatorParams{}};
  a.record_control(0.1, 0.5, 0.3);
  b.record_control(0.1, 0.5, 0.3);
  const SkidSlipEstimate ea = a.estimate(filter), eb = b.estimate(filter);
  EXPECT_NEAR(eb.slip.omega_s, 0.45 * ea.slip.omega_s, 1e-15);
  EXPECT_NEAR(eb.slip.v_s[0], 0.4 * ea.slip.v_s[0], 1e-15);
  EXPECT_NEAR(eb.slip.dv_s[1], 0.4 * ea.slip.dv_s[1], 1e-15);
  EXPECT_NEAR(eb.slip.dv_s_du2[0], 0.4 * ea.slip.dv_s_du2[0], 1e-15);
}

TEST(SkidSlipEstimator, FilteredU2RateFollowsARamp) {
  SkidSlipEstimator estimator;
  const double T = 1.0 / 64.0;
  for (int n = 0; n < 200; ++n) estimator.record_control(n * T, 0.0, 0.5 * n * T);  // u̇2 = 0.5
  EXPECT_NEAR(estimator.du2_filtered(), 0.5, 1e-6);
}

TEST(SkidSlipEstimator, InvalidCoefficientsThrow) {
  for (double bad : {-0.1, 1.1, std::nan("")}) {
    SkidSlipEstimatorParams p;
    p.delta_omega = bad;
    EXPECT_THROW(SkidSlipEstimator{p}, std::invalid_argument);
    p = SkidSlipEstimatorParams{};
    p.delta_x = bad;
    EXPECT_THROW(SkidSlipEstimator{p}, std::invalid_argument);
    p = SkidSlipEstimatorParams{};
    p.delta_y = bad;
    EXPECT_THROW(SkidSlipEstimator{p}, std::invalid_argument);
  }
  SkidSlipEstimatorParams p;
  p.u2_rate_time_constant = 0.0;
  EXPECT_THROW(SkidSlipEstimator{p}, std::invalid_argument);
}

}  // namespace
}  // namespace vfo
