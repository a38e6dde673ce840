// Rotor faults: after each kind of fault the body wrench is F times the thrusts with the failed
// rotor's entry replaced (0, the stuck value, effectiveness x thrust); the timing, several
// faults in one run, the health output, save/restore, and the parameter checks.
#include "aerowrench/plant/rotor_faults.hpp"
#include "aerowrench/plant/plant.hpp"
#include "plant_test_support.hpp"

#include <gtest/gtest.h>
#include <functional>
#include <limits>
#include <string>

namespace aerowrench {
namespace {

constexpr double kStep = 1e-3;

Eigen::MatrixXd hand_matrix(const Design& design) {
  Eigen::MatrixXd F(6, design.rotor_count());
  for (int i = 0; i < design.rotor_count(); ++i) F.col(i) = test::hand_column(design.rotors[i]);
  return F;
}

Wrench body_wrench(const Plant& plant) {
  Wrench w;
  w << plant.outputs().body_force_B_N, plant.outputs().body_torque_B_Nm;
  return w;
}

RotorFault fault(int rotor, double start_s, RotorFaultKind kind, double stuck_thrust_N = 0.0,
                 double effectiveness = 1.0) {
  return RotorFault{rotor, start_s, kind, stuck_thrust_N, effectiveness};
}

struct Scenario {
  Design design = test::reference_design("park_kim_table1");
  PlantParams params;
  RotorVector u;
  Scenario() {
    params.wall.enabled = false;
    u = test::exact_hover_thrust(design);
    params.initial.thrust_N = u;
  }
  Plant plant() {
    Plant p(design, params);
    p.set_thrust_commands(u);
    return p;
  }
};

void expect_wrench(const Plant& plant, const Eigen::MatrixXd& F, const RotorVector& thrust_N) {
  const Wrench expected = F * thrust_N;
  EXPECT_LT((body_wrench(plant) - expected).norm(), 1e-12 * (1.0 + expected.norm()))
      << "at t = " << plant.time() << " s: " << body_wrench(plant).transpose() << " vs "
      << expected.transpose();
}

TEST(RotorFaults, EachKindGivesTheHealthyColumnsTimesTheThrusts) {
  struct Case {
    RotorFault fault;
    double thrust_N;  // the produced thrust of rotor 3
    double health;
  };
  Scenario run;
  const Eigen::MatrixXd F = hand_matrix(run.design);
  const double u3 = run.u[2];
  const double max_N = run.design.rotors[2].thrust_max_N;
  const Case cases[] = {
      {fault(3, 0.01, RotorFaultKind::stopped), 0.0, 0.0},
      {fault(3, 0.01, RotorFaultKind::stuck, 0.8 * max_N), 0.8 * max_N, 0.0},
      {fault(3, 0.01, RotorFaultKind::loss_of_effectiveness, 0.0, 0.35), 0.35 * u3, 0.35},
  };
  for (const Case& c : cases) {
    run.params.faults[1] = c.fault;
    Plant plant = run.plant();
    plant.advance_to(0.02);
    RotorVector thrust = run.u;
    thrust[2] = c.thrust_N;
    expect_wrench(plant, F, thrust);
    EXPECT_DOUBLE_EQ(plant.outputs().thrust_N[2], c.thrust_N);
    EXPECT_EQ(plant.outputs().rotor_health[2], c.health);
    EXPECT_EQ(plant.outputs().rotor_health[0], 1.0);
    const double c_f = run.design.rotors[2].thrust_coefficient;
    EXPECT_NEAR(plant.outputs().rotor_speed_radps[2], std::sqrt(c.thrust_N / c_f), 1e-9);
    EXPECT_EQ(plant.outputs().rotor_speed_radps[0], std::sqrt(run.u[0] / c_f));
  }
}

TEST(RotorFaults, LossOfEffectivenessScalesTheLaggedThrust) {
  Scenario run;
  run.params.motor_time_constant_s = 0.03;
  run.params.motor_delay_s = 0.005;
  run.params.faults[0] = fault(5, 0.0, RotorFaultKind::loss_of_effectiveness, 0.0, 0.6);
  const Eigen::MatrixXd F = hand_matrix(run.design);
  RotorDynamics reference(run.design, kStep, 0.03, 0.005, run.u);
  Plant plant = run.plant();
  const RotorVector command = 1.3 * run.u;
  plant.set_thrust_commands(command);
  for (int k = 0; k < 50; ++k) {
    RotorVector healthy = reference.step(command);
    healthy[4] *= 0.6;
    plant.advance_by(kStep);
    expect_wrench(plant, F, healthy);
  }
}

TEST(RotorFaults, AFaultActsFromTheFirstPhysicsStepAtOrAfterItsStart) {
  Scenario run;
  const Eigen::MatrixXd F = hand_matrix(run.design);
  RotorVector stopped = run.u;
  stopped[0] = 0.0;
  for (const double start_s : {0.010, 0.0095}) {
    run.params.faults[3] = fault(1, start_s, RotorFaultKind::stopped);
    Plant plant = run.plant();
    for (int k = 1; k <= 20; ++k) {
      plant.advance_by(kStep);  // the step [(k - 1) h, k h]
      const bool acted = (k - 1) * kStep >= start_s - 1e-9;
      expect_wrench(plant, F, acted ? stopped : run.u);
      EXPECT_EQ(plant.outputs().rotor_health[0], k * kStep >= start_s - 1e-9 ? 0.0 : 1.0)
          << "k = " << k << ", start " << start_s;
    }
  }
}

TEST(RotorFaults, SeveralFaultsInOneRunTheLatestOnARotorActs) {
  Scenario run;
  const Eigen::MatrixXd F = hand_matrix(run.design);
  run.params.faults = {fault(1, 0.005, RotorFaultKind::stopped),
                       fault(4, 0.010, RotorFaultKind::loss_of_effectiveness, 0.0, 0.5),
                       fault(4, 0.020, RotorFaultKind::stuck, 2.0),
                       fault(6, 0.015, RotorFaultKind::stuck, 1.5)};
  Plant plant = run.plant();
  struct Expected {
    double t_s;
    double thrust[6];
    double health[6];
  };
  const RotorVector& u = run.u;
  const Expected checks[] = {
      {0.004, {u[0], u[1], u[2], u[3], u[4], u[5]}, {1, 1, 1, 1, 1, 1}},
      {0.009, {0.0, u[1], u[2], u[3], u[4], u[5]}, {0, 1, 1, 1, 1, 1}},
      {0.014, {0.0, u[1], u[2], 0.5 * u[3], u[4], u[5]}, {0, 1, 1, 0.5, 1, 1}},
      {0.019, {0.0, u[1], u[2], 0.5 * u[3], u[4], 1.5}, {0, 1, 1, 0.5, 1, 0}},
      {0.030, {0.0, u[1], u[2], 2.0, u[4], 1.5}, {0, 1, 1, 0, 1, 0}},
  };
  for (const Expected& e : checks) {
    plant.advance_to(e.t_s);
    const RotorVector thrust = Eigen::Map<const Eigen::VectorXd>(e.thrust, 6);
    expect_wrench(plant, F, thrust);
    EXPECT_EQ(plant.outputs().rotor_health, (Eigen::Map<const Eigen::VectorXd>(e.health, 6)))
        << "t = " << e.t_s;
  }
}

TEST(RotorFaults, RestoringASnapshotBeforeTheFaultRepeatsTheRun) {
  Scenario run;
  run.params.faults[0] = fault(2, 0.012, RotorFaultKind::stopped);
  Plant plant = run.plant();
  plant.advance_to(0.008);
  const PlantState before = plant.save_state();
  plant.advance_to(0.03);
  const PlantOutputs first = plant.outputs();
  plant.restore_state(before);
  EXPECT_EQ(plant.outputs().rotor_health[1], 1.0);
  plant.advance_to(0.03);
  EXPECT_EQ(plant.outputs().rotor_health, first.rotor_health);
  EXPECT_EQ(plant.outputs().body_force_B_N, first.body_force_B_N);
  EXPECT_EQ(plant.outputs().truth.p_W, first.truth.p_W);
  EXPECT_EQ(first.rotor_health[1], 0.0);
}

void expect_rejected(const RotorFault& f, const std::string& text) {
  const Design design = test::reference_design("park_kim_table1");
  PlantParams params;
  params.faults[2] = f;
  try {
    Plant plant(design, params);
    ADD_FAILURE() << "accepted, expected an error with '" << text << "'";
  } catch (const PlantError& error) {
    EXPECT_NE(std::string(error.what()).find(text), std::string::npos) << error.what();
  }
}

TEST(RotorFaults, InvalidFaultsNameTheSlotAndField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(fault(7, 0.0, RotorFaultKind::stopped), "faults[2].rotor = 7 is not a rotor");
  expect_rejected(fault(-1, 0.0, RotorFaultKind::stopped), "faults[2].rotor = -1");
  expect_rejected(fault(1, 0.0, static_cast<RotorFaultKind>(4)), "faults[2].kind = 4");
  expect_rejected(fault(1, -0.5, RotorFaultKind::stopped), "faults[2].start_s = -0.5");
  expect_rejected(fault(1, nan, RotorFaultKind::stopped), "faults[2].start_s = nan");
  expect_rejected(fault(1, 0.0, RotorFaultKind::stuck, 30.0), "faults[2].stuck_thrust_N = 30 N");
  expect_rejected(fault(1, 0.0, RotorFaultKind::stuck, nan), "faults[2].stuck_thrust_N");
  expect_rejected(fault(1, 0.0, RotorFaultKind::loss_of_effectiveness, 0.0, 1.5),
                  "faults[2].effectiveness = 1.5 is not in [0, 1]");
  expect_rejected(fault(1, 0.0, RotorFaultKind::loss_of_effectiveness, 0.0, -0.1),
                  "faults[2].effectiveness");
}

TEST(RotorFaults, UnusedSlotsAndDefaultsLeaveEveryRotorHealthy) {
  Scenario run;
  run.params.faults[0] = fault(0, 0.0, RotorFaultKind::stopped);  // rotor 0: unused
  run.params.faults[1] = fault(2, 0.0, RotorFaultKind::none);
  Plant plant = run.plant();
  plant.advance_to(0.01);
  EXPECT_EQ(plant.outputs().rotor_health, RotorVector::Ones(6));
  expect_wrench(plant, hand_matrix(run.design), run.u);
}

}  // namespace
}  // namespace aerowrench
