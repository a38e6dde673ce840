// Pose and twist of the body: p_W, v_W of the centre of mass, q_WB (body to world), omega_B.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aerowrench {

struct RigidBodyState {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB =
      Eigen::Quaterniond::Identity();  // w() x() y() z(), unit, w >= 0 not enforced
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();
};

}  // namespace aerowrench
