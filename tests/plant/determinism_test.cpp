// Determinism, independent plants in one process and on several threads, state snapshots.
#include "aerowrench/plant/plant.hpp"
#include "plant_test_support.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <thread>
#include <vector>

namespace aerowrench {
namespace {

// A run that exercises everything: noise, lag, delay, F/T noise and filter, contact, disturbance.
PlantParams busy_params(std::uint64_t seed) {
  PlantParams params;
  params.motor_time_constant_s = 0.03;
  params.motor_delay_s = 0.005;
  params.noise = NoiseParams{0.01, 0.02, 3.0 * M_PI / 180.0, 0.1};
  params.ft_sensor = FtSensorParams{0.2, 0.02, 0.005};
  params.wall.distance_m = 0.6 + 0.02 + 0.003;
  params.disturbance = {Eigen::Vector3d(2.0, 2.0, 2.0), Eigen::Vector3d(0.1, 0.2, 0.0), 0.3, 0.6};
  params.seed = seed;
  return params;
}

// Hover plus a 20 N push into the wall plus a wobble.
RotorVector command_at(const Design& design, const RotorVector& hover, int k) {
  Wrench push = Wrench::Zero();
  push[0] = 20.0;
  RotorVector u = hover + allocation_matrix(design).completeOrthogonalDecomposition().solve(push);
  u[0] += 0.5 * std::sin(0.01 * k);
  return u.cwiseMax(design.thrust_min_N()).cwiseMin(design.thrust_max_N());
}

std::vector<double> flatten(const PlantOutputs& out) {
  std::vector<double> x;
  auto add = [&x](const auto& v) { x.insert(x.end(), v.data(), v.data() + v.size()); };
  for (const RigidBodyState* s : {&out.measured, &out.truth}) {
    add(s->p_W);
    add(s->v_W);
    add(s->q_WB.coeffs());
    add(s->omega_B);
  }
  add(out.ft_force_B_N);
  add(out.ft_torque_B_Nm);
  add(out.thrust_N);
  add(out.rotor_speed_radps);
  add(out.body_force_B_N);
  add(out.body_torque_B_Nm);
  add(out.tip_position_W_m);
  x.push_back(out.penetration_m);
  x.push_back(out.in_contact ? 1.0 : 0.0);
  return x;
}

// Runs steps [first, last] with advance_to at each millisecond; returns the outputs after each.
std::vector<std::vector<double>> run(Plant& plant, const RotorVector& hover, int first, int last) {
  std::vector<std::vector<double>> trace;
  for (int k = first; k <= last; ++k) {
    plant.set_thrust_commands(command_at(plant.design(), hover, k));
    EXPECT_EQ(plant.advance_to(k * 1e-3), PlantStatus::ok) << plant.error_message();
    trace.push_back(flatten(plant.outputs()));
  }
  return trace;
}

class Determinism : public ::testing::Test {
 protected:
  Design design = test::reference_design("park_kim_table1");
  RotorVector hover = test::exact_hover_thrust(design);
};

TEST_F(Determinism, SameSeedSameOutputsBitForBit) {
  Plant a(design, busy_params(11));
  Plant b(design, busy_params(11));
  // Interleaved: a and b alternate, so any shared state would show up as a difference.
  for (int k = 1; k <= 1000; ++k) {
    const auto ta = run(a, hover, k, k);
    const auto tb = run(b, hover, k, k);
    ASSERT_EQ(ta, tb) << "step " << k;
  }
  EXPECT_TRUE(a.outputs().in_contact);
  Plant c(design, busy_params(12));
  run(c, hover, 1, 1000);
  EXPECT_NE(flatten(c.outputs()), flatten(a.outputs()));    // the seed matters
  EXPECT_EQ(c.outputs().truth.p_W, a.outputs().truth.p_W);  // only through the noise
}

TEST_F(Determinism, PlantsOnSeveralThreadsMatchASequentialRun) {
  Plant reference(design, busy_params(21));
  const auto expected = run(reference, hover, 1, 800);
  std::vector<std::vector<std::vector<double>>> traces(3);
  std::vector<std::thread> threads;
  for (int i = 0; i < 3; ++i) {
    threads.emplace_back([&, i] {
      Plant plant(design, busy_params(21));
      traces[i] = run(plant, hover, 1, 800);
    });
  }
  for (auto& thread : threads) thread.join();
  for (const auto& trace : traces) {
    EXPECT_EQ(trace, expected);
  }
}

TEST_F(Determinism, PlantMovesToAnotherThread) {
  Plant reference(design, busy_params(5));
  const auto expected = run(reference, hover, 1, 400);
  Plant plant(design, busy_params(5));
  auto first = run(plant, hover, 1, 200);
  std::thread([&] {
    auto second = run(plant, hover, 201, 400);
    first.insert(first.end(), second.begin(), second.end());
  }).join();
  EXPECT_EQ(first, expected);
}

TEST_F(Determinism, SnapshotRestoresBitForBit) {
  Plant plant(design, busy_params(31));
  run(plant, hover, 1, 400);
  const PlantState snapshot = plant.save_state();
  const auto continued = run(plant, hover, 401, 900);
  plant.restore_state(snapshot);
  EXPECT_EQ(plant.time(), 0.4);
  EXPECT_EQ(run(plant, hover, 401, 900), continued);
  // Into another plant made with the same parameters.
  Plant other(design, busy_params(31));
  other.restore_state(snapshot);
  EXPECT_EQ(run(other, hover, 401, 900), continued);
}

TEST_F(Determinism, MovedPlantKeepsRunning) {
  Plant reference(design, busy_params(3));
  const auto expected = run(reference, hover, 1, 300);
  Plant source(design, busy_params(3));
  auto first = run(source, hover, 1, 100);
  Plant moved(std::move(source));
  auto rest = run(moved, hover, 101, 300);
  first.insert(first.end(), rest.begin(), rest.end());
  EXPECT_EQ(first, expected);
}

}  // namespace
}  // namespace aerowrench
