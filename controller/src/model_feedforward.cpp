#include "model_feedforward.hpp"

namespace aerowrench::controller {

ModelFeedforward model_feedforward(double mass_kg, double gravity_mps2,
                                   const Eigen::Matrix3d& inertia_B, const Reference& ref,
                                   const VehicleState& x) {
  ModelFeedforward ff;
  ff.R_d = ref.q_WB.toRotationMatrix();
  const Eigen::Matrix3d R_rel = x.R_WB.transpose() * ff.R_d;
  ff.omega_d_B = R_rel * ref.omega_B;
  const Eigen::Vector3d alpha_ff = R_rel * ref.alpha_B - x.omega_B.cross(ff.omega_d_B);
  ff.force_W = mass_kg * (ref.a_W + gravity_mps2 * Eigen::Vector3d::UnitZ());
  ff.torque_B = inertia_B * alpha_ff + x.omega_B.cross(inertia_B * x.omega_B);
  return ff;
}

}  // namespace aerowrench::controller
