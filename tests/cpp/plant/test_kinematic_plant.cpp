#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "vfo/plant/kinematic_plant.hpp"
#include "skid_fixtures.hpp"

namespace vfo {
namespace {

// Constant u and v_s: θ(t) = θ0 + (u1 + ω_s) t; with ω = u1 + ω_s the position is
// x = x0 + v_sx t + (u2/ω)(sin θ − sin θ0), y = y0 + v_sy t − (u2/ω)(cos θ − cos θ0).
TEST(KinematicPlant, MatchesClosedFormSolution) {
  const Eigen::Vector3d slip = test::kConstantSkidSlip;
  KinematicPlant plant(KinematicPlantParams{}, slip);
  plant.reset(Eigen::Vector3d(0.4, 1.0, -1.0));
  plant.set_input(2.0, 0.7);
  plant.advance(5.0);
  const double w = 2.3, t = 5.0, th = 0.4 + w * t;
  EXPECT_NEAR(plant.time(), 5.0, 1e-12);
  EXPECT_NEAR(plant.pose()[0], th, 1e-12);
  EXPECT_NEAR(plant.pose()[1], 1.0 + 0.05 * t + 0.7 / w * (std::sin(th) - std::sin(0.4)), 1e-9);
  EXPECT_NEAR(plant.pose()[2], -1.0 - 0.08 * t - 0.7 / w * (std::cos(th) - std::cos(0.4)), 1e-9);
}

TEST(KinematicPlant, StateDependentSkidSlip) {
  // A lateral skid proportional to u1·u2, pointing to the left of the heading.
  KinematicPlant plant(KinematicPlantParams{}, [](double, const Eigen::Vector3d& q,
                                                  const Eigen::Vector2d& u) {
    const double lateral = -0.05 * u[0] * u[1];
    return Eigen::Vector3d(0.0, -lateral * std::sin(q[0]), lateral * std::cos(q[0]));
  });
  plant.reset(Eigen::Vector3d::Zero());
  plant.set_input(1.0, 1.0);
  const Eigen::Vector3d rate = plant.pose_rate();
  EXPECT_NEAR(rate[2], -0.05, 1e-15);
  EXPECT_NEAR(rate[1], 1.0, 1e-15);
}

TEST(KinematicPlant, InvalidStepThrows) {
  KinematicPlantParams p;
  p.step = 0.0;
  EXPECT_THROW(KinematicPlant{p}, std::invalid_argument);
  EXPECT_THROW(KinematicPlant(KinematicPlantParams{}, SkidSlipField{}), std::invalid_argument);
}

}  // namespace
}  // namespace vfo
