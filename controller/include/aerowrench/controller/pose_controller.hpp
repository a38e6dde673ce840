// Tognon & Franchi eq. 18: model inversion + feed-forward + PID, full-pose tracking in any orientation.
//   w_d = G^-1 ( M a_d - b + K_D de + K_P e + K_I int e ),
//   f_B   = R^T ( m (a_d + g e3) + Kp_p e_p + Kd_p de_p + Ki_p int e_p ),        e_p = p_d - p
//   tau_B = J alpha_ff + omega x J omega + Kp_R e_R + Kd_R de_R + Ki_R int e_R,
//   e_R = 1/2 (R^T R_d - R_d^T R)^vee,  de_R = R^T R_d omega_d - omega,
//   alpha_ff = R^T R_d alpha_d - omega x (R^T R_d omega_d)   (= d/dt of R^T R_d omega_d).
// e_R is written "desired relative to actual" so that, like e_p and de_R, it is desired - actual and
// positive gains stabilise (the paper prints R_d^T R - R^T R_d, which flips the sign of the P term).
#pragma once

#include "aerowrench/controller/wrench_controller.hpp"
#include "aerowrench/design/design.hpp"

#include <Eigen/Core>

namespace aerowrench::controller {

struct PoseGains {
  Eigen::Vector3d kp_position = Eigen::Vector3d::Constant(40.0);  // N/m
  Eigen::Vector3d kd_position = Eigen::Vector3d::Constant(20.0);  // N s/m
  Eigen::Vector3d ki_position = Eigen::Vector3d::Constant(10.0);  // N/(m s)
  Eigen::Vector3d kp_attitude = Eigen::Vector3d::Constant(4.0);   // N m/rad
  Eigen::Vector3d kd_attitude = Eigen::Vector3d::Constant(1.0);   // N m s/rad
  Eigen::Vector3d ki_attitude = Eigen::Vector3d::Constant(1.0);   // N m/(rad s)
  // Anti-windup: each integral of the error is clamped to +-limit (m s, rad s).
  Eigen::Vector3d integral_limit_position = Eigen::Vector3d::Constant(1.0);
  Eigen::Vector3d integral_limit_attitude = Eigen::Vector3d::Constant(1.0);
};
void validate(const PoseGains& gains);  // throws ControllerError naming the gain: finite, >= 0

struct PoseControllerState {
  Eigen::Vector3d integral_position = Eigen::Vector3d::Zero();  // int e_p dt
  Eigen::Vector3d integral_attitude = Eigen::Vector3d::Zero();  // int e_R dt
};

class PoseController final : public WrenchController {
 public:
  PoseController(const Design& design, const PoseGains& gains);
  Wrench update(const Reference& ref, const VehicleState& state, double dt_s) override;
  void reset() override;
  IntegratorState integrators() const override;
  void set_integrators(const IntegratorState& integrators) override;
  ControllerKind kind() const override { return ControllerKind::kPose; }
  const PoseControllerState& state() const { return state_; }

 private:
  const PoseGains gains_;
  const double mass_kg_;
  const double gravity_mps2_;
  const Eigen::Matrix3d inertia_B_;
  PoseControllerState state_;
};

}  // namespace aerowrench::controller
