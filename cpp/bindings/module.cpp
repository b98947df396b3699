#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "vfo: VFO trajectory tracking with skid-slip compensation (Michałek et al., AMCS 2009)";
  vfo::bindings::bind_math(m);
  vfo::bindings::bind_trajectory(m);
  vfo::bindings::bind_control(m);
  vfo::bindings::bind_estimation(m);
  vfo::bindings::bind_plant(m);
  vfo::bindings::bind_loop(m);
  vfo::bindings::bind_sim(m);
  vfo::bindings::bind_vision(m);  // before config: ExperimentConfig.vision names its type
  vfo::bindings::bind_config(m);
  vfo::bindings::bind_lcm(m);
}
