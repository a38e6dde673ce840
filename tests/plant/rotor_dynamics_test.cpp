// Rotor dynamics: first-order lag, transport delay, thrust limits, rotor speed.
#include "aerowrench/plant/rotor_dynamics.hpp"
#include "aerowrench/plant/plant.hpp"
#include "plant_test_support.hpp"

#include <gtest/gtest.h>
#include <cmath>

namespace aerowrench {
namespace {

constexpr double kStep = 1e-3;
constexpr double kTau = 0.03;

RotorVector unit_command(int n, int i, double value) {
  RotorVector u = RotorVector::Zero(n);
  u[i] = value;
  return u;
}

TEST(RotorDynamics, LagFollowsTheExponentialAndItsStepMean) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  RotorDynamics rotors(design, kStep, kTau, 0.0, RotorVector::Zero(n));
  const double target = 10.0;
  for (int k = 1; k <= 300; ++k) {
    const RotorVector& mean = rotors.step(unit_command(n, 2, target));
    const double t = k * kStep;
    EXPECT_LT(std::abs(rotors.thrust_N()[2] / target - (1.0 - std::exp(-t / kTau))), 1e-3);
    EXPECT_NEAR(rotors.thrust_N()[2], target * (1.0 - std::exp(-t / kTau)), 1e-12);
    // Mean over the step = (1/h) * integral of target (1 - exp(-s / tau)) ds over [t - h, t].
    const double integral =
        target * (kStep - kTau * (std::exp(-(t - kStep) / kTau) - std::exp(-t / kTau)));
    EXPECT_NEAR(mean[2], integral / kStep, 1e-12);
    EXPECT_EQ(rotors.thrust_N()[0], 0.0);
  }
}

TEST(RotorDynamics, IdealMotorIsImmediate) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  RotorDynamics rotors(design, kStep, 0.0, 0.0, RotorVector::Zero(n));
  const RotorVector& mean = rotors.step(unit_command(n, 1, 7.5));
  EXPECT_EQ(mean[1], 7.5);
  EXPECT_EQ(rotors.thrust_N()[1], 7.5);
}

TEST(RotorDynamics, DelayShiftsTheResponseByExactlyTheDelay) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  const RotorVector initial = RotorVector::Constant(n, 1.0);
  RotorDynamics plain(design, kStep, kTau, 0.0, initial);
  RotorDynamics delayed(design, kStep, kTau, 0.025, initial);
  ASSERT_EQ(delayed.delay_steps(), 25);
  std::vector<double> plain_response;
  for (int k = 1; k <= 200; ++k) {
    plain.step(unit_command(n, 0, 10.0));
    delayed.step(unit_command(n, 0, 10.0));
    plain_response.push_back(plain.thrust_N()[0]);
    if (k <= 25) {
      EXPECT_EQ(delayed.thrust_N()[0], 1.0) << "step " << k;  // still the initial command
    } else {
      EXPECT_EQ(delayed.thrust_N()[0], plain_response[k - 26]) << "step " << k;
    }
  }
}

TEST(RotorDynamics, DelayIsRoundedToWholeSteps) {
  const Design design = test::reference_design("park_kim_table1");
  const RotorVector zero = RotorVector::Zero(design.rotor_count());
  EXPECT_EQ(RotorDynamics(design, kStep, 0.0, 0.0024, zero).delay_steps(), 2);
  EXPECT_DOUBLE_EQ(RotorDynamics(design, kStep, 0.0, 0.0026, zero).delay_s(), 0.003);
  EXPECT_EQ(RotorDynamics(design, 0.002, 0.0, 0.07, zero).delay_steps(), 35);
}

TEST(RotorDynamics, LimitsClip) {
  const Design design = test::reference_design("tognon_n7_paper");
  const int n = design.rotor_count();
  const double max_N = design.rotors[0].thrust_max_N;
  const double min_N = design.rotors[0].thrust_min_N;
  RotorDynamics ideal(design, kStep, 0.0, 0.0, RotorVector::Zero(n));
  EXPECT_EQ(ideal.thrust_N()[3], min_N);  // the initial value is clipped too
  RotorVector command = RotorVector::Constant(n, -3.0);
  command[0] = 100.0;
  ideal.step(command);
  EXPECT_EQ(ideal.thrust_N()[0], max_N);
  EXPECT_EQ(ideal.thrust_N()[1], min_N);
  EXPECT_EQ(ideal.applied_thrust_N()[0], max_N);

  RotorDynamics lagged(design, kStep, kTau, 0.0, RotorVector::Constant(n, min_N));
  for (int k = 1; k <= 200; ++k) {
    lagged.step(command);
    const double unclipped = 100.0 + (min_N - 100.0) * std::exp(-k * kStep / kTau);
    EXPECT_NEAR(lagged.thrust_N()[0], std::min(unclipped, max_N), 1e-9) << "step " << k;
    EXPECT_EQ(lagged.thrust_N()[1], min_N);
  }
}

TEST(RotorDynamics, RotorSpeedFromThrustCoefficient) {
  const Design design = test::reference_design("tognon_n7_paper");
  const int n = design.rotor_count();
  RotorDynamics rotors(design, kStep, 0.0, 0.0, RotorVector::LinSpaced(n, 1.0, 7.0));
  const RotorVector omega = rotors.rotor_speed_radps();
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(design.rotors[i].thrust_coefficient * omega[i] * omega[i], 1.0 + i, 1e-12);
  }
  // Tognon: v = 9.9e-4 N/Hz^2, so 16.731 N is 130 Hz.
  RotorDynamics full(design, kStep, 0.0, 0.0, RotorVector::Constant(n, 16.731));
  EXPECT_NEAR(full.rotor_speed_radps()[0] / (2.0 * M_PI), 130.0, 1e-3);
}

TEST(RotorDynamics, PlantReportsLaggedDelayedThrust) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  PlantParams params;
  params.wall.enabled = false;
  params.motor_time_constant_s = kTau;
  params.motor_delay_s = 0.02;
  params.initial.thrust_N = RotorVector::Zero(n);
  Plant plant(design, params);
  EXPECT_DOUBLE_EQ(plant.motor_delay_s(), 0.02);
  plant.set_thrust_commands(unit_command(n, 4, 10.0));
  for (int k = 1; k <= 150; ++k) {
    ASSERT_EQ(plant.advance_to(k * kStep), PlantStatus::ok);
    const double t = k * kStep - 0.02;
    const double expected = t <= 0.0 ? 0.0 : 10.0 * (1.0 - std::exp(-t / kTau));
    EXPECT_NEAR(plant.outputs().thrust_N[4], expected, 1e-9) << "step " << k;
    EXPECT_NEAR(
        design.rotors[4].thrust_coefficient * std::pow(plant.outputs().rotor_speed_radps[4], 2),
        expected, 1e-9);
  }
}

}  // namespace
}  // namespace aerowrench
