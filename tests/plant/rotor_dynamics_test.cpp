// Rotor dynamics: first-order lag on thrust or on rotor speed, transport delay, thrust limits,
// rotor speed.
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

// The rotor-speed model's closed forms (Tognon tech. report Sec. D): omega(t) = omega_cmd +
// (omega0 - omega_cmd) exp(-t / tau), T = c_f omega^2.
double speed_response(double omega0, double omega_cmd, double t) {
  return omega_cmd + (omega0 - omega_cmd) * std::exp(-t / kTau);
}

// (1/h) int_{t0}^{t0+h} c_f omega(s)^2 ds by composite Simpson with 2000 intervals: an
// independent check of the closed-form step mean.
double simpson_mean_thrust(double c_f, double omega0, double omega_cmd, double t0, double h) {
  const int m = 2000;
  double sum = 0.0;
  for (int j = 0; j <= m; ++j) {
    const double w = speed_response(omega0, omega_cmd, t0 + h * j / m);
    const double weight = (j == 0 || j == m) ? 1.0 : (j % 2 == 1 ? 4.0 : 2.0);
    sum += weight * c_f * w * w;
  }
  return sum * (h / m) / 3.0 / h;
}

class BothModels : public ::testing::TestWithParam<MotorModel> {};

TEST(RotorDynamics, ThrustLagFollowsTheExponentialAndItsStepMean) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  RotorDynamics rotors(design, kStep, kTau, 0.0, RotorVector::Zero(n), MotorModel::thrust);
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

TEST_P(BothModels, IdealMotorIsImmediate) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  RotorDynamics rotors(design, kStep, 0.0, 0.0, RotorVector::Zero(n), GetParam());
  const RotorVector& mean = rotors.step(unit_command(n, 1, 7.5));
  EXPECT_EQ(mean[1], 7.5);
  EXPECT_EQ(rotors.thrust_N()[1], 7.5);
}

TEST_P(BothModels, DelayShiftsTheResponseByExactlyTheDelay) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  const RotorVector initial = RotorVector::Constant(n, 1.0);
  RotorDynamics plain(design, kStep, kTau, 0.0, initial, GetParam());
  RotorDynamics delayed(design, kStep, kTau, 0.025, initial, GetParam());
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

TEST(RotorDynamics, LimitsClipTheThrustLag) {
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

  RotorDynamics lagged(design, kStep, kTau, 0.0, RotorVector::Constant(n, min_N),
                       MotorModel::thrust);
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

TEST(RotorDynamics, PlantReportsLaggedDelayedThrustOfTheThrustModel) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  PlantParams params;
  params.wall.enabled = false;
  params.motor_time_constant_s = kTau;
  params.motor_delay_s = 0.02;
  params.motor_model = MotorModel::thrust;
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

TEST(RotorDynamics, SpeedLagFollowsTheExponentialOfOmegaAndThrustIsItsSquare) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  const double c_f = design.rotors[2].thrust_coefficient;
  const double start_N = 2.0, target_N = 10.0;
  const double omega0 = std::sqrt(start_N / c_f), omega_cmd = std::sqrt(target_N / c_f);
  RotorDynamics rotors(design, kStep, kTau, 0.0, RotorVector::Constant(n, start_N));
  ASSERT_EQ(rotors.model(), MotorModel::rotor_speed);  // the default
  for (int k = 1; k <= 300; ++k) {
    const RotorVector& mean = rotors.step(unit_command(n, 2, target_N));
    const double t = k * kStep;
    const double omega = speed_response(omega0, omega_cmd, t);
    EXPECT_NEAR(rotors.rotor_speed_radps()[2], omega, 1e-9 * omega_cmd) << "step " << k;
    EXPECT_NEAR(rotors.thrust_N()[2], c_f * omega * omega, 1e-11) << "step " << k;
    EXPECT_NEAR(mean[2], simpson_mean_thrust(c_f, omega0, omega_cmd, t - kStep, kStep), 1e-11)
        << "step " << k;
    // Rotor 0 is commanded 0 N: omega decays from omega0 towards 0.
    const double omega_off = speed_response(omega0, 0.0, t);
    EXPECT_NEAR(rotors.thrust_N()[0], c_f * omega_off * omega_off, 1e-11) << "step " << k;
  }
  // It is not the thrust lag: at t = tau the thrust lag is at 10 - 8 / e = 7.06 N, the speed
  // lag at ((1 - 1/e) sqrt(10) + sqrt(2) / e)^2 = 6.35 N (T grows as omega squared).
  RotorDynamics speed(design, kStep, kTau, 0.0, RotorVector::Constant(n, start_N));
  RotorDynamics thrust(design, kStep, kTau, 0.0, RotorVector::Constant(n, start_N),
                       MotorModel::thrust);
  for (int k = 1; k <= 30; ++k) {
    speed.step(unit_command(n, 2, target_N));
    thrust.step(unit_command(n, 2, target_N));
  }
  const double omega_tau = speed_response(omega0, omega_cmd, kTau);
  EXPECT_NEAR(speed.thrust_N()[2], c_f * omega_tau * omega_tau, 1e-11);
  EXPECT_NEAR(thrust.thrust_N()[2], target_N + (start_N - target_N) * std::exp(-1.0), 1e-11);
  EXPECT_NEAR(speed.thrust_N()[2], 6.346, 1e-3);
  EXPECT_NEAR(thrust.thrust_N()[2], 7.057, 1e-3);
}

