// vfo_lcm_peer: load generator and round-trip meter for vfo-station (bench/lcm/run_lcm.py).
//
// Publishes vision_pose_t frames of the paper's circle (the reference pose q_t(t) plus a constant
// offset, so the controller has a non-zero error) at a fixed rate with consecutive sequence
// numbers and a frame clock (utime) that advances by exactly one period per frame, and checks
// that every frame gets its wheel command (mtv3_wheel_cmd_t.frame_sequence names the frame it
// answers). Publication follows an absolute schedule (ppoll with 1 ns timer slack while LCM
// messages are handled in between); a late frame is published at once, so the average rate holds.
// Round trip: CLOCK_MONOTONIC just before lcm_publish of a frame → its command handled here.
// Open loop: the poses do not respond to the commands (this measures the station, not the plant).
// After the last frame it waits --drain seconds for late commands and the station's FAULT-state
// status (its counters), then writes a JSON summary.

#include <lcm/lcm.h>
#include <poll.h>
#include <sys/prctl.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "vfo/config/experiment_config.hpp"
#include "vfo_lcm/mtv3_wheel_cmd_t.hpp"
#include "vfo_lcm/vfo_status_t.hpp"
#include "vfo_lcm/vision_pose_t.hpp"

namespace {

std::int64_t mono_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

std::int64_t realtime_us() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

struct Peer {
  std::int64_t frames = 0;              // frames to publish
  std::vector<std::int64_t> publish_ns; // per frame; 0 = not yet published
  std::vector<std::int64_t> rtt_ns;     // per frame; -1 = no command yet
  std::int64_t answered = 0, duplicates = 0, foreign = 0, bad = 0;
  std::int64_t nonframe_commands = 0;   // watchdog/stop commands (frame_sequence −1)
  std::int64_t tracking = 0, idle = 0, watchdog_answers = 0;  // sources of the frame answers
  std::int64_t out_of_order = 0;        // a command for an older frame than the last answered
  std::int64_t last_answered = -1;
  bool have_status = false;
  vfo_lcm::vfo_status_t status{};
};

void on_command(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  const std::int64_t now = mono_ns();
  auto* p = static_cast<Peer*>(user);
  vfo_lcm::mtv3_wheel_cmd_t cmd{};
  const int size = static_cast<int>(rbuf->data_size);
  if (cmd.decode(rbuf->data, 0, size) != size) {
    ++p->bad;
    return;
  }
  const std::int64_t s = cmd.frame_sequence;
  if (s < 0) {
    ++p->nonframe_commands;
    return;
  }
  if (s >= p->frames || p->publish_ns[static_cast<std::size_t>(s)] == 0) {
    ++p->foreign;
    return;
  }
  auto& rtt = p->rtt_ns[static_cast<std::size_t>(s)];
  if (rtt >= 0) {
    ++p->duplicates;
    return;
  }
  rtt = now - p->publish_ns[static_cast<std::size_t>(s)];
  ++p->answered;
  if (s < p->last_answered) ++p->out_of_order;
  p->last_answered = std::max(p->last_answered, s);
  switch (cmd.source) {
    case vfo_lcm::mtv3_wheel_cmd_t::SOURCE_TRACKING: ++p->tracking; break;
    case vfo_lcm::mtv3_wheel_cmd_t::SOURCE_IDLE: ++p->idle; break;
    default: ++p->watchdog_answers; break;
  }
}

void on_status(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  auto* p = static_cast<Peer*>(user);
  const int size = static_cast<int>(rbuf->data_size);
  if (p->status.decode(rbuf->data, 0, size) == size) p->have_status = true;
}

/// Handles LCM messages until monotonic time `deadline_ns` (ppoll on LCM's notify fd).
void serve_until(lcm_t* lcm, std::int64_t deadline_ns) {
  const int fd = lcm_get_fileno(lcm);
  for (;;) {
    const std::int64_t left = deadline_ns - mono_ns();
    if (left <= 0) return;
    pollfd pfd{fd, POLLIN, 0};
    timespec ts{static_cast<time_t>(left / 1000000000), static_cast<long>(left % 1000000000)};
    const int r = ppoll(&pfd, 1, &ts, nullptr);
    if (r > 0) {
      lcm_handle(lcm);
    } else if (r < 0 && errno != EINTR) {
      std::perror("ppoll");
      return;
    }
  }
}

/// Nearest-rank quantile of sorted `v` [ns → s].
double q(const std::vector<std::int64_t>& v, double p) {
  if (v.empty()) return NAN;
  const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
  return 1e-9 * static_cast<double>(v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)]);
}

