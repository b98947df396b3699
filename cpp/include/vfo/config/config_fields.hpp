#pragma once
/// @file
/// The one list of configurable fields. For every parameter struct, visit(v, p) names each field
/// with its TOML key, unit, meaning and plausibility range; visit_config(v, c) walks the whole file
/// (tables in order, the trajectory and tracker kinds, the ground preset); visit_members(v, p)
/// walks the structs that are not one TOML table (their sub-structs and fields set elsewhere).
/// The TOML reader, the override path, the writer, the key table (configs/README.md), the range
/// checks and the Python bindings are visitors of these walks; nothing else lists a field.
///
/// A visitor V provides what the walks it is given call:
///   v(key, field, unit, meaning[, range])  one field (double, int, uint64, bool, string, Vector3d,
///                                          vector<pair<double, double>>); every numeric field but
///                                          the seeds has a plausibility Range (each element of an
///                                          array)
///   v.table(path, meaning)                 the following fields belong to table `path` ("filter.theta")
///   v.kind(key, field, choices, meaning)   a string field selecting which struct follows
///   v.variant(current, kind) -> bool       whether to walk the struct of `kind` (the reader and the
///                                          writer: only the selected one; the key table: all)
///   v.preset(key, ground, meaning)         the ground preset, which resets the fields after it
///   v.member(name, field, meaning)         (visit_members only) a sub-struct or a field that is no
///                                          key of its own table

#include <array>
#include <limits>
#include <type_traits>
#include <utility>

#include "vfo/config/experiment_config.hpp"
#include "vfo/loop/tracking_loop.hpp"
#include "vfo/plant/vision_sensor_params.hpp"
#include "vfo/trajectory/trajectory_config.hpp"
#include "vfo/vision/vision_params.hpp"

namespace vfo::config_fields {

/// A numeric key's plausibility range and why: a value outside it is a typo or a unit mistake
/// (k1 = 1e308, rate = 1e9) that the components' own checks (> 0, finite) would accept. The
/// bounds are wide on purpose: every value of the presets, the configs and the tests lies inside.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  ///< min itself excluded
  bool max_open = false;  ///< max itself excluded
  const char* why = nullptr;  ///< nullptr: no range (strings, booleans, seeds)

  constexpr bool bounded() const { return why != nullptr; }
  /// Whether `x` lies inside (NaN never does).
  constexpr bool contains(double x) const {
    return (min_open ? x > min : x >= min) && (max_open ? x < max : x <= max);
  }
};

constexpr Range closed(double min, double max, const char* why) { return {min, max, false, false, why}; }
constexpr Range open_closed(double min, double max, const char* why) { return {min, max, true, false, why}; }
constexpr Range open_open(double min, double max, const char* why) { return {min, max, true, true, why}; }

/// No range: the default of a visitor's range argument.
inline constexpr Range kNoRange{};


template <typename V> void visit(V& v, VfoParams& p) {
  v("k1", p.k1, "1/s", "orienting gain k1 > 0 of (19)",
    open_closed(0.0, 1e3, "k1 > 0 (19); a heading gain above 1000 1/s is beyond any camera rate"));
  v("kp", p.kp, "1/s", "position gain kp > 0 of (22)",
    open_closed(0.0, 1e3, "kp > 0 (22); a position gain above 1000 1/s is beyond any camera rate"));
  v("epsilon", p.epsilon, "m/s",
    "radius ε > 0 of the vicinity of H* = 0 in which θ_a is held (section 3)",
    open_closed(0.0, 10.0, "ε > 0; a vicinity above 10 m/s holds θ_a for ever on any ground robot"));
}

template <typename V> void visit(V& v, RamseteParams& p) {
  v("b", p.b, "rad²/m²", "aggressiveness b > 0 of RAMSETE (WPILib default 2)",
    open_closed(0.0, 1e3, "b > 0; WPILib suggests 2"));
  v("zeta", p.zeta, "-", "damping ζ ∈ (0, 1) of RAMSETE (WPILib default 0.7)",
    open_open(0.0, 1.0, "the RAMSETE damping is defined in (0, 1)"));
}

template <typename V> void visit(V& v, LtvUnicycleParams& p) {
  v("q_x", p.q_x, "m", "tolerated longitudinal error, Q = diag(1/q²) (Bryson; WPILib 0.0625)",
    open_closed(0.0, 100.0, "a tolerance beyond 100 m means no position feedback"));
  v("q_y", p.q_y, "m", "tolerated lateral error (WPILib 0.125)",
    open_closed(0.0, 100.0, "a tolerance beyond 100 m means no position feedback"));
  v("q_theta", p.q_theta, "rad", "tolerated heading error (WPILib 2)",
    open_closed(0.0, 100.0, "a tolerance beyond 100 rad means no heading feedback"));
  v("r_v", p.r_v, "m/s", "tolerated speed correction, R = diag(1/r²) (WPILib 1)",
    open_closed(0.0, 100.0, "beyond 100 m/s no ground robot follows the correction"));
  v("r_omega", p.r_omega, "rad/s", "tolerated yaw-rate correction (WPILib 2)",
    open_closed(0.0, 1e3, "beyond 1000 rad/s no ground robot follows the correction"));
  v("period", p.period, "s", "discretisation period T > 0 of the LQR: the frame period 1/[sensor] rate",
    closed(1e-4, 1.0, "a frame period of a 1 Hz … 10 kHz camera"));
}

