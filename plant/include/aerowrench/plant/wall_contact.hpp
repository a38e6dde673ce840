// The wall and the tool tip contact, without ODE types (the ODE glue is private to plant.cpp).
#pragma once

#include "aerowrench/plant/plant_params.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aerowrench {

// ODE's soft constraint for a spring k and damper c at step h (ODE manual, "Soft constraint and
// constraint force mixing"): ERP = h k / (h k + c), CFM = 1 / (h k + c).
struct ContactSoftness {
  double erp = 0.0;
  double cfm = 0.0;
};
ContactSoftness contact_softness(double stiffness_Npm, double damping_Nspm, double step_s);

// The wall plane n . x = offset with unit outward normal n (WallParams). Throws PlantError for a
// zero or non-finite normal, non-positive stiffness, negative damping or friction.
class Wall {
 public:
  Wall(const WallParams& params, const Eigen::Vector3d& initial_p_W);
  const Eigen::Vector3d& normal_W() const { return normal_W_; }
  double offset_m() const { return offset_m_; }
  // Positive outside (on the drone's side), negative inside the wall.
  double signed_distance_m(const Eigen::Vector3d& x_W) const {
    return normal_W_.dot(x_W) - offset_m_;
  }

 private:
  Eigen::Vector3d normal_W_;
  double offset_m_;
};

// The wrench the tool exerts on the environment, seen by a sensor at the bar root (the centre of
// mass), in the body frame: f_B = -R_WB^T f_W, tau_B = R_WB^T (c_W - p_W) x f_B, where f_W is the
// contact force on the drone acting at the contact point c_W.
struct ToolWrench {
  Eigen::Vector3d force_B_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_B_Nm = Eigen::Vector3d::Zero();
};
ToolWrench tool_wrench_B(const Eigen::Quaterniond& q_WB, const Eigen::Vector3d& p_W,
                         const Eigen::Vector3d& contact_point_W,
                         const Eigen::Vector3d& force_on_drone_W_N);

}  // namespace aerowrench
