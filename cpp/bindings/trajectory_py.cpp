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

  StructBinder<CircleParams>(m, "CircleParams", "Circle; defaults are the paper's.")
      .fields_from_list()
      .validator([](const CircleParams& p) { CircleTrajectory{p}; })
      .done();
  py::class_<CircleTrajectory, Trajectory, std::shared_ptr<CircleTrajectory>>(m, "CircleTrajectory")
      .def(py::init<const CircleParams&>(), py::arg("params") = CircleParams{})
      .def_property_readonly("params", &CircleTrajectory::params);

  StructBinder<LineParams>(m, "LineParams", "Straight line.")
      .fields_from_list()
      .validator([](const LineParams& p) { LineTrajectory{p}; })
      .done();
  py::class_<LineTrajectory, Trajectory, std::shared_ptr<LineTrajectory>>(m, "LineTrajectory")
      .def(py::init<const LineParams&>(), py::arg("params") = LineParams{})
      .def_property_readonly("params", &LineTrajectory::params);

  StructBinder<SinusoidParams>(m, "SinusoidParams", "Sinusoid about a straight axis.")
      .fields_from_list()
      .validator([](const SinusoidParams& p) { SinusoidTrajectory{p}; })
      .done();
  py::class_<SinusoidTrajectory, Trajectory, std::shared_ptr<SinusoidTrajectory>>(
      m, "SinusoidTrajectory")
      .def(py::init<const SinusoidParams&>(), py::arg("params") = SinusoidParams{})
      .def_property_readonly("params", &SinusoidTrajectory::params);

  StructBinder<LemniscateParams>(m, "LemniscateParams", "Figure eight (lemniscate of Gerono).")
      .fields_from_list()
      .validator([](const LemniscateParams& p) { LemniscateTrajectory{p}; })
      .done();
  py::class_<LemniscateTrajectory, Trajectory, std::shared_ptr<LemniscateTrajectory>>(
      m, "LemniscateTrajectory")
      .def(py::init<const LemniscateParams&>(), py::arg("params") = LemniscateParams{})
      .def_property_readonly("params", &LemniscateTrajectory::params);
}

}  // namespace vfo::bindings