template <typename V> void visit(V& v, KanayamaParams& p) {
  v("kx", p.kx, "1/s", "longitudinal gain K_x > 0 (Kanayama et al. 1990: 10)",
    open_closed(0.0, 1e3, "K_x > 0; above 1000 1/s beyond any camera rate"));
  v("ky", p.ky, "1/m²", "lateral gain K_y > 0 (Kanayama et al. 1990: 6.4e-3 1/cm²)",
    open_closed(0.0, 1e4, "K_y > 0; Kanayama's 64 1/m² times 150"));
  v("ktheta", p.ktheta, "1/m", "heading gain K_θ > 0 (Kanayama et al. 1990: 0.16 1/cm)",
    open_closed(0.0, 1e3, "K_θ > 0; Kanayama's 16 1/m times 60"));
}

template <typename V> void visit(V& v, DflParams& p) {
  v("kp", p.kp, "1/s²", "position gain kp > 0 of the linearised output y = (x, y)",
    open_closed(0.0, 1e4, "kp > 0; above 1e4 1/s² beyond any camera rate"));
  v("kd", p.kd, "1/s", "velocity gain kd > 0 of the linearised output",
    open_closed(0.0, 1e3, "kd > 0; above 1000 1/s beyond any camera rate"));
  v("min_speed", p.min_speed, "m/s", "|ξ| below this divides by ±min_speed (the singularity ξ = 0)",
    open_closed(0.0, 10.0, "> 0 (the singularity); above any ground robot's speed"));
  v("period", p.period, "s", "integration period T > 0 of the speed state ξ: the frame period 1/[sensor] rate",
    closed(1e-4, 1.0, "a frame period of a 1 Hz … 10 kHz camera"));
}

template <typename V> void visit_loop(V& v, TrackingLoopParams& p) {
  v("use_filtered_pose", p.use_filtered_pose, "-",
    "feed the controller the filtered pose instead of the vision pose (paper: false)");
  v("compensation", p.compensation, "-",
    "initial compensator state of a station run (experiments follow [experiment] compensation_on)");
  v("vision_latency", p.vision_latency, "s",
    "frames arrive this long after exposure (default: [sensor] latency_frames / rate)",
    closed(0.0, 1.0, "a frame a second old is no pose to track with"));
  v("predict_half_step", p.predict_half_step, "-",
    "evaluate the law at the middle of the coming interval (removes the zero-order-hold error)");
}

template <typename V> void visit(V& v, SkidSlipEstimatorParams& p) {
  v("delta_omega", p.delta_omega, "-", "cautious coefficient δω ∈ [0, 1] of (29)",
    closed(0.0, 1.0, "a cautious coefficient of (29)"));
  v("delta_x", p.delta_x, "-", "cautious coefficient δx ∈ [0, 1] of (30)",
    closed(0.0, 1.0, "a cautious coefficient of (30)"));
  v("delta_y", p.delta_y, "-", "cautious coefficient δy ∈ [0, 1] of (31)",
    closed(0.0, 1.0, "a cautious coefficient of (31)"));
  v("u2_rate_time_constant", p.u2_rate_time_constant, "s",
    "time constant T_f > 0 of the low-pass on the finite difference of u2",
    open_closed(0.0, 100.0, "T_f > 0; a low-pass slower than 100 s never follows u2"));
  v("align_to_filter_time", p.align_to_filter_time, "-",
    "project u2⁻ on the heading at t + T/2, the instant ẑ_v refers to (false: literal (30)–(31))");
}

template <typename V> void visit(V& v, SkidSlipObserverParams& p) {
  v("position_noise", p.position_noise, "m/√s",
    "displacement the skid model does not explain, per √s; 0: one vision σy per frame (σy/√T)",
    closed(0.0, 10.0, "≥ 0; 10 m/√s is no model at all"));
  v("heading_noise", p.heading_noise, "rad/√s",
    "heading change the skid model does not explain, per √s; 0: σy(θ)/√T",
    closed(0.0, 10.0, "≥ 0; 10 rad/√s is no model at all"));
  v("skid_rate", p.skid_rate, "m/s per √s", "random-walk rate of the constant robot-frame skid",
    open_closed(0.0, 100.0, "> 0; 100 m/s per √s is no model at all"));
  v("yaw_skid_rate", p.yaw_skid_rate, "rad/s per √s", "random-walk rate of the constant yaw-rate skid",
    open_closed(0.0, 100.0, "> 0; 100 rad/s per √s is no model at all"));
  v("coefficient_rate", p.coefficient_rate, "s per √s",
    "random-walk rate of the skid's coefficients on the lateral/longitudinal acceleration",
    closed(0.0, 100.0, "≥ 0; 100 s per √s is no model at all"));
  v("drift_rate", p.drift_rate, "m/s per √s", "random-walk rate of the world-frame drift (a sloped floor)",
    closed(0.0, 100.0, "≥ 0; 100 m/s per √s is no model at all"));
  v("feedforward", p.feedforward, "-",
    "learn the skid's dependence on the reference accelerations (false: constant terms only)");
  v("max_skid_angle", p.max_skid_angle, "rad",
    "largest skid angle atan(|v_s^l|/|u2t|) fed back: beyond it the wheels slide",
    closed(0.0, 1.5, "an angle below π/2 (the observer's own check)"));
}

