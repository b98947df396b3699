// The spatial skid memory ([learning], skid_memory.hpp) in closed loop on the MTv3 plant and on
// the kinematic plant (2): what it must improve, and where it must do no harm.
//
// "Steady-state RMS ON" is the window of vfo_py.metrics with settle = 2 s: frames t >= 0 with the
// compensator ON, at least 2 s after the last switch (Table 1: [22, 40) and [62, 80)).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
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

TEST(SkidLearning, Measure) {
  for (const char* g : {"A", "B", "C"}) {
    for (bool learn : {false, true}) {
      const Rms r = rms_of(run(config_on(g, learn)));
      std::printf("%s learn=%d  steady ON %.2f mm  ON %.2f  OFF %.2f  ON/OFF %.3f\n", g, learn, r.on_steady * 1e3,
                  r.on * 1e3, r.off * 1e3, r.ratio());
    }
  }
}

}  // namespace
}  // namespace vfo
