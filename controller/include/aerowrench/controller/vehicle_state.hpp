// Measured state the controllers act on (Tognon Sec. II / Park & Kim eq. 1 notation).
#pragma once

#include <Eigen/Core>

namespace aerowrench::controller {

struct VehicleState {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();       // CoM position in the world frame (z up)
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();       // CoM velocity in the world frame
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  // body-to-world rotation
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();   // body angular velocity in body axes
  // Contact wrench the vehicle's tool exerts ON the environment, at the tool tip, body axes
  // (f_c, tau_c of Park & Kim eqs. 26, 29). Zero without contact.
  Eigen::Vector3d contact_force_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d contact_torque_B = Eigen::Vector3d::Zero();
};

}  // namespace aerowrench::controller
