#include "aerowrench/optimise/tognon_eigen_nlp.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace aerowrench::optimise {

namespace {

Eigen::VectorXd epigraph_start(const RotorGeometry& geometry, const Eigen::VectorXd& v) {
  const Eigen::MatrixXd F = allocation_from(geometry, v);
  const Eigen::VectorXd lambda =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(F * F.transpose()).eigenvalues();
  Eigen::VectorXd x(v.size() + 2);
  x << v, lambda(5) * (1.0 + 1e-6), lambda(0) * (1.0 - 1e-6);
  return x;
}

}  // namespace

TognonEigenNlp::TognonEigenNlp(RotorGeometry geometry, const Eigen::VectorXd& directions)
    : StartedNlp(epigraph_start(geometry, directions)),
      n_(geometry.rotor_count()),
      geometry_(std::move(geometry)) {
  if (directions.size() != 3 * n_)
    throw std::invalid_argument("Tognon epigraph problem: start must hold 3 n values");
}

bool TognonEigenNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                  Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = 3 * n_ + 2;
  m = n_ + 6 + 12;
  nnz_jac_g = 3 * n_ + 6 * 3 * n_ + 12 * (3 * n_ + 1);
  nnz_h_lag = 3 * n_ * (3 * n_ + 1) / 2 + 2;  // the v block's lower triangle, then (a, a), (b, b)
  index_style = C_STYLE;
  return true;
}

bool TognonEigenNlp::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                     Ipopt::Index, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (int i = 0; i < 3 * n_; ++i) {
    x_l[i] = -1.0;
    x_u[i] = 1.0;
  }
  for (int i = 3 * n_; i < 3 * n_ + 2; ++i) {
    x_l[i] = 1e-9;
    x_u[i] = 2e19;
  }
  for (int i = 0; i < n_; ++i) g_l[i] = g_u[i] = 1.0;
  for (int k = 0; k < 6; ++k) g_l[n_ + k] = g_u[n_ + k] = 0.0;
  for (int r = 0; r < 12; ++r) {  // a - lambda_k >= 0, then lambda_k - b >= 0
    g_l[n_ + 6 + r] = 0.0;
    g_u[n_ + 6 + r] = 2e19;
  }
  return true;
}

bool TognonEigenNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  obj_value = std::log(x[3 * n_]) - std::log(x[3 * n_ + 1]);
  return std::isfinite(obj_value);
}

bool TognonEigenNlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool,
                                 Ipopt::Number* grad_f) {
  for (int i = 0; i < 3 * n_; ++i) grad_f[i] = 0.0;
  grad_f[3 * n_] = 1.0 / x[3 * n_];
  grad_f[3 * n_ + 1] = -1.0 / x[3 * n_ + 1];
  return true;
}

bool TognonEigenNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                            Ipopt::Number* g) {
  const Eigen::Map<const Eigen::VectorXd> v(x, 3 * n_);
  const Eigen::MatrixXd F = allocation_from(geometry_, v);
  const double violation = unit_and_balance_rows(v, F, g);
  const Eigen::VectorXd lambda =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(F * F.transpose(), Eigen::EigenvaluesOnly)
          .eigenvalues();
  for (int k = 0; k < 6; ++k) {
    g[n_ + 6 + k] = x[3 * n_] - lambda(k);
    g[n_ + 12 + k] = lambda(k) - x[3 * n_ + 1];
  }
  const double cond = lambda(0) > 0.0 ? std::sqrt(lambda(5) / lambda(0)) : INFINITY;
  if (violation < kNearFeasible && (best_.size() == 0 || cond < best_cond_)) {
    best_ = v;
    best_cond_ = cond;
  }
  return true;
}

