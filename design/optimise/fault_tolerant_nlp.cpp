#include "aerowrench/optimise/fault_tolerant_nlp.hpp"

#include "aerowrench/optimise/failure_null_margin.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aerowrench::optimise {

namespace {

// F with rotor r's column zeroed: F_r F_r^T is the Gram matrix of the remaining rotors.
Eigen::MatrixXd without_column(Eigen::MatrixXd F, int r) {
  F.col(r).setZero();
  return F;
}

Eigen::VectorXd gram_eigenvalues(const Eigen::MatrixXd& F) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(F * F.transpose(), Eigen::EigenvaluesOnly)
      .eigenvalues();
}

constexpr double kFloor = 1e-9;  // lower bound of a_r and b_r

// Throws unless n >= 8, the tolerated rotors are distinct and in 0..n-1, and margin > 0 when
// there are any.
bool tolerated_failures_checked(int n, const std::vector<int>& tolerated, double margin) {
  if (n < 8)
    throw std::invalid_argument(
        "fault-tolerant problem: needs n >= 8 rotors (7 must remain for omniplus)");
  for (std::size_t j = 0; j < tolerated.size(); ++j) {
    if (tolerated[j] < 0 || tolerated[j] >= n ||
        std::count(tolerated.begin(), tolerated.begin() + static_cast<long>(j), tolerated[j]) > 0)
      throw std::invalid_argument(
          "fault-tolerant problem: tolerated failures must be distinct rotors");
  }
  if (!tolerated.empty() && !(std::isfinite(margin) && margin > 0.0 && margin <= 1.0))
    throw std::invalid_argument("fault-tolerant problem: the null margin must be in (0, 1]");
  return true;
}

Eigen::VectorXd epigraph_start(const RotorGeometry& geometry, const Eigen::VectorXd& v,
                               const std::vector<int>& tolerated) {
  const int n = geometry.rotor_count();
  if (v.size() != 3 * n)
    throw std::invalid_argument("fault-tolerant problem: start must hold 3 n values");
  const Eigen::MatrixXd F = allocation_from(geometry, v);
  Eigen::VectorXd x(5 * n + 1 + n * static_cast<int>(tolerated.size()));
  x.head(3 * n) = v;
  double t = 0.0;
  for (int r = 0; r < n; ++r) {
    const Eigen::VectorXd lambda = gram_eigenvalues(without_column(F, r));
    const double a = std::max(lambda(5) * (1.0 + 1e-6), 2.0 * kFloor);
    const double b = std::clamp(lambda(0) * (1.0 - 1e-6), kFloor, a);
    x(3 * n + 1 + r) = a;
    x(3 * n + 1 + n + r) = b;
    t = std::max(t, std::log(a) - std::log(b));
  }
  x(3 * n) = t + 1e-6;
  for (std::size_t j = 0; j < tolerated.size(); ++j) {
    const int k = tolerated[j];
    FailureNullMargin m = failure_null_margin(geometry, v, k);
    if (m.y.size() == 0) {
      m.y = Eigen::VectorXd::Ones(n);
      m.y(k) = 0.0;
    }
    x.segment(5 * n + 1 + n * static_cast<int>(j), n) = m.y;
  }
  return x;
}

}  // namespace

double worst_single_failure_cond(const RotorGeometry& geometry, const Eigen::VectorXd& v) {
  const Eigen::MatrixXd F = allocation_from(geometry, v);
  double worst = 0.0;
  for (int r = 0; r < geometry.rotor_count(); ++r) {
    const Eigen::VectorXd lambda = gram_eigenvalues(without_column(F, r));
    if (!(lambda(0) > 1e-18 * std::max(lambda(5), 1.0))) return INFINITY;
    worst = std::max(worst, std::sqrt(lambda(5) / lambda(0)));
  }
  return worst;
}

FaultTolerantNlp::FaultTolerantNlp(RotorGeometry geometry, const Eigen::VectorXd& directions,
                                   std::vector<int> tolerated, double margin)
    : StartedNlp((tolerated_failures_checked(geometry.rotor_count(), tolerated, margin),
                  epigraph_start(geometry, directions, tolerated))),
      n_(geometry.rotor_count()),
      geometry_(std::move(geometry)),
      tolerated_(std::move(tolerated)),
      margin_(margin) {}

bool FaultTolerantNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = 5 * n_ + 1 + n_ * tolerated_count();
  m = n_ + 6 + 13 * n_ + 7 * tolerated_count();
  nnz_jac_g = 3 * n_ + 6 * 3 * n_ + n_ * (12 * (3 * n_ + 1) + 3) + tolerated_count() * 25 * n_;
  nnz_h_lag = 0;
  index_style = C_STYLE;
  return true;
}

bool FaultTolerantNlp::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                       Ipopt::Index, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (int i = 0; i < 3 * n_; ++i) {
    x_l[i] = -1.0;
    x_u[i] = 1.0;
  }
  x_l[t_index()] = 0.0;
  x_u[t_index()] = 2e19;
  for (int i = 3 * n_ + 1; i < 5 * n_ + 1; ++i) {
    x_l[i] = kFloor;
    x_u[i] = 2e19;
  }
  for (int i = 0; i < n_; ++i) g_l[i] = g_u[i] = 1.0;
  for (int k = 0; k < 6; ++k) g_l[n_ + k] = g_u[n_ + k] = 0.0;
  for (int row = n_ + 6; row < n_ + 6 + 13 * n_; ++row) {  // every failure row is >= 0
    g_l[row] = 0.0;
    g_u[row] = 2e19;
  }
  for (int j = 0; j < tolerated_count(); ++j) {
    for (int i = 0; i < n_; ++i) {
      const bool failed = i == tolerated_[static_cast<std::size_t>(j)];
      x_l[y_index(j) + i] = failed ? 0.0 : margin_;
      x_u[y_index(j) + i] = failed ? 0.0 : 2e19;
    }
    for (int k = 0; k < 6; ++k) g_l[tolerated_row(j) + k] = g_u[tolerated_row(j) + k] = 0.0;
    g_l[tolerated_row(j) + 6] = g_u[tolerated_row(j) + 6] = n_ - 1;
  }
  return true;
}

