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
#include <fstream>
#include <sstream>
#include <vector>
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

// Measured (vision seed 1, Table 1 schedule, learning from the start of the warm-up; the memory
// learns while compensating, from `settle` = 0.5 s after each switch ON): steady-state RMS ON
// without / with learning A 2.93 / 1.85 mm, B 3.29 / 2.28 mm, C 10.23 / 7.04 mm; ON/OFF A 0.211 /
// 0.158, B 0.189 / 0.158, C 0.285 / 0.222 (leak 0.2; C was 6.68 mm before places that disagree
// lost their weight: the price of the safety below; 7.19 mm before `settle`).
TEST(SkidLearning, MemoryHelpsOnThePaperGrounds) {
  for (const char* g : {"A", "B", "C"}) {
    SCOPED_TRACE(g);
    const Rms off = rms_of(run(config_on(g, false)));
    const Rms on = rms_of(run(config_on(g, true)));
    EXPECT_LE(on.on_steady, 0.95 * off.on_steady) << "steady-state RMS ON with learning vs without";
    EXPECT_LE(on.ratio(), 0.95 * off.ratio()) << "ON/OFF with learning vs without";
    std::printf("%s steady-state RMS ON %.2f / %.2f mm, ON/OFF %.3f / %.3f (without / with learning)\n", g,
                1e3 * off.on_steady, 1e3 * on.on_steady, off.ratio(), on.ratio());
  }
  EXPECT_LE(rms_of(run(config_on("A", true))).ratio(), 0.2);
  EXPECT_LE(rms_of(run(config_on("B", true))).ratio(), 0.2);
  EXPECT_LE(rms_of(run(config_on("C", true))).on_steady, 0.75 * rms_of(run(config_on("C", false))).on_steady);
}

// A uniform floor has no skid that varies by place: what the memory feeds there is what it learned
// of the loop's small repeatable error, at the vision noise's level. Before `settle` it learned the
// loop's transient after each switch ON and fed it back a lap later (C with mu_variation 0: 0.90 →
// 1.70 mm). The bound: less than 0.1 mm worse (a tenth of the vision noise σ), ON/OFF within 2 %.
// Measured (vision seeds 1, 2): C 0.90 / 0.91, 0.85 / 0.76 mm; B 0.65 / 0.72, 0.58 / 0.66 mm
// (without / with learning) — on B it is worse, by 0.07–0.08 mm (a shrinkage of the share by the
// passes' spread that removed it cost 9–28 % on the patchy floors: not taken).
TEST(SkidLearning, UniformFloorCostsLessThanATenthOfAMillimetre) {
  for (const char* g : {"B", "C"}) {
    for (std::uint64_t seed : {1, 2}) {
      SCOPED_TRACE(std::string(g) + " seed " + std::to_string(seed));
      ExperimentConfig off = config_on(g, false), on = config_on(g, true);
      off.experiment.ground.mu_variation = on.experiment.ground.mu_variation = 0.0;
      const Rms a = rms_of(run(off, seed)), b = rms_of(run(on, seed));
      std::printf("uniform %s seed %d steady-state RMS ON %.2f / %.2f mm, ON/OFF %.3f / %.3f (without / with learning)\n",
                  g, static_cast<int>(seed), 1e3 * a.on_steady, 1e3 * b.on_steady, a.ratio(), b.ratio());
      EXPECT_LE(b.on_steady, a.on_steady + 1e-4);
      EXPECT_LE(b.ratio(), 1.02 * a.ratio());
    }
  }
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
double kinematic_per_lap(bool learning, double seconds = 30.0) {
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
    plant.set_input(s.command.u_applied[0], s.command.u_applied[1]);
    plant.advance(T);
  }
  return std::sqrt(sq / n_sq);
}

// Measured: 23.85 mm without learning (30 s), 4.18 mm with learning after 20 s (3.38 mm with the
// leak 0.01 that let long runs drift: LongRunDoesNotDrift).
TEST(SkidLearning, PerLapSkidOnTheKinematicPlantIsLearnedWithin20s) {
  const double off = kinematic_per_lap(false);
  const double on = kinematic_per_lap(true, 20.0);
  std::printf("kinematic per-lap skid: %.2f mm without learning, %.2f mm with learning after 20 s\n", 1e3 * off,
              1e3 * on);
  EXPECT_LE(on, 0.005) << "off " << off << " m, on " << on << " m";
  EXPECT_LT(on, 0.25 * off);
}

}  // namespace
}  // namespace vfo

