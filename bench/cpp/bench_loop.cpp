// One tracking-loop step (filters + estimator + controller + wheel mapping) on the recorded
// frames of the paper experiment, with the Table 1 compensator schedule; with and without the
// skid memory ([learning]).

#include <benchmark/benchmark.h>

#include "bench_common.hpp"

namespace vfo::bench {
namespace {

// Passes over the frames before a learning benchmark's timing: the memory has learned the path.
constexpr int kWarmPasses = 3;

void BM_TrackingLoop_step(benchmark::State& state) {
  static const std::vector<char> comp = paper_compensation();
  run_tracking_loop(state, paper_config().experiment.loop, comp);
}

BENCHMARK(BM_TrackingLoop_step);

// The same step with the skid memory learning and feeding ([learning] enabled, its defaults) on
// the paper's estimator (the target is set on the recommended pair below).
void BM_TrackingLoop_step_learning(benchmark::State& state) {
  static const std::vector<char> comp = paper_compensation();
  TrackingLoopParams params = paper_config().experiment.loop;
  params.learning.enabled = true;
  run_tracking_loop(state, params, comp, kWarmPasses);
}

BENCHMARK(BM_TrackingLoop_step_learning);

// The pair the skid memory is meant for: the recommended configuration (observer, half-step
// prediction), without and with [learning]. The target: at most 1.3 times.
void BM_TrackingLoop_step_recommended(benchmark::State& state) {
  static const std::vector<char> comp = paper_compensation();
  run_tracking_loop(state, default_experiment_config().experiment.loop, comp);
}

BENCHMARK(BM_TrackingLoop_step_recommended);

void BM_TrackingLoop_step_recommended_learning(benchmark::State& state) {
  static const std::vector<char> comp = paper_compensation();
  TrackingLoopParams params = default_experiment_config().experiment.loop;
  params.learning.enabled = true;
  run_tracking_loop(state, params, comp, kWarmPasses);
}

BENCHMARK(BM_TrackingLoop_step_recommended_learning);

// The same with the option that learns a little where the wheels slide, with a phase lead
// (README, "Learning a repeated path").
void BM_TrackingLoop_step_recommended_learning_lead(benchmark::State& state) {
  static const std::vector<char> comp = paper_compensation();
  TrackingLoopParams params = default_experiment_config().experiment.loop;
  params.learning.enabled = true;
  params.learning.slide_weight = 0.05;
  params.learning.lead = 0.05;
  run_tracking_loop(state, params, comp, kWarmPasses);
}

BENCHMARK(BM_TrackingLoop_step_recommended_learning_lead);

}  // namespace
}  // namespace vfo::bench
