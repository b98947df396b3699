// Heap allocations per plant step must be zero. The counting operator new is defined once for
// the binary in loop/test_no_allocation.cpp.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "../loop/allocation_counter.hpp"
#include "vfo/plant/mtv3_plant.hpp"

namespace vfo {
namespace {

using testing::AllocationCounter;

// 10,000 steps of 1 ms with the command changing, on ground C uniform and with its friction
// field (one RK4 step per ms) and on the adhesive ground (tens of sub-steps per ms), plus every
// per-step getter.
TEST(PlantNoAllocation, AdvanceNeverAllocates) {
  for (const char* name : {"C", "C-field", "adhesive"}) {
    GroundParams ground = ground_preset(std::string(name) == "adhesive" ? "adhesive" : "C");
    ground.mu_variation = std::string(name) == "C" ? 0.0 : ground.mu_variation;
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
    EXPECT_EQ(allocations, 0u) << name;
    EXPECT_TRUE(std::isfinite(sum));
    EXPECT_NEAR(plant.time(), 10.0, 1e-9);
  }
}

}  // namespace
}  // namespace vfo
