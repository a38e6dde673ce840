// Park & Kim eqs. 25-29 (hybrid_controller.hpp) against hand-derived wrenches.
#include "aerowrench/controller/controller_factory.hpp"
#include "aerowrench/controller/error.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace aerowrench::controller {
namespace {

TEST(HybridController, ForceAxisPiPoseAxesPdAndToolCompensation) {
  const Design d = test::park_kim();
  HybridGains g;
  g.tool_offset_B_m = Eigen::Vector3d(0.5, 0.0, -0.1);
  HybridController c(d, g);
  Reference ref;
  ref.contact_wrench_d << 45, 0, 0, 0, 0, 0;
  ref.p_W = Eigen::Vector3d(0, 0, 1);
  VehicleState x;
  x.p_W = Eigen::Vector3d(0.3, 0.01, 1.02);  // the x offset must not matter: x is force-controlled
  x.v_W = Eigen::Vector3d(0.05, -0.1, 0.0);
  x.contact_force_B = Eigen::Vector3d(40, 0, 0);
  x.contact_torque_B = Eigen::Vector3d(0, 0.2, 0);
  const double dt = 0.001;
  const Wrench w = c.update(ref, x, dt);
  const double e_f = 40.0 - 45.0;
  const double fx =
      45.0 - g.kp_force[0] * e_f - g.ki_force[0] * dt * e_f - g.damping_wrench[0] * 0.05;
  const double fy = -g.kp_position[1] * 0.01 - g.kd_position[1] * (-0.1);
  const double fz = 3.5 * 9.81 - g.kp_position[2] * 0.02;
  EXPECT_NEAR(w[0], fx, 1e-12);
  EXPECT_NEAR(w[1], fy, 1e-12);
  EXPECT_NEAR(w[2], fz, 1e-12);
  // Eq. 29: r x f_c + tau_c = [0.5, 0, -0.1] x [40, 0, 0] + [0, 0.2, 0] = [0, -4 + 0.2, 0].
  // The moment row is pose-controlled (S_w = 0 there) and at the reference, so only eq. 29 remains.
  EXPECT_NEAR(w[3], 0.0, 1e-12);
  EXPECT_NEAR(w[4], -4.0 + 0.2, 1e-12);
  EXPECT_NEAR(w[5], 0.0, 1e-12);
  EXPECT_NEAR(c.state().integral_force[0], dt * e_f, 1e-15);
}

// Moment control selected on all axes, the pose selected on force: each half with its own law.
TEST(HybridController, SelectionMatricesSwapTheLaws) {
  const Design d = test::park_kim();
  HybridGains g;
  g.selection_wrench << 0, 0, 0, 1, 1, 1;
  g.selection_pose << 1, 1, 1, 0, 0, 0;
  g.tool_offset_B_m.setZero();
  HybridController c(d, g);
  Reference ref;
  ref.contact_wrench_d << 0, 0, 0, 0.1, 0.2, 0.3;
  VehicleState x;
  const double theta = 0.02;
  x.R_WB =
      Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();  // ignored by torque
  x.p_W = Eigen::Vector3d(0.1, 0, 0);
  x.contact_torque_B = Eigen::Vector3d(0.0, 0.2, 0.5);
  const Wrench w = c.update(ref, x, 0.0);
  const Eigen::Vector3d f_W(-g.kp_position[0] * 0.1, 0, 3.5 * 9.81);
  EXPECT_LE((w.head<3>() - x.R_WB.transpose() * f_W).norm(), 1e-12);
  const Eigen::Vector3d e_m = x.contact_torque_B - ref.contact_wrench_d.tail<3>();
  const Eigen::Vector3d tau =
      ref.contact_wrench_d.tail<3>() - g.kp_moment.cwiseProduct(e_m) + x.contact_torque_B;
  EXPECT_LE((w.tail<3>() - tau).norm(), 1e-12);
}

// Eq. 28 attitude error: a yaw of +theta gives a restoring -kp theta torque (pose-selected).
TEST(HybridController, AttitudeErrorRestores) {
  HybridGains g;
  g.tool_offset_B_m.setZero();
  HybridController c(test::park_kim(), g);
  VehicleState x;
  const double theta = 0.01;
  x.R_WB = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  x.omega_B = Eigen::Vector3d(0, 0, 0.1);
  const Wrench w = c.update(Reference(), x, 0.0);
  // omega x J omega = 0 for omega along a principal axis.
  EXPECT_NEAR(w[5], -g.kp_attitude[2] * std::sin(theta) - g.kd_attitude[2] * 0.1, 1e-12);
}

TEST(HybridController, ValidationNamesTheGain) {
  HybridGains g;
  g.selection_wrench[0] = 1.5;
  try {
    HybridController(test::park_kim(), g);
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_NE(std::string(e.what()).find("hybrid_gains.selection_wrench[0]"), std::string::npos);
  }
  g = HybridGains();
  g.tool_offset_B_m[1] = INFINITY;
  EXPECT_THROW(validate(g), ControllerError);
}

}  // namespace
}  // namespace aerowrench::controller
