// The skid-slip observer (vfo/estimation/skid_slip_observer.hpp) alone and in the tracking loop.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <memory>
#include <random>
#include <stdexcept>

#include "vfo/estimation/skid_slip_observer.hpp"
#include "vfo/loop/tracking_loop.hpp"
#include "vfo/plant/kinematic_plant.hpp"
#include "vfo/sim/closed_loop.hpp"
#include "skid_fixtures.hpp"

namespace vfo {
namespace {

constexpr double kT = 1.0 / 64.0;

// The kinematic plant (2) under the tracking loop at 64 Hz with Gaussian vision noise (the pose
// filter's σy: 1 mm, 5 mrad); returns ‖e*‖ at every frame.
template <typename Field>
std::vector<double> run_kinematic(const std::shared_ptr<const Trajectory>& trajectory, Field skid,
                                  const std::string& kind, double seconds, bool compensation = true) {
  TrackingLoopParams params;
  params.estimator_kind = kind;
  params.compensation = compensation;
  TrackingLoop loop(trajectory, params);
  KinematicPlant plant(KinematicPlantParams{}, SkidSlipField(skid));
  const ReferenceSample start = trajectory->sample(0.0);
  plant.reset(start.pose());
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  std::vector<double> error;
  for (int n = 0; n < static_cast<int>(seconds / kT); ++n) {
    const Eigen::Vector3d q = plant.pose();
    const TrackingStatus& s = loop.step(n * kT, q[0] + 5e-3 * normal(rng), q[1] + 1e-3 * normal(rng),
                                        q[2] + 1e-3 * normal(rng));
    const ReferenceSample r = trajectory->sample(n * kT);
    error.push_back(std::hypot(r.x - q[1], r.y - q[2]));
    plant.set_input(s.command.u_applied[0], s.command.u_applied[1]);
    plant.advance(kT);
  }
  return error;
}

double rms_after(const std::vector<double>& e, double t0) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = static_cast<std::size_t>(t0 / kT); k < e.size(); ++k, ++n) sum += e[k] * e[k];
  return std::sqrt(sum / n);
}

// Constant skid-slip unknown to the controller (global frame, as model (2) writes it: a sloped
// floor), noisy 64 Hz vision, full compensation: the error vanishes to the noise level.
TEST(SkidSlipObserver, ConstantSkidOnKinematicPlantLeavesUnder2mmAfter20s) {
  const auto circle = std::make_shared<CircleTrajectory>();
  const auto constant = [](double, const Eigen::Vector3d&, const Eigen::Vector2d&) {
    return test::kConstantSkidSlip;
  };
  const std::vector<double> on = run_kinematic(circle, constant, "observer", 30.0);
  const std::vector<double> off = run_kinematic(circle, constant, "observer", 30.0, false);
  double worst = 0.0;
  for (std::size_t k = static_cast<std::size_t>(20.0 / kT); k < on.size(); ++k) worst = std::max(worst, on[k]);
  // Measured: max 1.1 mm, RMS 0.53 mm (the vision-noise floor: 0.47 mm without skid); without the
  // half-step prediction the zero-order hold alone leaves 2.0 mm.
  EXPECT_LT(worst, 0.002) << "rms " << rms_after(on, 20.0);
  EXPECT_GT(rms_after(off, 20.0), 0.05);  // ‖v_s*‖/kp ≈ 0.094 m without compensation
}

