#include "vfo/vision/vision_driver.hpp"

#include <lcm/lcm.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "vfo/lcm/channels.hpp"
#include "vfo/lcm/clock.hpp"

namespace vfo::vision {
namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(std::floor(p * (v.size() - 1) + 0.5)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

VisionDriver::VisionDriver(VisionCore& core, const VisionDriverOptions& options)
    : core_(core), options_(options), buffer_(4096) {
  if (options_.source == "synthetic") {
    validate_channels({{"truth_channel", options_.truth_channel}}, {{"vision_channel", options_.lcm.vision_channel}});
    synthetic_ = std::make_unique<SyntheticCamera>(core_.detector().camera(), core_.detector().params(),
                                                   options_.synthetic);
  } else {
    FrameSourceOptions f = options_.frames;
    f.kind = options_.source;
    frames_ = make_frame_source(f, options_.start_utime);
  }
  if (!(options_.pace >= 0.0)) throw std::invalid_argument("pace must be >= 0, got " + std::to_string(options_.pace));
  if (!options_.latency_report.empty()) require_writable_file("latency_report", options_.latency_report);
  if (!options_.lcm.key_file.empty()) signer_.emplace(load_lcm_key(options_.lcm.key_file));
  lcm_ = lcm_create(options_.lcm.url.c_str());
  if (lcm_ == nullptr) throw std::runtime_error("LCM: cannot open URL '" + options_.lcm.url + "'");
  if (synthetic_ && lcm_subscribe(lcm_, options_.truth_channel.c_str(), &VisionDriver::on_truth, this) == nullptr) {
    throw std::runtime_error("LCM: cannot subscribe to '" + options_.truth_channel + "'");
  }
  latencies_.reserve(options_.latency_capacity);
}

VisionDriver::~VisionDriver() {
  if (lcm_ != nullptr) lcm_destroy(lcm_);
}

void VisionDriver::on_truth(const _lcm_recv_buf_t* rbuf, const char*, void* user) {
  auto* self = static_cast<VisionDriver*>(user);
  vfo_lcm::vision_pose_t truth;
  if (truth.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) return;
  self->render_truth(truth);
}

void VisionDriver::render_truth(const vfo_lcm::vision_pose_t& truth) {
  ++truths_;
  // The motion over the exposure from the previous true pose (a unicycle between two frames).
  double omega = 0.0, v = 0.0;
  if (last_truth_ && truth.utime > last_truth_->utime && truth.utime - last_truth_->utime < 200000) {
    const double dt = 1e-6 * static_cast<double>(truth.utime - last_truth_->utime);
    const double dth = std::remainder(truth.theta - last_truth_->theta, 2.0 * M_PI);
    const double mid = last_truth_->theta + 0.5 * dth;
    omega = dth / dt;
    v = ((truth.x - last_truth_->x) * std::cos(mid) + (truth.y - last_truth_->y) * std::sin(mid)) / dt;
  }
  last_truth_ = truth;
  synthetic_->render_moving({truth.theta, truth.x, truth.y}, omega, v, static_cast<std::uint64_t>(truth.sequence),
                            rendered_);
  if (rendered_.dropped) {
    ++dropped_;
    return;
  }
  const double t_in = monotonic_seconds();
  // The truth is stamped with the middle of the exposure; a camera would stamp the frame
  // exposure_latency later (VisionCore takes it off again).
  const std::int64_t capture_utime =
      truth.utime + std::llround(core_.detector().params().exposure_latency * 1e6);
  publish({rendered_.pixels.data(), rendered_.width, rendered_.height, rendered_.width}, capture_utime, truth.sequence,
          t_in);
}

void VisionDriver::publish(const ImageView& image, std::int64_t utime, std::int64_t sequence, double t_in) {
  const vfo_lcm::vision_pose_t& msg = core_.process(image, utime, sequence);
  const char* channel = options_.lcm.vision_channel.c_str();
  const int n = encode_message(msg, signer_ ? &*signer_ : nullptr, channel, buffer_.data(),
                               static_cast<int>(buffer_.size()));
  if (n > 0) lcm_publish(lcm_, channel, buffer_.data(), static_cast<unsigned>(n));
  if (latencies_.size() < latencies_.capacity()) latencies_.push_back(monotonic_seconds() - t_in);
}

void VisionDriver::print_line() const {
  const VisionCounters& c = core_.counters();
  std::fprintf(stderr, "[vfo-vision] frames %lld | valid %lld | invalid %lld | dropped %lld | latency p50 %.3f p99 %.3f ms\n",
               static_cast<long long>(c.frames), static_cast<long long>(c.valid), static_cast<long long>(c.invalid),
               static_cast<long long>(dropped_), 1e3 * percentile(latencies_, 0.5), 1e3 * percentile(latencies_, 0.99));
}

bool VisionDriver::write_latency_report() const {
  if (options_.latency_report.empty()) return true;
  std::FILE* f = std::fopen(options_.latency_report.c_str(), "w");
  if (f == nullptr) return false;
  const VisionCounters& c = core_.counters();
  std::fprintf(f,
               "{\"frames\": %lld, \"valid\": %lld, \"invalid\": %lld, \"dropped\": %lld, \"latency_p50\": %.9g, "
               "\"latency_p99\": %.9g, \"latency_max\": %.9g}\n",
               static_cast<long long>(c.frames), static_cast<long long>(c.valid), static_cast<long long>(c.invalid),
               static_cast<long long>(dropped_), percentile(latencies_, 0.5), percentile(latencies_, 0.99),
               latencies_.empty() ? 0.0 : *std::max_element(latencies_.begin(), latencies_.end()));
  return std::fclose(f) == 0;
}

int VisionDriver::run(const volatile std::sig_atomic_t& stop_flag) {
  int rc = 0;
  double last_print = monotonic_seconds();
  const double start = last_print;
  while (stop_flag == 0) {
    if (synthetic_) {
      if (lcm_handle_timeout(lcm_, 5) < 0) {
        // A signal interrupting the wait is the stop request, not a receive error.
        if (stop_flag == 0) rc = 1;
        break;
      }
    } else {
      if (!frames_->next(captured_)) break;
      if (options_.pace > 0.0) sleep_until(start + static_cast<double>(captured_.sequence) / options_.pace);
      const double t_in = monotonic_seconds();
      const cv::Mat& g = captured_.gray;
      publish({g.data, g.cols, g.rows, static_cast<int>(g.step)}, captured_.utime, captured_.sequence, t_in);
    }
    const double now = monotonic_seconds();
    if (options_.print_period > 0.0 && now - last_print >= options_.print_period) {
      print_line();
      last_print = now;
    }
  }
  if (options_.print_period > 0.0) print_line();
  if (!write_latency_report()) {
    std::fprintf(stderr, "vfo-vision: latency_report: cannot write '%s'\n", options_.latency_report.c_str());
    rc = 2;
  }
  return rc;
}

}  // namespace vfo::vision
