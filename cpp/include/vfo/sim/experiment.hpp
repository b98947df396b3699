#pragma once
/// @file
/// One whole simulated experiment of section 4: reference trajectory + MTv3 plant on a ground +
/// 64 Hz vision sensor + tracking loop + the compensator schedule of Table 1, all in C++ and
/// recorded at the vision rate. No Python runs per step.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "vfo/loop/tracking_loop.hpp"
#include "vfo/sim/experiment_params.hpp"
#include "vfo/plant/ground.hpp"
#include "vfo/plant/mtv3_plant.hpp"
#include "vfo/plant/vision_sensor.hpp"

namespace vfo {

/// The recorded signals, one row per vision frame (vision rate). Matrices are row-major N×k.
struct ExperimentTrace {
  using Rows2 = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
  using Rows3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  Eigen::VectorXd t;               ///< from the end of the warm-up [s]
  Rows3 q;                         ///< true pose [θ continuous, x, y]
  Rows3 q_ref;                     ///< reference pose
  Rows3 e;                         ///< true posture error [e_θ wrapped, e_x, e_y]
  Eigen::VectorXd e_norm;          ///< ‖e*‖ [m]
  Eigen::VectorXd delta_s;         ///< true skid-slip angle δ_s [rad]
  Eigen::VectorXd u1, u2;          ///< controller outputs (before rescaling) [rad/s, m/s]
  Eigen::VectorXd omega_left, omega_right;  ///< rescaled wheel commands [rad/s]
  Rows2 wheel_speeds;              ///< measured wheel speeds [ω_L, ω_R] [rad/s]
  /// WheelMapping's common factor in (0, 1]: < 1 where a wheel hit ω_max and (u1, u2) was rescaled.
  Eigen::VectorXd wheel_scale;
  Eigen::VectorXd H_norm;          ///< ‖H*‖ [m/s]
  Eigen::VectorXd theta_a, e_a;    ///< auxiliary orientation and error [rad]
  Eigen::VectorXd omega_s_true, omega_s_est;  ///< [rad/s]
  Rows2 v_s_true, v_s_est;                    ///< global frame [m/s]
  Rows2 v_s_local_true, v_s_local_est;        ///< robot frame [longitudinal, lateral] [m/s]
  /// Estimates before the cautious coefficients (δ = 1), comparable with the truth.
  Eigen::VectorXd omega_s_est_raw;  ///< [rad/s]
  Rows2 v_s_est_raw, v_s_local_est_raw;  ///< [m/s]
  Eigen::Matrix<bool, Eigen::Dynamic, 1> compensation;  ///< compensator state
  Eigen::Matrix<bool, Eigen::Dynamic, 1> frame_valid;   ///< the camera delivered a valid frame
  FrameCounters counters{};        ///< the loop's counts at the end

  /// The one list of recorded signals: f(name, matrix, units, components) for each, in this
  /// order (the names of vfo_py.trace and of the .npz/.csv files). `units`: one unit for every
  /// column ("m/s") or one per column ("rad,m,m"), "-" for none; `components`: the column labels
  /// of a matrix ("theta,x,y"), "" for one column.
  template <typename F> void for_each_signal(F&& f) {
    f("t", t, "s", ""); f("q", q, "rad,m,m", "theta,x,y"); f("q_ref", q_ref, "rad,m,m", "theta,x,y");
    f("e", e, "rad,m,m", "theta,x,y"); f("e_norm", e_norm, "m", ""); f("delta_s", delta_s, "rad", "");
    f("u1", u1, "rad/s", ""); f("u2", u2, "m/s", ""); f("omega_left", omega_left, "rad/s", "");
    f("omega_right", omega_right, "rad/s", ""); f("wheel_speeds", wheel_speeds, "rad/s", "left,right");
    f("wheel_scale", wheel_scale, "-", ""); f("H_norm", H_norm, "m/s", ""); f("theta_a", theta_a, "rad", "");
    f("e_a", e_a, "rad", ""); f("omega_s_true", omega_s_true, "rad/s", "");
    f("omega_s_est", omega_s_est, "rad/s", ""); f("v_s_true", v_s_true, "m/s", "x,y");
    f("v_s_est", v_s_est, "m/s", "x,y"); f("v_s_local_true", v_s_local_true, "m/s", "x,y");
    f("v_s_local_est", v_s_local_est, "m/s", "x,y"); f("omega_s_est_raw", omega_s_est_raw, "rad/s", "");
    f("v_s_est_raw", v_s_est_raw, "m/s", "x,y"); f("v_s_local_est_raw", v_s_local_est_raw, "m/s", "x,y");
    f("compensation", compensation, "-", ""); f("frame_valid", frame_valid, "-", "");
  }
};

/// Puts `plant` at the reference start q_t(0) plus `schedule.initial_offset`, moving with the
/// reference or at rest as `schedule.start` says. @throws std::invalid_argument on a bad start.
void reset_plant_at_start(Mtv3Plant& plant, const Trajectory& trajectory,
                          const ScheduleParams& schedule);

/// Compensator state at time t (from the end of the warm-up) under `schedule`.
bool compensation_at(const ScheduleParams& schedule, double t) noexcept;

/// Runs one experiment; `seed` seeds the vision sensor (overriding params.sensor.seed). With
/// learning on and `loop.learning.save_file` set, the skid map is written there at the end
/// (save_map_atomically(): a failed write leaves the previous file).
/// @throws std::invalid_argument on an invalid parameter (named), a null trajectory, a save_file
/// that cannot be written (checked before the run: map_path_problem()) or a failed write.
ExperimentTrace run_experiment(std::shared_ptr<const Trajectory> trajectory,
                               const ExperimentParams& params, std::uint64_t seed);

}  // namespace vfo
