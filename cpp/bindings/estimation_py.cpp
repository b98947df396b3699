#include "bindings.hpp"

#include <pybind11/numpy.h>
#include "vfo/estimation/kalman_axis.hpp"
#include "vfo/estimation/pose_filter.hpp"
#include "vfo/estimation/skid_slip_estimator.hpp"
#include "vfo/estimation/skid_map_file.hpp"
#include "vfo/estimation/skid_memory.hpp"
#include "vfo/estimation/skid_slip_observer.hpp"

namespace py = pybind11;

namespace vfo::bindings {

void bind_estimation(py::module_& m) {
  StructBinder<KalmanAxisParams>(m, "KalmanAxisParams", "Noise model of one filter axis (27)-(28).")
      .fields_from_list()
      .validator([](const KalmanAxisParams& p) { KalmanAxis{p}; })
      .done();

  py::class_<KalmanAxis>(m, "KalmanAxis", "Kalman filter of one pose coordinate, state [q, v, a].")
      .def(py::init<const KalmanAxisParams&>(), py::arg("params") = KalmanAxisParams{})
      .def("initialise", &KalmanAxis::initialise, py::arg("y"))
      .def("predict", &KalmanAxis::predict, py::arg("T"))
      .def("correct", &KalmanAxis::correct, py::arg("y"))
      .def("predicted", &KalmanAxis::predicted, py::arg("T"))
      .def_property_readonly("initialised", &KalmanAxis::initialised)
      .def_property_readonly("state", &KalmanAxis::state)
      .def_property_readonly("covariance", &KalmanAxis::covariance)
      .def_property_readonly("params", &KalmanAxis::params)
      .def_static("transition", &KalmanAxis::transition, py::arg("T"));

  py::enum_<FrameStatus>(m, "FrameStatus")
      .value("INITIALISED", FrameStatus::kInitialised)
      .value("ACCEPTED", FrameStatus::kAccepted)
      .value("PREDICTED_ONLY", FrameStatus::kPredictedOnly)
      .value("REJECTED_TIMESTAMP", FrameStatus::kRejectedTimestamp);

  StructBinder<PoseFilterParams>(m, "PoseFilterParams", "Noise models of the theta and x/y axes.")
      .fields_from_list()
      .validator([](const PoseFilterParams& p) { PoseFilter{p}; })
      .done();

  py::class_<PoseFilter>(m, "PoseFilter", "Three Kalman axes for theta, x, y with theta unwrapping.")
      .def(py::init<const PoseFilterParams&>(), py::arg("params") = PoseFilterParams{})
      .def("update", &PoseFilter::update, py::arg("t"), py::arg("theta"), py::arg("x"), py::arg("y"))
      .def("predict_to", &PoseFilter::predict_to, py::arg("t"))
      .def("reset", &PoseFilter::reset)
      .def_property_readonly("initialised", &PoseFilter::initialised)
      .def_property_readonly("time", &PoseFilter::time)
      .def_property_readonly("pose", &PoseFilter::pose)
      .def_property_readonly("velocity", &PoseFilter::velocity)
      .def_property_readonly("acceleration", &PoseFilter::acceleration)
      .def("axis", &PoseFilter::axis, py::arg("i"), py::return_value_policy::reference_internal);

  StructBinder<SkidSlipEstimatorParams>(m, "SkidSlipEstimatorParams",
                                        "Cautious coefficients (paper: 0.45, 0.4, 0.4) and T_f.")
      .fields_from_list()
      .validator([](const SkidSlipEstimatorParams& p) { SkidSlipEstimator{p}; })
      .done();

  StructBinder<SkidSlipObserverParams>(m, "SkidSlipObserverParams",
                                       "Extended-state skid-slip observer (kind 'observer').")
      .fields_from_list()
      .validator([](const SkidSlipObserverParams& p) { validate(p); })
      .done();

  StructBinder<LearningParams>(m, "LearningParams", "Spatial skid memory ([learning], off by default).")
      .fields_from_list()
      .validator([](const LearningParams& p) { validate(p); })
      .done();

  py::class_<SkidMemory>(m, "SkidMemory",
                         "ILC skid correction per place of the floor (kernel regression on a grid).")
      .def(py::init<const LearningParams&, double, double>(), py::arg("params"), py::arg("centre_x"),
           py::arg("centre_y"))
      .def("update",
           py::overload_cast<const Eigen::Vector3d&, const Eigen::Vector2d&, double, double, double>(
               &SkidMemory::update),
           py::arg("pose"), py::arg("value"), py::arg("distance"),
           py::arg("odometer"), py::arg("weight") = 1.0)
      .def("query", [](const SkidMemory& s, const Eigen::Vector3d& pose, double odometer) {
             const SkidMemorySample q = s.query(pose, odometer);
             return py::make_tuple(q.value, q.confidence);
           }, py::arg("pose"), py::arg("odometer"), "(value [v_sx^l, v_sy^l], confidence) at pose [theta, x, y]")
      .def("commit_all", &SkidMemory::commit_all)
      .def("save", &SkidMemory::save, py::arg("path"))
      .def("load", &SkidMemory::load, py::arg("path"))
      .def("clear", &SkidMemory::clear)
      .def("weight", &SkidMemory::weight, py::arg("ix"), py::arg("iy"), py::arg("ih"))
      .def("mean", &SkidMemory::mean, py::arg("ix"), py::arg("iy"), py::arg("ih"))
      .def(
          "arrays",
          [](const SkidMemory& s) {
            const py::ssize_t n = s.cells(), nh = s.heading_bins();
            py::array_t<double> w({nh, n, n});
            py::array_t<double> v({nh, n, n, py::ssize_t{2}});
            auto W = w.mutable_unchecked<3>();
            auto V = v.mutable_unchecked<4>();
            for (py::ssize_t h = 0; h < nh; ++h) {
              for (py::ssize_t iy = 0; iy < n; ++iy) {
                for (py::ssize_t ix = 0; ix < n; ++ix) {
                  const int i = static_cast<int>(ix), j = static_cast<int>(iy), k = static_cast<int>(h);
                  W(h, iy, ix) = s.weight(i, j, k);
                  const Eigen::Vector2d mean = s.mean(i, j, k);
                  V(h, iy, ix, 0) = mean[0];
                  V(h, iy, ix, 1) = mean[1];
                }
              }
            }
            const double half = 0.5 * static_cast<double>(n - 1) * s.cell_size();
            py::array_t<double> xs(n), ys(n);
            for (py::ssize_t i = 0; i < n; ++i) {
              xs.mutable_at(i) = s.centre_x() - half + static_cast<double>(i) * s.cell_size();
              ys.mutable_at(i) = s.centre_y() - half + static_cast<double>(i) * s.cell_size();
            }
            py::dict out;
            out["x"] = xs;
            out["y"] = ys;
            out["weight"] = w;
            out["value"] = v;
            return out;
          },
          "The map as NumPy arrays: x [n], y [n] (corner positions, m), weight [heading_bins, n, n] "
          "(passes), value [heading_bins, n, n, 2] ([v_sx^l, v_sy^l], m/s), indexed [ih, iy, ix].")
      .def_property_readonly("centre_x", &SkidMemory::centre_x)
      .def_property_readonly("centre_y", &SkidMemory::centre_y)
      .def_property_readonly("cell_size", &SkidMemory::cell_size)
      .def_property_readonly("cells", &SkidMemory::cells)
      .def_property_readonly("heading_bins", &SkidMemory::heading_bins);
  m.def(
      "save_map_atomically",
      [](const SkidMemory& memory, const std::string& path) {
        const MapSaveResult r = save_map_atomically(memory, path);
        if (!r.ok) throw std::invalid_argument(r.error);
      },
      py::arg("memory"), py::arg("path"),
      "Writes the memory's map to path through a checked temporary renamed over it (vfo-station's "
      "save at a run's end). Raises ValueError (one line) on failure; path is then left as it was.");
  m.def("memory_hash", &memory_hash, py::arg("memory"),
        "FNV-1a 64 of the memory's content (0: empty): vfo-station's status map_hash.");

  StructBinder<SkidSlipEstimate>(m, "SkidSlipEstimate", "Estimate (29)-(33) and its local frame.")
      .field("slip", &SkidSlipEstimate::slip)
      .field("v_s_local", &SkidSlipEstimate::v_s_local)
      .field("raw", &SkidSlipEstimate::raw)
      .field("v_s_local_raw", &SkidSlipEstimate::v_s_local_raw)
      .field("du2_filtered", &SkidSlipEstimate::du2_filtered)
      .done();

  py::class_<SkidSlipEstimator>(m, "SkidSlipEstimator", "Skid-slip estimator (29)-(33).")
      .def(py::init<const SkidSlipEstimatorParams&>(), py::arg("params") = SkidSlipEstimatorParams{})
      .def("estimate", &SkidSlipEstimator::estimate, py::arg("filter"))
      .def("record_control", &SkidSlipEstimator::record_control, py::arg("t"), py::arg("u1"),
           py::arg("u2"))
      .def("reset", &SkidSlipEstimator::reset)
      .def_property_readonly("u1_previous", &SkidSlipEstimator::u1_previous)
      .def_property_readonly("u2_previous", &SkidSlipEstimator::u2_previous)
      .def_property_readonly("du2_filtered", &SkidSlipEstimator::du2_filtered)
      .def_property_readonly("params", &SkidSlipEstimator::params);
}

}  // namespace vfo::bindings
