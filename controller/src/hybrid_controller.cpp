#include "aerowrench/controller/hybrid_controller.hpp"

#include "gain_checks.hpp"
#include "model_feedforward.hpp"
#include "so3.hpp"

#include <limits>

namespace aerowrench::controller {

void validate(const HybridGains& g) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  require_in_range(g.selection_wrench, "hybrid_gains.selection_wrench", 0.0, 1.0);
  require_in_range(g.selection_pose, "hybrid_gains.selection_pose", 0.0, 1.0);
  require_in_range(g.kp_force, "hybrid_gains.kp_force", 0.0, kInf);
  require_in_range(g.ki_force, "hybrid_gains.ki_force", 0.0, kInf);
  require_in_range(g.kp_moment, "hybrid_gains.kp_moment", 0.0, kInf);
  require_in_range(g.ki_moment, "hybrid_gains.ki_moment", 0.0, kInf);
  require_in_range(g.kp_position, "hybrid_gains.kp_position", 0.0, kInf);
  require_in_range(g.kd_position, "hybrid_gains.kd_position", 0.0, kInf);
  require_in_range(g.kp_attitude, "hybrid_gains.kp_attitude", 0.0, kInf);
  require_in_range(g.kd_attitude, "hybrid_gains.kd_attitude", 0.0, kInf);
  require_in_range(g.damping_wrench, "hybrid_gains.damping_wrench", 0.0, kInf);
  require_finite_vector(g.tool_offset_B_m, "hybrid_gains.tool_offset_B_m");
  require_in_range(g.integral_limit_force, "hybrid_gains.integral_limit_force", 0.0, kInf);
  require_in_range(g.integral_limit_moment, "hybrid_gains.integral_limit_moment", 0.0, kInf);
}

HybridController::HybridController(const Design& design, const HybridGains& gains)
    : gains_(validated(gains)),
      mass_kg_(design.mass_kg),
      gravity_mps2_(design.gravity_mps2),
      inertia_B_(design.inertia_B_kgm2) {}

void HybridController::reset() { state_ = HybridControllerState(); }

IntegratorState HybridController::integrators() const {
  IntegratorState x;
  x << state_.integral_force, state_.integral_moment;
  return x;
}

void HybridController::set_integrators(const IntegratorState& x) {
  require_within_limit(x.head<3>(), gains_.integral_limit_force, "integral_force");
  require_within_limit(x.tail<3>(), gains_.integral_limit_moment, "integral_moment");
  state_.integral_force = x.head<3>();
  state_.integral_moment = x.tail<3>();
}

Wrench HybridController::update(const Reference& ref, const VehicleState& x, double dt_s) {
  const Eigen::Matrix3d& R = x.R_WB;

  // Wrench control, eq. 26 (+ the velocity damping of hybrid_controller.hpp).
  const Eigen::Vector3d f_d_W = ref.contact_wrench_d.head<3>();
  const Eigen::Vector3d tau_d_B = ref.contact_wrench_d.tail<3>();
  const Eigen::Vector3d e_f = R * x.contact_force_B - f_d_W;
  const Eigen::Vector3d e_m = x.contact_torque_B - tau_d_B;
  state_.integral_force += dt_s * e_f;
  state_.integral_moment += dt_s * e_m;
  clamp_symmetric(state_.integral_force, gains_.integral_limit_force);
  clamp_symmetric(state_.integral_moment, gains_.integral_limit_moment);
  const Eigen::Vector3d f_w = f_d_W - gains_.kp_force.cwiseProduct(e_f) -
                              gains_.ki_force.cwiseProduct(state_.integral_force) -
                              gains_.damping_wrench.cwiseProduct(x.v_W);
  const Eigen::Vector3d tau_w = tau_d_B - gains_.kp_moment.cwiseProduct(e_m) -
                                gains_.ki_moment.cwiseProduct(state_.integral_moment);

  // Pose control, eqs. 27-28.
  const ModelFeedforward ff = model_feedforward(mass_kg_, gravity_mps2_, inertia_B_, ref, x);
  const Eigen::Vector3d e_t = x.p_W - ref.p_W;
  const Eigen::Vector3d de_t = x.v_W - ref.v_W;
  const Eigen::Vector3d e_r = rotation_error(ff.R_d, R);
  const Eigen::Vector3d e_omega = x.omega_B - ff.omega_d_B;
  const Eigen::Vector3d f_p =
      ff.force_W - gains_.kp_position.cwiseProduct(e_t) - gains_.kd_position.cwiseProduct(de_t);
  const Eigen::Vector3d tau_p =
      ff.torque_B - gains_.kp_attitude.cwiseProduct(e_r) - gains_.kd_attitude.cwiseProduct(e_omega);

  // Selection, eq. 25, and the tool-offset compensation, eq. 29.
  const Eigen::Vector3d f_W = gains_.selection_wrench.head<3>().cwiseProduct(f_w) +
                              gains_.selection_pose.head<3>().cwiseProduct(f_p);
  const Eigen::Vector3d tau_B = gains_.selection_wrench.tail<3>().cwiseProduct(tau_w) +
                                gains_.selection_pose.tail<3>().cwiseProduct(tau_p) +
                                gains_.tool_offset_B_m.cross(x.contact_force_B) +
                                x.contact_torque_B;
  Wrench w;
  w << R.transpose() * f_W, tau_B;
  return w;
}

}  // namespace aerowrench::controller
