#include "bench_common.hpp"

#include <map>
#include <string>

#include "vfo/loop/tracking_loop.hpp"
#include "vfo/sim/closed_loop.hpp"
#include "vfo/trajectory/trajectory.hpp"

namespace vfo::bench {

const ExperimentConfig& paper_config() {
  static const ExperimentConfig config = paper_experiment_config();
  return config;
}

namespace {

// Keeps the frames the closed loop feeds the tracking loop.
class FrameRecorder final : public FrameHook {
 public:
  explicit FrameRecorder(std::vector<Frame>& frames) : frames_(frames) {}
  void before_loop(VisionFrame& f, const ClosedLoopStep&) override {
    frames_.push_back({f.t, f.theta, f.x, f.y});
  }

 private:
  std::vector<Frame>& frames_;
};

}  // namespace

const std::vector<Frame>& paper_frames(const char* ground) {
  static std::map<std::string, std::vector<Frame>> cache;
  std::vector<Frame>& frames = cache[ground];
  if (!frames.empty()) return frames;
  const ExperimentConfig& cfg = paper_config();
  ExperimentParams p = cfg.experiment;
  p.ground = ground_preset(ground);
  ClosedLoopSim sim(make_trajectory(cfg.trajectory), p, cfg.seed);
  frames.reserve(static_cast<std::size_t>(sim.frames()));
  FrameRecorder recorder(frames);
  sim.run(&recorder);
  return frames;
}

std::vector<char> paper_compensation() {
  const auto& frames = paper_frames();
  std::vector<char> comp(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) comp[k] = compensation_at(paper_config().experiment.schedule, frames[k].t);
  return comp;
}

void run_tracking_loop(benchmark::State& state, const TrackingLoopParams& params,
                       const std::vector<char>& compensation, int warm_passes) {
  const auto& frames = paper_frames();
  TrackingLoop loop(make_trajectory(paper_config().trajectory), params);
  loop.set_reference_start(-paper_config().experiment.schedule.warmup);
  for (int pass = 0; pass < warm_passes; ++pass) {
    for (std::size_t k = 0; k < frames.size(); ++k) {
      loop.set_compensation(compensation[k] != 0);
      loop.step(frames[k].t, frames[k].theta, frames[k].x, frames[k].y);
    }
    loop.reset();
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& f = frames[i];
    loop.set_compensation(compensation[i] != 0);
    const TrackingStatus& s = loop.step(f.t, f.theta, f.x, f.y);
    benchmark::DoNotOptimize(s.command.omega_left);
    if (++i == frames.size()) {
      i = 0;
      loop.reset();  // once per 5,760 steps
    }
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace vfo::bench