/// --stall-probe: sleeps of 1 ms (1 ns timer slack) for `seconds`; how late they end says how long
/// this process can be kept off the CPU (by other processes, or by the hypervisor below the guest
/// scheduler, which SCHED_FIFO cannot help). No LCM.
int stall_probe(double seconds, const std::string& json_path) {
  prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0);
  std::vector<std::int64_t> over;
  over.reserve(static_cast<std::size_t>(seconds * 1000) + 16);
  const std::int64_t end = mono_ns() + static_cast<std::int64_t>(seconds * 1e9);
  for (std::int64_t t = mono_ns(); t < end;) {
    const timespec ts{0, 1000000};
    nanosleep(&ts, nullptr);
    const std::int64_t now = mono_ns();
    over.push_back(now - t - 1000000);
    t = now;
  }
  const auto count_over = [&](std::int64_t ns) {
    return static_cast<long long>(std::count_if(over.begin(), over.end(), [&](std::int64_t v) { return v > ns; }));
  };
  const long long c1 = count_over(1000000), c5 = count_over(5000000), c20 = count_over(20000000);
  std::sort(over.begin(), over.end());
  char out[1024];
  std::snprintf(out, sizeof out,
                "{\"what\": \"oversleep of 1 ms sleeps\", \"seconds\": %.6g, \"sleeps\": %zu, "
                "\"median_s\": %.9g, \"p99_s\": %.9g, \"p999_s\": %.9g, \"max_s\": %.9g, "
                "\"over_1ms\": %lld, \"over_5ms\": %lld, \"over_20ms\": %lld}\n",
                seconds, over.size(), q(over, 0.5), q(over, 0.99), q(over, 0.999), q(over, 1.0), c1, c5, c20);
  std::fputs(out, stdout);
  if (!json_path.empty()) {
    if (std::FILE* f = std::fopen(json_path.c_str(), "w")) {
      std::fputs(out, f);
      std::fclose(f);
    }
  }
  return 0;
}

