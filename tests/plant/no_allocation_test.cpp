// The stepping loop allocates nothing on the heap (C++ operator new is counted here; ODE's own
// allocator reuses its step arena once it has grown).
#include "aerowrench/plant/plant.hpp"
#include "allocation_counter.hpp"
#include "plant_test_support.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace aerowrench {
namespace {

TEST(NoAllocation, SteppingInContactWithNoiseAllocatesNothing) {
  const Design design = test::reference_design("park_kim_table1");
  Wrench push = Wrench::Zero();
  push[0] = 40.0;
  PlantParams params;
  params.motor_time_constant_s = 0.03;
  params.motor_delay_s = 0.01;
  params.noise = NoiseParams{0.01, 0.02, 0.05, 0.1};
  params.ft_sensor = FtSensorParams{0.1, 0.01, 0.005};
  params.wall.distance_m = 0.6 + 0.02 + 0.001;
  params.initial.thrust_N = test::exact_hover_thrust(design) +
                            allocation_matrix(design).completeOrthogonalDecomposition().solve(push);
  params.disturbance = {Eigen::Vector3d(0.0, 1.0, 0.0), Eigen::Vector3d::Zero(), 0.2, 0.3};
  Plant plant(design, params);
  const RotorVector command = params.initial.thrust_N;
  ASSERT_EQ(plant.advance_to(0.1), PlantStatus::ok);
  const long before = test::allocation_count();
  for (int k = 101; k <= 500; ++k) {
    plant.set_thrust_commands(command);
    plant.advance_to(k * 1e-3);
  }
  EXPECT_EQ(test::allocation_count() - before, 0);
  EXPECT_TRUE(plant.outputs().in_contact);
  EXPECT_EQ(plant.status(), PlantStatus::ok);
}

}  // namespace
}  // namespace aerowrench