namespace vfo {
namespace {

// Short runs with the compensator ON throughout (1 s warm-up, then `seconds`), the memory learning
// from the first frame: RMS ‖e*‖ from 2 laps after the start to the end.
constexpr double kLap = 2.0 * 3.14159265358979 * 0.3 / 0.93;  // the paper circle's lap [s]

ExperimentConfig short_run(const std::string& ground, bool learning, double seconds = 10.0) {
  ExperimentConfig c = config_on(ground, learning);
  c.experiment.schedule.warmup = 1.0;
  c.experiment.schedule.warmup_compensation = true;
  c.experiment.schedule.duration = seconds;
  c.experiment.schedule.compensation_on = {{0.0, seconds}};
  return c;
}

double rms_after_two_laps(const ExperimentTrace& tr) {
  double s = 0.0;
  int n = 0;
  for (Eigen::Index i = 0; i < tr.t.size(); ++i) {
    if (tr.t[i] + 1.0 < 2.0 * kLap) continue;
    s += tr.e_norm[i] * tr.e_norm[i];
    ++n;
  }
  return std::sqrt(s / n);
}

// A map learned over `seconds` on `ground` (saved by the run, as a shell would): its file.
std::string learned_map(const std::string& ground, const std::string& name) {
  ExperimentConfig c = short_run(ground, true, 30.0);
  c.experiment.loop.learning.save_file = ::testing::TempDir() + name;
  run(c);
  return c.experiment.loop.learning.save_file;
}

// The map learned on C (30 s) loaded on B, and the same map shifted by 0.5 m on C: after 2 laps
// no worse than the observer alone (the places whose miss opposes what they learned lose it).
// Measured: B alone 3.57 mm, with C's map 3.02 mm (12.5 mm without `distrust`); C alone 13.67 mm,
// with the shifted map 8.58 mm (14.7 mm without `distrust`).
TEST(SkidLearning, MapOfAnotherFloorDoesNoHarmAfterTwoLaps) {
  const std::string map = learned_map("C", "skid_map_C.txt");
  const double alone = rms_after_two_laps(run(short_run("B", false)));
  ExperimentConfig c = short_run("B", true);
  c.experiment.loop.learning.map_file = map;
  const ExperimentTrace trm = run(c);
  const double with_map = rms_after_two_laps(trm);
  EXPECT_LE(with_map, alone) << "observer alone " << alone << " m";
  std::printf("B alone %.3f mm, with C's map %.3f mm\n", 1e3 * alone, 1e3 * with_map);

  // The same map shifted by 0.5 m (a map of a different floor), on C.
  std::ifstream in(map);
  std::ostringstream shifted;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#' && ++line_no == 2) {
      std::istringstream is(line);
      std::string word;
      double cx = 0.0, cy = 0.0;
      is >> word >> cx >> cy;
      std::string rest;
      std::getline(is, rest);
      char head[128];
      std::snprintf(head, sizeof head, "grid %.17g %.17g", cx + 0.5, cy);
      line = head + rest;
    }
    shifted << line << '\n';
  }
  in.close();
  const std::string moved = ::testing::TempDir() + "skid_map_C_shifted.txt";
  std::ofstream(moved) << shifted.str();
  const double alone_c = rms_after_two_laps(run(short_run("C", false)));
  c = short_run("C", true);
  c.experiment.loop.learning.map_file = moved;
  const double with_moved = rms_after_two_laps(run(c));
  EXPECT_LE(with_moved, alone_c) << "observer alone " << alone_c << " m";
  std::printf("C alone %.3f mm, with the map shifted 0.5 m %.3f mm\n", 1e3 * alone_c, 1e3 * with_moved);
  std::remove(map.c_str());
  std::remove(moved.c_str());
}

