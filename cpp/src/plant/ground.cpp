// Ground presets. The paper gives no friction data, only the result: on all three grounds the
// lateral skid v_sy^l is "about 0.1 m/s in the mean value, but temporarily even almost 0.2 m/s",
// with the most intensive skid on C (Sec. 4.3, Figs. 6, 11, 16). The presets are calibrated to
// that with the open-loop paper circle (wheel commands of u2 = 0.93 m/s, u1 = 3.1 rad/s, start
// rolling without slip, means over t = 5–10 s, default Mtv3Params; test_mtv3_plant.cpp):
//
//   ground     mu    creep_lat  creep_long   v_sy^l    v_sx^l    omega_s    delta_s
//   A          0.55  0.12       0.05         -0.101    -0.014    +0.20      -0.110   [m/s, m/s, rad/s, rad]
//   B          0.60  0.165      0.05         -0.120    -0.013    +0.17      -0.130
//   C          0.48  0.16       0.05         -0.176    -0.024    +0.25      -0.191
//   adhesive   1.0   0.002      0.001        -0.0008   -0.0001   +0.002     -0.001
//
// (v_sy^l < 0: outwards of the left-hand circle.) The circle needs ω v ≈ 2.9 m/s² ≈ 0.29 g, so
// with the 80 % of the weight on the wheels μ must exceed ≈ 0.37; C breaks away (spins out) at
// μ ≈ 0.43, so its 0.48 keeps ~10 % margin. Why the values differ:
//  - A, smooth teflon-like: moderate grip, creep_lateral 0.12 m/s to land the 0.1 m/s skid.
//  - B, porous veneered: the texture grips more (μ 0.6) but the fibres make the contact softer
//    (larger creep), giving a slightly larger mean skid than A with different dynamics.
//  - C, smooth varnished, "highly slippery": lowest μ, soft creep, the largest skid.
//  - adhesive: the nominal model (1); creep velocities of mm/s make the contacts stiff, which
//    Mtv3Plant absorbs by sub-stepping (integration_step() ≈ 1.5e-5 s). A longitudinal creep of
//    1 mm/s keeps the yaw creep (the wheels' lateral force acts off the CoM) at 0.002 rad/s.
// creep_longitudinal 0.05 m/s on A–C mainly sets the yaw-rate skid ω_s (0.02 m/s gives
// ω_s ≈ 0.08 rad/s on A with v_sy^l −0.097); the paper does not report ω_s, so the softer value,
// which also integrates at dt = 1e-3 with only 2 sub-steps, is an assumption. Support friction
// (μ 0.3, 0.01 m/s) is that of a plastic skid, the same on all grounds.

#include "vfo/plant/ground.hpp"

#include <stdexcept>

namespace vfo {

GroundParams ground_preset(const std::string& name) {
  GroundParams g;
  g.name = name;
  if (name == "A") {
    g.mu = 0.55;
    g.creep_longitudinal = 0.05;
    g.creep_lateral = 0.12;
  } else if (name == "B") {
    g.mu = 0.6;
    g.creep_longitudinal = 0.05;
    g.creep_lateral = 0.165;
  } else if (name == "C") {
    g.mu = 0.48;
    g.creep_longitudinal = 0.05;
    g.creep_lateral = 0.16;
  } else if (name == "adhesive") {
    g.mu = 1.0;
    g.creep_longitudinal = 0.001;
    g.creep_lateral = 0.002;
  } else {
    throw std::invalid_argument("ground_preset: unknown ground name '" + name +
                                "' (expected \"A\", \"B\", \"C\" or \"adhesive\")");
  }
  return g;
}

}  // namespace vfo
