#include "bindings.hpp"

namespace py = pybind11;

namespace vfo::bindings {

void bind_sim(py::module_& m) { (void)m; }

}  // namespace vfo::bindings