void usage() {
  std::fprintf(stderr,
               "usage: vfo_lcm_peer --url URL --rate HZ --duration S [--drain S] [--json FILE]\n"
               "       [--vision-channel C] [--command-channel C] [--status-channel C]\n"
               "       [--offset DTHETA DX DY] [--rtt-dump FILE]\n"
               "       vfo_lcm_peer --stall-probe S [--json FILE]   (1 ms sleeps; no LCM)\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string url = "udpm://239.255.76.67:7667?ttl=0", json_path, dump_path;
  std::string vision = "VISION_POSE", command = "MTV3_WHEEL_CMD", status = "VFO_STATUS";
  double rate = 1000.0, duration = 10.0, drain = 0.5, probe = 0.0;
  double offset[3] = {0.0, -0.1, 0.1};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        usage();
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--url") url = next();
    else if (a == "--rate") rate = std::atof(next());
    else if (a == "--duration") duration = std::atof(next());
    else if (a == "--drain") drain = std::atof(next());
    else if (a == "--json") json_path = next();
    else if (a == "--rtt-dump") dump_path = next();
    else if (a == "--stall-probe") probe = std::atof(next());
    else if (a == "--vision-channel") vision = next();
    else if (a == "--command-channel") command = next();
    else if (a == "--status-channel") status = next();
    else if (a == "--offset") {
      for (double& o : offset) o = std::atof(next());
    } else {
      usage();
      return 2;
    }
  }
  if (probe > 0.0) return stall_probe(probe, json_path);
  if (!(rate > 0.0 && rate <= 1e6) || !(duration > 0.0) || !(drain >= 0.0)) {
    usage();
    return 2;
  }
  prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0);  // ppoll wakes on time, not up to 50 µs late

  const vfo::ExperimentConfig config = vfo::default_experiment_config();
  const auto trajectory = vfo::make_trajectory(config.trajectory);

  Peer peer;
  peer.frames = static_cast<std::int64_t>(std::llround(rate * duration));
  peer.publish_ns.assign(static_cast<std::size_t>(peer.frames), 0);
  peer.rtt_ns.assign(static_cast<std::size_t>(peer.frames), -1);
  std::vector<std::int64_t> lateness_ns(static_cast<std::size_t>(peer.frames), 0);

  lcm_t* lcm = lcm_create(url.c_str());
  if (lcm == nullptr) {
    std::fprintf(stderr, "vfo_lcm_peer: cannot open %s\n", url.c_str());
    return 2;
  }
  lcm_subscription_set_queue_capacity(lcm_subscribe(lcm, command.c_str(), &on_command, &peer), 100000);

  // Precompute the frames (encoding is not what is measured, but keep the loop lean anyway).
  const double period = 1.0 / rate;
  const std::int64_t base_utime = realtime_us();
  vfo_lcm::vision_pose_t msg{};
  std::vector<std::uint8_t> buf(256);

  // Let the station see us (LCM's first-publish self test etc.) before the clock starts.
  serve_until(lcm, mono_ns() + 200000000);
  const std::int64_t start_ns = mono_ns();
  const double load_start = [] {
    double l[1] = {0};
    return getloadavg(l, 1) == 1 ? l[0] : NAN;
  }();
  for (std::int64_t k = 0; k < peer.frames; ++k) {
    const std::int64_t due = start_ns + static_cast<std::int64_t>(std::llround(1e9 * period * static_cast<double>(k)));
    const double t = period * static_cast<double>(k);
    const auto ref = trajectory->sample(t);
    msg.utime = base_utime + static_cast<std::int64_t>(std::llround(1e6 * t));
    msg.sequence = k;
    msg.theta = ref.theta + offset[0];
    msg.x = ref.x + offset[1];
    msg.y = ref.y + offset[2];
    msg.valid = 1;
    msg.quality = 1.0f;
    const int n = msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
    serve_until(lcm, due);
    const std::int64_t now = mono_ns();
    lateness_ns[static_cast<std::size_t>(k)] = now - due;
    peer.publish_ns[static_cast<std::size_t>(k)] = now;
    lcm_publish(lcm, vision.c_str(), buf.data(), n);
  }
  const std::int64_t end_ns = mono_ns();
  // Drain: late commands, then the station's status (it publishes one per watchdog tick in FAULT,
  // which it enters 0.1 s after the last frame).
  lcm_subscribe(lcm, status.c_str(), &on_status, &peer);
  serve_until(lcm, end_ns + static_cast<std::int64_t>(drain * 1e9));
  const double load_end = [] {
    double l[1] = {0};
    return getloadavg(l, 1) == 1 ? l[0] : NAN;
  }();
  lcm_destroy(lcm);

  std::vector<std::int64_t> rtt;
  rtt.reserve(static_cast<std::size_t>(peer.answered));
  std::int64_t first_missing = -1;
  for (std::int64_t k = 0; k < peer.frames; ++k) {
    const auto v = peer.rtt_ns[static_cast<std::size_t>(k)];
    if (v >= 0) rtt.push_back(v);
    else if (first_missing < 0) first_missing = k;
  }
  if (!dump_path.empty()) {
    if (std::FILE* f = std::fopen(dump_path.c_str(), "w")) {
      for (std::int64_t k = 0; k < peer.frames; ++k) std::fprintf(f, "%lld\n", static_cast<long long>(peer.rtt_ns[static_cast<std::size_t>(k)]));
      std::fclose(f);
    }
  }
  std::sort(rtt.begin(), rtt.end());
  std::sort(lateness_ns.begin(), lateness_ns.end());
  const double span = 1e-9 * static_cast<double>(peer.publish_ns.back() - peer.publish_ns.front());
  const double achieved = span > 0 ? static_cast<double>(peer.frames - 1) / span : NAN;
  const std::int64_t missing = peer.frames - peer.answered;
  const auto& st = peer.status;

  char out[4096];
  std::snprintf(
      out, sizeof out,
      "{\"rate_hz\": %.6g, \"duration_s\": %.6g, \"frames\": %lld, \"answered\": %lld, \"missing\": %lld, "
      "\"first_missing\": %lld, \"duplicates\": %lld, \"foreign\": %lld, \"bad\": %lld, "
      "\"out_of_order\": %lld, \"nonframe_commands\": %lld, \"answers_tracking\": %lld, "
      "\"answers_idle\": %lld, \"answers_watchdog\": %lld, "
      "\"achieved_rate_hz\": %.6g, \"send_wall_s\": %.6g, "
      "\"lateness_median_s\": %.6g, \"lateness_p99_s\": %.6g, \"lateness_max_s\": %.6g, "
      "\"rtt_count\": %zu, \"rtt_median_s\": %.9g, \"rtt_p90_s\": %.9g, \"rtt_p99_s\": %.9g, "
      "\"rtt_p999_s\": %.9g, \"rtt_max_s\": %.9g, "
      "\"station_status\": %s, \"station_frames_received\": %lld, \"station_frames_accepted\": %lld, "
      "\"station_sequence_gaps\": %lld, \"station_frames_rejected\": %lld, \"station_commands_sent\": %lld, "
      "\"station_watchdog_trips\": %lld, \"station_recoveries\": %lld, "
      "\"load_average_start\": %.3f, \"load_average_end\": %.3f}\n",
      rate, duration, static_cast<long long>(peer.frames), static_cast<long long>(peer.answered),
      static_cast<long long>(missing), static_cast<long long>(first_missing),
      static_cast<long long>(peer.duplicates), static_cast<long long>(peer.foreign),
      static_cast<long long>(peer.bad), static_cast<long long>(peer.out_of_order),
      static_cast<long long>(peer.nonframe_commands), static_cast<long long>(peer.tracking),
      static_cast<long long>(peer.idle), static_cast<long long>(peer.watchdog_answers), achieved,
      1e-9 * static_cast<double>(end_ns - start_ns), q(lateness_ns, 0.5), q(lateness_ns, 0.99),
      q(lateness_ns, 1.0), rtt.size(), q(rtt, 0.5), q(rtt, 0.9), q(rtt, 0.99), q(rtt, 0.999),
      q(rtt, 1.0), peer.have_status ? "true" : "false", static_cast<long long>(st.frames_received),
      static_cast<long long>(st.frames_accepted), static_cast<long long>(st.sequence_gaps),
      static_cast<long long>(st.frames_rejected), static_cast<long long>(st.commands_sent),
      static_cast<long long>(st.watchdog_trips), static_cast<long long>(st.recoveries), load_start, load_end);
  std::fputs(out, stdout);
  if (!json_path.empty()) {
    if (std::FILE* f = std::fopen(json_path.c_str(), "w")) {
      std::fputs(out, f);
      std::fclose(f);
    }
  }
  return missing == 0 ? 0 : 1;
}
