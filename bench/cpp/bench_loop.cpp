// One tracking-loop step (filters + estimator + controller + wheel mapping) on the recorded
// frames of the paper experiment, with the Table 1 compensator schedule.

#include <benchmark/benchmark.h>

#include "bench_common.hpp"

namespace vfo::bench {
namespace {

void BM_TrackingLoop_step(benchmark::State& state) {
  static const std::vector<char> comp = paper_compensation();
  run_tracking_loop(state, paper_config().experiment.loop, comp);
}

BENCHMARK(BM_TrackingLoop_step);

}  // namespace
}  // namespace vfo::bench