template <typename V> void visit(V& v, LearningParams& p) {
  v("enabled", p.enabled, "-",
    "learn the skid-slip per place of the floor and feed it ahead of time (off: the estimator alone)");
  v("cell_size", p.cell_size, "m", "grid spacing of the skid memory over the floor",
    closed(1e-3, 10.0, "a millimetre … 10 m (the memory's own check)"));
  v("extent", p.extent, "m", "side of the square mapped region, centred on the reference's",
    closed(1e-3, 1e3, "≥ one cell; a lab floor up to 1 km (at most 4095 cells per side)"));
  v("heading_bins", p.heading_bins, "-", "heading bins over 2π: the skid depends on the direction of travel",
    closed(1.0, 64.0, "1 … 64 (the memory's own check)"));
  v("lead", p.lead, "s",
    "ILC phase lead: the memory is read this much further along the reference than the law's instant",
    closed(0.0, 10.0, "≥ 0; beyond 10 s the robot is somewhere else"));
  v("learning_gain", p.learning_gain, "-",
    "ILC gain: share of the skid the compensation missed (−(ė + kp e)) added per pass",
    closed(0.0, 10.0, "in [0, 10] (the memory's own check)"));
  v("q_length", p.q_length, "m", "ILC Q-filter: path length over which the missed skid is averaged before it is learned",
    closed(0.0, 10.0, "≥ 0 (the memory's own check)"));
  v("forgetting", p.forgetting, "-", "leak of the learned correction towards zero at each update of a place (ILC's Q < 1: bounds the learning noise)",
    closed(0.0, 0.999, "in [0, 1) (the memory's own check)"));
  v("smoothing_window", p.smoothing_window, "s",
    "window over which the skid really had is measured after the fact (where the wheels slide)",
    closed(1e-3, 1.0, "a frame … a second (the memory's own check)"));
  v("sliding_angle", p.sliding_angle, "rad",
    "skid angle measured after the fact beyond which a place learns nothing (the wheels slide)",
    closed(1e-3, 1.5, "an angle below π/2 (the memory's own check)"));
  v("slide_weight", p.slide_weight, "-",
    "weight a frame still learns with where the wheels slide (0: nothing learned there; 0.05 with lead 0.05 s: docs/skid_memory.md)",
    closed(0.0, 1.0, "in [0, 1] (the memory's own check)"));
  v("pass_gap", p.pass_gap, "m", "path travelled away from a place after which its next visit is a new pass",
    closed(0.0, 1e3, "≥ 0 (the memory's own check)"));
  v("settle", p.settle, "s",
    "time after the compensator is switched on before the memory learns (the loop's own transient)",
    closed(0.0, 1e3, "≥ 0 (the memory's own check)"));
  v("distrust", p.distrust, "-",
    "how fast a place whose miss opposes what it learned loses its earlier passes (0: never)",
    closed(0.0, 1e3, "≥ 0 (the memory's own check)"));
  v("memory_passes", p.memory_passes, "passes",
    "weight a place keeps at most (passes over it): beyond it older laps are forgotten",
    closed(1e-3, 1e6, "> 0 (the memory's own check)"));
  v("confident_passes", p.confident_passes, "passes", "weight of a place at full confidence",
    closed(1e-3, 1e6, "> 0 and ≤ memory_passes (the memory's own check)"));
  v("max_share", p.max_share, "-", "largest confidence given to the memory's correction",
    closed(0.0, 1.0, "a share in [0, 1]"));
  v("max_correction", p.max_correction, "m/s", "largest correction of the velocity skid per axis",
    closed(0.0, 100.0, "≥ 0; 100 m/s is no bound"));
  v("map_file", p.map_file, "-",
    "skid map read at start (format in skid_memory.hpp; empty: start empty)");
  v("save_file", p.save_file, "-",
    "skid map written atomically at each run's end (vfo-station: STOP, run complete, FAULT, signal; "
    "never by vfo replay; empty: not saved)");
}

template <typename V> void visit(V& v, KalmanAxisParams& p) {
  v("sigma_q", p.sigma_q, "m | rad", "process noise σq on the displacement per step (27)",
    closed(0.0, 100.0, "≥ 0; 100 m (rad) per step is no model at all"));
  v("sigma_v", p.sigma_v, "m/s | rad/s", "process noise σv on the velocity per step (27)",
    closed(0.0, 100.0, "≥ 0; 100 m/s (rad/s) per step is no model at all"));
  v("sigma_a", p.sigma_a, "m/s² | rad/s²", "process noise σa on the acceleration per step (27)",
    closed(0.0, 1e3, "≥ 0; 1000 m/s² (rad/s²) per step is no model at all"));
  v("sigma_y", p.sigma_y, "m | rad", "measurement noise σy (28)",
    open_closed(0.0, 10.0, "> 0; a camera with 10 m (rad) noise measures nothing"));
  v("initial_sigma_v", p.initial_sigma_v, "m/s | rad/s", "initial velocity spread σv0 of P0",
    open_closed(0.0, 1e3, "> 0; beyond 1000 m/s (rad/s) P0 is ill-conditioned"));
  v("initial_sigma_a", p.initial_sigma_a, "m/s² | rad/s²", "initial acceleration spread σa0 of P0",
    open_closed(0.0, 1e4, "> 0; beyond 1e4 m/s² (rad/s²) P0 is ill-conditioned"));
}

