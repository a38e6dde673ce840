#include "allocation_data.hpp"

#include "aerowrench/controller/error.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <string>

namespace aerowrench::controller {

AllocationData make_allocation_data(const Design& design) {
  validate_design(design, design.name.empty() ? "<design>" : design.name);
  AllocationData data;
  data.n = design.rotor_count();
  data.F = allocation_matrix(design);
  const Eigen::MatrixXd F = data.F;
  data.rank = matrix_rank(F);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(F, Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd.setThreshold(1e-9);
  const Eigen::VectorXd s = svd.singularValues();
  Eigen::VectorXd s_inv = Eigen::VectorXd::Zero(s.size());
  for (Eigen::Index i = 0; i < svd.rank(); ++i) s_inv[i] = 1.0 / s[i];
  data.F_pinv = svd.matrixV() * s_inv.asDiagonal() * svd.matrixU().transpose();
  data.u_min_N = design.thrust_min_N();
  data.u_max_N = design.thrust_max_N();
  return data;
}

NullBasis null_basis_rank6(const AllocationData& data, const char* who) {
  if (data.rank != 6)
    throw ControllerError(std::string(who) + " allocator needs rank(F) = 6, the design has rank " +
                          std::to_string(data.rank));
  return null_space(Eigen::MatrixXd(data.F));
}

bool clamp_to_bounds(const AllocationData& data, RotorVector& u, double tol_N) {
  bool inside = true;
  for (int i = 0; i < data.n; ++i) {
    if (u[i] < data.u_min_N[i] - tol_N || u[i] > data.u_max_N[i] + tol_N) inside = false;
    u[i] = std::min(std::max(u[i], data.u_min_N[i]), data.u_max_N[i]);
  }
  return inside;
}

void reject_non_finite(const AllocationData& data, AllocationResult& out) {
  out.thrust_N = data.u_min_N;
  out.wrench_B = data.F * out.thrust_N;
  out.status = AllocationStatus::kSaturated;
}

}  // namespace aerowrench::controller
