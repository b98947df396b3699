// Heap allocations per plant step must be zero. The counting operator new is defined once for
// the binary in loop/test_no_allocation.cpp.

#include <gtest/gtest.h>

#include "../loop/allocation_counter.hpp"
#include "vfo/plant/mtv3_plant.hpp"

namespace vfo {
namespace {

using testing::AllocationCounter;

// 10,000 steps of 1 ms (each 2 RK4 sub-steps on ground C) with the command changing, on a
// uniform and on a non-uniform (friction field) ground, plus every per-step getter.
TEST(PlantNoAllocation, AdvanceNeverAllocates) {
  for (double mu_variation : {0.0, 0.2}) {
    GroundParams ground = ground_preset("C");
    ground.mu_variation = mu_variation;
    Mtv3Plant plant(Mtv3Params{}, ground);
    plant.reset(Eigen::Vector3d::Zero(), 0.93, 3.1);
    double sum = 0.0;
    std::uint64_t allocations = 0;
    {
      AllocationCounter counter;
      for (int n = 0; n < 10000; ++n) {
        const double turn = (n / 500) % 2 == 0 ? 1.0 : -1.0;
        plant.set_wheel_command(40.0 - turn * 5.0, 40.0 + turn * 5.0);
        plant.advance(1e-3);
        const TrueSkidSlip slip = plant.skid_slip();
        sum += plant.pose()[1] + plant.pose_rate()[0] + plant.wheel_speeds()[0] + slip.delta_s;
      }
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0u) << "mu_variation " << mu_variation;
    EXPECT_TRUE(std::isfinite(sum));
    EXPECT_NEAR(plant.time(), 10.0, 1e-9);
  }
}

}  // namespace
}  // namespace vfo
