#include "bindings.hpp"
#include "vfo/estimation/kalman_axis.hpp"
#include "vfo/estimation/pose_filter.hpp"
#include "vfo/estimation/skid_slip_estimator.hpp"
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

  py::class_<SkidMemory>(m, "SkidMemory", "Skid-slip per place of the floor (kernel regression on a grid).")
      .def(py::init<const LearningParams&, double, double>(), py::arg("params"), py::arg("centre_x"),
           py::arg("centre_y"))
      .def("update", &SkidMemory::update, py::arg("pose"), py::arg("local"), py::arg("skid"), py::arg("distance"))
      .def("query", [](const SkidMemory& s, const Eigen::Vector3d& pose) {
             const SkidMemorySample q = s.query(pose);
             return py::make_tuple(q.value, q.confidence);
           }, py::arg("pose"), "(value [v_sx^l, v_sy^l, omega_s], confidence) at pose [theta, x, y]")
      .def("save", &SkidMemory::save, py::arg("path"))
      .def("load", &SkidMemory::load, py::arg("path"))
      .def("clear", &SkidMemory::clear)
      .def("weight", &SkidMemory::weight, py::arg("ix"), py::arg("iy"), py::arg("ih"))
      .def("mean", &SkidMemory::mean, py::arg("ix"), py::arg("iy"), py::arg("ih"))
      .def_property_readonly("centre_x", &SkidMemory::centre_x)
      .def_property_readonly("centre_y", &SkidMemory::centre_y)
      .def_property_readonly("cell_size", &SkidMemory::cell_size)
      .def_property_readonly("cells", &SkidMemory::cells)
      .def_property_readonly("heading_bins", &SkidMemory::heading_bins);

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