// The same skid fixed in the robot frame (a lateral creep): also learned, by the model's
// constant terms; and a skid proportional to the lateral acceleration on a lemniscate is learned
// as a coefficient, so the loop tracks the varying demand without lag.
TEST(SkidSlipObserver, RobotFrameAndAccelerationProportionalSkidAreLearned) {
  const auto circle = std::make_shared<CircleTrajectory>();
  const auto lateral = [](double, const Eigen::Vector3d& q, const Eigen::Vector2d&) {
    const Eigen::Vector2d local(-0.01, -0.1);
    return Eigen::Vector3d(0.2, std::cos(q[0]) * local[0] - std::sin(q[0]) * local[1],
                           std::sin(q[0]) * local[0] + std::cos(q[0]) * local[1]);
  };
  EXPECT_LT(rms_after(run_kinematic(circle, lateral, "observer", 30.0), 20.0), 0.002);

  const auto lemniscate = std::make_shared<LemniscateTrajectory>();
  const auto creep = [](double, const Eigen::Vector3d& q, const Eigen::Vector2d& u) {
    const double a_lat = u[0] * u[1];  // the robot's own lateral acceleration
    const double v_lat = -0.03 * a_lat;
    return Eigen::Vector3d(0.0, -std::sin(q[0]) * v_lat, std::cos(q[0]) * v_lat);
  };
  const double on = rms_after(run_kinematic(lemniscate, creep, "observer", 40.0), 25.0);
  const double off = rms_after(run_kinematic(lemniscate, creep, "observer", 40.0, false), 25.0);
  const double paper = rms_after(run_kinematic(lemniscate, creep, "paper", 40.0), 25.0);
  EXPECT_LT(on, 0.2 * off) << "on " << on << " off " << off;
  EXPECT_LT(on, 0.5 * paper) << "on " << on << " paper " << paper;
}

// Full compensation (no scaling of the estimate) on the dynamic plant, fixed ON for 80 s on each
// paper ground: bounded, and below the uncompensated error.
TEST(SkidSlipObserver, FullCompensationIsStableOnEveryGround) {
  for (const char* ground : {"A", "B", "C"}) {
    ExperimentParams p;
    p.ground = ground_preset(ground);
    p.loop.estimator_kind = "observer";
    double rms[2];
    for (int on = 0; on < 2; ++on) {
      p.schedule.compensation_on = on ? std::vector<std::pair<double, double>>{{0.0, 80.0}}
                                      : std::vector<std::pair<double, double>>{};
      ClosedLoopSim sim(std::make_shared<CircleTrajectory>(), p, 1);
      double sum = 0.0, worst = 0.0;
      int n = 0;
      while (!sim.done()) {
        const ClosedLoopStep& s = sim.step();
        if (s.t < 40.0) continue;  // the second half
        const double e = std::hypot(s.reference.x - s.q[1], s.reference.y - s.q[2]);
        sum += e * e;
        worst = std::max(worst, e);
        ++n;
      }
      rms[on] = std::sqrt(sum / n);
      if (on) {
        EXPECT_LT(worst, 0.05) << ground;
      }
    }
    // Measured (seed 1, t = 40–80 s): ON/OFF 0.22, 0.20, 0.35 on A, B, C; the paper's δ scheme
    // gives 0.49, 0.39, 0.71 over the Table 1 intervals.
    EXPECT_LT(rms[1], (std::string(ground) == "C" ? 0.45 : 0.3) * rms[0])
        << ground << ": on " << rms[1] << " off " << rms[0];
  }
}

TEST(SkidSlipObserver, SlidingGuardFadesTheFedBackSkid) {
  SkidSlipObserverParams params;
  SkidSlipObserver observer(params);
  CircleParams cp;
  const ReferenceSample r = CircleTrajectory(cp).sample(0.0);
  // Feed a robot that drifts sideways at 0.5 m/s (skid angle atan(0.5/0.93) ≈ 0.49 rad), commanded
  // straight: the learned skid grows past tan(0.3)·0.93 = 0.29 m/s and the feedback fades.
  Eigen::Vector3d q(0.0, 0.0, 0.0);
  for (int n = 0; n < 64 * 10; ++n) {
    observer.record_control(n * kT, 0.0, 0.93);
    observer.update(n * kT, true, q, r);
    q += kT * Eigen::Vector3d(0.0, 0.93, 0.5);
  }
  const SkidSlipEstimate& e = observer.estimate();
  EXPECT_NEAR(e.v_s_local_raw[1], 0.5, 0.02);         // learned as it is
  const double angle = std::atan(0.5 / 0.93);
  const double expected_weight = std::max(0.0, 2.0 - std::tan(angle) / std::tan(0.3));
  EXPECT_NEAR(observer.feedback_weight(), expected_weight, 0.05);
  EXPECT_NEAR(e.v_s_local[1], expected_weight * e.v_s_local_raw[1], 1e-12);
}

