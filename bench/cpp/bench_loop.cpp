// One tracking-loop step (filters + estimator + controller + wheel mapping) on the recorded
// frames of the paper experiment, with the Table 1 compensator schedule.

#include <benchmark/benchmark.h>

#include "bench_common.hpp"

namespace vfo::bench {
namespace {

void BM_TrackingLoop_step(benchmark::State& state) {
  const auto& frames = paper_frames();
  const ExperimentConfig& cfg = paper_config();
  TrackingLoop loop(make_trajectory(cfg.trajectory), cfg.experiment.loop);
  loop.set_reference_start(-cfg.experiment.schedule.warmup);
  std::vector<char> comp(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) comp[k] = compensation_at(cfg.experiment.schedule, frames[k].t);
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& f = frames[i];
    loop.set_compensation(comp[i] != 0);
    const TrackingStatus& s = loop.step(f.t, f.theta, f.x, f.y);
    benchmark::DoNotOptimize(s.command.omega_left);
    if (++i == frames.size()) {
      i = 0;
      loop.reset();  // once per 5,760 steps
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TrackingLoop_step);

}  // namespace
}  // namespace vfo::bench
