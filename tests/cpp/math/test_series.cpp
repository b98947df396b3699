#include "vfo/math/series.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vfo {
namespace {

// The creep gain against std::tanh(n)/n (itself within an ulp or two) on n ∈ (0, 40] with 40,000
// points, densest where the three branches meet (n = 3 and 19): relative error ≤ 2e-15.
TEST(Series, TanhRatioOfSquareIsTanhOverNToLibmAccuracy) {
  EXPECT_EQ(tanh_ratio_of_square(0.0), 1.0);  // the n → 0 limit, no 0/0
  double worst = 0.0;
  for (int i = 1; i <= 40000; ++i) {
    const double n = 40.0 * std::pow(i / 40000.0, 2.0);
    const double expected = std::tanh(n) / n;
    worst = std::max(worst, std::fabs(tanh_ratio_of_square(n * n) / expected - 1.0));
  }
  for (double n : {2.999999999, 3.0, 3.000000001, 18.99999, 19.0, 19.00001, 1e-8, 1e-4, 1e3, 1e8}) {
    worst = std::max(worst, std::fabs(tanh_ratio_of_square(n * n) / (std::tanh(n) / n) - 1.0));
  }
  EXPECT_LT(worst, 2e-15);
  EXPECT_GT(worst, 0.0);
  EXPECT_TRUE(std::isnan(tanh_ratio_of_square(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_EQ(tanh_ratio_of_square(std::numeric_limits<double>::infinity()), 0.0);
}

// Rotation by a small angle against cos and sin of the exact θ + δ (long double: the double sum
// θ + δ alone is off by up to half an ulp of θ, 1.8e-15 at θ = 20), for θ over several turns and
// |δ| up to the series' limit 0.05: absolute error ≤ 4e-16; beyond it, std::cos/std::sin of the sum.
TEST(Series, RotationBySmallAngleIsCosAndSinOfTheSum) {
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double theta = -20.0 + 0.0201 * i;
    for (double delta : {0.0, 1e-9, -3e-4, 2.5e-3, -0.0123, 0.04999, -0.05}) {
      double c, s;
      rotate_by_small_angle(std::cos(theta), std::sin(theta), theta, delta, c, s);
      const long double exact = static_cast<long double>(theta) + delta;
      worst = std::max({worst, static_cast<double>(std::fabs(c - std::cos(exact))),
                        static_cast<double>(std::fabs(s - std::sin(exact)))});
    }
    for (double delta : {0.051, -0.3}) {
      double c, s;
      rotate_by_small_angle(std::cos(theta), std::sin(theta), theta, delta, c, s);
      EXPECT_EQ(c, std::cos(theta + delta));
      EXPECT_EQ(s, std::sin(theta + delta));
    }
  }
  EXPECT_LT(worst, 4e-16);
  double c, s;
  rotate_by_small_angle(1.0, 0.0, 0.0, std::numeric_limits<double>::quiet_NaN(), c, s);
  EXPECT_TRUE(std::isnan(c) && std::isnan(s));  // NaN is not "small": std::cos(NaN)
}

}  // namespace
}  // namespace vfo
