// Closed loop with the test's own rigid body: Tognon's trajectory with the printed n = 7 design
// (Sec. VII), and Park & Kim's contact scenario against an ideal spring wall (Sec. IV-B), 1 kHz.
#include "aerowrench/controller/flight_controller.hpp"
#include "closed_loop_support.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>

namespace aerowrench::controller {
namespace {

constexpr double kTognonV = 9.9e-4;  // N/Hz^2, T = v f^2

struct TrackingFigures {
  double max_position_error_m = 0.0;
  double max_attitude_error_deg = 0.0;
  double peak_speed_hz = 0.0;
  double min_speed_hz = 1e9;
  int saturated_steps = 0;
};

TrackingFigures fly_tognon(AllocatorKind allocator) {
  const Design d = test::tognon_n7();
  FlightControllerParams p;
  p.controller = ControllerKind::kPose;
  p.allocator = allocator;
  p.reference.kind = ReferenceKind::kTognonTrajectory;
  FlightController fc(d, p);
  const Eigen::MatrixXd F = allocation_matrix(d);
  const test::RigidBody body = test::body_of(d);
  test::BodyState s;  // starts on the reference: origin, identity, at rest
  const double dt = 1e-3;
  const int steps = static_cast<int>(std::lround((p.reference.tognon.duration_s + 2.0) / dt));
  TrackingFigures fig;
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    const ControllerCommand cmd = fc.step(t, dt, test::sense(s));
    fig.max_position_error_m =
        std::max(fig.max_position_error_m, (cmd.reference.p_W - s.p_W).norm());
    fig.max_attitude_error_deg = std::max(
        fig.max_attitude_error_deg, cmd.reference.q_WB.angularDistance(s.q_WB) * 180.0 / M_PI);
    for (int i = 0; i < d.rotor_count(); ++i) {
      const double f_hz = std::sqrt(cmd.thrust_cmd_N[i] / kTognonV);
      fig.peak_speed_hz = std::max(fig.peak_speed_hz, f_hz);
      fig.min_speed_hz = std::min(fig.min_speed_hz, f_hz);
    }
    fig.saturated_steps += cmd.saturated;
    const Eigen::VectorXd u = cmd.thrust_cmd_N;
    s = body.step(s, Wrench(F * u), dt);  // the plant applies F u from the design, not the command
  }
  return fig;
}

void report(const char* name, const TrackingFigures& f) {
  std::printf(
      "[ figures  ] %s: max |p_d - p| = %.3g m, max attitude error = %.3g deg, rotor speed "
      "%.1f .. %.1f Hz (limits 16 .. 130 Hz), saturated steps = %d\n",
      name, f.max_position_error_m, f.max_attitude_error_deg, f.min_speed_hz, f.peak_speed_hz,
      f.saturated_steps);
  ::testing::Test::RecordProperty("max_position_error_m", std::to_string(f.max_position_error_m));
  ::testing::Test::RecordProperty("max_attitude_error_deg",
                                  std::to_string(f.max_attitude_error_deg));
  ::testing::Test::RecordProperty("peak_rotor_speed_hz", std::to_string(f.peak_speed_hz));
  ::testing::Test::RecordProperty("min_rotor_speed_hz", std::to_string(f.min_speed_hz));
}

// Tognon Sec. VII / Fig. 5 with the paper's allocation u° (Problem 2).
TEST(ClosedLoop, PoseControllerTracksTognonTrajectoryNullSpaceShift) {
  const TrackingFigures f = fly_tognon(AllocatorKind::kNullSpaceShift);
  report("tognon n7, null_space_shift", f);
  EXPECT_LT(f.max_position_error_m, 0.01);
  EXPECT_LT(f.max_attitude_error_deg, 1.0);
  EXPECT_GE(f.min_speed_hz, 16.0 - 1e-9);
  EXPECT_LE(f.peak_speed_hz, 130.0 + 1e-9);
  EXPECT_EQ(f.saturated_steps, 0);
}

TEST(ClosedLoop, PoseControllerTracksTognonTrajectoryBoundedMinNorm) {
  const TrackingFigures f = fly_tognon(AllocatorKind::kBoundedMinNorm);
  report("tognon n7, bounded_min_norm", f);
  EXPECT_LT(f.max_position_error_m, 0.01);
  EXPECT_LT(f.max_attitude_error_deg, 1.0);
  EXPECT_GE(f.min_speed_hz, 16.0 - 1e-9);
  EXPECT_LE(f.peak_speed_hz, 130.0 + 1e-9);
  EXPECT_EQ(f.saturated_steps, 0);
}

// Position error of one axis under eq. 18 with an exactly realised wrench: the linear system
// m x'' = -kp x - kd x' - ki int x, integrated here with fine RK4 (no controller code involved).
double linear_axis_response(double m, double kp, double kd, double ki, double x0, double t_end) {
  Eigen::Vector3d y(0.0, x0, 0.0);  // [int x, x, x']
  auto f = [&](const Eigen::Vector3d& v) {
    return Eigen::Vector3d(v[1], v[2], (-kp * v[1] - kd * v[2] - ki * v[0]) / m);
  };
  const double h = 1e-4;
  for (int k = 0; k < static_cast<int>(std::lround(t_end / h)); ++k) {
    const Eigen::Vector3d k1 = f(y), k2 = f(y + h / 2 * k1), k3 = f(y + h / 2 * k2),
                          k4 = f(y + h * k3);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return y[1];
}

// Feedback, not only feed-forward: from 0.2 m and 20 deg off the hover pose back to it. The
// translation follows the linear closed loop of eq. 18 (the slow pole, about -ki/kp, sets the tail).
TEST(ClosedLoop, PoseControllerRecoversFromAnOffset) {
  const Design d = test::tognon_n7();
  const FlightControllerParams p;
  FlightController fc(d, p);
  const Eigen::MatrixXd F = allocation_matrix(d);
  const test::RigidBody body = test::body_of(d);
  test::BodyState s;
  const Eigen::Vector3d p0(0.2, -0.1, 0.1);
  s.p_W = p0;
  s.q_WB = Eigen::AngleAxisd(20.0 * M_PI / 180.0, Eigen::Vector3d(1, 1, 0).normalized());
  const double dt = 1e-3;
  double attitude_at_8 = 0.0;
  Eigen::Vector3d p_at_8 = Eigen::Vector3d::Zero();
  for (int k = 0; k < 16000; ++k) {
    if (k == 8000) {
      p_at_8 = s.p_W;
      attitude_at_8 = s.q_WB.angularDistance(Eigen::Quaterniond::Identity()) * 180.0 / M_PI;
    }
    const ControllerCommand cmd = fc.step(k * dt, dt, test::sense(s));
    ASSERT_FALSE(cmd.saturated);
    const Eigen::VectorXd u = cmd.thrust_cmd_N;
    s = body.step(s, Wrench(F * u), dt);
  }
  const PoseGains& g = p.pose_gains;
  for (int axis = 0; axis < 3; ++axis) {
    const double expected = linear_axis_response(
        d.mass_kg, g.kp_position[axis], g.kd_position[axis], g.ki_position[axis], p0[axis], 8.0);
    // 1e-5 m: the controller samples at 1 kHz (zero-order hold), the reference is continuous.
    EXPECT_NEAR(p_at_8[axis], expected, 1e-5) << "axis " << axis;
  }
  const double attitude_at_16 =
      s.q_WB.angularDistance(Eigen::Quaterniond::Identity()) * 180.0 / M_PI;
  std::printf(
      "[ figures  ] recovery from 0.2 m / 20 deg: |p| = %.3g m at 8 s, %.3g m at 16 s; attitude "
      "%.3g deg at 8 s, %.3g deg at 16 s\n",
      p_at_8.norm(), s.p_W.norm(), attitude_at_8, attitude_at_16);
  EXPECT_LT(s.p_W.norm(), 1e-3);
  EXPECT_LT(attitude_at_8, 1.0);
  EXPECT_LT(attitude_at_16, 0.2 * attitude_at_8);
}

// Tognon technical report: a [2, 2, 2] N world force at d_7 from 2 s to 10 s during the trajectory is
// rejected by the integral action.
TEST(ClosedLoop, PoseControllerRejectsTheReportDisturbance) {
  const Design d = test::tognon_n7();
  FlightControllerParams p;
  p.reference.kind = ReferenceKind::kTognonTrajectory;
  FlightController fc(d, p);
  const Eigen::MatrixXd F = allocation_matrix(d);
  test::RigidBody body = test::body_of(d);
  double t = 0.0;
  body.contact_point_B = d.rotors[6].position_B_m;
  body.contact_force_W = [&t](const test::BodyState&) {
    return (t >= 2.0 && t < 10.0) ? Eigen::Vector3d(2, 2, 2) : Eigen::Vector3d::Zero();
  };
  test::BodyState s;
  const double dt = 1e-3;
  double peak = 0.0, at_10 = 0.0, after_25 = 0.0;
  for (int k = 0; k < 30000; ++k) {
    t = k * dt;
    const ControllerCommand cmd = fc.step(t, dt, test::sense(s));
    const double e = (cmd.reference.p_W - s.p_W).norm();
    if (t < 10.0) peak = std::max(peak, e);
    if (k == 9999) at_10 = e;
    if (t >= 25.0) after_25 = std::max(after_25, e);
    const Eigen::VectorXd u = cmd.thrust_cmd_N;
    s = body.step(s, Wrench(F * u), dt);
  }
  std::printf(
      "[ figures  ] tognon n7, [2, 2, 2] N at d_7 2..10 s: peak error %.3g m, at 10 s %.3g m, "
      "max after 25 s %.3g m\n",
      peak, at_10, after_25);
  // Without integral action the error would stay at |f| / kp = 3.46 N / 40 N/m = 0.087 m.
  EXPECT_LT(peak, 0.087);
  EXPECT_LT(at_10, 0.5 * peak);
  EXPECT_LT(after_25, 0.01);
}

struct ContactFigures {
  double force_at_25_N = 0.0;
  double max_force_error_hold_N = 0.0;  // |f_c - f_d| over 17..25 s
  double max_yz_error_m = 0.0;
  double max_attitude_error_deg = 0.0;
  int saturated_steps = 0;
  bool within_bounds = true;
  Wrench final_wrench_cmd_B = Wrench::Zero();
};

// Park & Kim Sec. IV-B: the tool (0.5 m along x_B) touches an ideal spring wall x = x_wall at t = 0;
// the hybrid controller ramps the contact force 5-15 s to contact_N along +x and holds it to 25 s.
ContactFigures push_wall(double contact_N) {
  const Design d = test::park_kim();
  FlightControllerParams p;
  p.controller = ControllerKind::kHybrid;
  p.allocator = AllocatorKind::kBoundedMinNorm;
  p.reference.kind = ReferenceKind::kContactProfile;
  p.reference.contact.p_W = Eigen::Vector3d(0, 0, 1);
  p.reference.contact.final_contact_wrench << contact_N, 0, 0, 0, 0, 0;
  FlightController fc(d, p);
  const Eigen::MatrixXd F = allocation_matrix(d);
  const double stiffness = 5000.0;  // N/m
  const Eigen::Vector3d tool_B = p.hybrid_gains.tool_offset_B_m;
  const double x_wall = p.reference.contact.p_W.x() + tool_B.x();
  test::RigidBody body = test::body_of(d);
  body.contact_point_B = tool_B;
  auto penetration = [&](const test::BodyState& s) {
    return std::max(0.0, (s.p_W + s.q_WB.toRotationMatrix() * tool_B).x() - x_wall);
  };
  body.contact_force_W = [&](const test::BodyState& s) {
    return Eigen::Vector3d(-stiffness * penetration(s), 0, 0);  // the wall pushes back
  };
  test::BodyState s;
  s.p_W = p.reference.contact.p_W;
  const double dt = 1e-3;
  ContactFigures fig;
  for (int k = 0; k <= 25000; ++k) {
    const double t = k * dt;
    ControllerSensors c = test::sense(s);
    // The sensor reads what the tool exerts on the wall, in body axes.
    const double contact_now_N = stiffness * penetration(s);
    c.ft_force_B = s.q_WB.toRotationMatrix().transpose() * Eigen::Vector3d(contact_now_N, 0, 0);
    const ControllerCommand cmd = fc.step(t, dt, c);
    if (t >= 17.0)
      fig.max_force_error_hold_N =
          std::max(fig.max_force_error_hold_N, std::abs(contact_now_N - contact_N));
    fig.force_at_25_N = contact_now_N;
    fig.max_yz_error_m =
        std::max(fig.max_yz_error_m, (s.p_W - p.reference.contact.p_W).tail<2>().norm());
    fig.max_attitude_error_deg =
        std::max(fig.max_attitude_error_deg,
                 s.q_WB.angularDistance(Eigen::Quaterniond::Identity()) * 180 / M_PI);
    fig.saturated_steps += cmd.saturated;
    for (int i = 0; i < d.rotor_count(); ++i)
      fig.within_bounds = fig.within_bounds && cmd.thrust_cmd_N[i] >= d.rotors[i].thrust_min_N &&
                          cmd.thrust_cmd_N[i] <= d.rotors[i].thrust_max_N;
    fig.final_wrench_cmd_B = cmd.wrench_cmd_B;
    const Eigen::VectorXd u = cmd.thrust_cmd_N;
    s = body.step(s, Wrench(F * u), dt);
  }
  const Wrench& w = fig.final_wrench_cmd_B;
  std::printf(
      "[ figures  ] park-kim hybrid, %.0f N: contact force at 25 s = %.4f N, max |f - f_d| over "
      "17..25 s = %.3g N, y/z error max %.3g m, attitude max %.3g deg, saturated steps %d, "
      "final body wrench [%.3f %.3f %.3f %.3f %.3f %.3f]\n",
      contact_N, fig.force_at_25_N, fig.max_force_error_hold_N, fig.max_yz_error_m,
      fig.max_attitude_error_deg, fig.saturated_steps, w[0], w[1], w[2], w[3], w[4], w[5]);
  return fig;
}

// Inside the available wrench set with margin: exact tracking, body wrench -> [f, 0, m g, 0, 0, 0].
TEST(ClosedLoop, HybridControllerReachesTheContactForceOnASpringWall) {
  const Design d = test::park_kim();
  const ContactFigures f = push_wall(40.0);
  EXPECT_NEAR(f.force_at_25_N, 40.0, 0.05);
  EXPECT_LT(f.max_force_error_hold_N, 0.1);
  EXPECT_LT(f.max_yz_error_m, 0.01);
  EXPECT_LT(f.max_attitude_error_deg, 1.0);
  EXPECT_EQ(f.saturated_steps, 0);
  EXPECT_TRUE(f.within_bounds);
  Wrench expected;
  expected << 40.0, 0.0, d.mass_kg * d.gravity_mps2, 0.0, 0.0, 0.0;
  EXPECT_LE((f.final_wrench_cmd_B - expected).cwiseAbs().maxCoeff(), 0.05);
}

// The paper's 45 N: with the printed 4-decimal Table I design, F^-1 [45, 0, m g, 0, 0, 0] needs
// u_2 = u_5 = 25.30977 N > 25.3095 N (the largest pure f_x with zero torque is 44.9994 N), so the
// target sits on the boundary of AW and the allocator saturates; the force still gets within 0.5 N
// and every rotor stays within its bounds.
TEST(ClosedLoop, HybridControllerPaperContactForceOnTheBoundaryOfAW) {
  const ContactFigures f = push_wall(45.0);
  EXPECT_LT(f.max_force_error_hold_N, 0.5);
  EXPECT_LT(f.max_attitude_error_deg, 1.0);
  EXPECT_TRUE(f.within_bounds);
}

}  // namespace
}  // namespace aerowrench::controller
