#include "bindings.hpp"
#include "vfo/math/angles.hpp"

namespace py = pybind11;

namespace vfo::bindings {

void bind_math(py::module_& m) {
  m.attr("PI") = kPi;
  m.def("wrap_angle", py::vectorize(&wrap_angle), py::arg("angle"),
        "Wraps angles [rad] to (-pi, pi]; works element-wise on arrays.");
  m.def("atan2c", &atan2c, py::arg("y"), py::arg("x"), py::arg("previous"),
        "Continuous atan2 of eq. (13): the branch of atan2(y, x) nearest `previous` [rad].");
  py::class_<AngleUnwrapper>(m, "AngleUnwrapper", "Makes a stream of wrapped angles continuous.")
      .def(py::init<>())
      .def("unwrap", &AngleUnwrapper::unwrap, py::arg("wrapped"))
      .def("reset", &AngleUnwrapper::reset)
      .def_property_readonly("initialised", &AngleUnwrapper::initialised)
      .def_property_readonly("last", &AngleUnwrapper::last);
}

}  // namespace vfo::bindings
