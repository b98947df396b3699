#include "vfo/sim/experiment.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "vfo/estimation/skid_map_file.hpp"
#include "vfo/sim/closed_loop.hpp"
#include "vfo/util/validate.hpp"

namespace vfo {

void reset_plant_at_start(Mtv3Plant& plant, const Trajectory& trajectory,
                          const ScheduleParams& schedule) {
  validate_schedule(schedule);
  const ReferenceSample start = trajectory.sample(0.0);
  const Eigen::Vector3d q0 = start.pose() + schedule.initial_offset;
  if (schedule.start == "rest") {
    plant.reset(q0);
  } else {
    plant.reset(q0, start.u2, start.u1);
  }
}

namespace {

void resize(ExperimentTrace& tr, Eigen::Index n) {
  tr.for_each_signal([n](const char*, auto& signal, const char*, const char*) { signal.resize(n, signal.cols()); });
}

}  // namespace

bool compensation_at(const ScheduleParams& schedule, double t) noexcept {
  if (t < 0.0) return schedule.warmup_compensation;
  for (const auto& [start, end] : schedule.compensation_on) {
    if (t >= start && t < end) return true;
  }
  return false;
}

namespace {

// Records every frame of the closed loop into the trace.
class TraceRecorder final : public FrameHook {
 public:
  explicit TraceRecorder(ExperimentTrace& trace) : tr_(trace) {}
  void after_loop(const ClosedLoopStep& step) override {
    const Eigen::Index k = step.index;
    const TrackingStatus& s = *step.status;
    const ReferenceSample& ref = step.reference;
    const Eigen::Vector3d& q = step.q;
    tr_.t[k] = step.t;
    tr_.q.row(k) = q.transpose();
    tr_.q_ref.row(k) = ref.pose().transpose();
    tr_.e.row(k) << wrap_angle(ref.theta - q[0]), ref.x - q[1], ref.y - q[2];
    tr_.e_norm[k] = std::hypot(ref.x - q[1], ref.y - q[2]);
    tr_.delta_s[k] = step.truth.delta_s;
    tr_.u1[k] = s.control.u1;
    tr_.u2[k] = s.control.u2;
    tr_.omega_left[k] = s.command.omega_left;
    tr_.omega_right[k] = s.command.omega_right;
    tr_.wheel_speeds.row(k) = step.wheel_speeds.transpose();
    tr_.wheel_scale[k] = s.command.scale;
    tr_.H_norm[k] = s.control.H.norm();
    tr_.theta_a[k] = s.control.theta_a;
    tr_.e_a[k] = s.control.e_a;
    tr_.omega_s_est[k] = s.skid_slip.slip.omega_s;
    tr_.v_s_est.row(k) = s.skid_slip.slip.v_s.transpose();
    tr_.v_s_local_est.row(k) = s.skid_slip.v_s_local.transpose();
    tr_.omega_s_est_raw[k] = s.skid_slip.raw.omega_s;
    tr_.v_s_est_raw.row(k) = s.skid_slip.raw.v_s.transpose();
    tr_.v_s_local_est_raw.row(k) = s.skid_slip.v_s_local_raw.transpose();
    tr_.omega_s_true[k] = step.truth.omega_s;
    tr_.v_s_true.row(k) = step.truth.v_s.transpose();
    tr_.v_s_local_true.row(k) = step.truth.v_s_local.transpose();
    tr_.compensation[k] = step.compensation;
    tr_.frame_valid[k] = step.frame.valid;
  }

 private:
  ExperimentTrace& tr_;
};

}  // namespace

ExperimentTrace run_experiment(std::shared_ptr<const Trajectory> trajectory,
                               const ExperimentParams& params, std::uint64_t seed) {
  const LearningParams& learning = params.loop.learning;
  const bool save = learning.enabled && !learning.save_file.empty();
  if (save) {
    if (const std::string why = map_path_problem(learning.save_file); !why.empty()) {
      throw std::invalid_argument("LearningParams.save_file '" + learning.save_file + "': " + why);
    }
  }
  ClosedLoopSim sim(std::move(trajectory), params, seed);
  ExperimentTrace tr;
  resize(tr, sim.frames());
  TraceRecorder recorder(tr);
  sim.run(&recorder);
  tr.counters = sim.loop().counters();
  if (save) {
    const MapSaveResult saved = save_map_atomically(sim.loop().memory(), learning.save_file);
    if (!saved.ok) throw std::invalid_argument("LearningParams.save_file: " + saved.error);
  }
  return tr;
}

}  // namespace vfo