bool TognonEigenNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                                Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                                Ipopt::Number* values) {
  int e = unit_and_balance_jacobian(geometry_, x, iRow, jCol, values);
  if (values == nullptr) {
    for (int r = 0; r < 12; ++r) {
      for (int j = 0; j < 3 * n_; ++j, ++e) {
        iRow[e] = n_ + 6 + r;
        jCol[e] = j;
      }
      iRow[e] = n_ + 6 + r;
      jCol[e++] = r < 6 ? 3 * n_ : 3 * n_ + 1;
    }
    return true;
  }
  const Eigen::Map<const Eigen::VectorXd> v(x, 3 * n_);
  const Eigen::MatrixXd F = allocation_from(geometry_, v);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(F * F.transpose());
  for (int r = 0; r < 12; ++r) {
    const int k = r % 6;
    const double sign = r < 6 ? -1.0 : 1.0;
    const Eigen::VectorXd q = eig.eigenvectors().col(k);
    const Eigen::VectorXd Ftq = F.transpose() * q;
    for (int i = 0; i < n_; ++i) {
      const Eigen::Vector3d d =
          2.0 * Ftq(i) * (geometry_.M[static_cast<std::size_t>(i)].transpose() * q);
      for (int a = 0; a < 3; ++a) values[e++] = sign * d(a);
    }
    values[e++] = r < 6 ? 1.0 : -1.0;
  }
  return true;
}

bool TognonEigenNlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
                            Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index,
                            Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  const int nv = 3 * n_;
  if (values == nullptr) {
    int e = 0;
    for (int r = 0; r < nv; ++r)
      for (int c = 0; c <= r; ++c, ++e) {
        iRow[e] = r;
        jCol[e] = c;
      }
    iRow[e] = jCol[e] = nv;
    ++e;
    iRow[e] = jCol[e] = nv + 1;
    return true;
  }
  const Eigen::Map<const Eigen::VectorXd> v(x, nv);
  const Eigen::MatrixXd F = allocation_from(geometry_, v);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(F * F.transpose());
  const Eigen::VectorXd& ev = eig.eigenvalues();
  const Eigen::MatrixXd& Q = eig.eigenvectors();
  const Eigen::MatrixXd FtQ = F.transpose() * Q;  // (i, k): a_i^T q_k
  // m[i] column k: M_i^T q_k.
  std::vector<Eigen::Matrix<double, 3, 6>> m(static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i)
    m[static_cast<std::size_t>(i)] = geometry_.M[static_cast<std::size_t>(i)].transpose() * Q;
  Eigen::Matrix<double, 6, 1> w;  // lambda_k - b >= 0 minus a - lambda_k >= 0
  for (int k = 0; k < 6; ++k) w(k) = lambda[n_ + 12 + k] - lambda[n_ + 6 + k];
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(nv, nv);
  for (int i = 0; i < n_; ++i) {
    const Eigen::Matrix<double, 3, 6>& mi = m[static_cast<std::size_t>(i)];
    H.block<3, 3>(3 * i, 3 * i) =
        2.0 * lambda[i] * Eigen::Matrix3d::Identity() + 2.0 * mi * w.asDiagonal() * mi.transpose();
  }
  const double scale = std::max(std::abs(ev(5)), 1.0);
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < k; ++j) {
      const double gap = ev(k) - ev(j);
      if (std::abs(gap) <= kClusterGap * scale) continue;
      Eigen::VectorXd g(nv);
      for (int i = 0; i < n_; ++i)
        g.segment<3>(3 * i) = FtQ(i, k) * m[static_cast<std::size_t>(i)].col(j) +
                              FtQ(i, j) * m[static_cast<std::size_t>(i)].col(k);
      H.noalias() += (2.0 * (w(k) - w(j)) / gap) * g * g.transpose();
    }
  int e = 0;
  for (int r = 0; r < nv; ++r)
    for (int c = 0; c <= r; ++c) values[e++] = H(r, c);
  values[e++] = -obj_factor / (x[nv] * x[nv]);
  values[e] = obj_factor / (x[nv + 1] * x[nv + 1]);
  return true;
}

}  // namespace aerowrench::optimise
