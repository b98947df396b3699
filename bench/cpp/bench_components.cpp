// Per-call cost of the tracking loop's components on the frames of the paper experiment.

#include <benchmark/benchmark.h>

#include "bench_common.hpp"
#include "vfo/control/vfo_controller.hpp"
#include "vfo/control/wheel_mapping.hpp"
#include "vfo/estimation/kalman_axis.hpp"
#include "vfo/estimation/pose_filter.hpp"
#include "vfo/estimation/skid_slip_estimator.hpp"

namespace vfo::bench {
namespace {

// VfoController::compute at the reference and measured pose of each frame, with a skid-slip of
// the size the estimator reports on ground A.
void BM_VfoController_compute(benchmark::State& state) {
  const auto& frames = paper_frames();
  auto trajectory = make_trajectory(paper_config().trajectory);
  std::vector<ReferenceSample> refs;
  refs.reserve(frames.size());
  for (const Frame& f : frames) refs.push_back(trajectory->sample(f.t + 10.0));
  SkidSlip slip;
  slip.omega_s = 0.09;
  slip.v_s << 0.03, -0.02;
  slip.dv_s << 0.05, 0.08;
  VfoController controller(paper_config().experiment.loop.vfo);
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& f = frames[i];
    VfoOutput out = controller.compute(refs[i], Eigen::Vector3d(f.theta, f.x, f.y), slip);
    benchmark::DoNotOptimize(out);
    if (++i == frames.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_VfoController_compute);

void BM_WheelMapping_to_wheels(benchmark::State& state) {
  WheelMapping wheels(paper_config().experiment.loop.wheels);
  double u1 = 3.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(u1);
    WheelCommand cmd = wheels.to_wheels(u1, 0.93);
    benchmark::DoNotOptimize(cmd);
  }
}
BENCHMARK(BM_WheelMapping_to_wheels);

// One axis (x) of (27)–(28): prediction over the frame interval and Joseph-form correction.
void BM_KalmanAxis_predict_correct(benchmark::State& state) {
  const auto& frames = paper_frames();
  KalmanAxis axis(paper_config().experiment.loop.filter.position);
  axis.initialise(frames[0].x);
  std::size_t i = 1;
  for (auto _ : state) {
    axis.predict(1.0 / 64.0);
    axis.correct(frames[i].x);
    benchmark::DoNotOptimize(axis.state());
    if (++i == frames.size()) {
      i = 1;
      axis.initialise(frames[0].x);
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_KalmanAxis_predict_correct);

// The three axes with θ unwrapping (PoseFilter::update of an accepted frame).
void BM_PoseFilter_update(benchmark::State& state) {
  const auto& frames = paper_frames();
  PoseFilter filter(paper_config().experiment.loop.filter);
  std::size_t i = 0;
  for (auto _ : state) {
    const Frame& f = frames[i];
    benchmark::DoNotOptimize(filter.update(f.t, f.theta, f.x, f.y));
    if (++i == frames.size()) {
      i = 0;
      filter.reset();
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PoseFilter_update);

// (29)–(33) from a running filter, plus the u⁻ bookkeeping (the estimator's share of a step).
void BM_SkidSlipEstimator_estimate_record(benchmark::State& state) {
  const auto& frames = paper_frames();
  PoseFilter filter(paper_config().experiment.loop.filter);
  for (std::size_t k = 0; k < 640; ++k) filter.update(frames[k].t, frames[k].theta, frames[k].x, frames[k].y);
  SkidSlipEstimator estimator(paper_config().experiment.loop.paper);
  double t = frames[639].t;
  double u2 = 0.93;
  for (auto _ : state) {
    SkidSlipEstimate e = estimator.estimate(filter);
    benchmark::DoNotOptimize(e);
    t += 1.0 / 64.0;
    u2 = -u2;  // a changing u2 keeps the rate filter busy
    estimator.record_control(t, 3.1, u2);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SkidSlipEstimator_estimate_record);

}  // namespace
}  // namespace vfo::bench