TEST(SkidSlipObserver, MissingFramesPredictAndBadParametersThrow) {
  SkidSlipObserver observer;
  const ReferenceSample r = CircleTrajectory().sample(0.0);
  observer.update(0.0, true, Eigen::Vector3d(0.0, 1.0, 2.0), r);
  observer.record_control(0.0, 0.0, 1.0);
  observer.update(kT, false, Eigen::Vector3d::Zero(), r);
  EXPECT_NEAR(observer.pose()[1], 1.0 + kT, 1e-9);  // predicted along the heading
  observer.update(kT, true, Eigen::Vector3d(0.0, 5.0, 5.0), r);  // repeated time: ignored
  EXPECT_NEAR(observer.pose()[1], 1.0 + kT, 1e-9);
  SkidSlipObserverParams bad;
  bad.skid_rate = -1.0;
  EXPECT_THROW(SkidSlipObserver{bad}, std::invalid_argument);
  bad = {};
  bad.max_skid_angle = 2.0;
  EXPECT_THROW(SkidSlipObserver{bad}, std::invalid_argument);
  TrackingLoopParams loop;
  loop.estimator_kind = "magic";
  EXPECT_THROW(TrackingLoop(std::make_shared<CircleTrajectory>(), loop), std::invalid_argument);
}

}  // namespace
}  // namespace vfo

namespace vfo {
namespace {

// Frames delivered L periods after exposure (stamped with their exposure time) on the kinematic
// plant with a constant skid: with the latency known to the loop (command history + prediction)
// the error is as without latency; ignoring it leaves a larger error.
double latency_run(int latency_frames, bool known, const std::string& kind) {
  const auto circle = std::make_shared<CircleTrajectory>();
  TrackingLoopParams params;
  params.estimator_kind = kind;
  params.vision_latency = known ? latency_frames * kT : 0.0;
  TrackingLoop loop(circle, params);
  KinematicPlant plant(KinematicPlantParams{}, test::kConstantSkidSlip);
  plant.reset(circle->sample(0.0).pose());
  std::vector<Eigen::Vector3d> exposed;
  double sum = 0.0;
  int count = 0;
  for (int n = 0; n < 64 * 30; ++n) {
    exposed.push_back(plant.pose());
    if (n >= latency_frames) {
      const int k = n - latency_frames;
      const Eigen::Vector3d& q = exposed[static_cast<std::size_t>(k)];
      const TrackingStatus& s = loop.step(k * kT, q[0], q[1], q[2]);
      plant.set_input(s.command.u_applied[0], s.command.u_applied[1]);
    }
    if (n >= 64 * 20) {
      const ReferenceSample r = circle->sample(n * kT);
      const Eigen::Vector3d q = plant.pose();
      sum += (r.position() - q.tail<2>()).squaredNorm();
      ++count;
    }
    plant.advance(kT);
  }
  return std::sqrt(sum / count);
}

TEST(TrackingLoopLatency, KnownLatencyIsCompensatedForL124) {
  const double base = latency_run(0, true, "observer");
  for (int L : {1, 2, 4}) {
    const double known = latency_run(L, true, "observer");
    const double unknown = latency_run(L, false, "observer");
    // Measured: base 0.069 mm (the zero-order-hold floor); known 0.069 mm for L = 1, 2, 4;
    // unknown 1.8, 3.6, 7.5 mm.
    EXPECT_LT(known, 1.05 * base + 1e-6) << "L " << L;
    EXPECT_GT(unknown, 20.0 * known) << "L " << L;
  }
  // The paper's estimator pairs ẑ_v with the command applied at the exposure too: with L = 4 the
  // loop stays at its δ-limited error (0.073 m) where ignoring the latency gives 0.40 m.
  EXPECT_LT(latency_run(4, true, "paper"), 0.5 * latency_run(4, false, "paper"));
  {
  }
}

}  // namespace
}  // namespace vfo