template <typename V> void visit(V& v, Mtv3Params& p) {
  v("mass", p.mass, "kg", "robot mass",
    open_closed(0.0, 1e3, "a mobile robot, not a vehicle: up to a tonne"));
  v("yaw_inertia", p.yaw_inertia, "kg m²", "yaw inertia about the centre of mass",
    open_closed(0.0, 1e3, "> 0; up to a tonne-sized robot"));
  v("com_offset", p.com_offset, "m", "centre of mass ahead (+) of the wheel axle",
    closed(-10.0, 10.0, "within a robot 20 m long"));
  v("support_x", p.support_x, "m", "passive support (skid) position ahead (+) of the axle",
    closed(-10.0, 10.0, "within a robot 20 m long"));
  v("gravity", p.gravity, "m/s²", "gravitational acceleration",
    open_closed(0.0, 100.0, "> 0; any planet (Earth 9.81)"));
  v("wheel_radius", p.wheel_radius, "m", "wheel radius r of the real robot",
    open_closed(0.0, 1.0, "> 0; a wheel up to 2 m across"));
  v("track_width", p.track_width, "m", "distance b between the wheel contact points",
    open_closed(0.0, 10.0, "> 0; a robot up to 10 m wide"));
  v("wheel_inertia", p.wheel_inertia, "kg m²", "wheel + reflected rotor inertia about the wheel axis",
    open_closed(0.0, 10.0, "> 0; a 2 m wheel of 20 kg is 10 kg m²"));
  v("wheel_damping", p.wheel_damping, "N m s/rad", "gearbox viscous loss at the wheel",
    closed(0.0, 100.0, "≥ 0; beyond 100 N m s/rad the wheel cannot turn"));
  v("stall_torque", p.stall_torque, "N m", "current-limited motor torque at the wheel",
    open_closed(0.0, 1e4, "> 0; up to a tonne-sized robot"));
  v("free_speed", p.free_speed, "rad/s", "no-load wheel speed at full voltage (back-EMF limit)",
    open_closed(0.0, 1e4, "> 0; 1e4 rad/s is ~100 000 rpm at the wheel"));
  v("motor_time_constant", p.motor_time_constant, "s", "lag from torque demand to torque",
    open_closed(0.0, 10.0, "> 0; a motor slower than 10 s is no actuator"));
  v("pi_kp", p.pi_kp, "N m s/rad", "proportional gain of the on-board wheel-speed PI loop",
    open_closed(0.0, 1e4, "> 0; beyond 1e4 N m s/rad the PI is unstable at the plant step"));
  v("pi_ki", p.pi_ki, "N m/rad", "integral gain of the on-board wheel-speed PI loop",
    closed(0.0, 1e6, "≥ 0; beyond 1e6 N m/rad the PI is unstable at the plant step"));
  v("pi_antiwindup", p.pi_antiwindup, "1/s", "back-calculation rate of the PI anti-windup",
    closed(0.0, 1e6, "≥ 0; beyond 1e6 1/s faster than the plant step"));
  v("dt", p.dt, "s", "largest RK4 step of the plant (stiff grounds are sub-stepped)",
    closed(1e-5, 1e-3, "the plant's own bounds: ≥ 1e-5 s (cost), ≤ 1 ms (accuracy)"));
}

template <typename V> void visit(V& v, WheelParams& p) {
  v("wheel_radius", p.wheel_radius, "m",
    "controller's wheel radius r (default: [robot] wheel_radius)",
    open_closed(0.0, 1.0, "> 0; a wheel up to 2 m across"));
  v("track_width", p.track_width, "m", "controller's track width b (default: [robot] track_width)",
    open_closed(0.0, 10.0, "> 0; a robot up to 10 m wide"));
  v("omega_max", p.omega_max, "rad/s",
    "largest wheel speed command; larger pairs are rescaled, curvature kept",
    open_closed(0.0, 1e4, "> 0; 1e4 rad/s is ~100 000 rpm at the wheel"));
}

template <typename V> void visit(V& v, GroundParams& p) {
  v("mu", p.mu, "-", "wheel–ground Coulomb coefficient (force saturates at μN)",
    open_closed(0.0, 10.0, "> 0; rubber on dry concrete is ~1, adhesives ~3"));
  v("creep_longitudinal", p.creep_longitudinal, "m/s",
    "longitudinal slip speed at which the force reaches tanh(1) of μN",
    open_closed(0.0, 10.0, "> 0; above 10 m/s there is no traction"));
  v("creep_lateral", p.creep_lateral, "m/s", "the same, lateral direction",
    open_closed(0.0, 10.0, "> 0; above 10 m/s there is no traction"));
  v("support_mu", p.support_mu, "-", "Coulomb coefficient of the passive support",
    closed(0.0, 10.0, "≥ 0; as μ"));
  v("support_creep", p.support_creep, "m/s", "regularisation speed of the support friction",
    open_closed(0.0, 10.0, "> 0; as the creep speeds"));
  v("mu_variation", p.mu_variation, "-",
    "relative RMS of μ over the ground, in [0, 1] (0: uniform ground)",
    closed(0.0, 1.0, "a relative RMS in [0, 1]"));
  v("patch_size", p.patch_size, "m", "size of the friction patches",
    open_closed(0.0, 1e3, "> 0; patches beyond 1 km are one uniform ground"));
  v("field_seed", p.field_seed, "-", "seed of the friction field's realisation");
  v("field_grid", p.field_grid, "-",
    "sample the friction field from its interpolation grid (false: the exact sum of modes, to check the grid)");
}

