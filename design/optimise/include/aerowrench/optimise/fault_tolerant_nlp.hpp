// The fault-tolerant omniplus problem: minimise the worst cond(F) over single rotor failures,
//   min t  s.t.  b_r <= lambda_k(F_r F_r^T) <= a_r (k = 1..6),  log a_r - log b_r <= t  (each r),
//                |v_i|^2 = 1 (Tognon eq. 15),  F 1 = 0 (eq. 17),
// over x = [v (3n), t, a (n), b (n)], where F_r is F without rotor r's column (a failed rotor gives
// no thrust), so that max_r cond(F_r) = exp(t / 2) at a solution. The epigraph form of
// TognonEigenNlp once per failure; d lambda_k / d v_i = 2 (F_r^T q_k)_i M_i^T q_k. L-BFGS only.
#pragma once

#include "aerowrench/optimise/rotor_geometry.hpp"
#include "aerowrench/optimise/started_nlp.hpp"

namespace aerowrench::optimise {

// max_r cond(F_r) for stacked directions v; +inf when a failure leaves rank < 6.
double worst_single_failure_cond(const RotorGeometry& geometry, const Eigen::VectorXd& v);

class FaultTolerantNlp : public StartedNlp {
 public:
  // `directions`: 3n stacked v_i; a_r, b_r and t start just outside the eigenvalues they bound.
  FaultTolerantNlp(RotorGeometry geometry, const Eigen::VectorXd& directions);
  // The evaluated directions of least worst_single_failure_cond with |v_i|^2 - 1 and F 1 below
  // kNearFeasible (empty if none).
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

  int n_;
  RotorGeometry geometry_;
  Eigen::VectorXd best_;
  double best_cond_ = 0.0;
};

}  // namespace aerowrench::optimise
