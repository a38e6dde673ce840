#include "aerowrench/optimise/park_kim_nlp.hpp"

#include "aerowrench/design/wrench_set.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aerowrench::optimise {

namespace {

double smooth_max0_slope(double x, double epsilon) {
  return 0.5 * (1.0 + x / std::sqrt(x * x + epsilon));
}

template <class S>
bool in_subset(const S& s, int i) {
  for (const int j : s.index)
    if (j == i) return true;
  return false;
}

}  // namespace

ParkKimNlp::ParkKimNlp(RotorGeometry geometry, RequiredWrenchSet rw, double epsilon,
                       Eigen::VectorXd start)
    : StartedNlp(std::move(start)),
      n_(geometry.rotor_count()),
      geometry_(std::move(geometry)),
      rw_(std::move(rw)),
      epsilon_(epsilon) {
  if (n_ < 6 || n_ > 12) throw std::invalid_argument("Park & Kim problem: needs 6..12 rotors");
  if (!(epsilon_ > 0.0))
    throw std::invalid_argument("Park & Kim problem: smoothing epsilon must be > 0 (eq. 23)");
  if (start_point().size() != 4 * n_)
    throw std::invalid_argument("Park & Kim problem: start must hold 4 n values");
  std::vector<int> index{0, 1, 2, 3, 4};
  while (true) {
    subsets_.push_back(Subset{
        index, Eigen::Matrix<double, 6, 1>::Zero(), Eigen::Matrix<double, 6, 5>::Zero(), {}, {}});
    int i = 4;
    while (i >= 0 && index[static_cast<std::size_t>(i)] == n_ - 5 + i) --i;
    if (i < 0) break;
    ++index[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < 5; ++j)
      index[static_cast<std::size_t>(j)] = index[static_cast<std::size_t>(j - 1)] + 1;
  }
  x_ = Eigen::VectorXd::Constant(4 * n_, std::nan(""));
}

int ParkKimNlp::constraint_count() const {
  return 2 * static_cast<int>(subsets_.size()) * rows_per_facet() + n_ + 6;
}

void ParkKimNlp::evaluate(const Ipopt::Number* x) {
  const Eigen::Map<const Eigen::VectorXd> xv(x, 4 * n_);
  if (xv == x_) return;
  x_ = xv;
  jacobian_current_ = false;
  F_ = allocation_from(geometry_, x_.head(3 * n_));
  g_.resize(2 * static_cast<int>(subsets_.size()) * rows_per_facet());
  const double shift = (n_ - 5) * std::sqrt(epsilon_) / 2.0;
  int row = 0;
  for (Subset& s : subsets_) {
    Eigen::Matrix<double, 5, 6> A;
    for (int r = 0; r < 5; ++r) A.row(r) = F_.col(s.index[static_cast<std::size_t>(r)]).transpose();
    Eigen::JacobiSVD<Eigen::Matrix<double, 5, 6>> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    s.c = svd.matrixV().col(5);
    Eigen::Matrix<double, 6, 6> oriented;
    oriented.topRows<5>() = A;
    oriented.row(5) = s.c.transpose();
    if (oriented.determinant() < 0.0) s.c = -s.c;
    const Eigen::Matrix<double, 5, 1> sv = svd.singularValues();
    Eigen::Matrix<double, 5, 5> inv_sigma = Eigen::Matrix<double, 5, 5>::Zero();
    for (int k = 0; k < 5; ++k) inv_sigma(k, k) = sv(k) > 0.0 ? 1.0 / sv(k) : 0.0;
    s.pinv = svd.matrixV().leftCols<5>() * inv_sigma * svd.matrixU().transpose();
    for (int side = 0; side < 2; ++side) {
      const Eigen::Matrix<double, 6, 1> c = (side == 0 ? 1.0 : -1.0) * s.c;
      double d = -shift;
      s.D[side].setZero(n_);
      s.gvec[side].setZero();
      for (int i = 0; i < n_; ++i) {
        if (in_subset(s, i)) continue;  // p_i = c^T a_i = 0 identically: no term, no derivative
        const double p = c.dot(F_.col(i));
        const double span = geometry_.hi(i) - geometry_.lo(i);
        d += geometry_.lo(i) * p + smooth_max0(span * p, epsilon_);
        s.D[side](i) = geometry_.lo(i) + span * smooth_max0_slope(span * p, epsilon_);
        s.gvec[side] += s.D[side](i) * F_.col(i);
      }
      for (int part = 0; part < rows_per_facet(); ++part, ++row)
        g_(row) = part == 0 ? d - c.dot(rw_.hover) - rw_.ball_radius_N * c.head<3>().norm()
                            : d - c.dot(rw_.contacts[static_cast<std::size_t>(part - 1)]);
    }
  }
}

