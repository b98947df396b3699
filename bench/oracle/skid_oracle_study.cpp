// The skid-feed oracle study on ground C: the diagnostics behind the figures quoted in
// tests/cpp/sim/test_skid_oracle.cpp. A study, not a test: each prints its figures and asserts
// nothing; run `build/cpp/bench/vfo_skid_oracle_study` (a GoogleTest program for its filter:
// --gtest_filter='*IdealTimeIndexed*'). Not registered with ctest.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "skid_oracle.hpp"

namespace vfo::oracle {
namespace {

// Diagnostic: steady-state RMS ON and ON/OFF on C with the true skid fed now and ahead.
TEST(SkidOracle, DiagnosticTrueSkidFeedOnGroundC) {
  const ExperimentConfig c = config_c();
  const Rms observer = run_oracle(c, Feed::kObserver).rms();
  std::printf("C observer (product, no learning): steady RMS ON %.2f mm, ON/OFF %.3f\n", 1e3 * observer.on_steady,
              observer.ratio());
  for (bool wheels : {false, true}) {
    for (bool guard : {false, true}) {
      const char* name = wheels ? "wheels" : "command";
      const OracleRun now = run_oracle(c, Feed::kTruthNow, {wheels, guard, 0.0});
      std::printf("C true skid (vs %s%s) now: steady RMS ON %.2f mm, ON/OFF %.3f\n", name, guard ? ", guarded" : "",
                  1e3 * now.rms().on_steady, now.rms().ratio());
      for (double lead : {0.05, 0.1, 0.2}) {
        OracleRun run = now;
        for (int i = 1; i <= 3; ++i) {
          run = run_oracle(c, Feed::kTruthAhead, {wheels, guard, lead}, &run);
          std::printf("C true skid (vs %s%s) %.3f s ahead, iteration %d: steady RMS ON %.2f mm, ON/OFF %.3f\n", name,
                      guard ? ", guarded" : "", lead, i, 1e3 * run.rms().on_steady, run.rms().ratio());
        }
      }
    }
  }
}

// Diagnostic: the observer's own estimate read ahead (a perfect memory of what the observer
// learns, read `lead` ahead), fixed point over repeated runs.
TEST(SkidOracle, DiagnosticObserverReadAheadOnGroundC) {
  const ExperimentConfig c = config_c();
  for (double lead : {0.0, 0.05, 0.2}) {
    OracleRun run = run_oracle(c, Feed::kObserver);
    for (int i = 1; i <= 3; ++i) {
      run = run_oracle(c, Feed::kObserverAhead, {false, false, lead}, &run);
      std::printf("C observer's estimate read %.3f s ahead, iteration %d: steady RMS ON %.2f mm, ON/OFF %.3f\n", lead,
                  i, 1e3 * run.rms().on_steady, run.rms().ratio());
    }
  }
}

// Diagnostic: which true-skid feed is stable at all (uniform floors, A, B, C)?
TEST(SkidOracle, DiagnosticTrueSkidFeedShareAndLowPass) {
  for (const char* g : {"A", "B", "C", "uniform C"}) {
    ExperimentConfig c = config_c();
    c.experiment.ground = ground_preset(std::string(g) == "uniform C" ? "C" : g);
    if (std::string(g) == "uniform C") c.experiment.ground.mu_variation = 0.0;
    const Rms observer = run_oracle(c, Feed::kObserver).rms();
    std::printf("%s observer: steady RMS ON %.2f mm, ON/OFF %.3f\n", g, 1e3 * observer.on_steady, observer.ratio());
    for (bool wheels : {false}) {
      for (double share : {0.7, 1.0}) {
        for (double low_pass : {0.0, 0.05}) {
          const Rms r = run_oracle(c, Feed::kTruthNow, {wheels, true, 0.0, share, low_pass}).rms();
          std::printf("%s true skid vs %s, guarded, share %.1f, low-pass %.2f s: steady RMS ON %.2f mm, ON/OFF %.3f\n",
                      g, wheels ? "wheels" : "command", share, low_pass, 1e3 * r.on_steady, r.ratio());
        }
      }
    }
  }
}

// Diagnostic: where along the lap the product's steady-state error is (C, without / with learning):
// the RMS ‖e*‖ per 30° of reference phase, and the share of the squared error on 0–150°.
TEST(SkidOracle, DiagnosticProductErrorByPhaseOnGroundC) {
  for (bool learning : {false, true}) {
    ExperimentConfig c = config_c();
    c.experiment.loop.learning.enabled = learning;
    const ExperimentTrace tr = run_experiment(make_trajectory(c.trajectory), c.experiment, 1);
    double sq[12] = {0}, total = 0.0;
    int count[12] = {0}, n = 0;
    double last_switch = -1e9;
    for (Eigen::Index i = 0; i < tr.t.size(); ++i) {
      if (i > 0 && tr.compensation[i] != tr.compensation[i - 1]) last_switch = tr.t[i];
      if (tr.t[i] < 0.0 || !tr.compensation[i] || tr.t[i] - last_switch < 2.0) continue;
      double phase = std::atan2(tr.q_ref(i, 2), tr.q_ref(i, 1)) * 180.0 / M_PI;
      if (phase < 0) phase += 360.0;
      const int b = std::min(11, static_cast<int>(phase / 30.0));
      sq[b] += tr.e_norm[i] * tr.e_norm[i], ++count[b];
      total += tr.e_norm[i] * tr.e_norm[i], ++n;
    }
    std::printf("C %s learning: steady RMS ON %.2f mm; by phase [deg: mm]", learning ? "with" : "without",
                1e3 * std::sqrt(total / n));
    double patch = 0.0;
    for (int b = 0; b < 12; ++b) {
      std::printf(" %d: %.1f", 30 * b, 1e3 * std::sqrt(sq[b] / std::max(count[b], 1)));
      if (b < 5) patch += sq[b];
    }
    double rest = 0.0;
    int n_rest = 0;
    for (int b = 5; b < 12; ++b) rest += sq[b], n_rest += count[b];
    std::printf("; share of the squared error on 0-150 deg %.0f %%, RMS elsewhere %.2f mm\n", 100.0 * patch / total,
                1e3 * std::sqrt(rest / n_rest));
    // Frames where the wheels slide (true skid angle above the observer's max_skid_angle).
    const double limit = std::tan(c.experiment.loop.observer.max_skid_angle) * CircleParams{}.speed;
    double sq_slide = 0.0, sq_grip = 0.0;
    int n_slide = 0, n_grip = 0;
    last_switch = -1e9;
    for (Eigen::Index i = 0; i < tr.t.size(); ++i) {
      if (i > 0 && tr.compensation[i] != tr.compensation[i - 1]) last_switch = tr.t[i];
      if (tr.t[i] < 0.0 || !tr.compensation[i] || tr.t[i] - last_switch < 2.0) continue;
      const bool slides = tr.v_s_local_true.row(i).norm() > limit;
      (slides ? sq_slide : sq_grip) += tr.e_norm[i] * tr.e_norm[i];
      ++(slides ? n_slide : n_grip);
    }
    std::printf("C %s learning: sliding on %.1f %% of the steady ON frames, RMS there %.2f mm, elsewhere %.2f mm\n",
                learning ? "with" : "without", 100.0 * n_slide / (n_slide + n_grip), 1e3 * std::sqrt(sq_slide / std::max(n_slide, 1)),
                1e3 * std::sqrt(sq_grip / n_grip));
  }
}

// Diagnostic: the observer plus an ideal skid memory that learns the TRUE missed skid by time
// (exact, no spatial blur, the same instants every run), with the memory's sliding guard.
TEST(SkidOracle, DiagnosticObserverPlusTrueMissedSkidOnGroundC) {
  const ExperimentConfig c = config_c();
  for (bool wheels : {false}) {
    for (double gain : {0.3}) {
      for (double lead : {0.0, 0.1}) {
        OracleRun run = run_oracle(c, Feed::kObserver, {wheels});
        for (int i = 1; i <= 4; ++i) {
          run = next_missed_skid_feed(run, gain, lead, 0.2);
          run = run_oracle(c, Feed::kObserverPlusFeed, {wheels, true}, &run);
          std::printf("C observer + true missed skid (vs %s) gain %.1f lead %.2f s, run %d: steady RMS ON %.2f mm, "
                      "ON/OFF %.3f\n", wheels ? "wheels" : "command", gain, lead, i, 1e3 * run.rms().on_steady,
                      run.rms().ratio());
        }
      }
    }
  }
}

// Diagnostic: the observer plus an ideal time-indexed ILC on C (exact error, no noise in what it
// learns, the same instants every run): how far can learning from the error go?
TEST(SkidOracle, DiagnosticIdealTimeIndexedLearningOnGroundC) {
  const ExperimentConfig c = config_c();
  const double kp = c.experiment.loop.vfo.kp;
  for (double sliding : {10.0, 0.3}) {
    for (double gain : {0.3, 0.7}) {
      for (double lead : {0.1}) {
        for (double window : {0.5}) {
          OracleRun run = run_oracle(c, Feed::kObserver);
          for (int i = 1; i <= 6; ++i) {
            run = next_ilc_feed(run, kp, gain, lead, window, 0.2, sliding);
            run = run_oracle(c, Feed::kObserverPlusFeed, {false, true}, &run);
            std::printf("C observer + ideal ILC%s gain %.1f lead %.2f s Q %.1f s, run %d: steady RMS ON %.2f mm, "
                        "ON/OFF %.3f\n", sliding < 1.0 ? " (not where sliding)" : "", gain, lead, window, i,
                        1e3 * run.rms().on_steady, run.rms().ratio());
          }
        }
      }
    }
  }
}

// Diagnostic: the ideal ILC that feeds what the slide missed at the places BEFORE it (learning
// from t + lead, fed only where the wheels grip): pre-positioning ahead of the patch.
TEST(SkidOracle, DiagnosticIdealLearningFedAheadOfTheSlideOnGroundC) {
  const ExperimentConfig c = config_c();
  const double kp = c.experiment.loop.vfo.kp;
  for (double gain : {0.3, 0.7}) {
    for (double lead : {0.1, 0.2}) {
      OracleRun run = run_oracle(c, Feed::kObserver);
      for (int i = 1; i <= 6; ++i) {
        run = next_ilc_feed(run, kp, gain, lead, 0.5, 0.2, 0.3, 0.93, true);
        run = run_oracle(c, Feed::kObserverPlusFeed, {false, true}, &run);
        std::printf("C observer + ideal ILC fed ahead of the slide gain %.1f lead %.2f s, run %d: steady RMS ON %.2f mm, "
                    "ON/OFF %.3f\n", gain, lead, i, 1e3 * run.rms().on_steady, run.rms().ratio());
      }
    }
  }
}

// Diagnostic: the oracle of LearningThroughTheSlideBeatsSkippingItOnGroundC (ideal time-indexed
// learning through the slide, fresh vision seeds) on every paper ground and on uniform C: the mean
// of runs 5-8 against the observer alone.
TEST(SkidOracle, DiagnosticIdealLearningOnEveryGround) {
  for (const char* g : {"A", "B", "C", "uniform C"}) {
    ExperimentConfig c = config_c();
    c.experiment.ground = ground_preset(std::string(g) == "uniform C" ? "C" : g);
    if (std::string(g) == "uniform C") c.experiment.ground.mu_variation = 0.0;
    OracleRun run = run_oracle(c, Feed::kObserver);
    const Rms observer = run.rms();
    double mean = 0.0, ratio = 0.0;
    for (int i = 1; i <= 8; ++i) {
      run = next_ilc_feed(run, c.experiment.loop.vfo.kp, 1.0, 0.05, 0.5, 0.2);
      run = run_oracle(c, Feed::kObserverPlusFeed, {false, true}, &run, 1 + static_cast<std::uint64_t>(i));
      if (i > 4) mean += run.rms().on_steady / 4.0, ratio += run.rms().ratio() / 4.0;
    }
    std::printf("%s: observer %.2f mm, ON/OFF %.3f; + ideal learning through the slide (runs 5-8) %.2f mm, ON/OFF %.3f\n",
                g, 1e3 * observer.on_steady, observer.ratio(), 1e3 * mean, ratio);
  }
}

// Diagnostic: the product's memory made to learn through the slide as the oracle above
// (sliding_angle 1.5 rad: no frame left out; lead 0.05 s; learning_gain 1.0), across floors,
// against the defaults (vision seed 1): steady-state RMS ON [mm] / ON/OFF without learning, with
// the defaults, with these settings.
TEST(SkidOracle, DiagnosticMemoryLearningThroughTheSlideAcrossFloors) {
  struct Case {
    const char* name;
    const char* ground;
    double variation;  // mu_variation (< 0: the preset's)
    double patch;      // patch_size [m] (< 0: the preset's)
  };
  const Case cases[] = {{"A", "A", -1, -1},         {"B", "B", -1, -1},           {"C", "C", -1, -1},
                        {"uniform B", "B", 0.0, -1}, {"uniform C", "C", 0.0, -1},  {"C patch 0.06", "C", -1, 0.06},
                        {"C patch 0.25", "C", -1, 0.25}, {"B patch 0.06", "B", -1, 0.06}};
  for (const Case& k : cases) {
    std::printf("%-13s", k.name);
    for (int variant = 0; variant < 3; ++variant) {
      ExperimentConfig c = default_experiment_config();
      c.experiment.ground = ground_preset(k.ground);
      if (k.variation >= 0) c.experiment.ground.mu_variation = k.variation;
      if (k.patch > 0) c.experiment.ground.patch_size = k.patch;
      LearningParams& l = c.experiment.loop.learning;
      l.enabled = variant > 0;
      if (variant == 2) l.sliding_angle = 1.5, l.lead = 0.05, l.learning_gain = 1.0;
      const ExperimentTrace tr = run_experiment(make_trajectory(c.trajectory), c.experiment, 1);
      const std::vector<double> t(tr.t.data(), tr.t.data() + tr.t.size());
      const std::vector<double> e(tr.e_norm.data(), tr.e_norm.data() + tr.t.size());
      const std::vector<char> on(tr.compensation.data(), tr.compensation.data() + tr.t.size());
      const Rms r = rms_of(t, e, on);
      std::printf("  %5.2f / %.3f", 1e3 * r.on_steady, r.ratio());
    }
    std::printf("   (off, defaults, through the slide)\n");
  }
}

}  // namespace
}  // namespace vfo::oracle
