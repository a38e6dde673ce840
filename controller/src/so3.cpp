#include "so3.hpp"

namespace aerowrench::controller {

Eigen::Matrix3d hat(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& S) {
  return 0.5 * Eigen::Vector3d(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

Eigen::Vector3d rotation_error(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return vee(0.5 * (A.transpose() * B - B.transpose() * A));
}

}  // namespace aerowrench::controller
