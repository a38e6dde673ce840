// F(design) and its SVD-based properties (Park & Kim eqs. 2-4, Tognon & Franchi eqs. 1-3).
#include "aerowrench/design/allocation_matrix.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <limits>

namespace aerowrench {

Wrench allocation_column(const Rotor& rotor) {
  Wrench column;
  const Eigen::Vector3d& v = rotor.direction_B;
  column.head<3>() = v;
  column.tail<3>() = rotor.position_B_m.cross(v) + rotor.spin * rotor.drag_ratio_m * v;
  return column;
}

AllocationMatrix allocation_matrix(const Design& design) {
  AllocationMatrix F(6, design.rotor_count());
  for (int i = 0; i < design.rotor_count(); ++i) F.col(i) = allocation_column(design.rotors[i]);
  return F;
}

namespace {

Eigen::VectorXd singular_values(const Eigen::MatrixXd& F) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(F).singularValues();
}

}  // namespace

int matrix_rank(const Eigen::MatrixXd& F, double relative_tolerance) {
  const Eigen::VectorXd s = singular_values(F);
  if (s.size() == 0 || s[0] == 0.0) return 0;
  int rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s[i] > relative_tolerance * s[0]) ++rank;
  return rank;
}

double condition_number(const Eigen::MatrixXd& F) {
  const Eigen::VectorXd s = singular_values(F);
  if (s.size() < 6 || matrix_rank(F) < 6) return std::numeric_limits<double>::infinity();
  return s[0] / s[5];
}

Eigen::MatrixXd null_space(const Eigen::MatrixXd& F, double relative_tolerance) {
  const Eigen::Index n = F.cols();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(F, Eigen::ComputeFullV);
  const int rank = matrix_rank(F, relative_tolerance);
  return svd.matrixV().rightCols(n - rank);
}

bool is_balanced(const Eigen::MatrixXd& F, double tolerance) {
  return (F * Eigen::VectorXd::Ones(F.cols())).norm() <= tolerance;
}

}  // namespace aerowrench
