// FlightController::integrators() / set_integrators(): the documented layout ([int e_p; int e_R]
// for pose, [int e_f; int e_m] for hybrid) against hand-summed integrals and the control law, and
// a closed loop that a fresh controller continues bit for bit from a snapshot taken after 6 s.
#include "aerowrench/controller/error.hpp"
#include "aerowrench/controller/flight_controller.hpp"
#include "closed_loop_support.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace aerowrench::controller {
namespace {

// Constant errors: the integrators are the plain sums dt * e (below the anti-windup limits).
TEST(IntegratorState, LayoutMatchesTheIntegratedErrors) {
  const Design d = test::tognon_n7();
  const double dt = 0.002, angle = 0.05;
  const int steps = 40;
  ControllerSensors s;
  s.p_W = Eigen::Vector3d(0.1, -0.2, 0.05);  // hover reference at 0: e_p = -p
  s.q_WB = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ());
  s.ft_force_B = Eigen::Vector3d(2.0, 0.5, -1.0);
  s.ft_torque_B = Eigen::Vector3d(0.0, 0.3, 0.1);

  FlightController pose(d, FlightControllerParams());
  for (int k = 0; k < steps; ++k) pose.step(k * dt, dt, s);
  // e_R = 1/2 (R^T R_d - R_d^T R)^vee with R_d = I, R = R_z(angle): -sin(angle) e3.
  IntegratorState expected;
  expected << -steps * dt * s.p_W, 0.0, 0.0, -steps * dt * std::sin(angle);
  EXPECT_LE((pose.integrators() - expected).cwiseAbs().maxCoeff(), 1e-15) << pose.integrators();

  FlightControllerParams hp;
  hp.controller = ControllerKind::kHybrid;
  FlightController hybrid(d, hp);
  for (int k = 0; k < steps; ++k) hybrid.step(k * dt, dt, s);
  // Hover reference: f_d = tau_d = 0, so e_f = R f_c (world axes) and e_m = tau_c.
  const Eigen::Vector3d e_f = s.q_WB.toRotationMatrix() * s.ft_force_B;
  expected << steps * dt * e_f, steps * dt * s.ft_torque_B;
  EXPECT_LE((hybrid.integrators() - expected).cwiseAbs().maxCoeff(), 1e-14) << hybrid.integrators();
}

// Set integrators act through the gains: on the hover reference with zero errors and dt = 0 the
// pose law gives f_B = m g e3 + K_I,p x_p and tau_B = K_I,R x_R.
TEST(IntegratorState, SetIntegratorsEntersTheControlLaw) {
  const Design d = test::tognon_n7();
  const FlightControllerParams p;
  FlightController fc(d, p);
  IntegratorState x;
  x << 0.1, -0.2, 0.3, 0.05, -0.04, 0.02;
  fc.set_integrators(x);
  EXPECT_EQ(fc.integrators(), x);
  const ControllerCommand c = fc.step(0.0, 0.0, ControllerSensors());
  Wrench expected;
  expected << p.pose_gains.ki_position.cwiseProduct(x.head<3>()) +
                  d.mass_kg * d.gravity_mps2 * Eigen::Vector3d::UnitZ(),
      p.pose_gains.ki_attitude.cwiseProduct(x.tail<3>());
  EXPECT_LE((c.wrench_cmd_B - expected).cwiseAbs().maxCoeff(), 1e-12) << c.wrench_cmd_B;
  EXPECT_EQ(fc.integrators(), x);  // dt = 0 holds them
  fc.reset();
  EXPECT_EQ(fc.integrators(), IntegratorState::Zero());
}

TEST(IntegratorState, NonFiniteIntegratorsAreRejectedAndLeaveTheStateAlone) {
  FlightController fc(test::tognon_n7(), FlightControllerParams());
  IntegratorState x = IntegratorState::Constant(0.01);
  fc.set_integrators(x);
  IntegratorState bad = x;
  bad[4] = std::nan("");
  try {
    fc.set_integrators(bad);
    FAIL() << "NaN accepted";
  } catch (const ControllerError& e) {
    EXPECT_NE(std::string(e.what()).find("integrators"), std::string::npos) << e.what();
  }
  EXPECT_EQ(fc.integrators(), x);
}

