#include "bindings.hpp"
#include "vfo/trajectory/trajectory.hpp"

namespace py = pybind11;

namespace vfo::bindings {
namespace {

// Samples a trajectory at many instants: columns theta, x, y, dx, dy, ddx, ddy, u1, u2.
Eigen::Matrix<double, Eigen::Dynamic, 9, Eigen::RowMajor> sample_many(const Trajectory& traj,
                                                                      const Eigen::VectorXd& tau) {
  Eigen::Matrix<double, Eigen::Dynamic, 9, Eigen::RowMajor> out(tau.size(), 9);
  for (Eigen::Index i = 0; i < tau.size(); ++i) {
    const ReferenceSample s = traj.sample(tau[i]);
    out.row(i) << s.theta, s.x, s.y, s.dx, s.dy, s.ddx, s.ddy, s.u1, s.u2;
  }
  return out;
}

}  // namespace

void bind_trajectory(py::module_& m) {
  py::class_<ReferenceSample>(m, "ReferenceSample", "Reference q_t(tau) with derivatives.")
      .def(py::init<>())
      .def_readwrite("theta", &ReferenceSample::theta)
      .def_readwrite("x", &ReferenceSample::x)
      .def_readwrite("y", &ReferenceSample::y)
      .def_readwrite("dx", &ReferenceSample::dx)
      .def_readwrite("dy", &ReferenceSample::dy)
      .def_readwrite("ddx", &ReferenceSample::ddx)
      .def_readwrite("ddy", &ReferenceSample::ddy)
      .def_readwrite("u1", &ReferenceSample::u1)
      .def_readwrite("u2", &ReferenceSample::u2)
      .def_property_readonly("pose", &ReferenceSample::pose)
      .def("__repr__", [](const ReferenceSample& s) {
        return repr("ReferenceSample", std::pair("theta", s.theta), std::pair("x", s.x),
                    std::pair("y", s.y), std::pair("u1", s.u1), std::pair("u2", s.u2));
      });

  py::class_<Trajectory, std::shared_ptr<Trajectory>>(m, "Trajectory",
                                                       "Base of the reference trajectories.")
      .def("sample", &Trajectory::sample, py::arg("tau"), "Reference at time tau [s].")
      .def("sample_many", &sample_many, py::arg("tau"),
           "Array (N, 9): theta, x, y, dx, dy, ddx, ddy, u1, u2 at each tau [s].")
      .def("describe", &Trajectory::describe)
      .def("__repr__", [](const Trajectory& t) { return "<Trajectory " + t.describe() + ">"; });

  py::class_<CircleParams>(m, "CircleParams", "Circle; defaults are the paper's.")
      .def(py::init([](double radius, double speed, double center_x, double center_y,
                       double start_phase, bool counterclockwise, bool backward) {
             return CircleParams{radius, speed, center_x, center_y, start_phase, counterclockwise,
                                 backward};
           }),
           py::kw_only(), py::arg("radius") = 0.3, py::arg("speed") = 0.93,
           py::arg("center_x") = 0.0, py::arg("center_y") = 0.0, py::arg("start_phase") = 0.0,
           py::arg("counterclockwise") = true, py::arg("backward") = false)
      .def_readwrite("radius", &CircleParams::radius)
      .def_readwrite("speed", &CircleParams::speed)
      .def_readwrite("center_x", &CircleParams::center_x)
      .def_readwrite("center_y", &CircleParams::center_y)
      .def_readwrite("start_phase", &CircleParams::start_phase)
      .def_readwrite("counterclockwise", &CircleParams::counterclockwise)
      .def_readwrite("backward", &CircleParams::backward);
  py::class_<CircleTrajectory, Trajectory, std::shared_ptr<CircleTrajectory>>(m, "CircleTrajectory")
      .def(py::init<const CircleParams&>(), py::arg("params") = CircleParams{})
      .def_property_readonly("params", &CircleTrajectory::params);

  py::class_<LineParams>(m, "LineParams")
      .def(py::init([](double start_x, double start_y, double heading, double speed,
                       bool backward) {
             return LineParams{start_x, start_y, heading, speed, backward};
           }),
           py::kw_only(), py::arg("start_x") = 0.0, py::arg("start_y") = 0.0,
           py::arg("heading") = 0.0, py::arg("speed") = 0.5, py::arg("backward") = false)
      .def_readwrite("start_x", &LineParams::start_x)
      .def_readwrite("start_y", &LineParams::start_y)
      .def_readwrite("heading", &LineParams::heading)
      .def_readwrite("speed", &LineParams::speed)
      .def_readwrite("backward", &LineParams::backward);
  py::class_<LineTrajectory, Trajectory, std::shared_ptr<LineTrajectory>>(m, "LineTrajectory")
      .def(py::init<const LineParams&>(), py::arg("params") = LineParams{})
      .def_property_readonly("params", &LineTrajectory::params);

  py::class_<SinusoidParams>(m, "SinusoidParams")
      .def(py::init([](double start_x, double start_y, double heading, double axis_speed,
                       double amplitude, double angular_frequency, bool backward) {
             return SinusoidParams{start_x, start_y, heading, axis_speed, amplitude,
                                   angular_frequency, backward};
           }),
           py::kw_only(), py::arg("start_x") = 0.0, py::arg("start_y") = 0.0,
           py::arg("heading") = 0.0, py::arg("axis_speed") = 0.4, py::arg("amplitude") = 0.3,
           py::arg("angular_frequency") = 1.5, py::arg("backward") = false)
      .def_readwrite("axis_speed", &SinusoidParams::axis_speed)
      .def_readwrite("amplitude", &SinusoidParams::amplitude)
      .def_readwrite("angular_frequency", &SinusoidParams::angular_frequency)
      .def_readwrite("heading", &SinusoidParams::heading)
      .def_readwrite("backward", &SinusoidParams::backward);
  py::class_<SinusoidTrajectory, Trajectory, std::shared_ptr<SinusoidTrajectory>>(
      m, "SinusoidTrajectory")
      .def(py::init<const SinusoidParams&>(), py::arg("params") = SinusoidParams{})
      .def_property_readonly("params", &SinusoidTrajectory::params);

  py::class_<LemniscateParams>(m, "LemniscateParams")
      .def(py::init([](double center_x, double center_y, double size, double angular_frequency,
                       bool backward) {
             return LemniscateParams{center_x, center_y, size, angular_frequency, backward};
           }),
           py::kw_only(), py::arg("center_x") = 0.0, py::arg("center_y") = 0.0,
           py::arg("size") = 0.6, py::arg("angular_frequency") = 0.8, py::arg("backward") = false)
      .def_readwrite("size", &LemniscateParams::size)
      .def_readwrite("angular_frequency", &LemniscateParams::angular_frequency)
      .def_readwrite("backward", &LemniscateParams::backward);
  py::class_<LemniscateTrajectory, Trajectory, std::shared_ptr<LemniscateTrajectory>>(
      m, "LemniscateTrajectory")
      .def(py::init<const LemniscateParams&>(), py::arg("params") = LemniscateParams{})
      .def_property_readonly("params", &LemniscateTrajectory::params);
}

}  // namespace vfo::bindings
