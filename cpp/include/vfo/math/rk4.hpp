#pragma once
/// @file
/// Classical fourth-order Runge–Kutta step for fixed-size Eigen states.

namespace vfo {

/// One RK4 step of ẋ = f(t, x) from (t, x) over h; f must return the state type.
template <typename State, typename Derivative>
State rk4_step(const Derivative& f, double t, const State& x, double h) {
  const State k1 = f(t, x);
  const State k2 = f(t + 0.5 * h, State(x + 0.5 * h * k1));
  const State k3 = f(t + 0.5 * h, State(x + 0.5 * h * k2));
  const State k4 = f(t + h, State(x + h * k3));
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace vfo
