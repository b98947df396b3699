#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "vfo/estimation/kalman_axis.hpp"

namespace vfo {
namespace {

// An independent textbook Kalman filter written with explicit loops (no Eigen expressions):
// predict z = Fz, P = FPFᵀ + W; correct with the standard gain and the Joseph form.
struct ReferenceFilter {
  double z[3];
  double P[3][3];
  void predict(double T, const double W[3]) {
    const double F[3][3] = {{1, T, 0}, {0, 1, T}, {0, 0, 1}};
    double zn[3] = {0, 0, 0}, FP[3][3] = {}, Pn[3][3] = {};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) zn[i] += F[i][j] * z[j];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) FP[i][j] += F[i][k] * P[k][j];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) Pn[i][j] += FP[i][k] * F[j][k];
    for (int i = 0; i < 3; ++i) {
      z[i] = zn[i];
      for (int j = 0; j < 3; ++j) P[i][j] = Pn[i][j] + (i == j ? W[i] : 0.0);
    }
  }
  void correct(double y, double r) {
    const double S = P[0][0] + r;
    double K[3], A[3][3], AP[3][3] = {}, Pn[3][3] = {};
    for (int i = 0; i < 3; ++i) K[i] = P[i][0] / S;
    const double innovation = y - z[0];
    for (int i = 0; i < 3; ++i) z[i] += K[i] * innovation;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A[i][j] = (i == j ? 1.0 : 0.0) - (j == 0 ? K[i] : 0.0);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) AP[i][j] += A[i][k] * P[k][j];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        for (int k = 0; k < 3; ++k) Pn[i][j] += AP[i][k] * A[j][k];
        P[i][j] = Pn[i][j] + K[i] * r * K[j];
      }
  }
};

TEST(KalmanAxis, EqualsIndependentComputationWithVaryingSampleTime) {
  KalmanAxisParams p;
  KalmanAxis filter(p);
  ReferenceFilter ref{};
  const double W[3] = {p.sigma_q * p.sigma_q, p.sigma_v * p.sigma_v, p.sigma_a * p.sigma_a};
  const double r = p.sigma_y * p.sigma_y;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, p.sigma_y);
  std::uniform_real_distribution<double> jitter(0.8, 1.6);
  filter.initialise(0.1);
  ref.z[0] = 0.1;
  ref.z[1] = ref.z[2] = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) ref.P[i][j] = filter.covariance()(i, j);
  double t = 0.0;
  for (int n = 0; n < 500; ++n) {
    const double T = jitter(rng) / 64.0;  // the sample time varies
    t += T;
    const double y = 0.1 + 0.3 * std::sin(2.0 * t) + noise(rng);
    filter.predict(T);
    ref.predict(T, W);
    if (n % 7 != 3) {  // every seventh frame is missing: predict only
      filter.correct(y);
      ref.correct(y, r);
    }
    for (int i = 0; i < 3; ++i) {
      ASSERT_NEAR(filter.state()[i], ref.z[i], 1e-9 * (1.0 + std::abs(ref.z[i])));
      for (int j = 0; j < 3; ++j) ASSERT_NEAR(filter.covariance()(i, j), ref.P[i][j], 1e-12);
    }
  }
}

// On noise-free constant-acceleration data the filter converges to the model (27) exactly:
// q(n+1) = q(n) + T v(n), so v(n) is the forward difference, the velocity at t + T/2.
TEST(KalmanAxis, TracksConstantAccelerationAndStaysSymmetric) {
  KalmanAxis filter;  // position defaults
  const double T = 1.0 / 64.0;
  filter.initialise(0.0);
  for (int n = 1; n <= 640; ++n) {  // 10 s of q = 0.2 t + 0.05 t²
    const double t = n * T;
    filter.predict(T);
    filter.correct(0.2 * t + 0.05 * t * t);
  }
  EXPECT_NEAR(filter.position(), 0.2 * 10.0 + 0.05 * 100.0, 1e-9);
  EXPECT_NEAR(filter.velocity(), 0.2 + 0.1 * (10.0 + T / 2.0), 1e-6);
  EXPECT_NEAR(filter.acceleration(), 0.1, 1e-4);
  EXPECT_NEAR((filter.covariance() - filter.covariance().transpose()).norm(), 0.0, 1e-15);
  EXPECT_EQ(filter.covariance().llt().info(), Eigen::Success);  // positive definite
}

TEST(KalmanAxis, InvalidNoiseThrows) {
  KalmanAxisParams p;
  p.sigma_y = 0.0;
  EXPECT_THROW(KalmanAxis{p}, std::invalid_argument);
  p = KalmanAxisParams{};
  p.sigma_a = -1.0;
  EXPECT_THROW(KalmanAxis{p}, std::invalid_argument);
  p = KalmanAxisParams{};
  p.sigma_v = std::nan("");
  EXPECT_THROW(KalmanAxis{p}, std::invalid_argument);
  p = KalmanAxisParams{};
  p.initial_sigma_v = 0.0;
  EXPECT_THROW(KalmanAxis{p}, std::invalid_argument);
}

}  // namespace
}  // namespace vfo
