// One whole 90 s paper experiment (10 s warm-up + 80 s Table 1): 5,760 frames, the plant
// advanced 1/64 s per frame, everything recorded, as vfo_py.experiment.run calls it.

#include <benchmark/benchmark.h>

#include "bench_common.hpp"

namespace vfo::bench {
namespace {

void experiment(benchmark::State& state, const char* ground) {
  const ExperimentConfig& cfg = paper_config();
  ExperimentParams p = cfg.experiment;
  p.ground = ground_preset(ground);
  auto trajectory = make_trajectory(cfg.trajectory);
  const double simulated = p.schedule.warmup + p.schedule.duration;  // [s]
  for (auto _ : state) {
    ExperimentTrace tr = run_experiment(trajectory, p, cfg.seed);
    benchmark::DoNotOptimize(tr.e_norm.data());
  }
  state.counters["frames"] = std::lround(simulated * p.sensor.rate);
  state.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK_CAPTURE(experiment, A, "A")->Name("BM_PaperExperiment_90s/A")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(experiment, B, "B")->Name("BM_PaperExperiment_90s/B")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(experiment, C, "C")->Name("BM_PaperExperiment_90s/C")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vfo::bench
