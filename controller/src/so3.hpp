// Internal: SO(3) helpers shared by the controllers and the references.
#pragma once

#include <Eigen/Core>

namespace aerowrench::controller {

Eigen::Matrix3d hat(const Eigen::Vector3d& a);  // hat(a) b = a x b
Eigen::Vector3d vee(const Eigen::Matrix3d& S);  // inverse of hat on the skew part
// 1/2 (A^T B - B^T A)^vee: for B = A exp(hat(theta)) it is theta to first order.
Eigen::Vector3d rotation_error(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B);

}  // namespace aerowrench::controller
