// Model errors the controller does not know (model_errors.hpp): turned rotor directions and a
// centre of mass off the design's centre, against hand-derived rigid-body answers.
#include "aerowrench/plant/model_errors.hpp"
#include "aerowrench/plant/plant.hpp"
#include "plant_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace aerowrench {
namespace {

using test::reference_design;

PlantParams free_flight_params(int n) {
  PlantParams params;
  params.wall.enabled = false;
  params.initial.thrust_N = RotorVector::Zero(n);
  return params;
}

TEST(ModelErrors, EveryDirectionTurnsByTheAngleAndStaysUnit) {
  const Design design = reference_design("tognon_n7_paper");
  const double angle = 0.05;
  const Design turned = with_direction_errors(design, angle, 7);
  for (int i = 0; i < design.rotor_count(); ++i) {
    const Eigen::Vector3d v = design.rotors[i].direction_B.normalized();
    const Eigen::Vector3d w = turned.rotors[i].direction_B;
    EXPECT_NEAR(w.norm(), 1.0, 1e-15);
    EXPECT_NEAR(std::acos(std::clamp(v.dot(w), -1.0, 1.0)), angle, 1e-9) << "rotor " << i + 1;
    EXPECT_EQ(turned.rotors[i].position_B_m, design.rotors[i].position_B_m);
  }
  const Design again = with_direction_errors(design, angle, 7);
  const Design other = with_direction_errors(design, angle, 8);
  for (int i = 0; i < design.rotor_count(); ++i) {
    EXPECT_EQ(again.rotors[i].direction_B, turned.rotors[i].direction_B);
    EXPECT_GT((other.rotors[i].direction_B - turned.rotors[i].direction_B).norm(), 1e-6);
    EXPECT_EQ(with_direction_errors(design, 0.0, 7).rotors[i].direction_B,
              design.rotors[i].direction_B);
  }
}

TEST(ModelErrors, WrenchAboutAPointSubtractsItsMomentArm) {
  // f = e_z at the centre, seen from c = e_x: tau' = tau - c x f = tau + e_y.
  Eigen::Matrix<double, 6, 1> w;
  w << 0.0, 0.0, 1.0, 0.1, 0.2, 0.3;
  const Eigen::Matrix<double, 6, 1> about = wrench_about(Eigen::Vector3d::UnitX()) * w;
  Eigen::Matrix<double, 6, 1> expected;
  expected << 0.0, 0.0, 1.0, 0.1, 1.2, 0.3;
  EXPECT_LT((about - expected).norm(), 1e-15);
}

// A unit thrust of rotor i for one step from rest, with its direction turned by theta: the body
// force is a unit vector at theta from the design's direction (the controller's column).
TEST(ModelErrors, TheTrueRotorForceIsTurnedFromTheDesignsColumn) {
  Design design = reference_design("tognon_n7_paper");
  for (auto& rotor : design.rotors) rotor.thrust_min_N = 0.0;
  const int n = design.rotor_count();
  PlantParams params = free_flight_params(n);
  params.rotor_direction_error_rad = 0.03;
  for (int i = 0; i < n; ++i) {
    Plant plant(design, params);
    RotorVector command = RotorVector::Zero(n);
    command[i] = 1.0;
    plant.set_thrust_commands(command);
    ASSERT_EQ(plant.advance_to(params.physics_step_s), PlantStatus::ok);
    const Eigen::Vector3d f = plant.outputs().body_force_B_N;
    EXPECT_NEAR(f.norm(), 1.0, 1e-12);
    EXPECT_NEAR(std::acos(f.dot(design.rotors[i].direction_B.normalized())), 0.03, 1e-9);
  }
}

// Hover thrust (F u = [0 0 m g 0 0 0] about the design's centre) with the centre of mass at c:
// the net force is zero, so the centre of mass stays, and the torque about it is -c x (m g e_z),
// so from rest J domega/dt = -c x (m g e_z); the design's centre starts at initial.p_W.
TEST(ModelErrors, AnOffsetCentreOfMassTurnsAHoveringBody) {
  const Design design = reference_design("tognon_n7_optimised");
  PlantParams params = free_flight_params(design.rotor_count());
  params.initial.p_W = Eigen::Vector3d(0.5, -0.2, 1.0);
  params.initial.thrust_N = design.hover_thrust_N;
  params.com_offset_B_m = Eigen::Vector3d(0.01, -0.02, 0.005);
  Plant plant(design, params);
  plant.set_thrust_commands(design.hover_thrust_N);
  EXPECT_LT((plant.outputs().truth.p_W - params.initial.p_W).norm(), 1e-15);
  const double h = params.physics_step_s;
  ASSERT_EQ(plant.advance_to(h), PlantStatus::ok);
  const RigidBodyState& s = plant.outputs().truth;
  const Eigen::Vector3d weight_B(0.0, 0.0, design.mass_kg * design.gravity_mps2);
  const Eigen::Vector3d alpha =
      design.inertia_B_kgm2.inverse() * (-params.com_offset_B_m.cross(weight_B));
  EXPECT_LT((s.omega_B / h - alpha).norm(), 1e-6 * alpha.norm()) << s.omega_B.transpose() / h;
  // the centre of mass does not move in one step; the design's centre moves with the rotation
  const Eigen::Vector3d com_W = s.p_W + s.q_WB * params.com_offset_B_m;
  EXPECT_LT((com_W - (params.initial.p_W + params.com_offset_B_m)).norm(), 1e-9);
  const Eigen::Vector3d omega_W = s.q_WB * s.omega_B;
  EXPECT_LT((s.v_W + omega_W.cross(s.q_WB * params.com_offset_B_m)).norm(), 1e-9);
}

}  // namespace
}  // namespace aerowrench
