#include "vfo/plant/friction_field.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace vfo {
namespace {

constexpr double kPatch = 0.15;  // [m]
constexpr double kPi = 3.141592653589793;

struct Moments {
  double mean = 0.0;
  double rms = 0.0;
};

// Spatial moments of f over a square of 100 patch sizes (the longest mode wavelength is ≈ 15
// patch sizes, so its residual mean over the square is ≲ 0.02), from 100 000 uniform points.
Moments spatial_moments(const FrictionField& field) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> coordinate(0.0, 100.0 * kPatch);
  constexpr int kSamples = 100000;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double f = field.shape(coordinate(rng), coordinate(rng));
    sum += f;
    sum_sq += f * f;
  }
  return {sum / kSamples, std::sqrt(sum_sq / kSamples)};
}

// Spatial correlation E[f(p) f(p + r u)] / E[f²] over random points p and directions u.
double correlation_at(const FrictionField& field, double lag) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(0.0, 100.0 * kPatch);
  std::uniform_real_distribution<double> direction(0.0, 2.0 * kPi);
  constexpr int kSamples = 40000;
  double cross = 0.0;
  double power = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double x = coordinate(rng);
    const double y = coordinate(rng);
    const double a = direction(rng);
    const double f0 = field.shape(x, y);
    cross += f0 * field.shape(x + lag * std::cos(a), y + lag * std::sin(a));
    power += f0 * f0;
  }
  return cross / power;
}

TEST(FrictionField, ZeroMeanUnitRmsOverLargeArea) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Moments m = spatial_moments(FrictionField(0.2, kPatch, seed));
    EXPECT_NEAR(m.mean, 0.0, 0.03) << "seed " << seed;
    EXPECT_NEAR(m.rms, 1.0, 0.02) << "seed " << seed;
  }
}

// Gaussian covariance ρ(r) = exp(−r²/(2ℓ²)), ℓ = patch_size/2: ρ(ℓ/2) = e^(−1/8) = 0.88,
// ρ(patch_size) = e^(−2) = 0.135, ρ(3 patch_size) = e^(−18) ≈ 0. A realisation with N = 24
// modes has (1/N) Σ J0(|k_i| r) instead; with the stratified radii it stays within ≈ 0.01 of ρ
// (seeds 1–8 measured 0.879–0.886, 0.132–0.137, |·| ≤ 0.007; the sampling error is ≈ 0.01).
TEST(FrictionField, CorrelationLengthIsPatchSize) {
  for (std::uint64_t seed : {1u, 5u}) {
    const FrictionField field(0.2, kPatch, seed);
    const double near = correlation_at(field, kPatch / 4.0);
    const double one = correlation_at(field, kPatch);
    const double far = correlation_at(field, 3.0 * kPatch);
    EXPECT_NEAR(near, std::exp(-1.0 / 8.0), 0.04) << "seed " << seed;
    EXPECT_NEAR(one, std::exp(-2.0), 0.04) << "seed " << seed;
    EXPECT_LT(std::abs(far), 0.04) << "seed " << seed;
  }
}

TEST(FrictionField, DeterministicPerSeed) {
  const FrictionField a(0.2, kPatch, 11);
  const FrictionField b(0.2, kPatch, 11);
  const FrictionField c(0.2, kPatch, 12);
  int differing = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = 0.037 * i - 1.0;
    const double y = 0.021 * i + 0.5;
    EXPECT_EQ(a.factor(x, y), b.factor(x, y));
    if (a.shape(x, y) != c.shape(x, y)) ++differing;
  }
  EXPECT_EQ(differing, 100);
}

TEST(FrictionField, FactorIsOnePlusAmplitudeTimesShapeAboveTheFloor) {
  const FrictionField field(0.2, kPatch, 3);
  EXPECT_DOUBLE_EQ(field.mu_variation(), 0.2);
  for (int i = 0; i < 50; ++i) {
    const double x = 0.05 * i;
    const double y = -0.03 * i;
    const double expected = 1.0 + 0.2 * field.shape(x, y);
    if (expected > FrictionField::kMinFactor) {
      EXPECT_DOUBLE_EQ(field.factor(x, y), expected);
    }
  }
}

// factors() (three contacts in one pass; what the plant samples with field_grid = false) is
// factor() at each point, bit for bit, whichever build of the mode sum (AVX or SSE2) the CPU
// selects; uniform ground gives ones.
TEST(FrictionField, FactorsOfThreePointsAreFactorBitForBit) {
  const FrictionField field(0.3, kPatch, 5);
  int differing = 0;
  for (int i = 0; i < 500; ++i) {
    const double x[3] = {0.013 * i - 2.0, 0.7 - 0.011 * i, 0.029 * i};
    const double y[3] = {0.5 - 0.017 * i, 0.023 * i - 1.0, -0.007 * i};
    double out[3];
    field.factors(x, y, out);
    for (int p = 0; p < 3; ++p) {
      if (out[p] != field.factor(x[p], y[p])) ++differing;
    }
  }
  EXPECT_EQ(differing, 0);
  double ones[3];
  FrictionField().factors({0.1, 0.2, 0.3}, {0.0, 1.0, 2.0}, ones);
  EXPECT_EQ(ones[0], 1.0);
  EXPECT_EQ(ones[2], 1.0);
}