// Other paths over the same floor, learning from the start (30 s): a lemniscate (crossing itself)
// and the circle driven backwards.
TEST(SkidLearning, LemniscateAndBackwardCircleAreNoWorse) {
  for (int path = 0; path < 2; ++path) {
    SCOPED_TRACE(path == 0 ? "lemniscate" : "backward circle");
    for (const char* g : {"B", "C"}) {
      SCOPED_TRACE(g);
      double rms[2];
      for (int learning = 0; learning < 2; ++learning) {
        ExperimentConfig c = short_run(g, learning != 0, 30.0);
        if (path == 0) {
          c.trajectory.type = "lemniscate";
        } else {
          c.trajectory.circle.backward = true;
        }
        rms[learning] = rms_after_two_laps(run(c));
      }
      // Measured: lemniscate B 1.52 / 0.98 mm, C 3.35 / 2.74 mm; backward circle B 4.79 / 3.57 mm,
      // C 24.0 / 17.2 mm (without / with learning).
      EXPECT_LE(rms[1], rms[0]);
    }
  }
}

// A saved map continues bit for bit: the second run of a simulation reset in memory (the loop's
// reset keeps the memory) equals a fresh simulation started from the map file the first wrote.
TEST(SkidLearning, SavedMapContinuesBitForBit) {
  ExperimentConfig c = short_run("C", true, 6.0);
  c.experiment.loop.learning.save_file = ::testing::TempDir() + "skid_map_continue.txt";
  ClosedLoopSim sim(make_trajectory(c.trajectory), c.experiment, 1);
  sim.run();
  sim.loop().memory().save(c.experiment.loop.learning.save_file);
  sim.reset();
  std::vector<Eigen::Vector3d> in_memory;
  while (!sim.done()) in_memory.push_back(sim.step().q);
  ExperimentConfig d = short_run("C", true, 6.0);
  d.experiment.loop.learning.map_file = c.experiment.loop.learning.save_file;
  ClosedLoopSim from_file(make_trajectory(d.trajectory), d.experiment, 1);
  std::vector<Eigen::Vector3d> loaded;
  while (!from_file.done()) loaded.push_back(from_file.step().q);
  EXPECT_TRUE(in_memory == loaded);
  // And the map changed the run (it is not empty).
  ClosedLoopSim fresh(make_trajectory(c.trajectory), short_run("C", true, 6.0).experiment, 1);
  std::vector<Eigen::Vector3d> empty;
  while (!fresh.done()) empty.push_back(fresh.step().q);
  EXPECT_FALSE(empty == loaded);
  std::remove(c.experiment.loop.learning.save_file.c_str());
}

// A robot that runs its path for long: 300 s with the compensator ON throughout (≈ 150 laps).
// RMS ‖e*‖ per 40 s from 20 s on must not grow: what the memory learns converges, it does not
// drift (a leak of 0.01 a pass let the learning noise random-walk: B rose from 2.05 to 3.86 mm,
// above the observer alone). Measured with the default leak 0.2: B 2.14 → 2.14 mm, C 6.88 → 6.67 mm.
TEST(SkidLearning, LongRunDoesNotDrift) {
  for (const char* g : {"B", "C"}) {
    SCOPED_TRACE(g);
    double first = 0.0, last = 0.0, alone = 0.0;
    for (int learning = 0; learning < 2; ++learning) {
      const ExperimentTrace tr = run(short_run(g, learning != 0, 300.0));
      double s[2] = {0.0, 0.0}, s_all = 0.0;
      int n[2] = {0, 0}, n_all = 0;
      for (Eigen::Index i = 0; i < tr.t.size(); ++i) {
        const double sq = tr.e_norm[i] * tr.e_norm[i];
        if (tr.t[i] >= 20.0) {
          s_all += sq;
          ++n_all;
        }
        const int k = tr.t[i] >= 20.0 && tr.t[i] < 60.0 ? 0 : tr.t[i] >= 260.0 ? 1 : -1;
        if (k < 0) continue;
        s[k] += sq;
        ++n[k];
      }
      if (learning == 0) {
        alone = std::sqrt(s_all / n_all);
      } else {
        first = std::sqrt(s[0] / n[0]);
        last = std::sqrt(s[1] / n[1]);
      }
    }
    std::printf("%s 300 s: observer alone %.2f mm; learning [20, 60) s %.2f mm, [260, 300) s %.2f mm\n", g, 1e3 * alone,
                1e3 * first, 1e3 * last);
    EXPECT_LE(last, 1.1 * first);
    EXPECT_LT(last, 0.8 * alone);
  }
}

