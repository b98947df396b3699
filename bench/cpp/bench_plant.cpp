// One plant step: Mtv3Plant::advance(1e-3), i.e. 1 ms of RK4 (sub-stepped on stiff grounds)
// with the creep-law friction at three contacts, driving the paper circle.

#include <benchmark/benchmark.h>

#include "bench_common.hpp"
#include "vfo/plant/mtv3_plant.hpp"

namespace vfo::bench {
namespace {

// mu_variation < 0: the preset's own friction field (A–C are non-uniform); >= 0 replaces it.
void plant_step(benchmark::State& state, const char* ground, double mu_variation) {
  GroundParams g = ground_preset(ground);
  if (mu_variation >= 0.0) g.mu_variation = mu_variation;
  Mtv3Plant plant(paper_config().experiment.robot, g);
  const double r = 0.02, half_b = 0.033, v = 0.93, w = 3.1;
  plant.reset(Eigen::Vector3d::Zero(), v, w);
  plant.set_wheel_command((v - w * half_b) / r, (v + w * half_b) / r);
  for (auto _ : state) {
    plant.advance(1e-3);
    benchmark::DoNotOptimize(plant.state());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["substeps"] = 1e-3 / plant.integration_step();
  // Friction-grid cells filled per step (the grid's work beyond interpolation; ≈ 0 once the
  // robot re-drives its circle).
  state.counters["grid_cell_fills_per_step"] =
      static_cast<double>(plant.friction_field().grid_cells_filled()) / static_cast<double>(state.iterations());
}

BENCHMARK_CAPTURE(plant_step, A, "A", -1.0)->Name("BM_Mtv3Plant_advance_1ms/A");
BENCHMARK_CAPTURE(plant_step, B, "B", -1.0)->Name("BM_Mtv3Plant_advance_1ms/B");
BENCHMARK_CAPTURE(plant_step, C, "C", -1.0)->Name("BM_Mtv3Plant_advance_1ms/C");
BENCHMARK_CAPTURE(plant_step, A_uniform, "A", 0.0)->Name("BM_Mtv3Plant_advance_1ms/A_uniform");

}  // namespace
}  // namespace vfo::bench