// The grid the plant samples (sampled_factors) against the exact sum, at 20,000 random points
// over the grid, on the three presets' patch sizes and amplitudes: the bicubic Hermite error
// with h = patch/16 is of order (h⁴/384) Σ(k_x⁴ + k_y⁴) sqrt(2/N) (the largest |k| h ≈ 0.35);
// measured: at most 2.1e-5 of the unit field, i.e. ≤ 6e-6 in μ/μ0 on C.
TEST(FrictionField, SampledFactorsAreTheExactFieldTo3e5OfItsAmplitude) {
  struct Case { double a, patch; std::uint64_t seed; };
  for (const Case& c : {Case{0.15, 0.15, 5}, Case{0.18, 0.15, 4}, Case{0.30, 0.13, 5}, Case{1.0, 0.05, 9}}) {
    FrictionField field(c.a, c.patch, c.seed);
    ASSERT_GT(field.grid_step(), 0.0);
    EXPECT_DOUBLE_EQ(field.grid_step(), c.patch / FrictionField::kGridPerPatch);
    EXPECT_GE(field.grid_half_width(), std::min(4.0, FrictionField::kGridMaxHalf * field.grid_step()) - 1e-12);
    std::mt19937_64 rng(c.seed);
    std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
    double worst = 0.0;
    for (int i = 0; i < 20000; ++i) {
      const double x = coordinate(rng), y = coordinate(rng);
      const double exact = field.factor(x, y);
      if (exact == FrictionField::kMinFactor) continue;  // on the floor both are the floor
      worst = std::max(worst, std::fabs(field.sampled_factor(x, y) - exact));
    }
    EXPECT_LT(worst, 3e-5 * c.a) << "patch " << c.patch;
    EXPECT_GT(worst, 0.0);  // it is an interpolation, not the sum
    EXPECT_GT(field.grid_cells_filled(), 1000);
  }
}

// A sample depends on its point only: fields of the same patch size and seed share one grid
// (filled once per process: a second field refills nothing), a private grid filled in the
// opposite order and a copy give the same bits, other seeds and patch sizes get their own grid;
// off the grid and for three points at once it is what factors() gives.
TEST(FrictionField, SampledFactorsDoNotDependOnTheOrderOfVisitsOrOnSharing) {
  constexpr int kPoints = 3000;
  std::vector<double> xs(kPoints), ys(kPoints), first(kPoints);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coordinate(-0.6, 0.6);
  for (int i = 0; i < kPoints; ++i) {
    xs[i] = coordinate(rng);
    ys[i] = coordinate(rng);
  }
  // A seed no other test uses, so that this process's grid for it starts empty.
  FrictionField forward(0.3, 0.13, 987654321);
  EXPECT_EQ(forward.grid_cells_filled(), 0);
  for (int i = 0; i < kPoints; ++i) first[i] = forward.sampled_factor(xs[i], ys[i]);
  const std::int64_t filled = forward.grid_cells_filled();
  EXPECT_GT(filled, 1000);
  // The same ground built again: it shares the filled grid and samples the same bits.
  FrictionField again(0.3, 0.13, 987654321);
  EXPECT_EQ(again.grid_cells_filled(), filled);
  int differing = 0;
  for (int i = kPoints - 1; i >= 0; --i) differing += again.sampled_factor(xs[i], ys[i]) != first[i];
  EXPECT_EQ(again.grid_cells_filled(), filled);  // nothing refilled
  // Another amplitude shares the unit field's grid too: 1 + a f from the same f.
  FrictionField weaker(0.15, 0.13, 987654321);
  EXPECT_EQ(weaker.grid_cells_filled(), filled);
  // A grid of its own (not shared), filled in the opposite order: the same bits.
  FrictionField backward(0.3, 0.13, 987654321, FrictionField::GridSharing::kPrivate);
  EXPECT_EQ(backward.grid_cells_filled(), 0);
  for (int i = kPoints - 1; i >= 0; --i) differing += backward.sampled_factor(xs[i], ys[i]) != first[i];
  EXPECT_EQ(backward.grid_cells_filled(), filled);
  EXPECT_EQ(forward.grid_cells_filled(), filled);
  // Another seed or patch size: another grid.
  EXPECT_EQ(FrictionField(0.3, 0.13, 987654322).grid_cells_filled(), 0);
  EXPECT_EQ(FrictionField(0.3, 0.12, 987654321).grid_cells_filled(), 0);
  FrictionField copy = forward;
  for (int i = 0; i < kPoints; ++i) differing += copy.sampled_factor(xs[i], ys[i]) != first[i];
  for (int i = 0; i + 2 < kPoints; i += 3) {
    double out[3];
    forward.sampled_factors({xs[i], xs[i + 1], xs[i + 2]}, {ys[i], ys[i + 1], ys[i + 2]}, out);
    for (int p = 0; p < 3; ++p) differing += out[p] != first[i + p];
  }
  EXPECT_EQ(differing, 0);
  // Off the grid: the exact sum (all three points, if one is off).
  const double far = forward.grid_half_width() + 1.0;
  double out[3], exact[3];
  forward.sampled_factors({0.1, far, 0.2}, {0.0, 0.3, -0.1}, out);
  forward.factors({0.1, far, 0.2}, {0.0, 0.3, -0.1}, exact);
  for (int p = 0; p < 3; ++p) EXPECT_EQ(out[p], exact[p]);
  EXPECT_EQ(FrictionField().sampled_factor(0.3, 0.4), 1.0);
}