void ParkKimNlp::evaluate_jacobian() {
  if (jacobian_current_) return;
  jacobian_current_ = true;
  jac_.setZero(g_.size(), 3 * n_);
  int row = 0;
  for (const Subset& s : subsets_) {
    for (int side = 0; side < 2; ++side) {
      const Eigen::Matrix<double, 6, 1> c = (side == 0 ? 1.0 : -1.0) * s.c;
      Eigen::Matrix<double, 3, kMaxRotors> Mc;  // column k: M_k^T c, d(c^T a_k)/dv_k
      for (int k = 0; k < n_; ++k)
        Mc.col(k) = geometry_.M[static_cast<std::size_t>(k)].transpose() * c;
      for (int part = 0; part < rows_per_facet(); ++part, ++row) {
        Eigen::Matrix<double, 6, 1> w_eff;
        if (part == 0) {
          const double cf = c.head<3>().norm();
          w_eff = rw_.hover;
          if (cf > 0.0) w_eff.head<3>() += rw_.ball_radius_N * c.head<3>() / cf;
        } else {
          w_eff = rw_.contacts[static_cast<std::size_t>(part - 1)];
        }
        const Eigen::Matrix<double, 6, 1> h = s.gvec[side] - w_eff;
        for (int k = 0; k < n_; ++k) {
          double factor = s.D[side](k);
          for (int p = 0; p < 5; ++p)
            if (s.index[static_cast<std::size_t>(p)] == k) factor = -h.dot(s.pinv.col(p));
          jac_.block<1, 3>(row, 3 * k) = factor * Mc.col(k).transpose();
        }
      }
    }
  }
}

Eigen::VectorXd ParkKimNlp::constraints(const Eigen::VectorXd& x) {
  Eigen::VectorXd g(constraint_count());
  eval_g(4 * n_, x.data(), true, constraint_count(), g.data());
  return g;
}

bool ParkKimNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                              Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = 4 * n_;
  m = constraint_count();
  const int facet_rows = 2 * static_cast<int>(subsets_.size()) * rows_per_facet();
  nnz_jac_g = facet_rows * 3 * n_ + 3 * n_ + 6 * 4 * n_;
  nnz_h_lag = 0;
  index_style = C_STYLE;
  return true;
}

bool ParkKimNlp::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                 Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (int i = 0; i < 3 * n_; ++i) {
    x_l[i] = -1.0;
    x_u[i] = 1.0;
  }
  for (int i = 0; i < n_; ++i) {
    x_l[3 * n_ + i] = geometry_.lo(i);
    x_u[3 * n_ + i] = geometry_.hi(i);
  }
  const int facet_rows = m - n_ - 6;
  for (int r = 0; r < facet_rows; ++r) {
    g_l[r] = 0.0;
    g_u[r] = 2e19;
  }
  for (int i = 0; i < n_; ++i) g_l[facet_rows + i] = g_u[facet_rows + i] = 1.0;
  for (int k = 0; k < 6; ++k) g_l[facet_rows + n_ + k] = g_u[facet_rows + n_ + k] = rw_.hover(k);
  return true;
}

bool ParkKimNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  obj_value = 0.0;
  for (int i = 0; i < n_; ++i) obj_value += std::pow(std::max(0.0, x[3 * n_ + i]), 1.5);
  return true;
}

bool ParkKimNlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  for (int i = 0; i < 3 * n_; ++i) grad_f[i] = 0.0;
  for (int i = 0; i < n_; ++i) grad_f[3 * n_ + i] = 1.5 * std::sqrt(std::max(0.0, x[3 * n_ + i]));
  return true;
}

bool ParkKimNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                        Ipopt::Number* g) {
  evaluate(x);
  const int facet_rows = static_cast<int>(g_.size());
  for (int r = 0; r < facet_rows; ++r) g[r] = g_(r);
  for (int i = 0; i < n_; ++i) g[facet_rows + i] = F_.col(i).head<3>().squaredNorm();
  const Eigen::Map<const Eigen::VectorXd> u(x + 3 * n_, n_);
  const Eigen::Matrix<double, 6, 1> w = F_ * u;
  for (int k = 0; k < 6; ++k) g[facet_rows + n_ + k] = w(k);
  return true;
}

bool ParkKimNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                            Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  const int facet_rows = 2 * static_cast<int>(subsets_.size()) * rows_per_facet();
  int e = 0;
  if (values == nullptr) {
    for (int r = 0; r < facet_rows; ++r)
      for (int j = 0; j < 3 * n_; ++j, ++e) {
        iRow[e] = r;
        jCol[e] = j;
      }
    for (int i = 0; i < n_; ++i)
      for (int a = 0; a < 3; ++a, ++e) {
        iRow[e] = facet_rows + i;
        jCol[e] = 3 * i + a;
      }
    for (int k = 0; k < 6; ++k)
      for (int j = 0; j < 4 * n_; ++j, ++e) {
        iRow[e] = facet_rows + n_ + k;
        jCol[e] = j;
      }
    return true;
  }
  evaluate(x);
  evaluate_jacobian();
  for (int r = 0; r < facet_rows; ++r)
    for (int j = 0; j < 3 * n_; ++j) values[e++] = jac_(r, j);
  for (int i = 0; i < n_; ++i)
    for (int a = 0; a < 3; ++a) values[e++] = 2.0 * x[3 * i + a];
  for (int k = 0; k < 6; ++k) {
    for (int i = 0; i < n_; ++i)
      for (int a = 0; a < 3; ++a)
        values[e++] = x[3 * n_ + i] * geometry_.M[static_cast<std::size_t>(i)](k, a);
    for (int i = 0; i < n_; ++i) values[e++] = F_(k, i);
  }
  return true;
}

}  // namespace aerowrench::optimise
