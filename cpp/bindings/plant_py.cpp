#include <pybind11/functional.h>

#include "bindings.hpp"
#include "vfo/plant/kinematic_plant.hpp"

namespace py = pybind11;

namespace vfo::bindings {

void bind_plant(py::module_& m) {
  StructBinder<KinematicPlantParams>(m, "KinematicPlantParams", "RK4 step of the kinematic plant.")
      .field("step", &KinematicPlantParams::step, "[s]")
      .done();

  py::class_<KinematicPlant>(m, "KinematicPlant",
                             "Kinematic model (2): qdot = G(q)u + v_s, integrated by RK4.")
      .def(py::init([](const KinematicPlantParams& params, py::object skid_slip) {
             if (skid_slip.is_none()) return KinematicPlant(params);
             if (PyCallable_Check(skid_slip.ptr())) {
               return KinematicPlant(params, skid_slip.cast<SkidSlipField>());
             }
             return KinematicPlant(params, skid_slip.cast<Eigen::Vector3d>());
           }),
           py::kw_only(), py::arg("params") = KinematicPlantParams{},
           py::arg("skid_slip") = py::none(),
           "skid_slip: None, a constant [omega_s, v_sx, v_sy], or a callable f(t, q, u) -> 3-vector.")
      .def("reset", &KinematicPlant::reset, py::arg("q0"), py::arg("t0") = 0.0)
      .def("set_input", &KinematicPlant::set_input, py::arg("u1"), py::arg("u2"))
      .def("advance", &KinematicPlant::advance, py::arg("duration"))
      .def_property_readonly("time", &KinematicPlant::time)
      .def_property_readonly("pose", &KinematicPlant::pose)
      .def_property_readonly("input", &KinematicPlant::input)
      .def_property_readonly("skid_slip", &KinematicPlant::skid_slip)
      .def_property_readonly("pose_rate", &KinematicPlant::pose_rate);
}

}  // namespace vfo::bindings
