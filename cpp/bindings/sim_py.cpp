#include <algorithm>
#include <string>
#include <type_traits>

#include "bindings.hpp"
#include "vfo/sim/closed_loop.hpp"
#include "vfo/sim/experiment.hpp"

namespace py = pybind11;

namespace vfo::bindings {
namespace {

// The trace as a dict of numpy arrays keyed like the .npz file of vfo_py.trace.
py::dict trace_to_dict(ExperimentTrace& tr) {
  py::dict d;
  tr.for_each_signal([&d](const char* name, const auto& signal, const char*, const char*) { d[name] = signal; });
  d["e_theta"] = Eigen::VectorXd(tr.e.col(0));
  return d;
}

// "a,b,c" as ("a", "b", "c"); "" as ().
py::tuple split_list(const std::string& text) {
  py::list out;
  std::size_t start = 0;
  while (!text.empty() && start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    out.append(text.substr(start, end - start));
    start = end + 1;
  }
  return py::tuple(out);
}

// The signal list of ExperimentTrace: (name, columns, units, components, boolean) per signal.
py::list trace_signals() {
  py::list out;
  ExperimentTrace tr;
  tr.for_each_signal([&out](const char* name, const auto& signal, const char* units, const char* components) {
    using Scalar = typename std::decay_t<decltype(signal)>::Scalar;
    out.append(py::make_tuple(name, static_cast<int>(signal.cols()), split_list(units), split_list(components),
                              std::is_same_v<Scalar, bool>));
  });
  return out;
}

}  // namespace

void bind_sim(py::module_& m) {
  m.def("trace_signals", &trace_signals,
        "The recorded signals of run_experiment in order: (name, columns, units, components, boolean); "
        "units has one entry for all columns or one per column, components labels the columns of a matrix.");
  StructBinder<ScheduleParams>(m, "ScheduleParams", "Warm-up, duration and Table 1 schedule.")
      .fields_from_list()
      .validator(&validate_schedule)
      .done();

  StructBinder<ExperimentParams>(m, "ExperimentParams", "Everything but the trajectory.")
      .fields_from_list()
      .validator([](const ExperimentParams& p) {
        TrackingLoop(std::make_shared<CircleTrajectory>(), p.loop);
        Mtv3Plant(p.robot, p.ground);
        VisionSensor{p.sensor};
        validate_schedule(p.schedule);
      })
      .done();

  py::class_<ClosedLoopStep>(m, "ClosedLoopStep", "One simulated frame (ClosedLoopSim.step()).")
      .def_readonly("index", &ClosedLoopStep::index)
      .def_readonly("t", &ClosedLoopStep::t, "[s] from the end of the warm-up")
      .def_readonly("q", &ClosedLoopStep::q, "true pose at the exposure")
      .def_readonly("reference", &ClosedLoopStep::reference)
      .def_readonly("truth", &ClosedLoopStep::truth)
      .def_readonly("frame", &ClosedLoopStep::frame, "the frame the loop received")
      .def_readonly("compensation", &ClosedLoopStep::compensation)
      .def_property_readonly("status", [](const ClosedLoopStep& s) { return *s.status; },
                             "the loop's TrackingStatus (a copy)")
      .def_readonly("wheel_speeds", &ClosedLoopStep::wheel_speeds);

  py::class_<ClosedLoopSim>(m, "ClosedLoopSim",
                            "The closed loop of section 4 frame by frame: plant -> camera -> loop.")
      .def(py::init<std::shared_ptr<const Trajectory>, const ExperimentParams&, std::uint64_t>(),
           py::arg("trajectory"), py::arg("params"), py::arg("seed"))
      .def("reset", &ClosedLoopSim::reset)
      .def("step", [](ClosedLoopSim& s) { return s.step(); }, "Simulate the next frame.")
      .def_property_readonly("frames", &ClosedLoopSim::frames)
      .def_property_readonly("next_index", &ClosedLoopSim::next_index)
      .def_property_readonly("done", &ClosedLoopSim::done)
      .def_property_readonly("period", &ClosedLoopSim::period);

  m.def("compensation_at", &compensation_at, py::arg("schedule"), py::arg("t"));
  m.def(
      "run_experiment",
      [](std::shared_ptr<const Trajectory> trajectory, const ExperimentParams& params,
         std::uint64_t seed) {
        ExperimentTrace trace;
        {
          py::gil_scoped_release release;  // pure C++: other Python threads may run meanwhile
          trace = run_experiment(std::move(trajectory), params, seed);
        }
        py::dict d = trace_to_dict(trace);
        d["counters"] = trace.counters;
        return d;
      },
      py::arg("trajectory"), py::arg("params"), py::arg("seed"),
      "Run one experiment in C++; returns a dict of numpy arrays at the vision rate.");
}

}  // namespace vfo::bindings
