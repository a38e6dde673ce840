// Plant::restore_state refuses a snapshot no plant can have reached, naming the field, and
// leaves the plant as it was. The quaternion cases run in a child process: ODE aborts the
// process on a zero or NaN quaternion, which must show as a failure, not end the test run.
#include "aerowrench/plant/plant.hpp"
#include "plant_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <string>

namespace aerowrench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Fixture {
  Design design = test::reference_design("park_kim_table1");
  PlantParams params = make_params(design);
  Plant plant{design, params};
  PlantState good;

  static PlantParams make_params(const Design& design) {
    PlantParams p;
    p.wall.enabled = false;
    p.motor_time_constant_s = 0.02;
    p.motor_delay_s = 0.003;
    p.noise.position_sigma_m = 0.01;
    p.initial.thrust_N = test::exact_hover_thrust(design);
    return p;
  }
  Fixture() {
    plant.set_thrust_commands(test::exact_hover_thrust(design));
    if (plant.advance_by(0.05) != PlantStatus::ok) std::abort();
    good = plant.save_state();
  }
};

// The message of the PlantError restore_state throws for `edit` applied to a good snapshot,
// "" when it accepts it; the plant is unchanged after a refusal and still steps.
std::string refusal(const std::function<void(PlantState&)>& edit) {
  Fixture f;
  PlantState crafted = f.good;
  edit(crafted);
  try {
    f.plant.restore_state(crafted);
  } catch (const PlantError& e) {
    const PlantState after = f.plant.save_state();
    if (after.step_index != f.good.step_index || after.rotors.thrust_N != f.good.rotors.thrust_N) {
      return "changed the plant";
    }
    if (f.plant.advance_by(0.01) != PlantStatus::ok) return "left a plant that cannot step";
    return e.what();
  }
  return "";
}

