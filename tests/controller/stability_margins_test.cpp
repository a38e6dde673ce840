// Stability margins against hand-derived single-axis loops (crossover and Routh-Hurwitz), against
// simulations of the linear loop and of the vehicle (controller + rigid body) just below and just
// above each margin, and the vehicle's margins against its decoupled axes.
#include "aerowrench/controller/stability_margins.hpp"
#include "aerowrench/controller/error.hpp"
#include "closed_loop_support.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <limits>

namespace aerowrench::controller {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// J theta'' = u, u = -(kp theta + kd theta' + ki int theta) at the interface.
InterfaceLoop single_axis(double J, double kp, double kd, double ki) {
  InterfaceLoop loop;
  const int n = ki > 0.0 ? 3 : 2;  // [theta, theta', int theta]
  loop.A = Eigen::MatrixXd::Zero(n, n);
  loop.A(0, 1) = 1.0;
  if (ki > 0.0) loop.A(2, 0) = 1.0;
  loop.B = Eigen::MatrixXd::Zero(n, 1);
  loop.B(1, 0) = 1.0 / J;
  loop.C = Eigen::MatrixXd::Zero(1, n);
  loop.C(0, 0) = -kp;
  loop.C(0, 1) = -kd;
  if (ki > 0.0) loop.C(0, 2) = -ki;
  loop.channels = {"u"};
  loop.loops = {"attitude"};
  return loop;
}

// Gain crossover of the PID loop |kp + j (kd w - ki / w)| = J w^2, by bisection (the left side
// minus the right side falls from +inf to -inf once), and its phase margin.
struct Crossover {
  double omega, phase_margin, delay_margin;
};
Crossover pid_crossover(double J, double kp, double kd, double ki) {
  auto f = [&](double w) { return std::hypot(kp, kd * w - ki / w) - J * w * w; };
  double lo = 1e-3, hi = 1e4;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? lo : hi) = mid;
  }
  const double w = 0.5 * (lo + hi);
  const double pm = std::atan2(kd * w - ki / w, kp);
  return {w, pm, pm / w};
}

// Routh-Hurwitz on J tau s^4 + J s^3 + kd s^2 + kp s + ki (ki = 0: J tau s^3 + J s^2 + kd s + kp):
// a3 a2 - a4 a1 > 0 and (a3 a2 - a4 a1) a1 > a3^2 a0, i.e. tau < (kd - J ki / kp) / kp;
// without ki, a2 a1 > a3 a0: J kd > J tau kp, tau < kd / kp.
double routh_lag_limit(double J, double kp, double kd, double ki) {
  return (kd - J * ki / kp) / kp;
}

// Peak |theta| over the last fifth over the peak over the second fifth (the first holds the
// transient of the initial condition) of a simulation of the single-axis loop with lag tau and
// delay T (explicit Euler, dt = 1e-5 s).
double growth(double J, double kp, double kd, double ki, double tau, double T, double t_end) {
  const double dt = 1e-5;
  const int steps = static_cast<int>(t_end / dt);
  std::deque<double> line(static_cast<size_t>(std::lround(T / dt)) + 1, 0.0);
  double theta = 0.01, rate = 0.0, integral = 0.0, u = 0.0;
  double first = 0.0, last = 0.0;
  for (int k = 0; k < steps; ++k) {
    line.push_back(-(kp * theta + kd * rate + ki * integral));
    const double delayed = line.front();
    line.pop_front();
    u = tau > 0.0 ? u + dt * (delayed - u) / tau : delayed;
    theta += dt * rate;
    rate += dt * u / J;
    integral += dt * theta;
    if (k >= steps / 5 && k < 2 * steps / 5) first = std::max(first, std::abs(theta));
    if (k >= 4 * steps / 5) last = std::max(last, std::abs(theta));
  }
  return last / first;
}