// The option the next two tests measure: learning a little where the wheels slide, with a lead.
ExperimentConfig with_slide_option(ExperimentConfig c) {
  c.experiment.loop.learning.slide_weight = 0.05;
  c.experiment.loop.learning.lead = 0.05;
  return c;
}

// The option that learns a little where the wheels slide (slide_weight 0.05) with a phase lead
// (lead 0.05 s): better than the defaults on C, A and B no worse than the defaults + 5 %, and the map
// it learns on C is still safe on B. Measured (vision seed 1): C 6.60 mm / ON/OFF 0.211 (defaults
// 7.04 / 0.222), A 1.88, B 2.28 mm; B with that C map after 2 laps 3.03 mm (alone 3.57).
TEST(SkidLearning, LearningALittleWhereTheWheelsSlideWithALeadHelpsOnCAndIsSafe) {
  for (const char* g : {"A", "B", "C"}) {
    SCOPED_TRACE(g);
    const Rms defaults = rms_of(run(config_on(g, true)));
    const Rms option = rms_of(run(with_slide_option(config_on(g, true))));
    std::printf("%s steady-state RMS ON %.2f / %.2f mm, ON/OFF %.3f / %.3f (defaults / the option)\n", g,
                1e3 * defaults.on_steady, 1e3 * option.on_steady, defaults.ratio(), option.ratio());
    if (std::string(g) == "C") {
      EXPECT_LE(option.on_steady, 0.97 * defaults.on_steady);
      EXPECT_LE(option.ratio(), 0.97 * defaults.ratio());
    } else {
      EXPECT_LE(option.on_steady, 1.05 * defaults.on_steady);
      EXPECT_LE(option.ratio(), 1.05 * defaults.ratio());
    }
  }
  ExperimentConfig learn_c = with_slide_option(short_run("C", true, 30.0));
  learn_c.experiment.loop.learning.save_file = ::testing::TempDir() + "skid_map_C_option.txt";
  run(learn_c);
  const double alone = rms_after_two_laps(run(short_run("B", false)));
  ExperimentConfig on_b = with_slide_option(short_run("B", true));
  on_b.experiment.loop.learning.map_file = learn_c.experiment.loop.learning.save_file;
  const double with_map = rms_after_two_laps(run(on_b));
  std::printf("B alone %.3f mm, with the option's C map %.3f mm\n", 1e3 * alone, 1e3 * with_map);
  EXPECT_LE(with_map, alone);
}

// A second run from the first one's map (the robot that runs its path again, `learning.map_file`),
// with the slide option: on C its ratio_on_off meets 0.2, which no first run does (the switch-on
// transients hold it: the learning report's budget) and its error is lower than the first run's; A
// and B meet 0.2 too and stay within their first run's error + 5 %.
// Measured (run 1 vision seed 1, run 2 seed 2): C 6.60 / 0.211 then 5.89 / 0.197 (the defaults 7.04 /
// 0.222 then 7.02 / 0.227); A 1.88 then 1.71 mm, B 2.28 then 2.26 mm. Other seed pairs (3→4, 5→6, 7→8)
// give C 0.196, 0.200, 0.195: at the target, with no margin (a third run: 0.184–0.195).
TEST(SkidLearning, TheSlideOptionMeetsTheRatioOnCFromASecondRun) {
  for (const char* g : {"A", "B", "C"}) {
    SCOPED_TRACE(g);
    ExperimentConfig first = with_slide_option(config_on(g, true));
    first.experiment.loop.learning.save_file = ::testing::TempDir() + "skid_map_first_run_" + g + ".txt";
    const Rms one = rms_of(run(first, 1));
    ExperimentConfig second = first;
    second.experiment.loop.learning.map_file = first.experiment.loop.learning.save_file;
    second.experiment.loop.learning.save_file.clear();
    const Rms two = rms_of(run(second, 2));
    std::printf("%s with the slide option: run 1 %.2f mm / %.3f, run 2 from its map %.2f mm / %.3f\n", g,
                1e3 * one.on_steady, one.ratio(), 1e3 * two.on_steady, two.ratio());
    std::remove(first.experiment.loop.learning.save_file.c_str());
    EXPECT_LE(two.ratio(), 0.2);
    EXPECT_LE(two.on_steady, (std::string(g) == "C" ? 1.0 : 1.05) * one.on_steady);
  }
}

}  // namespace
}  // namespace vfo
