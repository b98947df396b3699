#pragma once
// The one list of configurable fields: for every parameter struct its TOML key, unit and meaning,
// and visit_config(), the walk over the whole file (tables in order, the trajectory kind, the
// ground preset). The reader, the override path, the TOML writer and the key table
// (config_keys(), configs/README.md) are visitors of this walk and nothing else lists a key.
//
// A visitor V provides:
//   v(key, field, unit, meaning)          one field (double, int, uint64, bool, string, Vector3d,
//                                          vector<pair<double, double>>)
//   v.table(path, meaning)                 the following fields belong to table `path` ("filter.theta")
//   v.kind(key, field, choices, meaning)   a string field selecting which struct follows
//   v.variant(current, kind) -> bool       whether to walk the struct of `kind` (the reader and the
//                                          writer: only the selected one; the key table: all)
//   v.preset(key, ground, meaning)         the ground preset, which resets the fields after it

#include <array>

#include "vfo/config/experiment_config.hpp"

namespace vfo::config_fields {

inline constexpr std::array<const char*, 4> kTrajectoryTypes{"circle", "line", "sinusoid",
                                                             "lemniscate"};
inline constexpr std::array<const char*, 2> kEstimatorKinds{"paper", "observer"};

template <typename V> void visit(V& v, VfoParams& p) {
  v("k1", p.k1, "1/s", "orienting gain k1 > 0 of (19)");
  v("kp", p.kp, "1/s", "position gain kp > 0 of (22)");
  v("epsilon", p.epsilon, "m/s",
    "radius ε > 0 of the vicinity of H* = 0 in which θ_a is held (section 3)");
}

template <typename V> void visit(V& v, RamseteParams& p) {
  v("b", p.b, "rad²/m²", "aggressiveness b > 0 of RAMSETE (WPILib default 2)");
  v("zeta", p.zeta, "-", "damping ζ ∈ (0, 1) of RAMSETE (WPILib default 0.7)");
}

template <typename V> void visit(V& v, LtvUnicycleParams& p) {
  v("q_x", p.q_x, "m", "tolerated longitudinal error, Q = diag(1/q²) (Bryson; WPILib 0.0625)");
  v("q_y", p.q_y, "m", "tolerated lateral error (WPILib 0.125)");
  v("q_theta", p.q_theta, "rad", "tolerated heading error (WPILib 2)");
  v("r_v", p.r_v, "m/s", "tolerated speed correction, R = diag(1/r²) (WPILib 1)");
  v("r_omega", p.r_omega, "rad/s", "tolerated yaw-rate correction (WPILib 2)");
  v("period", p.period, "s", "discretisation period T > 0 of the LQR: the frame period 1/[sensor] rate");
}

template <typename V> void visit(V& v, KanayamaParams& p) {
  v("kx", p.kx, "1/s", "longitudinal gain K_x > 0 (Kanayama et al. 1990: 10)");
  v("ky", p.ky, "1/m²", "lateral gain K_y > 0 (Kanayama et al. 1990: 6.4e-3 1/cm²)");
  v("ktheta", p.ktheta, "1/m", "heading gain K_θ > 0 (Kanayama et al. 1990: 0.16 1/cm)");
}

template <typename V> void visit(V& v, DflParams& p) {
  v("kp", p.kp, "1/s²", "position gain kp > 0 of the linearised output y = (x, y)");
  v("kd", p.kd, "1/s", "velocity gain kd > 0 of the linearised output");
  v("min_speed", p.min_speed, "m/s", "|ξ| below this divides by ±min_speed (the singularity ξ = 0)");
  v("period", p.period, "s", "integration period T > 0 of the speed state ξ: the frame period 1/[sensor] rate");
}

template <typename V> void visit_loop(V& v, TrackingLoopParams& p) {
  v("use_filtered_pose", p.use_filtered_pose, "-",
    "feed the controller the filtered pose instead of the vision pose (paper: false)");
  v("compensation", p.compensation, "-",
    "initial compensator state of a station run (experiments follow [experiment] compensation_on)");
  v("vision_latency", p.vision_latency, "s",
    "frames arrive this long after exposure (default: [sensor] latency_frames / rate)");
  v("predict_half_step", p.predict_half_step, "-",
    "evaluate the law at the middle of the coming interval (removes the zero-order-hold error)");
}

template <typename V> void visit(V& v, SkidSlipEstimatorParams& p) {
  v("delta_omega", p.delta_omega, "-", "cautious coefficient δω ∈ [0, 1] of (32)");
  v("delta_x", p.delta_x, "-", "cautious coefficient δx ∈ [0, 1] of (30)");
  v("delta_y", p.delta_y, "-", "cautious coefficient δy ∈ [0, 1] of (31)");
  v("u2_rate_time_constant", p.u2_rate_time_constant, "s",
    "time constant T_f > 0 of the low-pass on the finite difference of u2");
  v("align_to_filter_time", p.align_to_filter_time, "-",
    "project u2⁻ on the heading at t + T/2, the instant ẑ_v refers to (false: literal (30)–(31))");
}

template <typename V> void visit(V& v, SkidSlipObserverParams& p) {
  v("position_noise", p.position_noise, "m/√s",
    "displacement the skid model does not explain, per √s; 0: one vision σy per frame (σy/√T)");
  v("heading_noise", p.heading_noise, "rad/√s",
    "heading change the skid model does not explain, per √s; 0: σy(θ)/√T");
  v("skid_rate", p.skid_rate, "m/s per √s", "random-walk rate of the constant robot-frame skid");
  v("yaw_skid_rate", p.yaw_skid_rate, "rad/s per √s", "random-walk rate of the constant yaw-rate skid");
  v("coefficient_rate", p.coefficient_rate, "s per √s",
    "random-walk rate of the skid's coefficients on the lateral/longitudinal acceleration");
  v("drift_rate", p.drift_rate, "m/s per √s", "random-walk rate of the world-frame drift (a sloped floor)");
  v("feedforward", p.feedforward, "-",
    "learn the skid's dependence on the reference accelerations (false: constant terms only)");
  v("max_skid_angle", p.max_skid_angle, "rad",
    "largest skid angle atan(|v_s^l|/|u2t|) fed back: beyond it the wheels slide");
}

template <typename V> void visit(V& v, KalmanAxisParams& p) {
  v("sigma_q", p.sigma_q, "m | rad", "process noise σq on the displacement per step (27)");
  v("sigma_v", p.sigma_v, "m/s | rad/s", "process noise σv on the velocity per step (27)");
  v("sigma_a", p.sigma_a, "m/s² | rad/s²", "process noise σa on the acceleration per step (27)");
  v("sigma_y", p.sigma_y, "m | rad", "measurement noise σy (28)");
  v("initial_sigma_v", p.initial_sigma_v, "m/s | rad/s", "initial velocity spread σv0 of P0");
  v("initial_sigma_a", p.initial_sigma_a, "m/s² | rad/s²", "initial acceleration spread σa0 of P0");
}

template <typename V> void visit(V& v, Mtv3Params& p) {
  v("mass", p.mass, "kg", "robot mass");
  v("yaw_inertia", p.yaw_inertia, "kg m²", "yaw inertia about the centre of mass");
  v("com_offset", p.com_offset, "m", "centre of mass ahead (+) of the wheel axle");
  v("support_x", p.support_x, "m", "passive support (skid) position ahead (+) of the axle");
  v("gravity", p.gravity, "m/s²", "gravitational acceleration");
  v("wheel_radius", p.wheel_radius, "m", "wheel radius r of the real robot");
  v("track_width", p.track_width, "m", "distance b between the wheel contact points");
  v("wheel_inertia", p.wheel_inertia, "kg m²", "wheel + reflected rotor inertia about the wheel axis");
  v("wheel_damping", p.wheel_damping, "N m s/rad", "gearbox viscous loss at the wheel");
  v("stall_torque", p.stall_torque, "N m", "current-limited motor torque at the wheel");
  v("free_speed", p.free_speed, "rad/s", "no-load wheel speed at full voltage (back-EMF limit)");
  v("motor_time_constant", p.motor_time_constant, "s", "lag from torque demand to torque");
  v("pi_kp", p.pi_kp, "N m s/rad", "proportional gain of the on-board wheel-speed PI loop");
  v("pi_ki", p.pi_ki, "N m/rad", "integral gain of the on-board wheel-speed PI loop");
  v("pi_antiwindup", p.pi_antiwindup, "1/s", "back-calculation rate of the PI anti-windup");
  v("dt", p.dt, "s", "largest RK4 step of the plant (stiff grounds are sub-stepped)");
}

template <typename V> void visit(V& v, WheelParams& p) {
  v("wheel_radius", p.wheel_radius, "m",
    "controller's wheel radius r (default: [robot] wheel_radius)");
  v("track_width", p.track_width, "m", "controller's track width b (default: [robot] track_width)");
  v("omega_max", p.omega_max, "rad/s",
    "largest wheel speed command; larger pairs are rescaled, curvature kept");
}

template <typename V> void visit(V& v, GroundParams& p) {
  v("mu", p.mu, "-", "wheel–ground Coulomb coefficient (force saturates at μN)");
  v("creep_longitudinal", p.creep_longitudinal, "m/s",
    "longitudinal slip speed at which the force reaches tanh(1) of μN");
  v("creep_lateral", p.creep_lateral, "m/s", "the same, lateral direction");
  v("support_mu", p.support_mu, "-", "Coulomb coefficient of the passive support");
  v("support_creep", p.support_creep, "m/s", "regularisation speed of the support friction");
  v("mu_variation", p.mu_variation, "-",
    "relative RMS of μ over the ground, in [0, 1] (0: uniform ground)");
  v("patch_size", p.patch_size, "m", "size of the friction patches");
  v("field_seed", p.field_seed, "-", "seed of the friction field's realisation");
}

template <typename V> void visit(V& v, VisionSensorParams& p) {
  v("rate", p.rate, "Hz", "frame rate of the camera (the paper's 64 Hz)");
  v("sigma_position", p.sigma_position, "m", "position noise per axis");
  v("sigma_theta", p.sigma_theta, "rad", "heading noise");
  v("latency_frames", p.latency_frames, "frames", "delivery delay of each frame after exposure");
  v("drop_probability", p.drop_probability, "-", "per frame, probability that a drop burst starts");
  v("drop_burst_length", p.drop_burst_length, "frames", "length of each drop burst (≥ 1)");
}

template <typename V> void visit(V& v, CircleParams& p) {
  v("radius", p.radius, "m", "circle radius");
  v("speed", p.speed, "m/s", "|u2t| > 0; u1t = speed / radius");
  v("center_x", p.center_x, "m", "centre x");
  v("center_y", p.center_y, "m", "centre y");
  v("start_phase", p.start_phase, "rad", "polar angle of the start point about the centre");
  v("counterclockwise", p.counterclockwise, "-", "turning direction");
  v("backward", p.backward, "-", "driven in reverse gear (u2t < 0)");
}

template <typename V> void visit(V& v, LineParams& p) {
  v("start_x", p.start_x, "m", "start x");
  v("start_y", p.start_y, "m", "start y");
  v("heading", p.heading, "rad", "direction of travel along the line");
  v("speed", p.speed, "m/s", "|u2t| > 0");
  v("backward", p.backward, "-", "driven in reverse gear (u2t < 0)");
}

template <typename V> void visit(V& v, SinusoidParams& p) {
  v("start_x", p.start_x, "m", "start x");
  v("start_y", p.start_y, "m", "start y");
  v("heading", p.heading, "rad", "direction of the sinusoid's axis");
  v("axis_speed", p.axis_speed, "m/s", "speed v > 0 along the axis");
  v("amplitude", p.amplitude, "m", "amplitude a ≥ 0 across the axis");
  v("angular_frequency", p.angular_frequency, "rad/s", "angular frequency ω ≥ 0 in time");
  v("backward", p.backward, "-", "driven in reverse gear (u2t < 0)");
}

template <typename V> void visit(V& v, LemniscateParams& p) {
  v("center_x", p.center_x, "m", "centre x");
  v("center_y", p.center_y, "m", "centre y");
  v("size", p.size, "m", "half-width a > 0 of the figure eight");
  v("angular_frequency", p.angular_frequency, "rad/s", "angular frequency ω > 0 (one lap 2π/ω)");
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
  v("watchdog_timeout", p.watchdog_timeout, "s", "no valid frame for this long: zero command, FAULT");
  v("key_file", p.key_file, "-",
    "authenticated LCM: file of ≥ 32 raw key bytes (HMAC-SHA256 on every message); empty: off");
}

template <typename V> void visit(V& v, StationGuardParams& p) {
  v("max_utime_step", p.max_utime_step, "s",
    "a frame more than this ahead of the last accepted one is rejected");
  v("resync_frames", p.resync_frames, "frames",
    "a consistent run of this many rejected frames re-anchors the clock / re-initialises the loop");
  v("workspace_bound", p.workspace_bound, "m", "a pose with |x| or |y| beyond this is rejected");
  v("theta_bound", p.theta_bound, "rad", "a heading with |θ| beyond this is rejected");
  v("max_speed", p.max_speed, "m/s", "innovation gate: largest robot speed");
  v("max_yaw_rate", p.max_yaw_rate, "rad/s", "innovation gate: largest robot yaw rate");
  v("gate_margin_position", p.gate_margin_position, "m",
    "innovation gate: position margin beyond max_speed · Δt");
  v("gate_margin_theta", p.gate_margin_theta, "rad",
    "innovation gate: heading margin beyond max_yaw_rate · Δt");
  v("max_frame_age", p.max_frame_age, "s",
    "a frame this much older than the frame clock predicts at receipt: zero command, FAULT");
  v("frame_clock_drift", p.frame_clock_drift, "s/s",
    "rate at which the best utime − now offset is forgotten (a lasting latency step is accepted)");
}

template <typename V> void visit(V& v, ScheduleParams& p) {
  v("warmup", p.warmup, "s", "time before t = 0 with the compensator in warmup_compensation");
  v("duration", p.duration, "s", "recorded time after the warm-up");
  v("warmup_compensation", p.warmup_compensation, "-", "compensator state during the warm-up");
  v("compensation_on", p.compensation_on, "s",
    "[start, end) intervals with the compensator ON, OFF elsewhere (Table 1)");
  v("initial_offset", p.initial_offset, "rad, m, m",
    "robot start pose minus the reference start [Δθ, Δx, Δy]");
  v("start", p.start, "-",
    "\"moving\": the robot starts with the reference's speed; \"rest\": standing still");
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
  if (v.variant(c.experiment.loop.controller_kind, "vfo")) visit(v, c.experiment.loop.controller);
  if (v.variant(c.experiment.loop.controller_kind, "ramsete")) visit(v, c.experiment.loop.ramsete);
  if (v.variant(c.experiment.loop.controller_kind, "ltv")) visit(v, c.experiment.loop.ltv);
  if (v.variant(c.experiment.loop.controller_kind, "kanayama")) visit(v, c.experiment.loop.kanayama);
  if (v.variant(c.experiment.loop.controller_kind, "dfl")) visit(v, c.experiment.loop.dfl);
  v.table("loop", "tracking loop wiring");
  visit_loop(v, c.experiment.loop);
  v.table("estimator", "skid-slip estimator; kind selects the keys that follow");
  v.kind("kind", c.experiment.loop.estimator_kind, kEstimatorKinds,
         "paper: (29)–(33) with cautious δ's | observer: extended-state observer");
  if (v.variant(c.experiment.loop.estimator_kind, "paper")) visit(v, c.experiment.loop.estimator);
  if (v.variant(c.experiment.loop.estimator_kind, "observer")) visit(v, c.experiment.loop.observer);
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
}

}  // namespace vfo::config_fields
