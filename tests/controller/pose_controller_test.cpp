// Tognon eq. 18 (pose_controller.hpp) against hand-derived wrenches.
#include "aerowrench/controller/controller_factory.hpp"
#include "aerowrench/controller/error.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace aerowrench::controller {
namespace {

PoseGains diagonal_gains() {
  PoseGains g;
  g.kp_position = Eigen::Vector3d(10, 20, 30);
  g.kd_position = Eigen::Vector3d(1, 2, 3);
  g.ki_position = Eigen::Vector3d(5, 6, 7);
  g.kp_attitude = Eigen::Vector3d(4, 5, 6);
  g.kd_attitude = Eigen::Vector3d(0.4, 0.5, 0.6);
  g.ki_attitude = Eigen::Vector3d(0.1, 0.2, 0.3);
  return g;
}

// On the reference (zero error) the wrench is the model inversion M a_d - b rotated into the body.
TEST(PoseController, ModelInversionOnTheReference) {
  const Design d = test::tognon_n7();
  PoseController c(d, diagonal_gains());
  Reference ref;
  ref.p_W = Eigen::Vector3d(1, 2, 3);
  ref.v_W = Eigen::Vector3d(0.1, 0.2, 0.3);
  ref.a_W = Eigen::Vector3d(0.5, -0.4, 0.3);
  ref.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  ref.omega_B = Eigen::Vector3d(0.3, -0.2, 0.5);
  ref.alpha_B = Eigen::Vector3d(1.0, 0.5, -0.7);
  VehicleState x;
  x.p_W = ref.p_W;
  x.v_W = ref.v_W;
  x.R_WB = ref.q_WB.toRotationMatrix();
  x.omega_B = ref.omega_B;
  const Wrench w = c.update(ref, x, 0.001);
  const double m = 1.3, g = 9.81, J = 0.03;
  const Eigen::Vector3d f_W = m * (ref.a_W + Eigen::Vector3d(0, 0, g));
  EXPECT_LE((w.head<3>() - x.R_WB.transpose() * f_W).norm(), 1e-12);
  // J alpha + omega x J omega, and omega x (J omega) = 0 for J = 0.03 I.
  EXPECT_LE((w.tail<3>() - J * ref.alpha_B).norm(), 1e-12);
  EXPECT_EQ(c.state().integral_position.norm() + c.state().integral_attitude.norm(), 0.0);
}

// Each error term with its gain and the sign that restores the reference.
TEST(PoseController, PidTermsAndSigns) {
  const Design d = test::tognon_n7();
  const PoseGains gains = diagonal_gains();
  PoseController c(d, gains);
  Reference ref;  // at the origin, identity, at rest
  VehicleState x;
  x.p_W = Eigen::Vector3d(0.1, -0.2, 0.05);
  x.v_W = Eigen::Vector3d(-0.3, 0.1, 0.2);
  const double theta = 0.01;
  x.R_WB =
      Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()).toRotationMatrix();  // rolled by +theta
  x.omega_B = Eigen::Vector3d(0.0, 0.2, 0.0);
  const double dt = 0.01;
  const Wrench w = c.update(ref, x, dt);
  const Eigen::Vector3d e_p = -x.p_W, de_p = -x.v_W;
  const Eigen::Vector3d f_W =
      1.3 * Eigen::Vector3d(0, 0, 9.81) + gains.kp_position.cwiseProduct(e_p) +
      gains.kd_position.cwiseProduct(de_p) + gains.ki_position.cwiseProduct(dt * e_p);
  EXPECT_LE((w.head<3>() - x.R_WB.transpose() * f_W).norm(), 1e-12);
  // e_R = 1/2 (R^T R_d - R_d^T R)^vee = -sin(theta) e_x for a roll of theta.
  const Eigen::Vector3d e_R(-std::sin(theta), 0, 0);
  const Eigen::Vector3d de_R = -x.omega_B;
  const Eigen::Vector3d tau = gains.kp_attitude.cwiseProduct(e_R) +
                              gains.kd_attitude.cwiseProduct(de_R) +
                              gains.ki_attitude.cwiseProduct(dt * e_R);
  EXPECT_LE((w.tail<3>() - tau).norm(), 1e-12);
  EXPECT_LT(w[3], 0.0);  // a positive roll is answered by a negative roll torque
  // Integrators accumulate, clamp at the limit, and reset.
  for (int i = 0; i < 10000; ++i) c.update(ref, x, dt);
  EXPECT_NEAR(c.state().integral_position[0], -gains.integral_limit_position[0], 1e-15);
  EXPECT_NEAR(c.state().integral_attitude[0], -gains.integral_limit_attitude[0], 1e-15);
  c.reset();
  EXPECT_EQ(c.state().integral_position.norm(), 0.0);
}

TEST(PoseController, ValidationNamesTheGain) {
  PoseGains g;
  g.kd_attitude[2] = -1.0;
  try {
    validate(g);
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_NE(std::string(e.what()).find("pose_gains.kd_attitude[2]"), std::string::npos);
  }
  g = PoseGains();
  g.ki_position[0] = std::nan("");
  EXPECT_THROW(PoseController(test::tognon_n7(), g), ControllerError);
  EXPECT_EQ(
      make_wrench_controller(ControllerKind::kPose, test::tognon_n7(), PoseGains(), HybridGains())
          ->kind(),
      ControllerKind::kPose);
  EXPECT_EQ(parse_controller_kind("hybrid"), ControllerKind::kHybrid);
  EXPECT_STREQ(to_string(ControllerKind::kPose), "pose");
  EXPECT_THROW(parse_controller_kind("lqr"), ControllerError);
}

}  // namespace
}  // namespace aerowrench::controller
