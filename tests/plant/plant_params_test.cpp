// Invalid parameters are rejected naming the parameter; divergence is an error state.
#include "aerowrench/plant/plant.hpp"
#include "plant_test_support.hpp"

#include <gtest/gtest.h>
#include <functional>
#include <limits>

namespace aerowrench {
namespace {

void expect_rejected(const std::function<void(PlantParams&)>& change, const std::string& name) {
  const Design design = test::reference_design("park_kim_table1");
  PlantParams params;
  change(params);
  try {
    Plant plant(design, params);
    ADD_FAILURE() << "accepted, expected an error naming " << name;
  } catch (const PlantError& error) {
    EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << error.what();
  }
}

TEST(PlantParams, InvalidParametersNameTheParameter) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_rejected([](PlantParams& p) { p.motor_time_constant_s = -0.01; }, "motor_time_constant_s");
  expect_rejected([](PlantParams& p) { p.motor_delay_s = -0.001; }, "motor_delay_s");
  expect_rejected([](PlantParams& p) { p.motor_delay_s = 11.0; }, "motor_delay_s");
  expect_rejected([](PlantParams& p) { p.physics_step_s = 0.0; }, "physics_step_s");
  expect_rejected([](PlantParams& p) { p.physics_step_s = -1e-3; }, "physics_step_s");
  expect_rejected([nan](PlantParams& p) { p.physics_step_s = nan; }, "physics_step_s");
  expect_rejected([](PlantParams& p) { p.wall.distance_m = 0.5; }, "tool.tip_offset_B_m");
  expect_rejected([](PlantParams& p) { p.wall.stiffness_Npm = 0.0; }, "wall.stiffness_Npm");
  expect_rejected([](PlantParams& p) { p.wall.damping_Nspm = -1.0; }, "wall.damping_Nspm");
  expect_rejected([](PlantParams& p) { p.wall.friction_coefficient = -0.1; },
                  "wall.friction_coefficient");
  expect_rejected([](PlantParams& p) { p.wall.normal_W.setZero(); }, "wall.normal_W");
  expect_rejected([](PlantParams& p) { p.tool.tip_radius_m = 0.0; }, "tool.tip_radius_m");
  expect_rejected([](PlantParams& p) { p.noise.position_sigma_m = -1.0; },
                  "noise.position_sigma_m");
  expect_rejected([](PlantParams& p) { p.noise.attitude_sigma_rad = -1.0; },
                  "noise.attitude_sigma_rad");
  expect_rejected([](PlantParams& p) { p.ft_sensor.filter_time_constant_s = -1.0; },
                  "ft_sensor.filter_time_constant_s");
  expect_rejected([](PlantParams& p) { p.initial.thrust_N = RotorVector::Zero(3); },
                  "initial.thrust_N");
  expect_rejected([nan](PlantParams& p) { p.initial.p_W.x() = nan; }, "initial.p_W");
  expect_rejected([](PlantParams& p) { p.initial.q_WB.coeffs().setZero(); }, "initial.q_WB");
  expect_rejected([](PlantParams& p) { p.limits.max_distance_m = 0.0; }, "limits.max_distance_m");
  expect_rejected([](PlantParams& p) { p.motor_model = static_cast<MotorModel>(-1); },
                  "motor_model");
  expect_rejected([](PlantParams& p) { p.mass_scale = 0.0; }, "mass_scale");
  expect_rejected([nan](PlantParams& p) { p.inertia_scale = nan; }, "inertia_scale");
  expect_rejected([](PlantParams& p) { p.com_offset_B_m = Eigen::Vector3d(0.8, 0.0, 0.7); },
                  "com_offset_B_m");
  expect_rejected([nan](PlantParams& p) { p.com_offset_B_m.z() = nan; }, "com_offset_B_m");
  expect_rejected([](PlantParams& p) { p.rotor_direction_error_rad = -1e-9; },
                  "rotor_direction_error_rad");
  expect_rejected([](PlantParams& p) { p.rotor_direction_error_rad = 1.6; },
                  "rotor_direction_error_rad");
}

TEST(PlantParams, ValidateStandaloneAndAccessors) {
  const Design design = test::reference_design("tognon_n7_paper");
  PlantParams params;
  params.motor_delay_s = 0.0034;
  EXPECT_NO_THROW(validate_plant_params(design, params));
  PlantParams bad = params;
  bad.motor_time_constant_s = -1.0;
  EXPECT_THROW(validate_plant_params(design, bad), PlantError);
  Plant plant(design, params);
  EXPECT_EQ(plant.rotor_count(), 7);
  EXPECT_EQ(plant.design().name, design.name);
  EXPECT_EQ(plant.params().motor_delay_s, 0.0034);
  EXPECT_DOUBLE_EQ(plant.motor_delay_s(), 0.003);
  EXPECT_EQ(plant.status(), PlantStatus::ok);
  EXPECT_TRUE(plant.error_message().empty());
  // Before the first step: the design's hover thrust, its wrench, no contact.
  EXPECT_EQ(plant.outputs().thrust_N, design.hover_thrust_N);
  EXPECT_LT((plant.outputs().body_force_B_N -
             Eigen::Vector3d(0.0, 0.0, design.mass_kg * design.gravity_mps2))
                .norm(),
            1e-2);
  EXPECT_FALSE(plant.outputs().in_contact);
}

TEST(PlantParams, ToolTipTouchingOrInsideTheWall) {
  const Design design = test::reference_design("park_kim_table1");
  PlantParams params;  // tip at 0.6 m, radius 0.02 m
  params.wall.distance_m = 0.62;
  EXPECT_NO_THROW(Plant(design, params));  // touching is allowed
  params.wall.distance_m = 0.619;
  EXPECT_THROW(Plant(design, params), PlantError);
  params.wall.enabled = false;
  EXPECT_NO_THROW(Plant(design, params));
  params.wall.enabled = true;
  params.tool.enabled = false;
  EXPECT_NO_THROW(Plant(design, params));
  // A yawed start turns the bar away from the wall.
  params.tool.enabled = true;
  params.initial.q_WB = Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ());
  EXPECT_NO_THROW(Plant(design, params));
}

