#pragma once
/// @file
/// Parameters of the simulated MTv3 (mtv3_plant.hpp), apart from the plant so that a program that
/// only reads a configuration does not compile or link the simulation.

namespace vfo {

/// Physical and numerical parameters. Defaults describe a robot of the MTv3's class: a
/// two-wheeled robot fitting a 7.5 cm cube with small geared DC motors.
struct Mtv3Params {
  // --- body ---
  double mass = 0.35;            // [kg] small robot with motors, batteries, radio and LED marker mast: 0.3–0.4 kg class
  double yaw_inertia = 2.9e-4;   // [kg m^2] about the CoM: uniform 7 cm × 7 cm box, m(a²+b²)/12
  double com_offset = -0.006;    // [m] CoM ahead (+) of the axle; slightly behind, towards the support (batteries)
  double support_x = -0.03;      // [m] passive support (skid/caster) position ahead (+) of the axle; rear skid inside the 7.5 cm footprint
  double gravity = 9.81;         // [m/s^2]
  // --- wheels (the same for both) ---
  double wheel_radius = 0.02;    // [m] r of u1 = r(ωR−ωL)/b, u2 = r(ωR+ωL)/2
  double track_width = 0.066;    // [m] b, wheel contact distance; fits the 7.5 cm cube
  double wheel_inertia = 1e-5;   // [kg m^2] wheel (~2e-6) + gear ratio² × rotor (30² × ~9e-9), about the wheel axis
  double wheel_damping = 1e-5;   // [N m s/rad] gearbox viscous loss at the wheel: ~1 % of stall torque at 50 rad/s
  // --- motors (torque at the wheel, after the gearbox) ---
  double stall_torque = 0.05;    // [N m] current-limited torque; class of a 6 V 30:1 micro metal gearmotor (~0.06 N m)
  double free_speed = 100.0;     // [rad/s] no-load speed at full voltage (~1000 rpm): back-EMF limit, allows ≥ 60 rad/s
  double motor_time_constant = 0.002;  // [s] lag from torque demand to torque (current loop, PWM filter)
  // --- on-board wheel-speed PI loops (torque demand = kp e + ki ∫e) ---
  double pi_kp = 0.008;          // [N m s/rad] bandwidth kp/(J + m r²/2) ≈ 100 rad/s on a loaded wheel; ~550 rad/s, 40° margin, on a free one
  double pi_ki = 0.16;           // [N m/rad] PI zero at ki/kp = 20 rad/s, well below the bandwidth
  double pi_antiwindup = 50.0;   // [1/s] back-calculation rate pulling the integrator back while the torque saturates
  // --- integration ---
  double dt = 1e-3;              // [s] maximum RK4 step, in [1e-5, 1e-3] (1 to 100 kHz); stiff grounds are sub-stepped automatically
};

/// The checks of the Mtv3Plant constructor. @throws std::invalid_argument naming the field and value.
void validate(const Mtv3Params& p);

}  // namespace vfo
