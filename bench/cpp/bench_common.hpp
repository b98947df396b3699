#pragma once
// Shared inputs of the benchmarks: the paper's experiment parameters and a recorded stream of
// vision frames (the closed loop on ground A), so that the per-step benchmarks see the same
// numbers the loop sees in the 90 s experiment.

#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "vfo/config/experiment_config.hpp"
#include "vfo/sim/experiment.hpp"

namespace vfo::bench {

/// One vision frame as the tracking loop receives it.
struct Frame {
  double t, theta, x, y;  // [s, rad, m, m]
};

/// Frames of the paper experiment (warm-up included) on `ground`, recorded once per process.
const std::vector<Frame>& paper_frames(const char* ground = "A");

/// The paper's configuration (configs/paper.toml defaults).
const ExperimentConfig& paper_config();

/// The Table 1 compensator state of each of paper_frames() (1: ON).
std::vector<char> paper_compensation();

/// The benchmark loop of a TrackingLoop step with `params` on paper_frames(), the compensator
/// switched per `compensation` (one entry a frame); reset once per pass over the frames. The
/// first `warm_passes` passes run before the timing (a skid memory that has learned: the steady
/// state of a robot on its repeated path).
void run_tracking_loop(benchmark::State& state, const TrackingLoopParams& params,
                       const std::vector<char>& compensation, int warm_passes = 0);

}  // namespace vfo::bench
