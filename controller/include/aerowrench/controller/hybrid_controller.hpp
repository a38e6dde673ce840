// Park & Kim eqs. 25-29: hybrid wrench/pose control with diagonal selection matrices.
//   w = S_w [f_w; tau_w] + S_p [f_p; tau_p]                                        (25)
//   f_w = f_d - K_Pf e_f - K_If int e_f,  tau_w = tau_d - K_Pm e_m - K_Im int e_m  (26)
//   f_p = m (a_d + g e3) - K_Pt e_t - K_Dt de_t,
//   tau_p = omega x J omega + J alpha_ff - K_Pr e_r - K_Dr e_omega                 (27)
//   e_r = 1/2 (R_d^T R - R^T R_d)^vee,  e_omega = omega - R^T R_d omega_d          (28)
//   w_fin = w + [0; r_tool x f_c + tau_c]                                          (29)
// e_f = f_c - f_d with f_c the measured contact force in W, e_m = tau_c - tau_d in B, e_t = p - p_d.
// Force rows of S_w, S_p select world axes (the task frame), torque rows body axes; the selected
// world force is rotated into the body: f_B = R^T f_W. The paper's "-m g e3" (its sign convention) is
// written here as the gravity compensation +m g e3; a_d, alpha_ff (see pose_controller.hpp) are the
// reference feed-forward, zero in the paper's scenario.
// Added to the paper: -damping_wrench (S_w-selected) v_W, a velocity damping in the force-controlled
// world directions; an ideal (undamped) spring contact under pure PI force control is not
// asymptotically stable (characteristic polynomial m s^3 + (1 + K_P) k s + K_I k lacks s^2), it is with
// damping D > m K_I / (1 + K_P). Set it to 0 for the paper's law.
#pragma once

#include "aerowrench/controller/wrench_controller.hpp"
#include "aerowrench/design/design.hpp"

#include <Eigen/Core>

namespace aerowrench::controller {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct HybridGains {
  // Diagonals of S_w and S_p, each entry in [0, 1]. Default: force control along x_W, pose
  // control of the other five axes (Park & Kim Sec. IV-B, pushing along +x).
  Vector6d selection_wrench = (Vector6d() << 1, 0, 0, 0, 0, 0).finished();
  Vector6d selection_pose = (Vector6d() << 0, 1, 1, 1, 1, 1).finished();
  Eigen::Vector3d kp_force = Eigen::Vector3d::Constant(0.5);         // N/N
  Eigen::Vector3d ki_force = Eigen::Vector3d::Constant(2.0);         // 1/s
  Eigen::Vector3d kp_moment = Eigen::Vector3d::Constant(0.5);        // (N m)/(N m)
  Eigen::Vector3d ki_moment = Eigen::Vector3d::Constant(2.0);        // 1/s
  Eigen::Vector3d kp_position = Eigen::Vector3d::Constant(60.0);     // N/m
  Eigen::Vector3d kd_position = Eigen::Vector3d::Constant(30.0);     // N s/m
  Eigen::Vector3d kp_attitude = Eigen::Vector3d::Constant(8.0);      // N m/rad
  Eigen::Vector3d kd_attitude = Eigen::Vector3d::Constant(2.0);      // N m s/rad
  Eigen::Vector3d damping_wrench = Eigen::Vector3d::Constant(20.0);  // N s/m, see above
  Eigen::Vector3d tool_offset_B_m =
      Eigen::Vector3d(0.5, 0.0, 0.0);  // r_com of eq. 29: CoM -> tool tip
  // Anti-windup: each integral of e_f (N s) and e_m (N m s) is clamped to +-limit.
  Eigen::Vector3d integral_limit_force = Eigen::Vector3d::Constant(50.0);
  Eigen::Vector3d integral_limit_moment = Eigen::Vector3d::Constant(10.0);
};
void validate(const HybridGains& gains);  // throws ControllerError naming the gain

struct HybridControllerState {
  Eigen::Vector3d integral_force = Eigen::Vector3d::Zero();   // int e_f dt (world axes)
  Eigen::Vector3d integral_moment = Eigen::Vector3d::Zero();  // int e_m dt (body axes)
};

class HybridController final : public WrenchController {
 public:
  HybridController(const Design& design, const HybridGains& gains);
  Wrench update(const Reference& ref, const VehicleState& state, double dt_s) override;
  void reset() override;
  IntegratorState integrators() const override;
  void set_integrators(const IntegratorState& integrators) override;
  ControllerKind kind() const override { return ControllerKind::kHybrid; }
  const HybridControllerState& state() const { return state_; }

 private:
  const HybridGains gains_;
  const double mass_kg_;
  const double gravity_mps2_;
  const Eigen::Matrix3d inertia_B_;
  HybridControllerState state_;
};

}  // namespace aerowrench::controller