TEST(RotorDynamics, SpeedLagTargetsTheClippedCommand) {
  const Design design = test::reference_design("tognon_n7_paper");
  const int n = design.rotor_count();
  const double c_f = design.rotors[0].thrust_coefficient;
  const double max_N = design.rotors[0].thrust_max_N;
  const double min_N = design.rotors[0].thrust_min_N;
  const double middle_N = 0.5 * (min_N + max_N);
  RotorDynamics rotors(design, kStep, kTau, 0.0, RotorVector::Constant(n, middle_N));
  RotorVector command = RotorVector::Constant(n, -3.0);
  command[0] = 100.0;
  const double omega0 = std::sqrt(middle_N / c_f);
  for (int k = 1; k <= 400; ++k) {
    rotors.step(command);
    // omega_cmd = sqrt(clip(100 N) / c_f): the thrust approaches max_N, never reaches it early.
    const double up = speed_response(omega0, std::sqrt(max_N / c_f), k * kStep);
    const double down = speed_response(omega0, std::sqrt(min_N / c_f), k * kStep);
    EXPECT_NEAR(rotors.thrust_N()[0], c_f * up * up, 1e-10) << "step " << k;
    EXPECT_NEAR(rotors.thrust_N()[1], c_f * down * down, 1e-10) << "step " << k;
    EXPECT_LE(rotors.thrust_N()[0], max_N);
    EXPECT_GE(rotors.thrust_N()[1], min_N);
  }
  EXPECT_LT(rotors.thrust_N()[0], max_N);  // 400 steps = 13.3 tau: still below by round-off
  EXPECT_NEAR(rotors.thrust_N()[0], max_N, 1e-4);
}

TEST_P(BothModels, PartsOfAStepEndWhereTheWholeStepEnds) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  const RotorVector initial = RotorVector::Constant(n, 3.0);
  RotorDynamics whole(design, kStep, kTau, 0.003, initial, GetParam());
  RotorDynamics parts(design, kStep, kTau, 0.003, initial, GetParam());
  for (int k = 0; k < 20; ++k) {
    const RotorVector command = RotorVector::Constant(n, 4.0 + 0.5 * k);
    const RotorVector whole_mean = whole.step(command);
    const RotorVector first = parts.step(command, 0.3 * kStep, false);
    const RotorVector second = parts.step(command, 0.7 * kStep, true);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(parts.thrust_N()[i], whole.thrust_N()[i], 1e-12) << "step " << k;
      EXPECT_NEAR(0.3 * first[i] + 0.7 * second[i], whole_mean[i], 1e-12) << "step " << k;
    }
  }
}

TEST(RotorDynamics, PartOfAStepOfTheSpeedLagHasTheClosedFormMean) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  const double c_f = design.rotors[1].thrust_coefficient;
  const double omega0 = std::sqrt(1.0 / c_f), omega_cmd = std::sqrt(12.0 / c_f);
  RotorDynamics rotors(design, kStep, kTau, 0.0, RotorVector::Constant(n, 1.0));
  const double part = 0.37 * kStep;
  const RotorVector& mean = rotors.step(RotorVector::Constant(n, 12.0), part, false);
  EXPECT_NEAR(mean[1], simpson_mean_thrust(c_f, omega0, omega_cmd, 0.0, part), 1e-11);
  const double omega = speed_response(omega0, omega_cmd, part);
  EXPECT_NEAR(rotors.thrust_N()[1], c_f * omega * omega, 1e-11);
}