// A saved state holds integrators within +-limit (the anti-windup clamp): one beyond is refused,
// naming it, the limit itself is accepted.
TEST(IntegratorState, IntegratorsBeyondTheirAntiWindupLimitAreRejected) {
  const FlightControllerParams p;
  FlightController fc(test::tognon_n7(), p);
  IntegratorState x = IntegratorState::Zero();
  x[1] = p.pose_gains.integral_limit_position[1];
  x[5] = -p.pose_gains.integral_limit_attitude[2];
  fc.set_integrators(x);
  EXPECT_EQ(fc.integrators(), x);
  for (const int i : {1, 5}) {
    IntegratorState beyond = x;
    beyond[i] *= 1.0 + 1e-12;
    try {
      fc.set_integrators(beyond);
      FAIL() << "entry " << i << " beyond its limit accepted";
    } catch (const ControllerError& e) {
      const std::string name = i == 1 ? "integral_position[1]" : "integral_attitude[2]";
      EXPECT_NE(std::string(e.what()).find(name + " = "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("anti-windup limit +-1.0"), std::string::npos)
          << e.what();
    }
    EXPECT_EQ(fc.integrators(), x);
  }
}

// An ideal spring wall x = x_m touched by the tool at tool_B; stiffness 0: no wall.
struct Wall {
  double stiffness_N_per_m = 0.0;
  double x_m = 0.0;
  Eigen::Vector3d tool_B = Eigen::Vector3d::Zero();
  // The force the tool exerts on the wall along +x_W.
  double force_N(const test::BodyState& s) const {
    const double x_tool = (s.p_W + s.q_WB.toRotationMatrix() * tool_B).x();
    return stiffness_N_per_m * std::max(0.0, x_tool - x_m);
  }
};

struct Loop {
  Design design;
  FlightControllerParams params;
  test::RigidBody body;
  test::BodyState start;
  Wall wall;

  ControllerSensors sense(const test::BodyState& s) const {
    ControllerSensors c = test::sense(s);
    c.ft_force_B = s.q_WB.toRotationMatrix().transpose() * Eigen::Vector3d(wall.force_N(s), 0, 0);
    return c;
  }
  // Steps k0 .. k1 - 1 at 1 kHz from s; returns the commands and leaves s at k1.
  std::vector<ControllerCommand> fly(FlightController& fc, test::BodyState& s, int k0,
                                     int k1) const {
    const Eigen::MatrixXd F = allocation_matrix(design);
    std::vector<ControllerCommand> out;
    for (int k = k0; k < k1; ++k) {
      out.push_back(fc.step(k * 1e-3, 1e-3, sense(s)));
      const Eigen::VectorXd u = out.back().thrust_cmd_N;
      s = body.step(s, Wrench(F * u), 1e-3);
    }
    return out;
  }
};

// Tognon's trajectory, started 0.1 m off, with a constant [1, -1, 0.5] N push at rotor 7.
Loop tognon_loop() {
  Loop l;
  l.design = test::tognon_n7();
  l.params.reference.kind = ReferenceKind::kTognonTrajectory;
  l.body = test::body_of(l.design);
  l.body.contact_point_B = l.design.rotors[6].position_B_m;
  l.body.contact_force_W = [](const test::BodyState&) { return Eigen::Vector3d(1.0, -1.0, 0.5); };
  l.start.p_W = Eigen::Vector3d(0.1, 0.0, -0.05);
  return l;
}

// Park & Kim's contact scenario (hybrid control, ramp from 5 s) against a 5000 N/m wall.
Loop contact_loop() {
  Loop l;
  l.design = test::park_kim();
  l.params.controller = ControllerKind::kHybrid;
  l.params.reference.kind = ReferenceKind::kContactProfile;
  l.params.reference.contact.p_W = Eigen::Vector3d(0, 0, 1);
  l.body = test::body_of(l.design);
  l.wall = Wall{5000.0, l.params.hybrid_gains.tool_offset_B_m.x(),
                l.params.hybrid_gains.tool_offset_B_m};
  l.body.contact_point_B = l.wall.tool_B;
  const Wall wall = l.wall;
  l.body.contact_force_W = [wall](const test::BodyState& s) {
    return Eigen::Vector3d(-wall.force_N(s), 0, 0);  // the wall pushes back
  };
  l.start.p_W = l.params.reference.contact.p_W;
  return l;
}

void expect_same(const std::vector<ControllerCommand>& a, const std::vector<ControllerCommand>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].thrust_cmd_N, b[k].thrust_cmd_N) << "step " << k;
    ASSERT_EQ(a[k].wrench_cmd_B, b[k].wrench_cmd_B) << "step " << k;
    ASSERT_EQ(a[k].wrench_alloc_B, b[k].wrench_alloc_B) << "step " << k;
    ASSERT_EQ(a[k].saturated, b[k].saturated) << "step " << k;
  }
}

// The snapshot at 6 s, put into a freshly built controller, continues the run for 1 s bit for bit;
// the fresh controller without it does not (the integrators carry the run's history).
void check_snapshot_reproduces(const Loop& l) {
  constexpr int kSave = 6000, kEnd = 7000;
  FlightController original(l.design, l.params);
  test::BodyState s = l.start;
  l.fly(original, s, 0, kSave);
  const IntegratorState snapshot = original.integrators();
  const test::BodyState s_saved = s;
  const std::vector<ControllerCommand> expected = l.fly(original, s, kSave, kEnd);

  FlightController restored(l.design, l.params);
  restored.set_integrators(snapshot);
  EXPECT_EQ(restored.integrators(), snapshot);
  s = s_saved;
  expect_same(l.fly(restored, s, kSave, kEnd), expected);
  EXPECT_EQ(restored.integrators(), original.integrators());

  FlightController fresh(l.design, l.params);
  s = s_saved;
  const std::vector<ControllerCommand> without = l.fly(fresh, s, kSave, kSave + 1);
  EXPECT_GT((without[0].wrench_cmd_B - expected[0].wrench_cmd_B).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(IntegratorState, SnapshotAfterSixSecondsReproducesThePoseRun) {
  check_snapshot_reproduces(tognon_loop());
}

TEST(IntegratorState, SnapshotAfterSixSecondsReproducesTheContactRun) {
  check_snapshot_reproduces(contact_loop());
}

}  // namespace
}  // namespace aerowrench::controller
