// Rigid body: free fall, torque-free spin, hover, F(design) columns, disturbance, a true mass
// and inertia that differ from the design's.
#include "aerowrench/plant/plant.hpp"
#include "plant_test_support.hpp"

#include <gtest/gtest.h>

namespace aerowrench {
namespace {

using test::reference_design;

PlantParams free_flight_params() {
  PlantParams params;
  params.wall.enabled = false;
  return params;
}

TEST(RigidBody, FreeFallMatchesClosedForm) {
  const Design design = reference_design("park_kim_table1");  // thrust_min = 0: zero thrust
  PlantParams params = free_flight_params();
  params.initial.p_W = Eigen::Vector3d(0.1, 0.2, 0.3);
  params.initial.v_W = Eigen::Vector3d(1.0, -2.0, 3.0);
  params.initial.thrust_N = RotorVector::Zero(design.rotor_count());
  Plant plant(design, params);
  const Eigen::Vector3d g_W(0.0, 0.0, -design.gravity_mps2);
  const double h = params.physics_step_s;
  for (int k = 1; k <= 10; ++k) {
    const double t = 0.1 * k;
    ASSERT_EQ(plant.advance_to(t), PlantStatus::ok);
    const RigidBodyState& s = plant.outputs().truth;
    const Eigen::Vector3d p_exact = params.initial.p_W + params.initial.v_W * t + 0.5 * g_W * t * t;
    // ODE's semi-implicit Euler: v exact, p off by exactly h t g / 2 (its known first-order term).
    EXPECT_LT((s.v_W - (params.initial.v_W + g_W * t)).norm(), 1e-10);
    EXPECT_LT((s.p_W - (p_exact + 0.5 * h * t * g_W)).norm(), 1e-10);
    EXPECT_LE((s.p_W - p_exact).norm(), 0.5 * h * t * design.gravity_mps2 + 1e-10);
    EXPECT_EQ(s.q_WB.coeffs(), Eigen::Quaterniond::Identity().coeffs());
    EXPECT_EQ(s.omega_B.norm(), 0.0);
  }
}

struct SpinDrift {
  double momentum = 0.0;  // max |L_W(t) - L_W(0)| / |L_W(0)| over 2 s
  double energy = 0.0;    // max relative change of the rotational kinetic energy
  double omega_change = 0.0;
};

SpinDrift torque_free_spin(double physics_step_s) {
  Design design = reference_design("park_kim_table1");
  design.inertia_B_kgm2 << 0.10, 0.01, 0.00, 0.01, 0.20, 0.02, 0.00, 0.02, 0.30;
  PlantParams params = free_flight_params();
  params.physics_step_s = physics_step_s;
  params.initial.thrust_N = RotorVector::Zero(design.rotor_count());
  params.initial.omega_B = Eigen::Vector3d(1.0, 2.0, 0.5);  // not about a principal axis
  Plant plant(design, params);
  const Eigen::Matrix3d& J = design.inertia_B_kgm2;
  const Eigen::Vector3d L0_W = J * params.initial.omega_B;
  const double energy0 = 0.5 * params.initial.omega_B.dot(J * params.initial.omega_B);
  SpinDrift drift;
  for (int k = 1; k <= 20; ++k) {
    EXPECT_EQ(plant.advance_to(0.1 * k), PlantStatus::ok);
    const RigidBodyState& s = plant.outputs().truth;
    const Eigen::Vector3d L_W = s.q_WB * (J * s.omega_B);
    drift.momentum = std::max(drift.momentum, (L_W - L0_W).norm() / L0_W.norm());
    drift.energy =
        std::max(drift.energy, std::abs(0.5 * s.omega_B.dot(J * s.omega_B) - energy0) / energy0);
    drift.omega_change = std::max(drift.omega_change, (s.omega_B - params.initial.omega_B).norm());
  }
  return drift;
}

// Torque-free: L_W = R J omega_B is constant. ODE's implicit gyroscopic step is first order,
// so the drift must be small and halve with the step.
TEST(RigidBody, TorqueFreeSpinKeepsAngularMomentum) {
  const SpinDrift coarse = torque_free_spin(1e-3);
  const SpinDrift fine = torque_free_spin(0.5e-3);
  EXPECT_GT(coarse.omega_change, 0.1);  // the body-frame rate really precesses
  EXPECT_LT(coarse.momentum, 5e-3);
  EXPECT_LT(coarse.energy, 5e-3);
  EXPECT_NEAR(fine.momentum / coarse.momentum, 0.5, 0.05);
  EXPECT_NEAR(fine.energy / coarse.energy, 0.5, 0.05);
}

void expect_hover_holds(const Design& design) {
  PlantParams params = free_flight_params();
  params.initial.p_W = Eigen::Vector3d(0.5, -0.5, 2.0);
  params.initial.thrust_N = test::exact_hover_thrust(design);
  Plant plant(design, params);
  ASSERT_EQ(plant.advance_to(10.0), PlantStatus::ok);
  const RigidBodyState& s = plant.outputs().truth;
  EXPECT_LT((s.p_W - params.initial.p_W).norm(), 1e-6) << design.name;
  EXPECT_LT(s.q_WB.angularDistance(Eigen::Quaterniond::Identity()), 1e-6) << design.name;
  EXPECT_LT((plant.outputs().body_force_B_N -
             Eigen::Vector3d(0.0, 0.0, design.mass_kg * design.gravity_mps2))
                .norm(),
            1e-9);
}

TEST(RigidBody, HoverThrustHoldsThePose) {
  expect_hover_holds(reference_design("park_kim_table1"));
  expect_hover_holds(reference_design("tognon_n7_paper"));
}

// Unit thrust on rotor i for one step from rest: the body wrench recovered from the velocity
// change (f = m (dv/dt - g), tau = J domega/dt) is column i of F, written out by hand.
void expect_columns(Design design) {
  for (auto& rotor : design.rotors) {
    rotor.thrust_min_N = 0.0;  // so that the other rotors can be off
  }
  const int n = design.rotor_count();
  const Eigen::Vector3d g_W(0.0, 0.0, -design.gravity_mps2);
  for (int i = 0; i < n; ++i) {
    PlantParams params = free_flight_params();
    params.initial.thrust_N = RotorVector::Zero(n);
    Plant plant(design, params);
    RotorVector command = RotorVector::Zero(n);
    command[i] = 1.0;
    plant.set_thrust_commands(command);
    const double h = params.physics_step_s;
    ASSERT_EQ(plant.advance_to(h), PlantStatus::ok);
    const RigidBodyState& s = plant.outputs().truth;
    Eigen::Matrix<double, 6, 1> measured;
    measured << design.mass_kg * (s.v_W / h - g_W), design.inertia_B_kgm2 * (s.omega_B / h);
    const Eigen::Matrix<double, 6, 1> expected = test::hand_column(design.rotors[i]);
    EXPECT_LT((measured - expected).norm(), 1e-9) << design.name << " rotor " << i + 1 << "\n"
                                                  << measured.transpose() << "\n"
                                                  << expected.transpose();
    const Wrench column = allocation_column(design.rotors[i]);
    EXPECT_LT((plant.outputs().body_force_B_N - column.head<3>()).norm(), 1e-15);
    EXPECT_LT((plant.outputs().body_torque_B_Nm - column.tail<3>()).norm(), 1e-15);
  }
}

TEST(RigidBody, UnitThrustGivesAllocationColumn) {
  expect_columns(reference_design("park_kim_table1"));
  expect_columns(reference_design("tognon_n7_paper"));
}

// With mass_scale = s_m and inertia_scale = s_J the unit thrust of rotor i for one step from
// rest gives dv/dt = F_i^f / (s_m m) + g and domega/dt = (s_J J)^-1 F_i^tau.
TEST(RigidBody, TrueMassAndInertiaAreTheDesignsScaled) {
  Design design = reference_design("tognon_n7_paper");
  for (auto& rotor : design.rotors) rotor.thrust_min_N = 0.0;
  const int n = design.rotor_count();
  PlantParams params = free_flight_params();
  params.initial.thrust_N = RotorVector::Zero(n);
  params.mass_scale = 1.05;
  params.inertia_scale = 0.9;
  Plant plant(design, params);
  RotorVector command = RotorVector::Zero(n);
  command[3] = 1.0;
  plant.set_thrust_commands(command);
  const double h = params.physics_step_s;
  ASSERT_EQ(plant.advance_to(h), PlantStatus::ok);
  const RigidBodyState& s = plant.outputs().truth;
  const Eigen::Matrix<double, 6, 1> column = test::hand_column(design.rotors[3]);
  const Eigen::Vector3d g_W(0.0, 0.0, -design.gravity_mps2);
  EXPECT_LT((s.v_W / h - (column.head<3>() / (1.05 * design.mass_kg) + g_W)).norm(), 1e-9);
  const Eigen::Vector3d alpha = (0.9 * design.inertia_B_kgm2).inverse() * column.tail<3>();
  EXPECT_LT((s.omega_B / h - alpha).norm(), 1e-9 * alpha.norm());
}

TEST(RigidBody, DisturbanceActsInItsWindowAtTheBodyPoint) {
  Design design = reference_design("tognon_n7_paper");
  for (auto& rotor : design.rotors) {
    rotor.thrust_min_N = 0.0;
  }
  PlantParams params = free_flight_params();
  params.initial.thrust_N = RotorVector::Zero(design.rotor_count());
  const Eigen::Vector3d f_W(2.0, 2.0, 2.0);
  const Eigen::Vector3d d7_B = design.rotors[6].position_B_m;
  params.disturbance = {f_W, d7_B, 0.005, 0.010};
  Plant plant(design, params);
  const double h = params.physics_step_s;
  const Eigen::Vector3d g_W(0.0, 0.0, -design.gravity_mps2);
  Eigen::Vector3d v_before = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_before = Eigen::Vector3d::Zero();
  for (int k = 1; k <= 15; ++k) {
    ASSERT_EQ(plant.advance_to(k * h), PlantStatus::ok);
    const RigidBodyState& s = plant.outputs().truth;
    const bool active = (k - 1) >= 5 && (k - 1) < 10;
    const Eigen::Vector3d expected_a =
        g_W + (active ? Eigen::Vector3d(f_W / design.mass_kg) : Eigen::Vector3d::Zero());
    EXPECT_LT(((s.v_W - v_before) / h - expected_a).norm(), 1e-9) << "step " << k;
    if (k == 6) {  // first step of the window, from rest: J domega/dt = d_7 x f
      const Eigen::Vector3d tau = design.inertia_B_kgm2 * ((s.omega_B - omega_before) / h);
      EXPECT_LT((tau - d7_B.cross(f_W)).norm(), 1e-9);
    }
    if (k <= 5) {
      EXPECT_EQ(s.omega_B.norm(), 0.0);
    }
    v_before = s.v_W;
    omega_before = s.omega_B;
  }
}

}  // namespace
}  // namespace aerowrench