template <typename V> void visit(V& v, VisionSensorParams& p) {
  v("rate", p.rate, "Hz", "frame rate of the camera (the paper's 64 Hz)",
    closed(1.0, 1e4, "1 Hz … 10 kHz: the station answers every frame over LCM; 1e9 Hz is a typo"));
  v("sigma_position", p.sigma_position, "m", "position noise per axis",
    closed(0.0, 1.0, "≥ 0; a camera with 1 m noise measures nothing"));
  v("sigma_theta", p.sigma_theta, "rad", "heading noise",
    closed(0.0, 3.15, "≥ 0; a heading noise beyond π measures nothing"));
  v("latency_frames", p.latency_frames, "frames", "delivery delay of each frame after exposure",
    closed(0.0, kMaxVisionLatencyFrames, "the simulated camera's delay ring holds 31 frames"));
  v("drop_probability", p.drop_probability, "-", "per frame, probability that a drop burst starts",
    closed(0.0, 1.0, "a probability"));
  v("drop_burst_length", p.drop_burst_length, "frames", "length of each drop burst (≥ 1)",
    closed(1.0, 1e6, "≥ 1 frame; 1e6 frames is 4 h dark at 64 Hz"));
}

template <typename V> void visit(V& v, CircleParams& p) {
  v("radius", p.radius, "m", "circle radius",
    open_closed(0.0, 1e3, "> 0; a lab floor, not a race track"));
  v("speed", p.speed, "m/s", "|u2t| > 0; u1t = speed / radius",
    open_closed(0.0, 10.0, "> 0; 10 m/s is 6× the MTv3's top speed r·ω_max"));
  v("center_x", p.center_x, "m", "centre x",
    closed(-1e4, 1e4, "within 10 km (the station rejects poses beyond 100 m)"));
  v("center_y", p.center_y, "m", "centre y",
    closed(-1e4, 1e4, "within 10 km (the station rejects poses beyond 100 m)"));
  v("start_phase", p.start_phase, "rad", "polar angle of the start point about the centre",
    closed(-1e3, 1e3, "an angle; beyond ±1000 rad a typo"));
  v("counterclockwise", p.counterclockwise, "-", "turning direction");
  v("backward", p.backward, "-", "driven in reverse gear (u2t < 0)");
}

template <typename V> void visit(V& v, LineParams& p) {
  v("start_x", p.start_x, "m", "start x",
    closed(-1e4, 1e4, "within 10 km (the station rejects poses beyond 100 m)"));
  v("start_y", p.start_y, "m", "start y",
    closed(-1e4, 1e4, "within 10 km (the station rejects poses beyond 100 m)"));
  v("heading", p.heading, "rad", "direction of travel along the line",
    closed(-1e3, 1e3, "an angle; beyond ±1000 rad a typo"));
  v("speed", p.speed, "m/s", "|u2t| > 0",
    open_closed(0.0, 10.0, "> 0; 10 m/s is 6× the MTv3's top speed r·ω_max"));
  v("backward", p.backward, "-", "driven in reverse gear (u2t < 0)");
}

template <typename V> void visit(V& v, SinusoidParams& p) {
  v("start_x", p.start_x, "m", "start x",
    closed(-1e4, 1e4, "within 10 km (the station rejects poses beyond 100 m)"));
  v("start_y", p.start_y, "m", "start y",
    closed(-1e4, 1e4, "within 10 km (the station rejects poses beyond 100 m)"));
  v("heading", p.heading, "rad", "direction of the sinusoid's axis",
    closed(-1e3, 1e3, "an angle; beyond ±1000 rad a typo"));
  v("axis_speed", p.axis_speed, "m/s", "speed v > 0 along the axis",
    open_closed(0.0, 10.0, "> 0; 10 m/s is 6× the MTv3's top speed r·ω_max"));
  v("amplitude", p.amplitude, "m", "amplitude a ≥ 0 across the axis",
    closed(0.0, 1e3, "≥ 0; a lab floor, not a race track"));
  v("angular_frequency", p.angular_frequency, "rad/s", "angular frequency ω ≥ 0 in time",
    closed(0.0, 1e3, "≥ 0; above 1000 rad/s beyond any camera rate"));
  v("backward", p.backward, "-", "driven in reverse gear (u2t < 0)");
}

template <typename V> void visit(V& v, LemniscateParams& p) {
  v("center_x", p.center_x, "m", "centre x",
    closed(-1e4, 1e4, "within 10 km (the station rejects poses beyond 100 m)"));
  v("center_y", p.center_y, "m", "centre y",
    closed(-1e4, 1e4, "within 10 km (the station rejects poses beyond 100 m)"));
  v("size", p.size, "m", "half-width a > 0 of the figure eight",
    open_closed(0.0, 1e3, "> 0; a lab floor, not a race track"));
  v("angular_frequency", p.angular_frequency, "rad/s", "angular frequency ω > 0 (one lap 2π/ω)",
    open_closed(0.0, 1e3, "> 0; above 1000 rad/s beyond any camera rate"));
  v("backward", p.backward, "-", "driven in reverse gear (u2t < 0)");
}

template <typename V> void visit(V& v, LcmConfig& p) {
  v("url", p.url, "-", "LCM URL (ttl=0: traffic never leaves the host)");
  v("vision_channel", p.vision_channel, "-", "vision frames, camera → station");
  v("command_channel", p.command_channel, "-", "wheel commands, station → robot");
  v("status_channel", p.status_channel, "-", "station telemetry");
  v("station_command_channel", p.station_command_channel, "-",
    "operator commands START, STOP, COMPENSATION_ON/OFF");
  v("wheel_state_channel", p.wheel_state_channel, "-", "wheel states, robot → station");
  v("config_channel", p.config_channel, "-",
    "the station's whole config as TOML (at start, on START, about once a second): logs carry it");
  v("command_ack_channel", p.command_ack_channel, "-",
    "the station's answer to each operator command (accepted, or refused and why)");
  v("watchdog_timeout", p.watchdog_timeout, "s", "no valid frame for this long: zero command, FAULT",
    closed(0.02, 60.0,
           "≥ 20 ms: more than a 64 Hz frame period (1e-9 restarts the loop every frame); ≤ 60 s "
           "(1e9 switches the watchdog off)"));
  v("key_file", p.key_file, "-",
    "authenticated LCM: file of ≥ 32 raw key bytes (HMAC-SHA256 on every message); empty: off");
}

