// The fault-tolerant omniplus problem: minimise the worst cond(F) over single rotor failures,
//   min t  s.t.  b_r <= lambda_k(F_r F_r^T) <= a_r (k = 1..6),  log a_r - log b_r <= t  (each r),
//                |v_i|^2 = 1 (Tognon eq. 15),  F 1 = 0 (eq. 17),
// over x = [v (3n), t, a (n), b (n)], where F_r is F without rotor r's column (a failed rotor gives
// no thrust), so that max_r cond(F_r) = exp(t / 2) at a solution. The epigraph form of
// TognonEigenNlp once per failure; d lambda_k / d v_i = 2 (F_r^T q_k)_i M_i^T q_k. L-BFGS only.
// Each tolerated failure k adds y^k (n) with F y^k = 0, y^k_k = 0, sum y^k = n - 1 and
// y^k_i >= margin (i != k): the rotors left after k fails stay omniplus (failure_null_margin.hpp);
// d (F y) / d v_i = y_i M_i, d (F y) / d y_i = M_i v_i.
#pragma once

#include "aerowrench/optimise/rotor_geometry.hpp"
#include "aerowrench/optimise/started_nlp.hpp"

#include <vector>

namespace aerowrench::optimise {

// max_r cond(F_r) for stacked directions v; +inf when a failure leaves rank < 6.
double worst_single_failure_cond(const RotorGeometry& geometry, const Eigen::VectorXd& v);

class FaultTolerantNlp : public StartedNlp {
 public:
  // `directions`: 3n stacked v_i; a_r, b_r and t start just outside the eigenvalues they bound,
  // each y^k at the maximiser of failure_null_margin (or 1 with y_k = 0 when it has none).
  // `tolerated`: distinct 0-based rotors; `margin` > 0 the least y^k_i.
  FaultTolerantNlp(RotorGeometry geometry, const Eigen::VectorXd& directions,
                   std::vector<int> tolerated = {}, double margin = 0.0);
  // The evaluated directions of least worst_single_failure_cond with |v_i|^2 - 1 and F 1 below
  // kNearFeasible and every tolerated failure's margin at least `margin` - kNearFeasible (empty if
  // none).
  const Eigen::VectorXd& best() const { return best_; }
  static constexpr double kNearFeasible = 1e-7;

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;

 private:
  int t_index() const { return 3 * n_; }
  int a_index(int r) const { return 3 * n_ + 1 + r; }
  int b_index(int r) const { return 3 * n_ + 1 + n_ + r; }
  int failure_row(int r) const { return n_ + 6 + 13 * r; }  // 6 a-rows, 6 b-rows, the log row
  int y_index(int j) const { return 5 * n_ + 1 + n_ * j; }  // y of the j-th tolerated failure
  int tolerated_row(int j) const { return n_ + 6 + 13 * n_ + 7 * j; }  // 6 F y rows, the sum row
  int tolerated_count() const { return static_cast<int>(tolerated_.size()); }

  int n_;
  RotorGeometry geometry_;
  std::vector<int> tolerated_;
  double margin_;
  Eigen::VectorXd best_;
  double best_cond_ = 0.0;
};

}  // namespace aerowrench::optimise