bool FaultTolerantNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool,
                              Ipopt::Number& obj_value) {
  obj_value = x[t_index()];
  return true;
}

bool FaultTolerantNlp::eval_grad_f(Ipopt::Index, const Ipopt::Number*, bool,
                                   Ipopt::Number* grad_f) {
  std::fill(grad_f, grad_f + 5 * n_ + 1 + n_ * tolerated_count(), 0.0);
  grad_f[t_index()] = 1.0;
  return true;
}

bool FaultTolerantNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                              Ipopt::Number* g) {
  const Eigen::Map<const Eigen::VectorXd> v(x, 3 * n_);
  const Eigen::MatrixXd F = allocation_from(geometry_, v);
  const double violation = unit_and_balance_rows(v, F, g);
  double worst = 0.0;
  for (int r = 0; r < n_; ++r) {
    const Eigen::VectorXd lambda = gram_eigenvalues(without_column(F, r));
    const int row = failure_row(r);
    const double a = x[a_index(r)], b = x[b_index(r)];
    for (int k = 0; k < 6; ++k) {
      g[row + k] = a - lambda(k);
      g[row + 6 + k] = lambda(k) - b;
    }
    g[row + 12] = x[t_index()] - std::log(a) + std::log(b);
    worst = lambda(0) > 0.0 ? std::max(worst, std::sqrt(lambda(5) / lambda(0))) : INFINITY;
  }
  for (int j = 0; j < tolerated_count(); ++j) {
    const Eigen::Map<const Eigen::VectorXd> y(x + y_index(j), n_);
    const Eigen::Matrix<double, 6, 1> Fy = F * y;
    for (int k = 0; k < 6; ++k) g[tolerated_row(j) + k] = Fy(k);
    g[tolerated_row(j) + 6] = y.sum();
  }
  if (violation < kNearFeasible && (best_.size() == 0 || worst < best_cond_) &&
      keeps_tolerated_failures(geometry_, v, tolerated_, margin_, kNearFeasible)) {
    best_ = v;
    best_cond_ = worst;
  }
  return true;
}

bool FaultTolerantNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                                  Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                                  Ipopt::Number* values) {
  int e = unit_and_balance_jacobian(geometry_, x, iRow, jCol, values);
  if (values == nullptr) {
    for (int r = 0; r < n_; ++r) {
      for (int q = 0; q < 12; ++q) {
        const int row = failure_row(r) + q;
        for (int j = 0; j < 3 * n_; ++j, ++e) {
          iRow[e] = row;
          jCol[e] = j;
        }
        iRow[e] = row;
        jCol[e++] = q < 6 ? a_index(r) : b_index(r);
      }
      for (const int column : {t_index(), a_index(r), b_index(r)}) {
        iRow[e] = failure_row(r) + 12;
        jCol[e++] = column;
      }
    }
    for (int j = 0; j < tolerated_count(); ++j) {
      for (int k = 0; k < 6; ++k) {
        for (int c = 0; c < 3 * n_; ++c, ++e) {
          iRow[e] = tolerated_row(j) + k;
          jCol[e] = c;
        }
        for (int i = 0; i < n_; ++i, ++e) {
          iRow[e] = tolerated_row(j) + k;
          jCol[e] = y_index(j) + i;
        }
      }
      for (int i = 0; i < n_; ++i, ++e) {
        iRow[e] = tolerated_row(j) + 6;
        jCol[e] = y_index(j) + i;
      }
    }
    return true;
  }
  const Eigen::Map<const Eigen::VectorXd> v(x, 3 * n_);
  const Eigen::MatrixXd F = allocation_from(geometry_, v);
  for (int r = 0; r < n_; ++r) {
    const Eigen::MatrixXd Fr = without_column(F, r);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Fr * Fr.transpose());
    for (int q = 0; q < 12; ++q) {
      const Eigen::VectorXd u = eig.eigenvectors().col(q % 6);
      const Eigen::VectorXd Ftu = Fr.transpose() * u;  // zero at rotor r
      const double sign = q < 6 ? -1.0 : 1.0;
      for (int i = 0; i < n_; ++i) {
        const Eigen::Vector3d d =
            2.0 * Ftu(i) * (geometry_.M[static_cast<std::size_t>(i)].transpose() * u);
        for (int c = 0; c < 3; ++c) values[e++] = sign * d(c);
      }
      values[e++] = q < 6 ? 1.0 : -1.0;
    }
    values[e++] = 1.0;
    values[e++] = -1.0 / x[a_index(r)];
    values[e++] = 1.0 / x[b_index(r)];
  }
  for (int j = 0; j < tolerated_count(); ++j) {
    const double* y = x + y_index(j);
    for (int k = 0; k < 6; ++k) {
      for (int i = 0; i < n_; ++i)
        for (int c = 0; c < 3; ++c)
          values[e++] = y[i] * geometry_.M[static_cast<std::size_t>(i)](k, c);
      for (int i = 0; i < n_; ++i)
        values[e++] = geometry_.M[static_cast<std::size_t>(i)].row(k).dot(v.segment<3>(3 * i));
    }
    for (int i = 0; i < n_; ++i) values[e++] = 1.0;
  }
  return true;
}

}  // namespace aerowrench::optimise