TEST(PlantParams, DesignWithoutThrustCoefficientIsRejected) {
  Design design = test::reference_design("park_kim_table1");
  design.rotors[2].thrust_coefficient = 0.0;
  try {
    Plant plant(design, PlantParams{});
    ADD_FAILURE() << "accepted";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("rotors[2].thrust_coefficient"), std::string::npos)
        << error.what();
  }
}

TEST(PlantParams, BadCommandsAndTimes) {
  const Design design = test::reference_design("park_kim_table1");
  Plant plant(design, PlantParams{});
  EXPECT_THROW(plant.set_thrust_commands(RotorVector::Zero(5)), PlantError);
  RotorVector command = RotorVector::Zero(6);
  command[3] = std::numeric_limits<double>::infinity();
  try {
    plant.set_thrust_commands(command);
    ADD_FAILURE() << "accepted";
  } catch (const PlantError& error) {
    EXPECT_NE(std::string(error.what()).find("thrust command 4"), std::string::npos);
  }
  EXPECT_THROW(plant.advance_to(std::numeric_limits<double>::quiet_NaN()), PlantError);
  DisturbanceParams disturbance;
  disturbance.force_W_N.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(plant.set_disturbance(disturbance), PlantError);
  EXPECT_EQ(plant.advance_to(-1.0), PlantStatus::ok);  // the past: nothing to do
  EXPECT_EQ(plant.time(), 0.0);
}

TEST(PlantParams, TimeEndsExactlyAtTheTarget) {
  const Design design = test::reference_design("park_kim_table1");
  PlantParams params;
  params.wall.enabled = false;
  params.physics_step_s = 2e-3;
  Plant plant(design, params);
  plant.advance_to(0.0109);  // five physics steps and 0.9 ms of the sixth
  EXPECT_DOUBLE_EQ(plant.time(), 0.0109);
  plant.advance_to(0.012 - 1e-12);  // within 1e-6 step of the boundary
  EXPECT_DOUBLE_EQ(plant.time(), 0.012);
  plant.advance_to(1.0);
  EXPECT_DOUBLE_EQ(plant.time(), 1.0);
}

TEST(PlantParams, SnapshotOfAnotherDesignIsRejected) {
  Plant six(test::reference_design("park_kim_table1"), PlantParams{});
  Plant seven(test::reference_design("tognon_n7_paper"), PlantParams{});
  EXPECT_THROW(seven.restore_state(six.save_state()), PlantError);
  PlantParams delayed;
  delayed.motor_delay_s = 0.01;
  Plant six_delayed(test::reference_design("park_kim_table1"), delayed);
  EXPECT_THROW(six_delayed.restore_state(six.save_state()), PlantError);
}

TEST(Divergence, FarAwayIsAnErrorState) {
  const Design design = test::reference_design("park_kim_table1");
  PlantParams params;
  params.wall.enabled = false;
  params.initial.thrust_N = RotorVector::Zero(6);
  params.limits.max_distance_m = 0.05;  // free fall covers 0.05 m in 0.101 s
  Plant plant(design, params);
  EXPECT_EQ(plant.advance_to(1.0), PlantStatus::diverged);
  EXPECT_NE(plant.error_message().find("far away"), std::string::npos) << plant.error_message();
  const double stopped_at = plant.time();
  EXPECT_NEAR(stopped_at, std::sqrt(2.0 * 0.05 / design.gravity_mps2), 2e-3);
  EXPECT_EQ(plant.advance_to(2.0), PlantStatus::diverged);
  EXPECT_EQ(plant.time(), stopped_at);
}