TEST(RotorDynamics, BothModelsAgreeBitForBitWithoutLag) {
  const Design design = test::reference_design("tognon_n7_paper");
  const int n = design.rotor_count();
  const RotorVector initial = RotorVector::LinSpaced(n, -1.0, 20.0);
  for (const double delay_s : {0.0, 0.004}) {
    RotorDynamics speed(design, kStep, 0.0, delay_s, initial, MotorModel::rotor_speed);
    RotorDynamics thrust(design, kStep, 0.0, delay_s, initial, MotorModel::thrust);
    EXPECT_EQ(speed.thrust_N(), thrust.thrust_N());
    EXPECT_EQ(speed.rotor_speed_radps(), thrust.rotor_speed_radps());
    for (int k = 0; k < 50; ++k) {
      RotorVector command(n);
      for (int i = 0; i < n; ++i) command[i] = 25.0 * std::sin(0.3 * k + i) - 3.0;
      const bool ends = k % 3 != 1;
      const double dt = ends ? kStep : 0.4 * kStep;
      EXPECT_EQ(speed.step(command, dt, ends), thrust.step(command, dt, ends)) << "step " << k;
      EXPECT_EQ(speed.thrust_N(), thrust.thrust_N()) << "step " << k;
      EXPECT_EQ(speed.rotor_speed_radps(), thrust.rotor_speed_radps()) << "step " << k;
    }
  }
}

TEST(RotorDynamics, StateOfTheOtherModelIsRefused) {
  const Design design = test::reference_design("park_kim_table1");
  const RotorVector initial = RotorVector::Constant(design.rotor_count(), 3.0);
  RotorDynamics speed(design, kStep, kTau, 0.0, initial, MotorModel::rotor_speed);
  RotorDynamics thrust(design, kStep, kTau, 0.0, initial, MotorModel::thrust);
  EXPECT_EQ(speed.state().speed_radps.size(), design.rotor_count());
  EXPECT_EQ(thrust.state().speed_radps.size(), 0);
  try {
    speed.set_state(thrust.state());
    ADD_FAILURE() << "a thrust-model state was accepted by the speed model";
  } catch (const PlantError& error) {
    EXPECT_NE(std::string(error.what()).find("motor_model"), std::string::npos) << error.what();
  }
  EXPECT_THROW(thrust.set_state(speed.state()), PlantError);
}

TEST(RotorDynamics, UnknownMotorModelIsRefused) {
  const Design design = test::reference_design("park_kim_table1");
  const RotorVector initial = RotorVector::Zero(design.rotor_count());
  try {
    RotorDynamics rotors(design, kStep, kTau, 0.0, initial, static_cast<MotorModel>(2));
    ADD_FAILURE() << "motor model 2 was accepted";
  } catch (const PlantError& error) {
    EXPECT_EQ(std::string(error.what()),
              "motor_model = 2 is not a motor model (0 = rotor_speed, 1 = thrust)");
  }
}

TEST(RotorDynamics, PlantReportsLaggedDelayedThrustOfTheSpeedModel) {
  const Design design = test::reference_design("park_kim_table1");
  const int n = design.rotor_count();
  const double c_f = design.rotors[4].thrust_coefficient;
  PlantParams params;
  params.wall.enabled = false;
  params.motor_time_constant_s = kTau;
  params.motor_delay_s = 0.02;
  params.initial.thrust_N = RotorVector::Zero(n);
  Plant plant(design, params);
  plant.set_thrust_commands(unit_command(n, 4, 10.0));
  for (int k = 1; k <= 150; ++k) {
    ASSERT_EQ(plant.advance_to(k * kStep), PlantStatus::ok);
    const double t = k * kStep - 0.02;
    const double omega = t <= 0.0 ? 0.0 : speed_response(0.0, std::sqrt(10.0 / c_f), t);
    EXPECT_NEAR(plant.outputs().rotor_speed_radps[4], omega, 1e-9) << "step " << k;
    EXPECT_NEAR(plant.outputs().thrust_N[4], c_f * omega * omega, 1e-9) << "step " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(RotorDynamics, BothModels,
                         ::testing::Values(MotorModel::rotor_speed, MotorModel::thrust));

}  // namespace
}  // namespace aerowrench