template <typename V> void visit(V& v, StationGuardParams& p) {
  v("max_utime_step", p.max_utime_step, "s",
    "a frame more than this ahead of the last accepted one is rejected",
    closed(1e-3, 3600.0, "the station's own bounds: a frame period … an hour"));
  v("resync_frames", p.resync_frames, "frames",
    "a consistent run of this many rejected frames re-anchors the clock / re-initialises the loop",
    closed(2.0, 1000.0, "the station's own bounds: a run needs 2 frames; 1000 is 16 s at 64 Hz"));
  v("workspace_bound", p.workspace_bound, "m", "a pose with |x| or |y| beyond this is rejected",
    closed(1e-3, 1e6, "the station's own bounds"));
  v("theta_bound", p.theta_bound, "rad", "a heading with |θ| beyond this is rejected",
    closed(10.0, 1e9, "the station's own bounds: ≥ 10 rad (the heading is continuous)"));
  v("max_speed", p.max_speed, "m/s", "innovation gate: largest robot speed",
    closed(1e-3, 1e3, "the station's own bounds"));
  v("max_yaw_rate", p.max_yaw_rate, "rad/s", "innovation gate: largest robot yaw rate",
    closed(1e-3, 1e4, "the station's own bounds"));
  v("gate_margin_position", p.gate_margin_position, "m",
    "innovation gate: position margin beyond max_speed · Δt",
    closed(0.0, 1e6, "the station's own bounds"));
  v("gate_margin_theta", p.gate_margin_theta, "rad",
    "innovation gate: heading margin beyond max_yaw_rate · Δt",
    closed(0.0, 1e3, "the station's own bounds"));
  v("max_frame_age", p.max_frame_age, "s",
    "a frame this much older than the frame clock predicts at receipt: zero command, FAULT",
    closed(1e-3, 3600.0, "the station's own bounds"));
  v("frame_clock_drift", p.frame_clock_drift, "s/s",
    "rate at which the best utime − now offset is forgotten (a lasting latency step is accepted)",
    closed(0.0, 1.0, "the station's own bounds: a rate in s/s"));
}

template <typename V> void visit(V& v, ScheduleParams& p) {
  v("warmup", p.warmup, "s", "time before t = 0 with the compensator in warmup_compensation",
    closed(0.0, 3600.0, "≥ 0; a warm-up beyond an hour is a typo"));
  v("duration", p.duration, "s", "recorded time after the warm-up",
    open_closed(0.0, 86400.0, "> 0; a day is 5.5 M frames at 64 Hz, the most a trace holds in memory"));
  v("warmup_compensation", p.warmup_compensation, "-", "compensator state during the warm-up");
  v("compensation_on", p.compensation_on, "s",
    "[start, end) intervals with the compensator ON, OFF elsewhere (Table 1)",
    closed(-1e6, 1e6, "each start and end: finite times within 11 days"));
  v("initial_offset", p.initial_offset, "rad, m, m",
    "robot start pose minus the reference start [Δθ, Δx, Δy]",
    closed(-100.0, 100.0, "each of Δθ, Δx, Δy: a start 100 rad or 100 m off the reference is a typo"));
  v("start", p.start, "-",
    "\"moving\": the robot starts with the reference's speed; \"rest\": standing still");
}

template <typename V> void visit(V& v, vision::Led3Params& p) {
  v("leds", p.leds, "m", "the three LEDs (x, y) in the robot frame (x forward, y left, origin at the axle midpoint)",
    closed(-1.0, 1.0, "each coordinate: on a robot's top, within 1 m of its axle"));
  v("height", p.height, "m", "height of the LED plane above the floor",
    closed(-10.0, 10.0, "a marker within 10 m of the floor"));
  v("threshold", p.threshold, "0..255", "an LED spot's pixels are at least this bright",
    closed(1.0, 255.0, "an 8-bit gray level"));
  v("min_area", p.min_area, "px", "smallest bright region taken for an LED",
    closed(1.0, 1e4, "at least one pixel; 1e4 px is a tenth of a VGA frame"));
  v("max_area", p.max_area, "px", "larger bright regions are glare, not LEDs",
    closed(1.0, 1e6, "at least one pixel; 1e6 px is more than a VGA frame"));
  v("side_tolerance", p.side_tolerance, "m", "a triangle whose sides differ more from the model's is no match",
    open_closed(0.0, 0.1, "> 0; beyond 10 cm any three spots match"));
  v("max_residual", p.max_residual, "m", "RMS of the rigid fit above this: frame invalid",
    open_closed(0.0, 0.1, "> 0; beyond 10 cm any fit passes"));
}