TEST(StabilityMargins, SingleAxisPdDelayMarginIsPhaseMarginOverCrossover) {
  const double J = 0.03, kp = 4.0, kd = 1.0;
  // J^2 w^4 = kp^2 + kd^2 w^2: w^2 = (kd^2 + sqrt(kd^4 + 4 J^2 kp^2)) / (2 J^2).
  const double wc =
      std::sqrt((kd * kd + std::sqrt(std::pow(kd, 4) + 4 * J * J * kp * kp)) / (2 * J * J));
  const double pm = std::atan2(kd * wc, kp);
  const StabilityMargins m = interface_margins(single_axis(J, kp, kd, 0.0));
  ASSERT_TRUE(m.stable);
  EXPECT_NEAR(m.delay_crossover_radps, wc, 1e-6 * wc);
  EXPECT_NEAR(m.delay_margin_s, pm / wc, 1e-8);
  EXPECT_NEAR(m.delay_margin_s, 0.0433, 5e-4);
  ASSERT_EQ(m.loops.size(), 1u);
  EXPECT_NEAR(m.loops[0].crossover_radps, wc, 1e-6 * wc);
  EXPECT_NEAR(m.loops[0].phase_margin_rad, pm, 1e-8);
  EXPECT_NEAR(m.loops[0].delay_margin_s, pm / wc, 1e-8);
  EXPECT_EQ(m.loops[0].gain_margin_upper, kInf);  // phase stays above -180 deg
  EXPECT_EQ(m.loops[0].gain_margin_lower, 0.0);
}

TEST(StabilityMargins, SingleAxisPdLagMarginIsRouthLimit) {
  const double J = 0.03, kp = 4.0, kd = 1.0;
  const StabilityMargins m = interface_margins(single_axis(J, kp, kd, 0.0));
  EXPECT_NEAR(m.lag_margin_s, kd / kp, 1e-9);
  // At the limit the cubic has roots +-j sqrt(kp / J).
  EXPECT_NEAR(m.lag_crossover_radps, std::sqrt(kp / J), 1e-6);
}

TEST(StabilityMargins, SingleAxisPidMarginsMatchCrossoverAndRouth) {
  const double J = 0.03, kp = 4.0, kd = 1.0, ki = 1.0;
  const Crossover c = pid_crossover(J, kp, kd, ki);
  const StabilityMargins m = interface_margins(single_axis(J, kp, kd, ki));
  ASSERT_TRUE(m.stable);
  EXPECT_NEAR(m.delay_margin_s, c.delay_margin, 1e-8);
  EXPECT_NEAR(m.delay_margin_s, 0.043, 5e-4);  // the outside check's figure
  EXPECT_NEAR(m.lag_margin_s, routh_lag_limit(J, kp, kd, ki), 1e-9);
  EXPECT_NEAR(m.lag_margin_s, 0.248, 5e-4);
  // The integral action makes the phase fall below -180 deg at low frequency: a lower gain margin.
  // There L = (kp s + kd s^2 + ki) / (J s^3) is real: kd w^2 = ki, |L| = kp w / (J w^3).
  const double w180 = std::sqrt(ki / kd);
  EXPECT_NEAR(m.loops[0].gain_margin_lower, J * w180 * w180 / kp, 1e-8);
  EXPECT_EQ(m.loops[0].gain_margin_upper, kInf);
}

TEST(StabilityMargins, LinearSimulationIsStableJustBelowAndUnstableJustAboveEachMargin) {
  const double J = 0.03, kp = 4.0, kd = 1.0, ki = 1.0;
  const StabilityMargins m = interface_margins(single_axis(J, kp, kd, ki));
  EXPECT_LT(growth(J, kp, kd, ki, 0.0, 0.97 * m.delay_margin_s, 8.0), 1.0);
  EXPECT_GT(growth(J, kp, kd, ki, 0.0, 1.03 * m.delay_margin_s, 8.0), 1.0);
  EXPECT_LT(growth(J, kp, kd, ki, 0.97 * m.lag_margin_s, 0.0, 20.0), 1.0);
  EXPECT_GT(growth(J, kp, kd, ki, 1.03 * m.lag_margin_s, 0.0, 20.0), 1.0);
}