// Two threads filling one shared grid at the same time (their own fields, same ground, opposite
// orders) sample what a private grid samples, bit for bit, and each cell is filled once.
TEST(FrictionField, ThreadsSharingAGridSampleThePrivateGridsBits) {
  constexpr int kPoints = 20000;
  std::vector<double> xs(kPoints), ys(kPoints), expected(kPoints);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  FrictionField reference(0.3, 0.13, 55555, FrictionField::GridSharing::kPrivate);
  for (int i = 0; i < kPoints; ++i) {
    xs[i] = coordinate(rng);
    ys[i] = coordinate(rng);
    expected[i] = reference.sampled_factor(xs[i], ys[i]);
  }
  std::vector<double> forward(kPoints), backward(kPoints);
  std::thread a([&] {
    FrictionField field(0.3, 0.13, 55555);
    for (int i = 0; i < kPoints; ++i) forward[i] = field.sampled_factor(xs[i], ys[i]);
  });
  std::thread b([&] {
    FrictionField field(0.3, 0.13, 55555);
    for (int i = kPoints - 1; i >= 0; --i) backward[i] = field.sampled_factor(xs[i], ys[i]);
  });
  a.join();
  b.join();
  int differing = 0;
  for (int i = 0; i < kPoints; ++i) differing += (forward[i] != expected[i]) + (backward[i] != expected[i]);
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(FrictionField(0.3, 0.13, 55555).grid_cells_filled(), reference.grid_cells_filled());
}

// With a = 1 the raw 1 + f dips below 0.1 on ≈ 18 % of the area (f < −0.9); μ must not.
TEST(FrictionField, FloorKeepsFrictionPositive) {
  const FrictionField field(1.0, kPatch, 2);
  int floored = 0;
  for (int i = 0; i < 200; ++i) {
    for (int j = 0; j < 200; ++j) {
      const double factor = field.factor(0.01 * i, 0.01 * j);
      EXPECT_GE(factor, FrictionField::kMinFactor);
      if (factor == FrictionField::kMinFactor) ++floored;
    }
  }
  EXPECT_GT(floored, 0);
}

TEST(FrictionField, ZeroVariationIsExactlyUniform) {
  const FrictionField defaulted;
  const FrictionField zero(0.0, 0.3, 99);
  EXPECT_TRUE(defaulted.uniform());
  EXPECT_TRUE(zero.uniform());
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(zero.factor(0.1 * i, -0.2 * i), 1.0);
    EXPECT_EQ(zero.shape(0.1 * i, -0.2 * i), 0.0);
    EXPECT_EQ(defaulted.factor(0.1 * i, -0.2 * i), 1.0);
  }
}

TEST(FrictionField, InvalidParamsThrowNamingTheField) {
  const auto expect_bad = [](double variation, double patch, const std::string& field) {
    try {
      FrictionField f(variation, patch, 1);
      ADD_FAILURE() << "no exception for " << field << " (" << variation << ", " << patch << ")";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expect_bad(-0.1, kPatch, "mu_variation");
  expect_bad(1.5, kPatch, "mu_variation");
  expect_bad(std::numeric_limits<double>::quiet_NaN(), kPatch, "mu_variation");
  expect_bad(0.2, 0.0, "patch_size");
  expect_bad(0.2, -1.0, "patch_size");
  expect_bad(0.2, std::numeric_limits<double>::infinity(), "patch_size");
}

}  // namespace
}  // namespace vfo
