// vfo_lcm_echo: the floor of the station's LCM round trip (bench/lcm/run_lcm.py). A bare LCM peer
// on the station's URL and channels: for every vision_pose_t it receives it publishes one
// mtv3_wheel_cmd_t (the station's reply message, so the same size back) that names the frame
// (frame_sequence) with zero set-points. No tracking loop, no status, no bookkeeping: what is left
// is LCM, the kernel and the scheduler. Same event loop as vfo-station (lcm_handle_timeout on
// LCM's socket) so that the difference between the two is the station's own work.

#include <lcm/lcm.h>

#include <algorithm>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "vfo_lcm/mtv3_wheel_cmd_t.hpp"
#include "vfo_lcm/vision_pose_t.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;

double mono_s() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
void on_signal(int) { g_stop = 1; }

struct Echo {
  lcm_t* lcm = nullptr;
  std::string command_channel;
  std::vector<std::uint8_t> buffer = std::vector<std::uint8_t>(4096);
  vfo_lcm::mtv3_wheel_cmd_t cmd{};
  std::int64_t answered = 0, bad = 0;
  std::vector<double> spans;  // callback entry -> command published [s], as vfo-station's latency
};

void on_vision(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  auto* e = static_cast<Echo*>(user);
  const double received = mono_s();
  vfo_lcm::vision_pose_t frame{};
  const int size = static_cast<int>(rbuf->data_size);
  if (frame.decode(rbuf->data, 0, size) != size) {
    ++e->bad;
    return;
  }
  e->cmd.utime = frame.utime;
  e->cmd.sequence = e->answered++;
  e->cmd.frame_sequence = frame.sequence;
  e->cmd.source = vfo_lcm::mtv3_wheel_cmd_t::SOURCE_TRACKING;
  const int n = e->cmd.encode(e->buffer.data(), 0, static_cast<int>(e->buffer.size()));
  if (n > 0) lcm_publish(e->lcm, e->command_channel.c_str(), e->buffer.data(), static_cast<unsigned>(n));
  if (e->spans.size() < e->spans.capacity()) e->spans.push_back(mono_s() - received);
}

}  // namespace

int main(int argc, char** argv) {
  std::string url = "udpm://239.255.76.67:7667?ttl=0", vision = "VISION_POSE";
  Echo echo;
  echo.command_channel = "MTV3_WHEEL_CMD";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 < argc && a == "--url") url = argv[++i];
    else if (i + 1 < argc && a == "--vision-channel") vision = argv[++i];
    else if (i + 1 < argc && a == "--command-channel") echo.command_channel = argv[++i];
    else {
      std::fprintf(stderr, "usage: vfo_lcm_echo [--url URL] [--vision-channel C] [--command-channel C]\n");
      return 2;
    }
  }
  echo.spans.reserve(1 << 20);
  echo.lcm = lcm_create(url.c_str());
  if (echo.lcm == nullptr) {
    std::fprintf(stderr, "vfo_lcm_echo: cannot open %s\n", url.c_str());
    return 2;
  }
  // As the station: every frame must be answered, none dropped from LCM's subscription queue.
  lcm_subscription_set_queue_capacity(lcm_subscribe(echo.lcm, vision.c_str(), &on_vision, &echo), 4096);
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  while (g_stop == 0) lcm_handle_timeout(echo.lcm, 100);
  lcm_destroy(echo.lcm);
  std::sort(echo.spans.begin(), echo.spans.end());
  const double median = echo.spans.empty() ? 0.0 : echo.spans[echo.spans.size() / 2];
  std::fprintf(stderr, "vfo_lcm_echo: answered %lld frames, %lld undecodable; receive -> published median %.1f us\n",
               static_cast<long long>(echo.answered), static_cast<long long>(echo.bad), 1e6 * median);
  return 0;
}