template <typename V> void visit(V& v, vision::AprilTagParams& p) {
  v("family", p.family, "-", "libapriltag family: tag36h11 (default; few false positives) | tag25h9 | tag16h5 | tagStandard41h12");
  v("id", p.id, "-", "id of the robot's tag in the family", closed(0.0, 1e5, "an id of a libapriltag family"));
  v("size", p.size, "m", "edge of the tag's black border square (libapriltag's tag size)",
    open_closed(0.0, 10.0, "> 0; a tag up to 10 m"));
  v("height", p.height, "m", "height of the tag's plane above the floor",
    closed(-10.0, 10.0, "a marker within 10 m of the floor"));
  v("offset_x", p.offset_x, "m", "tag centre ahead of the axle midpoint", closed(-1.0, 1.0, "on a robot's top"));
  v("offset_y", p.offset_y, "m", "tag centre left of the axle midpoint", closed(-1.0, 1.0, "on a robot's top"));
  v("offset_yaw", p.offset_yaw, "rad", "angle from the robot's x axis to the tag's x axis (printed right)",
    closed(-7.0, 7.0, "an angle within ±2π (and a little)"));
  v("max_hamming", p.max_hamming, "bits", "corrected bits accepted (0: exact codes only; use 0 with tag16h5)",
    closed(0.0, 3.0, "libapriltag corrects at most 3 bits"));
  v("decimate", p.decimate, "-", "libapriltag quad_decimate: quads searched on the image decimated by this, edges refined at full resolution",
    closed(1.0, 8.0, "libapriltag's useful decimations"));
  v("max_residual", p.max_residual, "m", "RMS of the corner fit above this: frame invalid",
    open_closed(0.0, 0.1, "> 0; beyond 10 cm any fit passes"));
}

template <typename V> void visit_vision(V& v, vision::VisionParams& p) {
  v("intrinsics_file", p.intrinsics_file, "-",
    "ROS camera_info YAML of the camera (plumb_bob); empty: the built-in 640×480 camera (f = 640 px)");
  v("rvec", p.rvec, "rad", "camera pose: Rodrigues vector of R in X_cam = R·X_floor + t (OpenCV)",
    closed(-7.0, 7.0, "each component: a rotation vector within ±2π (and a little)"));
  v("tvec", p.tvec, "m", "camera pose: t in X_cam = R·X_floor + t (OpenCV)",
    closed(-100.0, 100.0, "each component: a camera within 100 m of the floor origin"));
  v("exposure_time", p.exposure_time, "s", "shutter open time (the synthetic camera's motion blur)",
    closed(0.0, 1.0, "a shutter open up to a second"));
  v("exposure_latency", p.exposure_latency, "s",
    "capture timestamp minus the middle of the exposure (subtracted: VISION_POSE utime is the middle)",
    closed(-1.0, 1.0, "a timestamp within a second of its exposure"));
}

/// The whole configuration file, table by table, in the order the writer emits it.
template <typename V> void visit_config(V& v, ExperimentConfig& c) {
  v.table("experiment", "seed, timing and the compensator schedule (Table 1)");
  v("seed", c.seed, "-", "seed of the vision noise");
  visit(v, c.experiment.schedule);

  v.table("trajectory", "the reference trajectory q_t(τ); type selects the keys that follow");
  v.kind("type", c.trajectory.type, kTrajectoryTypes, "circle | line | sinusoid | lemniscate");
  if (v.variant(c.trajectory.type, "circle")) visit(v, c.trajectory.circle);
  if (v.variant(c.trajectory.type, "line")) visit(v, c.trajectory.line);
  if (v.variant(c.trajectory.type, "sinusoid")) visit(v, c.trajectory.sinusoid);
  if (v.variant(c.trajectory.type, "lemniscate")) visit(v, c.trajectory.lemniscate);

  v.table("controller", "tracking law; kind selects the keys that follow");
  v.kind("kind", c.experiment.loop.controller_kind, kTrackerKinds,
         "vfo: the paper's law (10)–(20) | ramsete | ltv: LTV unicycle LQR | kanayama | dfl: dynamic "
         "feedback linearisation");
  if (v.variant(c.experiment.loop.controller_kind, "vfo")) visit(v, c.experiment.loop.vfo);
  if (v.variant(c.experiment.loop.controller_kind, "ramsete")) visit(v, c.experiment.loop.ramsete);
  if (v.variant(c.experiment.loop.controller_kind, "ltv")) visit(v, c.experiment.loop.ltv);
  if (v.variant(c.experiment.loop.controller_kind, "kanayama")) visit(v, c.experiment.loop.kanayama);
  if (v.variant(c.experiment.loop.controller_kind, "dfl")) visit(v, c.experiment.loop.dfl);
  v.table("loop", "tracking loop wiring");
  visit_loop(v, c.experiment.loop);
  v.table("estimator", "skid-slip estimator; kind selects the keys that follow");
  v.kind("kind", c.experiment.loop.estimator_kind, kEstimatorKinds,
         "paper: (29)–(33) with cautious δ's | observer: extended-state observer");
  if (v.variant(c.experiment.loop.estimator_kind, "paper")) visit(v, c.experiment.loop.paper);
  if (v.variant(c.experiment.loop.estimator_kind, "observer")) visit(v, c.experiment.loop.observer);
  v.table("learning", "the spatial skid memory: learns the skid per place, feeds it ahead (off in the paper)");
  visit(v, c.experiment.loop.learning);
  v.table("filter.theta", "Kalman filter of θ (27)–(28)");
  visit(v, c.experiment.loop.filter.theta);
  v.table("filter.position", "Kalman filters of x and y (27)–(28)");
  visit(v, c.experiment.loop.filter.position);
  v.table("robot", "the simulated MTv3 (dynamic plant)");
  visit(v, c.experiment.robot);
  v.table("wheels", "the controller's wheel model and command limit");
  visit(v, c.experiment.loop.wheels);
  v.table("ground", "the ground: a preset, then any of its fields overridden");
  v.preset("preset", c.experiment.ground, "A | B | C | adhesive (ground.cpp lists their values)");
  visit(v, c.experiment.ground);
  v.table("sensor", "the simulated 64 Hz vision system (its seed is [experiment] seed)");
  visit(v, c.experiment.sensor);
  v.table("lcm", "LCM transport of vfo-station and vfo-robot-sim");
  visit(v, c.lcm);
  v.table("station", "vfo-station's guards against bad frames (clock, pose gate, frame age)");
  visit(v, c.station);
  v.table("vision", "vfo-vision: the overhead camera and the robot's marker; marker selects the keys that follow");
  visit_vision(v, c.vision);
  v.kind("marker", c.vision.marker, vision::kMarkerKinds,
         "led3: three LEDs in an asymmetric triangle (paper Sec. 4.1) | apriltag: one tag (libapriltag)");
  if (v.variant(c.vision.marker, "led3")) visit(v, c.vision.led3);
  if (v.variant(c.vision.marker, "apriltag")) visit(v, c.vision.apriltag);
}