// refusal() in a child process: the child exits 0 when the message contains `expected`.
void expect_refused(const std::function<void(PlantState&)>& edit, const std::string& expected) {
  EXPECT_EXIT(
      {
        const std::string message = refusal(edit);
        std::cerr << "message: " << message << "\n";
        std::exit(message.find(expected) != std::string::npos ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "")
      << expected;
}

void expect_in(const std::string& message, const std::string& expected) {
  EXPECT_NE(message.find(expected), std::string::npos)
      << "'" << message << "' lacks '" << expected << "'";
}

TEST(PlantStateChecks, TheIntactSnapshotIsAccepted) {
  EXPECT_EQ(refusal([](PlantState&) {}), "");
}

TEST(PlantStateChecks, ZeroNaNAndNonUnitQuaternionsAreRefused) {
  expect_refused(
      [](PlantState& s) {
        for (double& q : s.body_q_WB) q = 0.0;
      },
      "body_q_WB has norm 0, not 1");
  expect_refused([](PlantState& s) { s.body_q_WB[2] = kNaN; }, "body_q_WB[2] = nan is not finite");
  expect_refused([](PlantState& s) { s.body_q_WB[0] *= 1.001; }, "body_q_WB has norm 1.00");
  expect_refused([](PlantState& s) { s.outputs.truth.q_WB.coeffs().setZero(); },
                 "outputs.truth.q_WB has norm 0");
  expect_refused([](PlantState& s) { s.outputs.measured.q_WB.x() = kNaN; },
                 "outputs.measured.q_WB[0] = nan is not finite");
}

TEST(PlantStateChecks, ANonUnitQuaternionWithinTheToleranceIsAccepted) {
  EXPECT_EQ(refusal([](PlantState& s) {
              for (double& q : s.body_q_WB) q *= 1.0 + 1e-12;
            }),
            "");
}

TEST(PlantStateChecks, NonFinitePositionsVelocitiesAndRatesAreRefused) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  expect_in(refusal([&](PlantState& s) { s.body_p_W[1] = inf; }), "body_p_W[1] = inf");
  expect_in(refusal([](PlantState& s) { s.body_v_W[0] = kNaN; }), "body_v_W[0] = nan");
  expect_in(refusal([](PlantState& s) { s.body_omega_W[2] = kNaN; }), "body_omega_W[2] = nan");
  expect_in(refusal([](PlantState& s) { s.outputs.truth.v_W[2] = -inf; }),
            "outputs.truth.v_W[2] = -inf is not finite");
  expect_in(refusal([](PlantState& s) { s.command_N[0] = kNaN; }), "command_N[0] = nan");
  expect_in(refusal([](PlantState& s) { s.ft_sensor.torque_B_Nm[1] = kNaN; }),
            "ft_sensor.torque_B_Nm[1] = nan");
  expect_in(refusal([](PlantState& s) { s.outputs.penetration_m = kNaN; }),
            "outputs.penetration_m = nan");
}

TEST(PlantStateChecks, RotorThrustOutsideTheDesignLimitsAndNonFiniteCommandsAreRefused) {
  Fixture f;
  const double max_N = f.design.rotors[3].thrust_max_N, min_N = f.design.rotors[1].thrust_min_N;
  expect_in(refusal([&](PlantState& s) { s.rotors.thrust_N[3] = max_N + 1e-9; }),
            "rotor state: thrust_N[3] = 25.309500001 N is outside the rotor's "
            "limits [0, 25.3095] N");
  expect_in(refusal([&](PlantState& s) { s.rotors.thrust_N[1] = min_N - 1e-9; }),
            "thrust_N[1] = -1e-09 N is outside");
  EXPECT_EQ(refusal([&](PlantState& s) { s.rotors.thrust_N[3] = max_N; }), "");
  expect_in(refusal([](PlantState& s) { s.rotors.delay_line[4] = kNaN; }),
            "rotor state: delay_line[4] = nan is not finite");
}

TEST(PlantStateChecks, RotorSpeedOutsideTheDesignLimitsIsRefused) {
  Fixture f;
  ASSERT_EQ(f.params.motor_model, MotorModel::rotor_speed);
  const Rotor& rotor = f.design.rotors[2];
  const double w_max = std::sqrt(rotor.thrust_max_N / rotor.thrust_coefficient);
  expect_in(refusal([&](PlantState& s) { s.rotors.speed_radps[2] = w_max * (1.0 + 1e-6); }),
            "rotor state: speed_radps[2] = ");
  expect_in(refusal([&](PlantState& s) { s.rotors.speed_radps[2] = w_max * (1.0 + 1e-6); }),
            " rad/s is outside the rotor's limits [0, ");
  expect_in(refusal([](PlantState& s) { s.rotors.speed_radps[0] = -1.0; }),
            "speed_radps[0] = -1 rad/s is outside");
  expect_in(refusal([](PlantState& s) { s.rotors.speed_radps[5] = kNaN; }),
            "speed_radps[5] = nan rad/s is outside");
  EXPECT_EQ(refusal([&](PlantState& s) { s.rotors.speed_radps[2] = w_max; }), "");
}

TEST(PlantStateChecks, RingBufferHeadOutsideTheDelayLineIsRefused) {
  for (const int head : {-1, 3, 1000}) {
    SCOPED_TRACE(head);
    expect_in(refusal([&](PlantState& s) { s.rotors.delay_head = head; }),
              "rotor state does not fit this plant");
  }
  EXPECT_EQ(refusal([](PlantState& s) { s.rotors.delay_head = 2; }), "");  // 3 steps: 0..2
}

TEST(PlantStateChecks, UnreachableRandomStatusAndDisturbanceAreRefused) {
  expect_in(refusal([](PlantState& s) {
              s.random.s = {0, 0, 0, 0};
            }),
            "random.s is all zero, a state xoshiro256** never reaches");
  expect_in(refusal([](PlantState& s) { s.random.spare_normal = kNaN; }),
            "random.spare_normal = nan");
  expect_in(refusal([](PlantState& s) { s.status = static_cast<PlantStatus>(77); }),
            "status 77 is not a PlantStatus");
  expect_in(refusal([](PlantState& s) {
              s.disturbance.start_s = 2.0;
              s.disturbance.end_s = 1.0;
            }),
            "disturbance.end_s is before disturbance.start_s");
  expect_in(refusal([](PlantState& s) { s.divergence.t_s = kNaN; }),
            "divergence.t_s = nan is not finite");
}

}  // namespace
}  // namespace aerowrench