TEST(StabilityMargins, DelayMarginWithANominalLagIsSmaller) {
  const double J = 0.03, kp = 4.0, kd = 1.0, ki = 1.0;
  MarginOptions with_lag;
  with_lag.motor_time_constant_s = 0.03;
  const StabilityMargins m = interface_margins(single_axis(J, kp, kd, ki), with_lag);
  // Simulated: the delay margin found with the lag in the loop is where the loop turns unstable.
  EXPECT_LT(growth(J, kp, kd, ki, 0.03, 0.97 * m.delay_margin_s, 10.0), 1.0);
  EXPECT_GT(growth(J, kp, kd, ki, 0.03, 1.03 * m.delay_margin_s, 10.0), 1.0);
  EXPECT_LT(m.delay_margin_s, interface_margins(single_axis(J, kp, kd, ki)).delay_margin_s);
}

TEST(StabilityMargins, UnstableLoopHasNoMargins) {
  const StabilityMargins m = interface_margins(single_axis(0.03, 4.0, -1.0, 0.0));
  EXPECT_FALSE(m.stable);
  EXPECT_EQ(m.delay_margin_s, 0.0);
  EXPECT_EQ(m.lag_margin_s, 0.0);
  // Beyond its delay margin the nominal loop is unstable too.
  MarginOptions late;
  late.delay_s = 0.05;
  EXPECT_FALSE(interface_margins(single_axis(0.03, 4.0, 1.0, 1.0), late).stable);
}

TEST(StabilityMargins, VehicleAtDefaultGainsIsLimitedByItsAttitudeLoop) {
  const Design d = aerowrench::test::reference_design("tognon_n7_optimised");
  FlightControllerParams p;
  p.allocator = AllocatorKind::kNullSpaceShift;
  const PoseGains g;
  const StabilityMargins m = stability_margins(d, p);
  ASSERT_TRUE(m.stable);
  // Attitude and translation decouple at hover (the attitude -> force coupling through R^T
  // cancels without delay and only drives the translation with one), so the vehicle's margins are
  // the smaller of the single-axis margins of J = 0.03 and m = 1.3.
  const Crossover att =
      pid_crossover(0.03, g.kp_attitude.x(), g.kd_attitude.x(), g.ki_attitude.x());
  const Crossover pos = pid_crossover(1.3, g.kp_position.x(), g.kd_position.x(), g.ki_position.x());
  EXPECT_NEAR(m.delay_margin_s, std::min(att.delay_margin, pos.delay_margin), 1e-6);
  EXPECT_EQ(m.delay_limiting_channel.rfind("tau_B", 0), 0u) << m.delay_limiting_channel;
  EXPECT_EQ(m.lag_limiting_channel.rfind("tau_B", 0), 0u) << m.lag_limiting_channel;
  EXPECT_NEAR(
      m.lag_margin_s,
      std::min(routh_lag_limit(0.03, g.kp_attitude.x(), g.kd_attitude.x(), g.ki_attitude.x()),
               routh_lag_limit(1.3, g.kp_position.x(), g.kd_position.x(), g.ki_position.x())),
      1e-6);
  ASSERT_EQ(m.loops.size(), 6u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(m.loops[i].loop, "position");
    EXPECT_NEAR(m.loops[i].phase_margin_rad, pos.phase_margin, 1e-6);
    EXPECT_NEAR(m.loops[i].crossover_radps, pos.omega, 1e-5 * pos.omega);
    EXPECT_EQ(m.loops[3 + i].loop, "attitude");
    EXPECT_NEAR(m.loops[3 + i].phase_margin_rad, att.phase_margin, 1e-6);
    EXPECT_NEAR(m.loops[3 + i].delay_margin_s, att.delay_margin, 1e-6);
  }
}

TEST(StabilityMargins, HoverAttitudeDoesNotChangeTheMarginsOfAnIsotropicVehicle) {
  // The omniplus design hovers on its side; with J = 0.03 I and the gains equal on every axis the
  // decoupled loops are the same, only the gravity coupling term rotates.
  const Design d = aerowrench::test::reference_design("tognon_n7_optimised");
  FlightControllerParams p;
  p.allocator = AllocatorKind::kNullSpaceShift;
  const StabilityMargins upright = interface_margins(linearise_hover(d, p));
  const StabilityMargins side = interface_margins(linearise_hover(
      d, p, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))));
  ASSERT_TRUE(side.stable);
  EXPECT_NEAR(side.delay_margin_s, upright.delay_margin_s, 1e-6);
  EXPECT_NEAR(side.lag_margin_s, upright.lag_margin_s, 1e-6);
}

