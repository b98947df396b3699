#pragma once
/// @file
/// Short inline series for the plant's inner loop (Mtv3Plant::derivative and rk4_step), each
/// as accurate as the libm call it replaces (tests/cpp/math/test_series.cpp) and cheaper on the
/// step's critical path: no call, no square root or exp where the series suffices.

#include <cmath>

namespace vfo {

/// tanh(n)/n as a function of m = n² ≥ 0 (the creep law's gain; exactly 1 at m = 0).
///  - n < 3: Lambert's continued fraction tanh n / n = 1/(1 + m/(3 + m/(5 + … m/25))) (twelve
///    levels) as the ratio of two degree-6 polynomials in m with positive coefficients:
///    truncation < 7e-17, rounding < 1e-15 relative on [0, 9); no sqrt, no exp, no 0/0 at n = 0;
///  - 3 ≤ n ≤ 19: (1 − e^{−2n}) / ((1 + e^{−2n}) n);
///  - n > 19: 1/n, where e^{−2n} < 2^−54 leaves the formula above exactly 1/n.
inline double tanh_ratio_of_square(double m) noexcept {
  if (m < 9.0) {
    // Estrin's scheme (pairs, then powers m², m⁴): half the dependent steps of Horner's, and this
    // sits on the plant step's critical path.
    const double m2 = m * m;
    const double m4 = m2 * m2;
    const double num = ((1.0 + 0.14666666666666667 * m) + m2 * (0.0052173913043478265 + 6.625258799171843e-05 * m)) +
                       m4 * ((3.2286836253274086e-07 + 5.179706350792634e-10 * m) + m2 * 1.264885555749117e-13);
    const double den = ((1.0 + 0.48 * m) + m2 * (0.03188405797101449 + 0.0006625258799171842 * m)) +
                       m4 * ((5.230467473030402e-06 + 1.5193805295658393e-08 * m) + m2 * 1.1510458557316966e-11);
    return num / den;
  }
  const double n = std::sqrt(m);
  if (n > 19.0) return 1.0 / n;
  const double t = std::exp(-2.0 * n);
  return (1.0 - t) / ((1.0 + t) * n);
}

/// cos and sin of θ + δ from c = cos θ, s = sin θ, for a small step δ (an RK4 stage's heading):
/// the series of cos δ to δ⁸ and sin δ to δ⁷ (remainders < 3e-20 and 6e-18 for |δ| ≤ 0.05,
/// below the rounding of the result), std::cos and std::sin of θ + δ beyond that (or for NaN).
inline void rotate_by_small_angle(double c, double s, double theta, double delta, double& c_out,
                                  double& s_out) noexcept {
  if (!(std::fabs(delta) <= 0.05)) {
    c_out = std::cos(theta + delta);
    s_out = std::sin(theta + delta);
    return;
  }
  const double d2 = delta * delta;
  const double cd = 1.0 - d2 * (1.0 / 2 - d2 * (1.0 / 24 - d2 * (1.0 / 720 - d2 * (1.0 / 40320))));
  const double sd = delta * (1.0 - d2 * (1.0 / 6 - d2 * (1.0 / 120 - d2 * (1.0 / 5040))));
  c_out = c * cd - s * sd;
  s_out = s * cd + c * sd;
}

}  // namespace vfo
