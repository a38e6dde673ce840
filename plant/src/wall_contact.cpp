#include "aerowrench/plant/wall_contact.hpp"

#include "checks.hpp"

#include <cmath>

namespace aerowrench {

ContactSoftness contact_softness(double stiffness_Npm, double damping_Nspm, double step_s) {
  const double hk = step_s * stiffness_Npm;
  return ContactSoftness{hk / (hk + damping_Nspm), 1.0 / (hk + damping_Nspm)};
}

Wall::Wall(const WallParams& params, const Eigen::Vector3d& initial_p_W) {
  const double norm = params.normal_W.norm();
  if (!(std::isfinite(norm) && norm > 1e-9)) {
    throw PlantError("wall.normal_W", " must be a finite non-zero vector", params.normal_W.data(),
                     3);
  }
  if (!std::isfinite(params.distance_m)) {
    throw PlantError("wall.distance_m", " must be finite", &params.distance_m);
  }
  require_positive(params.stiffness_Npm, "wall.stiffness_Npm");
  require_non_negative(params.damping_Nspm, "wall.damping_Nspm");
  require_non_negative(params.friction_coefficient, "wall.friction_coefficient");
  normal_W_ = params.normal_W / norm;
  offset_m_ = normal_W_.dot(initial_p_W - params.distance_m * normal_W_);
}

ToolWrench tool_wrench_B(const Eigen::Quaterniond& q_WB, const Eigen::Vector3d& p_W,
                         const Eigen::Vector3d& contact_point_W,
                         const Eigen::Vector3d& force_on_drone_W_N) {
  const Eigen::Matrix3d R_BW = q_WB.toRotationMatrix().transpose();
  ToolWrench wrench;
  wrench.force_B_N = -(R_BW * force_on_drone_W_N);
  wrench.torque_B_Nm = (R_BW * (contact_point_W - p_W)).cross(wrench.force_B_N);
  return wrench;
}

}  // namespace aerowrench
