// Plant time: physics steps on the grid k physics_step_s counted with integers, a shorter part
// of a step where a communication step ends between two grid points, and steps whose count
// does not fit refused.
#include "aerowrench/plant/plant.hpp"
#include "plant_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace aerowrench;

namespace {

constexpr double kTau = 0.03;
constexpr double kDelay = 0.02;
constexpr double kCommandN = 10.0;

PlantParams lag_params(int rotors, MotorModel model = MotorModel::thrust) {
  PlantParams params;
  params.wall.enabled = false;
  params.motor_time_constant_s = kTau;
  params.motor_delay_s = kDelay;
  params.motor_model = model;
  params.initial.thrust_N = RotorVector::Zero(rotors);
  return params;
}

RotorVector command(int rotors) {
  RotorVector u = RotorVector::Zero(rotors);
  u[2] = kCommandN;
  return u;
}

// Rotor 3's thrust for the command applied from t = 0: delay, then the exact lag response of
// the thrust (MotorModel::thrust) or of the rotor speed (T = c_f omega^2, MotorModel::rotor_speed).
double lagged_thrust(double t) {
  const double since = t - kDelay;
  return since <= 0.0 ? 0.0 : kCommandN * (1.0 - std::exp(-since / kTau));
}
double speed_lagged_thrust(double t) {
  const double since = t - kDelay;
  const double rise = since <= 0.0 ? 0.0 : 1.0 - std::exp(-since / kTau);
  return kCommandN * rise * rise;  // c_f (omega_cmd rise)^2 with c_f omega_cmd^2 = kCommandN
}

}  // namespace

TEST(TimeStepping, AStepThatIsNotAMultipleEndsAtTheCommunicationPoint) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  Plant plant(design, lag_params(n));
  plant.set_thrust_commands(command(n));
  const double h = 1.5e-3;  // physics step 1 ms
  double last_v_z = 0.0;
  for (int k = 1; k <= 200; ++k) {
    ASSERT_EQ(plant.advance_to(k * h), PlantStatus::ok) << plant.error_message();
    EXPECT_NEAR(plant.time(), k * h, 1e-15) << "step " << k;
    EXPECT_NEAR(plant.outputs().thrust_N[2], lagged_thrust(k * h), 1e-9) << "step " << k;
    // Never frozen: the body keeps accelerating (it falls until the thrust builds up).
    EXPECT_NE(plant.outputs().truth.v_W.z(), last_v_z) << "step " << k;
    last_v_z = plant.outputs().truth.v_W.z();
  }
}

TEST(TimeStepping, AStepThatIsNotAMultipleEndsAtTheCommunicationPointWithTheSpeedLag) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  Plant plant(design, lag_params(n, MotorModel::rotor_speed));
  plant.set_thrust_commands(command(n));
  const double h = 1.5e-3;  // physics step 1 ms
  for (int k = 1; k <= 200; ++k) {
    ASSERT_EQ(plant.advance_to(k * h), PlantStatus::ok) << plant.error_message();
    EXPECT_NEAR(plant.outputs().thrust_N[2], speed_lagged_thrust(k * h), 1e-9) << "step " << k;
  }
}

TEST(TimeStepping, PartsOfAStepMatchTheWholeStepForConstantAcceleration) {
  // Free fall at zero thrust: v_z = -g t exactly whichever way [0, 3 ms] is cut.
  const Design design = test::reference_design("park_kim_table1");
  PlantParams params;
  params.wall.enabled = false;
  params.initial.thrust_N = RotorVector::Zero(design.rotor_count());
  Plant whole(design, params), parts(design, params);
  whole.set_thrust_commands(RotorVector::Zero(design.rotor_count()));
  parts.set_thrust_commands(RotorVector::Zero(design.rotor_count()));
  ASSERT_EQ(whole.advance_by(3e-3), PlantStatus::ok);
  for (const double h : {0.4e-3, 0.4e-3, 0.7e-3, 1.5e-3})
    ASSERT_EQ(parts.advance_by(h), PlantStatus::ok);
  EXPECT_NEAR(parts.time(), 3e-3, 1e-18);
  EXPECT_NEAR(whole.outputs().truth.v_W.z(), -design.gravity_mps2 * 3e-3, 1e-15);
  EXPECT_NEAR(parts.outputs().truth.v_W.z(), -design.gravity_mps2 * 3e-3, 1e-15);
}

TEST(TimeStepping, ASnapshotInsideAPhysicsStepResumesBitForBit) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  for (const MotorModel model : {MotorModel::thrust, MotorModel::rotor_speed}) {
    Plant a(design, lag_params(n, model)), b(design, lag_params(n, model));
    a.set_thrust_commands(command(n));
    ASSERT_EQ(a.advance_by(2.5e-3), PlantStatus::ok);
    b.restore_state(a.save_state());
    EXPECT_EQ(b.time(), a.time());
    for (int k = 0; k < 30; ++k) {
      ASSERT_EQ(a.advance_by(0.7e-3), PlantStatus::ok);
      ASSERT_EQ(b.advance_by(0.7e-3), PlantStatus::ok);
    }
    EXPECT_EQ(a.time(), b.time());
    EXPECT_EQ(a.outputs().truth.p_W, b.outputs().truth.p_W);
    EXPECT_EQ(a.outputs().thrust_N, b.outputs().thrust_N);
    EXPECT_EQ(a.outputs().rotor_speed_radps, b.outputs().rotor_speed_radps);
    PlantState bad = a.save_state();
    bad.open_step_s = 2e-3;  // more than a physics step
    EXPECT_THROW(b.restore_state(bad), PlantError);
  }
}

TEST(TimeStepping, StepsWhoseCountDoesNotFitAreRefused) {
  const Design design = test::reference_design("park_kim_table1");
  PlantParams params;
  params.wall.enabled = false;
  Plant plant(design, params);
  for (const double t : {1e16, 1e300}) {
    try {
      plant.advance_to(t);
      ADD_FAILURE() << "advance_to(" << t << ") accepted";
    } catch (const PlantError& error) {
      EXPECT_NE(std::string(error.what()).find("more than the 9007199254740992 the plant counts"),
                std::string::npos)
          << error.what();
    }
  }
  EXPECT_THROW(plant.advance_by(-1e-3), PlantError);
  EXPECT_THROW(plant.advance_by(std::nan("")), PlantError);
  EXPECT_EQ(plant.time(), 0.0);
  ASSERT_EQ(plant.advance_to(0.01), PlantStatus::ok);  // still usable
  EXPECT_NEAR(plant.time(), 0.01, 1e-15);
}
