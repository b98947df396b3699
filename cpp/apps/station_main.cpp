// vfo-station: the PC station of the paper's Fig. 3 as an LCM program. Vision frames in, rescaled
// wheel commands and telemetry out; see vfo/lcm/station_core.hpp for the behaviour.

#include <csignal>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "vfo/config/experiment_config.hpp"
#include "vfo/lcm/station_config.hpp"
#include "vfo/lcm/station_core.hpp"
#include "vfo/lcm/station_driver.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;

void on_signal(int) { g_stop = 1; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vfo-station: VFO tracking loop driven by LCM vision frames (Michałek et al. 2009, Fig. 3)"};
  std::string config_path;
  vfo::StationDriverOptions options;
  bool wait_start = false;
  bool quiet = false;
  double watchdog_timeout = -1.0;
  std::string url, vision, command, status, station_command;
  app.add_option("-c,--config", config_path, "experiment TOML (robot, gains, δ's, filter, trajectory, [lcm])")
      ->check(CLI::ExistingFile);
  app.add_option("--url", url, "LCM URL (default from [lcm] url: udpm://239.255.76.67:7667?ttl=0)");
  app.add_option("--vision-channel", vision, "vision frames in (default VISION_POSE)");
  app.add_option("--command-channel", command, "wheel commands out (default MTV3_WHEEL_CMD)");
  app.add_option("--status-channel", status, "telemetry out (default VFO_STATUS)");
  app.add_option("--station-command-channel", station_command, "operator commands in (default VFO_COMMAND)");
  app.add_option("--watchdog-timeout", watchdog_timeout, "vision timeout [s] (default [lcm] watchdog_timeout, 0.1)");
  app.add_option("--fault-rate", options.fault_rate, "zero-command rate while in FAULT [Hz]")->capture_default_str();
  app.add_flag("--wait-start", wait_start, "do not track until a START command arrives");
  app.add_flag("-q,--quiet", quiet, "no status line");
  app.add_option("--latency-report", options.latency_report, "write latency statistics (JSON) here on exit");
  CLI11_PARSE(app, argc, argv);

  try {
    vfo::StationParams station;
    vfo::ExperimentConfig config = vfo::load_station_config(config_path, station);
    vfo::LcmConfig& lcm = config.lcm;
    if (!url.empty()) lcm.url = url;
    if (!vision.empty()) lcm.vision_channel = vision;
    if (!command.empty()) lcm.command_channel = command;
    if (!status.empty()) lcm.status_channel = status;
    if (!station_command.empty()) lcm.station_command_channel = station_command;
    if (watchdog_timeout >= 0.0) lcm.watchdog_timeout = watchdog_timeout;
    station.watchdog_timeout = lcm.watchdog_timeout;
    station.autostart = !wait_start;
    options.lcm = lcm;
    if (quiet) options.print_period = 0.0;

    const auto core = vfo::make_station_core(config, station);
    vfo::StationDriver driver(*core, options);

    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    std::fprintf(stderr, "[vfo-station] %s: %s -> %s, status %s, commands %s, watchdog %.3f s%s\n",
                 lcm.url.c_str(), lcm.vision_channel.c_str(), lcm.command_channel.c_str(),
                 lcm.status_channel.c_str(), lcm.station_command_channel.c_str(),
                 station.watchdog_timeout, wait_start ? ", waiting for START" : "");
    return driver.run(g_stop);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vfo-station: %s\n", e.what());
    return 2;
  }
}