// ------------------------------------------------------------------------------ struct members
// The structs whose fields are not all keys of one table: their members in declaration order.

template <typename V> void visit_members(V& v, GroundParams& p) {
  v.member("name", p.name, "preset name (\"A\", \"C+overrides\", \"custom\"), for messages and logs");
  visit(v, p);
}

template <typename V> void visit_members(V& v, VisionSensorParams& p) {
  visit(v, p);
  v.member("seed", p.seed, "seed of the vision noise (a configuration file sets it from [experiment] seed)");
}

template <typename V> void visit_members(V& v, PoseFilterParams& p) {
  v.member("theta", p.theta, "Kalman filter of θ (27)–(28)");
  v.member("position", p.position, "Kalman filters of x and y (27)–(28)");
}

template <typename V> void visit_members(V& v, TrackingLoopParams& p) {
  v.member("controller_kind", p.controller_kind, "the tracking law: one of TRACKER_KINDS");
  v.member("vfo", p.vfo, "gains of the VFO law (10)–(20) (controller_kind 'vfo')");
  v.member("ramsete", p.ramsete, "gains of RAMSETE (controller_kind 'ramsete')");
  v.member("ltv", p.ltv, "tolerances of the LTV unicycle LQR (controller_kind 'ltv')");
  v.member("kanayama", p.kanayama, "gains of Kanayama's law (controller_kind 'kanayama')");
  v.member("dfl", p.dfl, "gains of dynamic feedback linearisation (controller_kind 'dfl')");
  v.member("filter", p.filter, "the three Kalman filters (27)–(28)");
  v.member("estimator_kind", p.estimator_kind, "the skid-slip estimator: one of ESTIMATOR_KINDS");
  v.member("paper", p.paper, "the paper's estimator (29)–(33) (estimator_kind 'paper')");
  v.member("observer", p.observer, "the extended-state observer (estimator_kind 'observer')");
  v.member("learning", p.learning, "the spatial skid memory (off by default)");
  v.member("wheels", p.wheels, "the controller's wheel model and command limit");
  visit_loop(v, p);
}

template <typename V> void visit_members(V& v, ExperimentParams& p) {
  v.member("loop", p.loop, "the tracking loop");
  v.member("robot", p.robot, "the simulated MTv3");
  v.member("ground", p.ground, "the ground");
  v.member("sensor", p.sensor, "the simulated camera");
  v.member("schedule", p.schedule, "warm-up, duration and the Table 1 schedule");
}

template <typename V> void visit_members(V& v, TrajectoryConfig& p) {
  v.member("type", p.type, "which trajectory: one of TRAJECTORY_TYPES");
  v.member("circle", p.circle, "parameters of type 'circle'");
  v.member("line", p.line, "parameters of type 'line'");
  v.member("sinusoid", p.sinusoid, "parameters of type 'sinusoid'");
  v.member("lemniscate", p.lemniscate, "parameters of type 'lemniscate'");
}

template <typename V> void visit_members(V& v, vision::VisionParams& p) {
  visit_vision(v, p);
  v.member("marker", p.marker, "the marker kind: one of MARKER_KINDS");
  v.member("led3", p.led3, "the LED triangle (marker 'led3')");
  v.member("apriltag", p.apriltag, "the AprilTag (marker 'apriltag')");
}

template <typename V> void visit_members(V& v, ExperimentConfig& p) {
  v.member("experiment", p.experiment, "everything but the trajectory");
  v.member("trajectory", p.trajectory, "the reference trajectory");
  v.member("lcm", p.lcm, "LCM transport");
  v.member("station", p.station, "the station's guards against bad frames");
  v.member("vision", p.vision, "vfo-vision: camera and marker");
  v.member("seed", p.seed, "seed of the vision noise");
}

/// The visitor type of the detection traits below (never defined: only their declarations are looked at).
struct FieldProbe;

/// Whether T has a field list of its own (visit(v, T&)): the structs of one TOML table.
template <typename T, typename = void> struct has_fields : std::false_type {};
template <typename T>
struct has_fields<T, std::void_t<decltype(visit(std::declval<FieldProbe&>(), std::declval<T&>()))>>
    : std::true_type {};
/// Whether T has a member walk (visit_members(v, T&)).
template <typename T, typename = void> struct has_members : std::false_type {};
template <typename T>
struct has_members<T, std::void_t<decltype(visit_members(std::declval<FieldProbe&>(), std::declval<T&>()))>>
    : std::true_type {};

}  // namespace vfo::config_fields