// A parameter error points at the value it refused inside the params the caller passed, so
// that a host can name it (the FMU does); what() keeps the library's name.
TEST(PlantParams, ErrorsPointAtTheRefusedValue) {
  const Design design = test::reference_design("park_kim_table1");
  auto refused = [&](const PlantParams& params) -> PlantError {
    try {
      validate_plant_params(design, params);
    } catch (const PlantError& e) {
      return e;
    }
    ADD_FAILURE() << "accepted";
    return PlantError("none");
  };
  PlantParams p;
  p.motor_delay_s = -0.25;
  PlantError e = refused(p);
  EXPECT_EQ(e.field(), &p.motor_delay_s);
  EXPECT_EQ(e.reason(), " = -0.25 must be finite and >= 0");
  EXPECT_EQ(std::string(e.what()), "motor_delay_s = -0.25 must be finite and >= 0");
  p = PlantParams();
  p.initial.p_W[2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refused(p).field(), &p.initial.p_W[2]);
  p = PlantParams();
  p.wall.normal_W.setZero();
  e = refused(p);
  EXPECT_EQ(e.field(), p.wall.normal_W.data());
  EXPECT_EQ(e.field_count(), 3);
  p = PlantParams();
  p.wall.distance_m = 0.5;  // tip at 0.6 m, radius 0.02 m: 0.12 m inside
  e = refused(p);
  EXPECT_EQ(e.field(), p.tool.tip_offset_B_m.data());
  EXPECT_EQ(e.see_also(), &p.wall.distance_m);
  EXPECT_NE(std::string(e.what()).find("(see wall.distance_m)"), std::string::npos) << e.what();
  p = PlantParams();
  p.limits.max_penetration_m = 0.0;
  EXPECT_EQ(refused(p).field(), &p.limits.max_penetration_m);
  EXPECT_EQ(PlantError("misuse").field(), nullptr);
}

TEST(Divergence, TheExceededLimitIsNamedAndPointedAt) {
  const Design design = test::reference_design("park_kim_table1");
  PlantParams params;
  params.wall.enabled = false;
  params.initial.thrust_N = RotorVector::Zero(6);
  params.limits.max_distance_m = 0.05;
  Plant plant(design, params);
  EXPECT_EQ(plant.exceeded_limit(), nullptr);
  ASSERT_EQ(plant.advance_to(1.0), PlantStatus::diverged);
  EXPECT_EQ(plant.exceeded_limit(), &plant.params().limits.max_distance_m);
  const Divergence& d = plant.divergence();
  EXPECT_EQ(d.t_s, plant.time());
  EXPECT_EQ(d.reason.rfind("the body is far away: |p_W - p0| = ", 0), 0u) << d.reason;
  const std::string message = plant.error_message();
  EXPECT_EQ(message.rfind("plant diverged at t = ", 0), 0u) << message;
  const std::string tail = " s: " + d.reason + " limits.max_distance_m";
  ASSERT_GT(message.size(), tail.size());
  EXPECT_EQ(message.substr(message.size() - tail.size()), tail) << message;
  Plant copy(design, params);  // the divergence survives a saved state
  copy.restore_state(plant.save_state());
  EXPECT_EQ(copy.exceeded_limit(), &copy.params().limits.max_distance_m);
  EXPECT_EQ(copy.divergence().reason, d.reason);
}

TEST(Divergence, ContactExplosionIsAnErrorState) {
  const Design design = test::reference_design("park_kim_table1");
  Wrench push = Wrench::Zero();
  push[0] = 40.0;
  const Eigen::MatrixXd F = allocation_matrix(design);
  PlantParams params;
  params.wall.distance_m = 0.6 + 0.02 + 0.001;
  params.initial.thrust_N =
      test::exact_hover_thrust(design) + F.completeOrthogonalDecomposition().solve(push);
  params.limits.max_contact_force_N = 20.0;
  Plant plant(design, params);
  EXPECT_EQ(plant.advance_to(2.0), PlantStatus::diverged);
  EXPECT_NE(plant.error_message().find("contact explosion"), std::string::npos)
      << plant.error_message();
}

TEST(Divergence, SpinningUpIsAnErrorState) {
  const Design design = test::reference_design("park_kim_table1");
  PlantParams params;
  params.wall.enabled = false;
  params.initial.omega_B = Eigen::Vector3d(0.0, 0.0, 50.0);
  params.limits.max_angular_speed_radps = 40.0;
  Plant plant(design, params);
  EXPECT_EQ(plant.advance_to(0.01), PlantStatus::diverged);
  EXPECT_NE(plant.error_message().find("max_angular_speed_radps"), std::string::npos);
}

}  // namespace
}  // namespace aerowrench
