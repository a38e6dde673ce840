#include "aerowrench/controller/pose_controller.hpp"

#include "gain_checks.hpp"
#include "model_feedforward.hpp"
#include "so3.hpp"

#include <limits>

namespace aerowrench::controller {

void validate(const PoseGains& g) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  require_in_range(g.kp_position, "pose_gains.kp_position", 0.0, kInf);
  require_in_range(g.kd_position, "pose_gains.kd_position", 0.0, kInf);
  require_in_range(g.ki_position, "pose_gains.ki_position", 0.0, kInf);
  require_in_range(g.kp_attitude, "pose_gains.kp_attitude", 0.0, kInf);
  require_in_range(g.kd_attitude, "pose_gains.kd_attitude", 0.0, kInf);
  require_in_range(g.ki_attitude, "pose_gains.ki_attitude", 0.0, kInf);
  require_in_range(g.integral_limit_position, "pose_gains.integral_limit_position", 0.0, kInf);
  require_in_range(g.integral_limit_attitude, "pose_gains.integral_limit_attitude", 0.0, kInf);
}

PoseController::PoseController(const Design& design, const PoseGains& gains)
    : gains_(validated(gains)),
      mass_kg_(design.mass_kg),
      gravity_mps2_(design.gravity_mps2),
      inertia_B_(design.inertia_B_kgm2) {}

void PoseController::reset() { state_ = PoseControllerState(); }

IntegratorState PoseController::integrators() const {
  IntegratorState x;
  x << state_.integral_position, state_.integral_attitude;
  return x;
}

void PoseController::set_integrators(const IntegratorState& x) {
  require_within_limit(x.head<3>(), gains_.integral_limit_position, "integral_position");
  require_within_limit(x.tail<3>(), gains_.integral_limit_attitude, "integral_attitude");
  state_.integral_position = x.head<3>();
  state_.integral_attitude = x.tail<3>();
}

Wrench PoseController::update(const Reference& ref, const VehicleState& x, double dt_s) {
  const Eigen::Matrix3d& R = x.R_WB;
  const ModelFeedforward ff = model_feedforward(mass_kg_, gravity_mps2_, inertia_B_, ref, x);

  const Eigen::Vector3d e_p = ref.p_W - x.p_W;
  const Eigen::Vector3d de_p = ref.v_W - x.v_W;
  const Eigen::Vector3d e_R = rotation_error(R, ff.R_d);
  const Eigen::Vector3d de_R = ff.omega_d_B - x.omega_B;

  state_.integral_position += dt_s * e_p;
  state_.integral_attitude += dt_s * e_R;
  clamp_symmetric(state_.integral_position, gains_.integral_limit_position);
  clamp_symmetric(state_.integral_attitude, gains_.integral_limit_attitude);

  const Eigen::Vector3d f_W = ff.force_W + gains_.kp_position.cwiseProduct(e_p) +
                              gains_.kd_position.cwiseProduct(de_p) +
                              gains_.ki_position.cwiseProduct(state_.integral_position);
  const Eigen::Vector3d tau_B = ff.torque_B + gains_.kp_attitude.cwiseProduct(e_R) +
                                gains_.kd_attitude.cwiseProduct(de_R) +
                                gains_.ki_attitude.cwiseProduct(state_.integral_attitude);

  Wrench w;
  w << R.transpose() * f_W, tau_B;
  return w;
}

}  // namespace aerowrench::controller
