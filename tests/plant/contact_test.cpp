// Wall, tool bar and force/torque sensor.
#include "aerowrench/plant/plant.hpp"
#include "aerowrench/plant/wall_contact.hpp"
#include "plant_test_support.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace aerowrench {
namespace {

TEST(WallContact, SoftnessFromSpringAndDamper) {
  // h k = 100, h k + c = 1100.
  const ContactSoftness soft = contact_softness(1e5, 1e3, 1e-3);
  EXPECT_NEAR(soft.erp, 1.0 / 11.0, 1e-15);
  EXPECT_NEAR(soft.cfm, 1.0 / 1100.0, 1e-18);
  const ContactSoftness stiff = contact_softness(1e5, 0.0, 1e-3);  // pure spring: ERP = 1
  EXPECT_EQ(stiff.erp, 1.0);
  EXPECT_NEAR(stiff.cfm, 1e-2, 1e-17);
}

TEST(WallContact, DefaultWallFacesMinusXAtTheDistance) {
  WallParams params;
  params.distance_m = 1.0;
  const Wall wall(params, Eigen::Vector3d(1.0, 2.0, 3.0));  // the plane x = 2
  EXPECT_EQ(wall.normal_W(), -Eigen::Vector3d::UnitX());
  EXPECT_DOUBLE_EQ(wall.signed_distance_m(Eigen::Vector3d(1.5, -7.0, 4.0)), 0.5);
  EXPECT_DOUBLE_EQ(wall.signed_distance_m(Eigen::Vector3d(2.25, 0.0, 0.0)), -0.25);

  params.normal_W = Eigen::Vector3d(1.0, 1.0, 0.0);  // normalised: (1, 1, 0) / sqrt 2
  params.distance_m = 2.0;
  const Wall tilted(params, Eigen::Vector3d::Zero());
  EXPECT_NEAR(tilted.signed_distance_m(Eigen::Vector3d::Zero()), 2.0, 1e-15);
  EXPECT_NEAR(tilted.signed_distance_m(Eigen::Vector3d(-std::sqrt(2.0), -std::sqrt(2.0), 5.0)), 0.0,
              1e-15);
}

TEST(WallContact, ToolWrenchByHand) {
  // Yawed 90 deg: the body x axis (the bar) is world +y; the wall pushes back along -y_W.
  const Eigen::Quaterniond q_WB(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d p_W(1.0, 0.0, 0.0);
  const ToolWrench on_axis =
      tool_wrench_B(q_WB, p_W, Eigen::Vector3d(1.0, 0.6, 0.0), Eigen::Vector3d(0.0, -45.0, 0.0));
  EXPECT_LT((on_axis.force_B_N - Eigen::Vector3d(45.0, 0.0, 0.0)).norm(), 1e-12);
  EXPECT_LT(on_axis.torque_B_Nm.norm(), 1e-12);
  // Contact 0.1 m above the bar: r_B = (0.6, 0, 0.1), tau = r_B x (45, 0, 0) = (0, 4.5, 0).
  const ToolWrench above =
      tool_wrench_B(q_WB, p_W, Eigen::Vector3d(1.0, 0.6, 0.1), Eigen::Vector3d(0.0, -45.0, 0.0));
  EXPECT_LT((above.torque_B_Nm - Eigen::Vector3d(0.0, 4.5, 0.0)).norm(), 1e-12);
}

// Park & Kim: hover thrust plus F^+ [F_push, 0, 0, 0, 0, 0] pushes the tool (tip at 0.6 m on
// the body x axis) into a wall 2 mm ahead of it.
TEST(WallContact, SensorReadsThePushForceAndTheContactDoesNotCreep) {
  const Design design = test::reference_design("park_kim_table1");
  const double push_N = 40.0;
  Wrench push = Wrench::Zero();
  push[0] = push_N;
  const Eigen::MatrixXd F = allocation_matrix(design);
  const RotorVector u =
      test::exact_hover_thrust(design) + F.completeOrthogonalDecomposition().solve(push);
  ASSERT_TRUE((u.array() >= design.thrust_min_N().array()).all() &&
              (u.array() <= design.thrust_max_N().array()).all())
      << u.transpose();

  PlantParams params;
  params.tool.tip_offset_B_m = Eigen::Vector3d(0.6, 0.0, 0.0);
  params.tool.tip_radius_m = 0.02;
  params.wall.distance_m = 0.6 + 0.02 + 0.002;
  params.wall.stiffness_Npm = 1e5;
  params.wall.damping_Nspm = 1e3;
  params.initial.p_W = Eigen::Vector3d(0.0, 0.0, 1.5);
  params.initial.thrust_N = u;
  Plant plant(design, params);
  ASSERT_EQ(plant.advance_to(0.01), PlantStatus::ok);
  EXPECT_FALSE(plant.outputs().in_contact);
  EXPECT_EQ(plant.outputs().ft_force_B_N.norm(), 0.0);

  ASSERT_EQ(plant.advance_to(1.0), PlantStatus::ok) << plant.error_message();
  const Eigen::Vector3d tip_at_1s = plant.outputs().tip_position_W_m;
  for (int k = 1; k <= 20; ++k) {
    ASSERT_EQ(plant.advance_to(1.0 + 0.1 * k), PlantStatus::ok) << plant.error_message();
    const PlantOutputs& out = plant.outputs();
    EXPECT_TRUE(out.in_contact);
    EXPECT_LT((out.ft_force_B_N - Eigen::Vector3d(push_N, 0.0, 0.0)).norm(), 0.01 * push_N)
        << out.ft_force_B_N.transpose();
    EXPECT_LT(out.ft_torque_B_Nm.norm(), 1e-3 * push_N);
    // The spring holds F_push at depth F_push / k (ERP/CFM mapping), within 1 %.
    EXPECT_NEAR(out.penetration_m, push_N / params.wall.stiffness_Npm, 0.01 * push_N / 1e5);
    EXPECT_LT((out.tip_position_W_m - tip_at_1s).norm(), 1e-6) << "creep at t = " << plant.time();
  }
}

// A configured pose: the wall as a floor (normal +z) 0.3 m + tip radius + 1 cm below the start,
// the tool pointing down. Unpowered, the drone lands on its tip: the sensor reads its weight,
// pressing down (-z in the body frame), and the spring holds it at depth m g / k.
TEST(WallContact, RestingOnAFloorWeighsTheDrone) {
  const Design design = test::reference_design("park_kim_table1");
  PlantParams params;
  params.tool.tip_offset_B_m = Eigen::Vector3d(0.0, 0.0, -0.3);
  params.wall.normal_W = Eigen::Vector3d::UnitZ();
  params.wall.distance_m = 0.3 + params.tool.tip_radius_m + 0.01;
  params.initial.p_W = Eigen::Vector3d(0.0, 0.0, 1.0);
  params.initial.thrust_N = RotorVector::Zero(design.rotor_count());
  Plant plant(design, params);
  ASSERT_EQ(plant.advance_to(2.0), PlantStatus::ok) << plant.error_message();
  const PlantOutputs& out = plant.outputs();
  const double weight_N = design.mass_kg * design.gravity_mps2;
  EXPECT_TRUE(out.in_contact);
  EXPECT_LT((out.ft_force_B_N - Eigen::Vector3d(0.0, 0.0, -weight_N)).norm(), 1e-3 * weight_N);
  EXPECT_LT(out.ft_torque_B_Nm.norm(), 1e-9);
  EXPECT_NEAR(out.penetration_m, weight_N / params.wall.stiffness_Npm, 1e-3 * weight_N / 1e5);
  EXPECT_NEAR(out.truth.p_W.z(), 1.0 - 0.01 - weight_N / params.wall.stiffness_Npm, 1e-6);
}

TEST(WallContact, DisabledWallIsNeverTouched) {
  const Design design = test::reference_design("park_kim_table1");
  PlantParams params;
  params.wall.enabled = false;
  params.initial.v_W = Eigen::Vector3d(2.0, 0.0, 0.0);
  params.initial.thrust_N = test::exact_hover_thrust(design);
  Plant plant(design, params);
  ASSERT_EQ(plant.advance_to(1.0), PlantStatus::ok);
  EXPECT_FALSE(plant.outputs().in_contact);
  EXPECT_NEAR(plant.outputs().truth.p_W.x(), 2.0, 1e-9);
}

TEST(WallContact, FrictionStopsSlidingAlongTheWall) {
  // The tip is pressed into the wall with 40 N and gets a 5 N sideways push at the contact: with
  // mu = 0.5 the friction (up to 20 N) holds it; with mu = 0 it slides.
  const Design design = test::reference_design("park_kim_table1");
  Wrench push = Wrench::Zero();
  push[0] = 40.0;
  const Eigen::MatrixXd F = allocation_matrix(design);
  const RotorVector u =
      test::exact_hover_thrust(design) + F.completeOrthogonalDecomposition().solve(push);
  for (const double mu : {0.5, 0.0}) {
    PlantParams params;
    params.wall.distance_m = 0.6 + 0.02 + 0.001;
    params.wall.friction_coefficient = mu;
    params.initial.thrust_N = u;
    const Eigen::Vector3d contact_B(0.6 + 0.02, 0.0, 0.0);  // no couple with the friction force
    params.disturbance = {Eigen::Vector3d(0.0, 5.0, 0.0), contact_B, 0.5, 1.5};
    Plant plant(design, params);
    ASSERT_EQ(plant.advance_to(0.5), PlantStatus::ok);
    const double y0 = plant.outputs().tip_position_W_m.y();
    ASSERT_EQ(plant.advance_to(1.0), PlantStatus::ok) << plant.error_message();
    const double slide = plant.outputs().tip_position_W_m.y() - y0;
    if (mu > 0.0) {
      EXPECT_LT(std::abs(slide), 1e-6);
    } else {
      EXPECT_GT(slide, 1e-2);
    }
  }
}

}  // namespace
}  // namespace aerowrench
