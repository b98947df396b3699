#include "bench_common.hpp"

#include <map>
#include <string>

#include "vfo/plant/mtv3_plant.hpp"
#include "vfo/plant/vision_sensor.hpp"

namespace vfo::bench {

const ExperimentConfig& paper_config() {
  static const ExperimentConfig config = default_experiment_config();
  return config;
}

const std::vector<Frame>& paper_frames(const char* ground) {
  static std::map<std::string, std::vector<Frame>> cache;
  std::vector<Frame>& frames = cache[ground];
  if (!frames.empty()) return frames;
  // The loop of run_experiment (sim/experiment.cpp), keeping the frames it feeds the loop.
  const ExperimentConfig& cfg = paper_config();
  ExperimentParams p = cfg.experiment;
  p.ground = ground_preset(ground);
  auto trajectory = make_trajectory(cfg.trajectory);
  VisionSensorParams sp = p.sensor;
  sp.seed = cfg.seed;
  VisionSensor sensor(sp);
  Mtv3Plant plant(p.robot, p.ground);
  TrackingLoop loop(trajectory, p.loop);
  const double T = sensor.period();
  const double warmup = p.schedule.warmup;
  loop.set_reference_start(-warmup);
  const ReferenceSample start = trajectory->sample(0.0);
  plant.reset(start.pose() + p.schedule.initial_offset, start.u2, start.u1);
  const long n = std::lround((warmup + p.schedule.duration) / T);
  frames.reserve(static_cast<std::size_t>(n));
  for (long k = 0; k < n; ++k) {
    const double t = -warmup + static_cast<double>(k) * T;
    loop.set_compensation(compensation_at(p.schedule, t));
    const VisionFrame f = sensor.capture(t, plant.pose());
    frames.push_back({f.t, f.theta, f.x, f.y});
    const TrackingStatus& s = loop.step(f.t, f.theta, f.x, f.y);
    plant.set_wheel_command(s.command.omega_left, s.command.omega_right);
    plant.advance(T);
  }
  return frames;
}

}  // namespace vfo::bench