TEST(StabilityMargins, IntegratorsWithoutGainAreLeftOut) {
  const Design d = aerowrench::test::reference_design("tognon_n7_optimised");
  FlightControllerParams p;
  p.allocator = AllocatorKind::kNullSpaceShift;
  p.pose_gains.ki_attitude.setZero();
  p.pose_gains.integral_limit_position.setZero();
  const InterfaceLoop loop = linearise_hover(d, p);
  EXPECT_EQ(loop.A.rows(), 12);
  const StabilityMargins m = interface_margins(loop);
  EXPECT_NEAR(m.lag_margin_s, 0.25, 1e-6);  // kd / kp of the PD attitude loop
}

// The vehicle (FlightController at 1 kHz + rigid body + the same lag or delay on every rotor)
// from a 0.005 rad tilt: the attitude error's peak over the last 2 s over that tilt (an unstable
// mode grows until the thrust bounds hold it, a stable one decays).
double vehicle_growth(double tau, double T, double t_end) {
  const Design d = aerowrench::test::reference_design("tognon_n7_optimised");
  FlightControllerParams p;
  p.allocator = AllocatorKind::kNullSpaceShift;
  FlightController fc(d, p);
  const test::RigidBody body = test::body_of(d);
  const AllocationMatrix F = allocation_matrix(d);
  const double dt = 1e-3, first = 0.005;
  test::BodyState s;
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(first, Eigen::Vector3d::UnitX()));
  std::deque<RotorVector> line(static_cast<size_t>(std::lround(T / dt)) + 1,
                               fc.step(0.0, 0.0, test::sense(test::BodyState())).thrust_cmd_N);
  RotorVector u = line.front();
  double last = 0.0;
  const int steps = static_cast<int>(t_end / dt);
  for (int k = 0; k < steps; ++k) {
    line.push_back(fc.step(k * dt, dt, test::sense(s)).thrust_cmd_N);
    const RotorVector delayed = line.front();
    line.pop_front();
    u = tau > 0.0 ? RotorVector(delayed + (u - delayed) * std::exp(-dt / tau)) : delayed;
    s = body.step(s, Wrench(F * u), dt);
    const double angle = Eigen::AngleAxisd(s.q_WB.normalized()).angle();
    if (k * dt >= t_end - 2.0) last = std::max(last, angle);
  }
  return last / first;
}

TEST(StabilityMargins, VehicleSimulationIsStableJustBelowAndUnstableJustAboveEachMargin) {
  const Design d = aerowrench::test::reference_design("tognon_n7_optimised");
  FlightControllerParams p;
  p.allocator = AllocatorKind::kNullSpaceShift;
  const StabilityMargins m = stability_margins(d, p);
  EXPECT_LT(vehicle_growth(0.0, 0.9 * m.delay_margin_s, 8.0), 1.0);
  EXPECT_GT(vehicle_growth(0.0, 1.1 * m.delay_margin_s, 8.0), 2.0);
  EXPECT_LT(vehicle_growth(0.9 * m.lag_margin_s, 0.0, 12.0), 1.0);
  EXPECT_GT(vehicle_growth(1.1 * m.lag_margin_s, 0.0, 12.0), 2.0);
}

TEST(StabilityMargins, BadInputIsRefusedNamingTheCause) {
  const Design d = aerowrench::test::reference_design("tognon_n7_optimised");
  FlightControllerParams p;
  p.controller = ControllerKind::kHybrid;
  try {
    linearise_hover(d, p);
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_NE(std::string(e.what()).find("hybrid"), std::string::npos) << e.what();
  }
  MarginOptions o;
  o.motor_time_constant_s = -0.1;
  try {
    interface_margins(single_axis(0.03, 4.0, 1.0, 1.0), o);
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_NE(std::string(e.what()).find("motor_time_constant_s"), std::string::npos);
  }
  InterfaceLoop bad = single_axis(0.03, 4.0, 1.0, 1.0);
  bad.C = Eigen::MatrixXd::Zero(2, 3);
  EXPECT_THROW(interface_margins(bad), ControllerError);
  p.controller = ControllerKind::kPose;
  EXPECT_THROW(linearise_hover(d, p, Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0)), ControllerError);
}

}  // namespace
}  // namespace aerowrench::controller
