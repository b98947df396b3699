// The spatial skid memory ([learning], skid_memory.hpp) in closed loop on the MTv3 plant and on
// the kinematic plant (2): what it must improve, and where it must do no harm.
//
// "Steady-state RMS ON" is the window of vfo_py.metrics with settle = 2 s: frames t >= 0 with the
// compensator ON, at least 2 s after the last switch (Table 1: [22, 40) and [62, 80)).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>

#include "vfo/config/experiment_config.hpp"
#include "vfo/plant/kinematic_plant.hpp"
#include "vfo/sim/closed_loop.hpp"
#include "vfo/sim/experiment.hpp"

namespace vfo {
namespace {

struct Rms {
  double on_steady = 0.0;  // [m] RMS ‖e*‖, ON, 2 s after each switch left out
  double on = 0.0;         // [m] RMS ‖e*‖ over the whole ON intervals
  double off = 0.0;        // [m] the same, OFF
  double ratio() const { return on / off; }
};

Rms rms_of(const ExperimentTrace& tr, double settle = 2.0) {
  double s_on = 0.0, s_off = 0.0, s_steady = 0.0;
  int n_on = 0, n_off = 0, n_steady = 0;
  double last_switch = -1e9;
  for (Eigen::Index i = 0; i < tr.t.size(); ++i) {
    if (i > 0 && tr.compensation[i] != tr.compensation[i - 1]) last_switch = tr.t[i];
    if (tr.t[i] < 0.0) continue;
    const double sq = tr.e_norm[i] * tr.e_norm[i];
    if (tr.compensation[i]) {
      s_on += sq;
      ++n_on;
      if (tr.t[i] - last_switch >= settle) {
        s_steady += sq;
        ++n_steady;
      }
    } else {
      s_off += sq;
      ++n_off;
    }
  }
  return {std::sqrt(s_steady / n_steady), std::sqrt(s_on / n_on), std::sqrt(s_off / n_off)};
}

ExperimentConfig config_on(const std::string& ground, bool learning) {
  ExperimentConfig c = default_experiment_config();
  c.experiment.ground = ground_preset(ground);
  c.experiment.loop.learning.enabled = learning;
  return c;
}

ExperimentTrace run(const ExperimentConfig& c, std::uint64_t seed = 1) {
  return run_experiment(make_trajectory(c.trajectory), c.experiment, seed);
}

// Measured (vision seed 1, Table 1 schedule, learning from the start of the warm-up):
// steady-state RMS ON without / with learning A 2.93 / 2.66 mm, B 3.29 / 3.13 mm,
// C 10.23 / 9.77 mm; ON/OFF A 0.211 / 0.199, B 0.189 / 0.186, C 0.285 / 0.278.
TEST(SkidLearning, MemoryDoesNoHarmAndHelpsOnThePaperGrounds) {
  for (const char* g : {"A", "B", "C"}) {
    SCOPED_TRACE(g);
    const Rms off = rms_of(run(config_on(g, false)));
    const Rms on = rms_of(run(config_on(g, true)));
    EXPECT_LE(on.on_steady, off.on_steady) << "steady-state RMS ON with learning vs without";
    EXPECT_LE(on.ratio(), off.ratio()) << "ON/OFF with learning vs without";
  }
  EXPECT_LE(rms_of(run(config_on("A", true))).ratio(), 0.2);
  EXPECT_LE(rms_of(run(config_on("B", true))).ratio(), 0.2);
}

TEST(SkidLearning, OffByDefaultLeavesTheTraceBitIdentical) {
  ExperimentConfig c = default_experiment_config();
  EXPECT_FALSE(c.experiment.loop.learning.enabled);
  EXPECT_FALSE(paper_experiment_config().experiment.loop.learning.enabled);
  c.experiment.ground = ground_preset("C");
  const ExperimentTrace a = run(c);
  c.experiment.loop.learning.cell_size = 0.2;  // any learning field: ignored while off
  const ExperimentTrace b = run(c);
  EXPECT_TRUE(a.q == b.q);
}

TEST(SkidLearning, LearningRunIsReplayExact) {
  const ExperimentConfig c = config_on("C", true);
  EXPECT_TRUE(run(c).q == run(c).q);
}

}  // namespace
}  // namespace vfo

namespace vfo {
namespace {

// The kinematic plant (2) on the paper's circle with noisy 64 Hz vision (σ 1 mm, 5 mrad) and a
// lateral skid varying once per lap, 0.1 sin(ω_lap t) m/s: RMS ‖e*‖ over [seconds − 10, seconds).
double kinematic_per_lap(bool learning, double seconds = 30.0, bool verbose = false) {
  auto circle = std::make_shared<CircleTrajectory>();
  const double lap = CircleParams{}.speed / CircleParams{}.radius;  // [rad/s]
  TrackingLoopParams params;
  params.learning.enabled = learning;
  TrackingLoop loop(circle, params);
  KinematicPlant plant({}, [lap](double t, const Eigen::Vector3d& q, const Eigen::Vector2d&) {
    const double lateral = 0.1 * std::sin(lap * t);
    return Eigen::Vector3d(0.0, -std::sin(q[0]) * lateral, std::cos(q[0]) * lateral);
  });
  plant.reset(circle->sample(0.0).pose());
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  const double T = 1.0 / 64.0;
  double sq = 0.0;
  int n_sq = 0;
  for (int n = 0; n * T < seconds; ++n) {
    const Eigen::Vector3d q = plant.pose();
    const TrackingStatus& s =
        loop.step(n * T, q[0] + 5e-3 * normal(rng), q[1] + 1e-3 * normal(rng), q[2] + 1e-3 * normal(rng));
    if (n * T >= seconds - 10.0) {
      const ReferenceSample r = circle->sample(n * T);
      sq += (r.x - q[1]) * (r.x - q[1]) + (r.y - q[2]) * (r.y - q[2]);
      ++n_sq;
    }
    if (verbose && n % 8 == 0 && n * T > seconds - 2.1) {
      std::printf("t %.3f true %.4f est %.4f corr %.4f c %.2f\n", n * T, 0.1 * std::sin(lap * n * T),
                  s.skid_slip.v_s_local[1], s.memory_correction[1], s.memory_confidence);
    }
    plant.set_input(s.command.u_applied[0], s.command.u_applied[1]);
    plant.advance(T);
  }
  return std::sqrt(sq / n_sq);
}

// Measured: 23.85 mm without, 19.69 mm with learning (max_share 0.5 halves the learned
// correction; with max_share = 1 it is 1.39 mm).
TEST(SkidLearning, PerLapSkidOnTheKinematicPlantIsAnticipated) {
  const double off = kinematic_per_lap(false);
  const double on = kinematic_per_lap(true);
  EXPECT_LT(on, 0.9 * off) << "off " << off << " m, on " << on << " m";
}

}  // namespace
}  // namespace vfo
