// Binding of vfo::StationCore (vfo/lcm/station_core.hpp): the station's exact per-message logic,
// driven from Python by raw LCM message bytes (vfo_py.replay). Messages go in and out as bytes;
// decode them with the vfo_lcm package.

#include <optional>
#include <string>

#include "bindings.hpp"
#include "vfo/lcm/auth.hpp"
#include "vfo/lcm/station_config.hpp"
#include "vfo/lcm/station_core.hpp"

namespace py = pybind11;

namespace vfo::bindings {

void bind_lcm(py::module_& m);

namespace {

template <typename Msg>
py::bytes encode(const Msg& msg) {
  std::string buf(static_cast<std::size_t>(msg.getEncodedSize()), '\0');
  msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return py::bytes(buf);
}

}  // namespace

void bind_lcm(py::module_& m) {
  // The authenticated-LCM freshness window (vfo/lcm/auth.hpp), for vfo_py.lcm_auth.
  m.attr("AUTH_MAX_AGE_US") = kAuthMaxAgeUs;
  m.def("config_hash", &config_hash, py::arg("config"),
        "FNV-1a 64 of the config's TOML as the writer prints it: the station's config_hash.");
  py::class_<StationCore>(m, "StationCore",
                          "vfo-station's logic without transport: bytes of vfo_lcm messages in, "
                          "wheel command and status out.")
      .def(py::init([](std::shared_ptr<const Trajectory> trajectory,
                       const TrackingLoopParams& loop, std::optional<double> watchdog_timeout,
                       bool autostart, std::int64_t config_hash) {
             StationParams p;
             p.watchdog_timeout = watchdog_timeout.value_or(p.watchdog_timeout);
             p.autostart = autostart;
             p.config_hash = config_hash;
             return std::make_unique<StationCore>(std::move(trajectory), loop, p);
           }),
           py::arg("trajectory"), py::arg("loop_params") = TrackingLoopParams{},
           py::arg("watchdog_timeout") = py::none(), py::arg("autostart") = true,
           py::arg("config_hash") = 0,
           "watchdog_timeout: the vision timeout [s], finite and > 0 (None: LcmConfig's default).")
      .def_static(
          "from_config",
          [](const std::string& config_path, std::optional<double> watchdog_timeout, bool autostart) {
            StationParams p;
            const ExperimentConfig config = load_station_config(config_path, p, watchdog_timeout);
            p.autostart = autostart;
            return make_station_core(config, p);
          },
          py::arg("config_path") = "", py::arg("watchdog_timeout") = py::none(),
          py::arg("autostart") = true,
          "The station vfo-station builds from the TOML at config_path ('' = defaults); "
          "watchdog_timeout [s] (finite, > 0) overrides [lcm] watchdog_timeout, None takes it.")
      .def_static(
          "from_experiment_config",
          [](const ExperimentConfig& config, std::optional<double> watchdog_timeout, bool autostart,
             std::optional<std::int64_t> hash) {
            StationParams p;
            set_station_params(config, p, hash ? *hash : config_hash(config));
            p.watchdog_timeout = watchdog_timeout.value_or(p.watchdog_timeout);
            p.autostart = autostart;
            return make_station_core(config, p);
          },
          py::arg("config"), py::arg("watchdog_timeout") = py::none(), py::arg("autostart") = true,
          py::arg("config_hash") = py::none(),
          "The station of an ExperimentConfig; config_hash: config_hash(config) if already known "
          "(None: computed); watchdog_timeout as for from_config.")
      .def(
          "handle_vision",
          [](StationCore& c, const py::bytes& data, double now) {
            const std::string_view v(data);
            return c.handle_vision(v.data(), static_cast<int>(v.size()), now);
          },
          py::arg("data"), py::arg("now") = 0.0,
          "Bytes of one vision message -> True if a new wheel command is to be published.")
      .def(
          "handle_station_command",
          [](StationCore& c, const py::bytes& data, double now) {
            const std::string_view v(data);
            return c.handle_station_command(v.data(), static_cast<int>(v.size()), now);
          },
          py::arg("data"), py::arg("now") = 0.0)
      .def("check_watchdog", &StationCore::check_watchdog, py::arg("now"))
      .def("command_bytes", [](const StationCore& c) { return encode(c.command()); },
           "The last wheel command, encoded (vfo_lcm.mtv3_wheel_cmd_t).")
      .def("status_bytes", [](const StationCore& c) { return encode(c.status()); },
           "The status, encoded (vfo_lcm.vfo_status_t).")
      .def("ack_bytes", [](const StationCore& c) { return encode(c.ack()); },
           "The answer to the last operator command, encoded (vfo_lcm.station_command_ack_t).")
      .def_property_readonly("runs_completed", &StationCore::runs_completed,
                             "Runs that ended normally (the vision stopped at the experiment's end).")
      .def_property_readonly("run_ends", &StationCore::run_ends,
                             "Ends of runs that tracked (STOP, run complete, FAULT): vfo-station saves "
                             "the skid map at each.")
      .def("memory", [](const StationCore& c) -> const SkidMemory& { return c.loop().memory(); },
           py::return_value_policy::reference_internal,
           "The loop's skid memory ([learning]; a minimal empty grid while learning is off).")
      .def_property_readonly("command",
                             [](const StationCore& c) {
                               const auto& k = c.command();
                               return py::make_tuple(k.omega_left, k.omega_right, k.frame_sequence,
                                                     static_cast<int>(k.source));
                             },
                             "(omega_left, omega_right, frame_sequence, source) of the last command.")
      .def_property_readonly("state", [](const StationCore& c) { return static_cast<int>(c.state()); })
      .def_property_readonly("config_hash", [](const StationCore& c) { return c.params().config_hash; })
      .def_property_readonly("watchdog_timeout",
                             [](const StationCore& c) { return c.params().watchdog_timeout; });
}

}  // namespace vfo::bindings
