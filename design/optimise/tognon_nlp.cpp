#include "aerowrench/optimise/tognon_nlp.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aerowrench::optimise {

TognonNlp::TognonNlp(RotorGeometry geometry, Eigen::VectorXd start, int stall_iterations)
    : StartedNlp(std::move(start)),
      n_(geometry.rotor_count()),
      geometry_(std::move(geometry)),
      stall_iterations_(stall_iterations) {
  if (start_point().size() != 3 * n_)
    throw std::invalid_argument("Tognon problem: start must hold 3 n values");
}

bool TognonNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                             Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = 3 * n_;
  m = n_ + 6;
  nnz_jac_g = 3 * n_ + 6 * 3 * n_;
  nnz_h_lag = 0;
  index_style = C_STYLE;
  return true;
}

bool TognonNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                Ipopt::Index, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (int i = 0; i < n; ++i) {
    x_l[i] = -1.0;
    x_u[i] = 1.0;
  }
  for (int i = 0; i < n_; ++i) g_l[i] = g_u[i] = 1.0;
  for (int k = 0; k < 6; ++k) g_l[n_ + k] = g_u[n_ + k] = 0.0;
  return true;
}

bool TognonNlp::eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  const Eigen::MatrixXd F = allocation_from(geometry_, Eigen::Map<const Eigen::VectorXd>(x, n));
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(F).singularValues();
  if (!(s(5) > 0.0)) return false;
  obj_value = s(0) / s(5);
  const Eigen::Map<const Eigen::VectorXd> v(x, n);
  double violation = F.rowwise().sum().cwiseAbs().maxCoeff();
  for (int i = 0; i < n_; ++i)
    violation = std::max(violation, std::abs(v.segment<3>(3 * i).squaredNorm() - 1.0));
  if (violation < 1e-5 && (best_.size() == 0 || obj_value < best_objective_)) {
    if (best_.size() == 0 || obj_value < best_objective_ * (1.0 - 1e-6))
      best_iteration_ = iteration_;
    best_ = v;
    best_objective_ = obj_value;
  }
  return true;
}

bool TognonNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  const Eigen::MatrixXd F = allocation_from(geometry_, Eigen::Map<const Eigen::VectorXd>(x, n));
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(F, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  if (!(s(5) > 0.0)) return false;
  const double cond = s(0) / s(5);
  for (int i = 0; i < n_; ++i) {
    const ColumnMap& M = geometry_.M[static_cast<std::size_t>(i)];
    const Eigen::Vector3d d_max = svd.matrixV()(i, 0) * (M.transpose() * svd.matrixU().col(0));
    const Eigen::Vector3d d_min = svd.matrixV()(i, 5) * (M.transpose() * svd.matrixU().col(5));
    const Eigen::Vector3d grad = (d_max - cond * d_min) / s(5);
    for (int a = 0; a < 3; ++a) grad_f[3 * i + a] = grad(a);
  }
  return true;
}

bool TognonNlp::eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index,
                       Ipopt::Number* g) {
  const Eigen::Map<const Eigen::VectorXd> v(x, n);
  unit_and_balance_rows(v, allocation_from(geometry_, v), g);
  return true;
}

bool TognonNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                           Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  unit_and_balance_jacobian(geometry_, x, iRow, jCol, values);
  return true;
}

bool TognonNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number,
                                      Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                      Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                      const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  iteration_ = iter;
  return best_.size() == 0 || iter - best_iteration_ <= stall_iterations_;
}

}  // namespace aerowrench::optimise
