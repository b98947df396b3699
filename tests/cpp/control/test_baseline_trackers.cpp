// The baseline trackers (baseline_trackers.hpp) on the kinematic plant (2): convergence from an
// initial offset without skid, forward and backward where the law allows it, and with a constant
// skid-slip the compensated law (exact estimate) beats the uncompensated one. The formulas
// themselves are checked against an independent NumPy implementation in
// tests/python/test_baseline_trackers.py.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "vfo/control/tracker.hpp"
#include "vfo/plant/kinematic_plant.hpp"
#include "vfo/trajectory/trajectory.hpp"
#include "skid_fixtures.hpp"

namespace vfo {
namespace {

constexpr double kT = 1.0 / 64.0;  // the camera's frame period: zero-order hold of each command [s]

Tracker make(const std::string& kind) {
  if (kind == "vfo") return Tracker(VfoController());
  if (kind == "ramsete") return Tracker(RamseteController());
  if (kind == "ltv") return Tracker(LtvUnicycleController());
  if (kind == "kanayama") return Tracker(KanayamaController());
  return Tracker(DflController());
}

struct TrackRun {
  double late_max = 0.0;        // max ‖e*‖ over the last 3 s [m]
  double late_max_theta = 0.0;  // max |e_θ| over the last 3 s [rad]
  double late_rms = 0.0;        // RMS ‖e*‖ over the last 5 s [m]
};

// `kind` at 64 Hz with zero-order hold on the kinematic plant with the constant skid `skid`
// = [ω_s, v_sx, v_sy], fed to the law when `compensate`; the robot starts 5 cm / 0.3 rad off.
TrackRun run(const std::string& kind, bool backward, const Eigen::Vector3d& skid, bool compensate,
        double duration = 15.0) {
  CircleParams cp;
  cp.backward = backward;
  const CircleTrajectory circle(cp);
  Tracker tracker = make(kind);
  KinematicPlantParams pp;
  pp.step = kT / 4.0;
  KinematicPlant plant(pp, skid);
  const ReferenceSample start = circle.sample(0.0);
  plant.reset(Eigen::Vector3d(start.theta + 0.3, start.x + 0.05, start.y - 0.05));
  SkidSlip slip;
  if (compensate) {
    slip.omega_s = skid[0];
    slip.v_s = skid.tail<2>();
  }
  TrackRun r;
  double sum_sq = 0.0;
  int n_rms = 0;
  const int steps = static_cast<int>(std::round(duration / kT));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * kT;
    const VfoOutput out = tracker.compute(circle.sample(t), plant.pose(), slip);
    const double err = std::hypot(out.e[1], out.e[2]);
    if (t > duration - 3.0) {
      r.late_max = std::max(r.late_max, err);
      r.late_max_theta = std::max(r.late_max_theta, std::abs(out.e[0]));
    }
    if (t > duration - 5.0) {
      sum_sq += err * err;
      ++n_rms;
    }
    plant.set_input(out.u1, out.u2);
    plant.advance(kT);
  }
  r.late_rms = std::sqrt(sum_sq / n_rms);
  return r;
}

// Without skid every law converges forward: ‖e*‖ → 0 (a constant command on a circle is exact
// under zero-order hold, so only the feedback's discretisation is left).
TEST(BaselineTrackers, ConvergeForwardWithoutSkid) {
  for (const char* kind : kTrackerKinds) {
    const TrackRun r = run(kind, false, Eigen::Vector3d::Zero(), false);
    EXPECT_LT(r.late_max, 1e-3) << kind;
    EXPECT_LT(r.late_max_theta, 1e-2) << kind;
  }
}

// Backward (u2t < 0): RAMSETE, LTV and DFL converge as VFO does; Kanayama's law needs v_r > 0
// (its Lyapunov function decreases only then) and is left out.
TEST(BaselineTrackers, ConvergeBackwardWhereTheLawAllows) {
  for (const char* kind : {"vfo", "ramsete", "ltv", "dfl"}) {
    const TrackRun r = run(kind, true, Eigen::Vector3d::Zero(), false);
    EXPECT_LT(r.late_max, 1e-3) << kind;
    EXPECT_LT(r.late_max_theta, 1e-2) << kind;
  }
}

// The constant skid v_s* = (0.05, −0.08) m/s, ω_s = 0.3 rad/s known exactly: the
// skid-corrected reference cuts each law's error at least tenfold, and (exact estimate) leaves a
// few mm: the zero-order hold over T = 1/64 s under skid (the loop's half-step prediction removes
// most of it).
TEST(BaselineTrackers, CompensationBeatsNoCompensationUnderConstantSkid) {
  const Eigen::Vector3d skid = test::kConstantSkidSlip;
  for (const char* kind : kTrackerKinds) {
    const TrackRun off = run(kind, false, skid, false);
    const TrackRun on = run(kind, false, skid, true);
    EXPECT_LT(on.late_rms, 0.1 * off.late_rms) << kind << ": ON " << on.late_rms << " OFF " << off.late_rms;
    EXPECT_LT(on.late_max, 5e-3) << kind;  // what is left: holding the command over T with the skid
  }
}

TEST(BaselineTrackers, ZeroSkidGivesTheNominalReferenceExactly) {
  const ReferenceSample r = LemniscateTrajectory().sample(1.3);
  const CorrectedReference c = skid_corrected_reference(r, SkidSlip{});
  EXPECT_EQ(c.theta, r.theta);
  EXPECT_EQ(c.v, r.u2);
  EXPECT_EQ(c.omega, r.u1);
  EXPECT_FALSE(c.singular);
}

// The corrected reference is what the wheels must do: g(θ_c) v_c + v_s = q̇_t, forward and backward.
TEST(BaselineTrackers, CorrectedReferenceRealisesTheReferenceVelocityUnderSkid) {
  for (bool backward : {false, true}) {
    CircleParams cp;
    cp.backward = backward;
    const ReferenceSample r = CircleTrajectory(cp).sample(0.7);
    SkidSlip s;
    s.omega_s = 0.3;
    s.v_s = test::kConstantSkidSlip.tail<2>();
    const CorrectedReference c = skid_corrected_reference(r, s);
    const Eigen::Vector2d moved = c.v * Eigen::Vector2d(std::cos(c.theta), std::sin(c.theta)) + s.v_s;
    EXPECT_NEAR((moved - r.velocity()).norm(), 0.0, 1e-12) << backward;
    EXPECT_LT(std::abs(wrap_angle(c.theta - r.theta)), 0.2) << backward;  // on the reference's branch
    EXPECT_EQ(c.v < 0.0, backward);
    EXPECT_NEAR(c.omega + s.omega_s, c.dtheta, 1e-15);
  }
}

// K stabilises the discretised error model at every speed, the floor 1e-4 m/s included.
TEST(BaselineTrackers, LtvGainStabilisesTheDiscreteModel) {
  const LtvUnicycleController ltv;
  for (double v : {-1.5, -0.3, 1e-4, 0.05, 0.93, 1.6}) {
    Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
    A(1, 2) = v * kT;
    Eigen::Matrix<double, 3, 2> B = Eigen::Matrix<double, 3, 2>::Zero();
    B(0, 0) = kT;
    B(2, 1) = kT;
    B(1, 1) = v * kT * kT / 2.0;
    const Eigen::Matrix3d closed = A - B * ltv.gain(v);
    const double radius = closed.eigenvalues().cwiseAbs().maxCoeff();
    EXPECT_LT(radius, 1.0) << v;
    EXPECT_TRUE(ltv.gain(v).allFinite()) << v;
  }
}

TEST(BaselineTrackers, DflSingularityIsGuarded) {
  DflController dfl;
  ReferenceSample r;  // standing still at the origin, heading 0
  const TrackerOutput out = dfl.compute(r, Eigen::Vector3d(0.0, -0.1, 0.2), SkidSlip{});
  EXPECT_TRUE(out.singular);
  EXPECT_TRUE(std::isfinite(out.u1));
  EXPECT_EQ(out.u2, dfl.params().min_speed);  // ξ starts at +min_speed (sgn u2t = +1)
}

TEST(BaselineTrackers, BadParametersThrowNamingTheField) {
  EXPECT_THROW(RamseteController(RamseteParams{2.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(RamseteController(RamseteParams{-1.0, 0.7}), std::invalid_argument);
  EXPECT_THROW(KanayamaController(KanayamaParams{10.0, 0.0, 16.0}), std::invalid_argument);
  LtvUnicycleParams lp;
  lp.period = 0.0;
  EXPECT_THROW(LtvUnicycleController{lp}, std::invalid_argument);
  DflParams dp;
  dp.min_speed = std::nan("");
  EXPECT_THROW(DflController{dp}, std::invalid_argument);
  try {
    KanayamaController(KanayamaParams{10.0, 64.0, -1.0});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("KanayamaParams.ktheta"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vfo
