// Problem 3 in epigraph form, smooth where cond(F) is not: over x = [v (3n), a, b]
//   min log a - log b  s.t.  b <= lambda_k(F F^T) <= a (k = 1..6), |v_i|^2 = 1 (eq. 15), F 1 = 0 (eq. 17),
// so that cond(F) = sqrt(a / b) at a solution. A repeated extreme eigenvalue (where sigma_max / sigma_min
// has a kink) is several active constraints here instead of a kink in the objective.
// d lambda_k / d v_i = 2 (F^T q_k)_i M_i^T q_k for the unit eigenvector q_k of F F^T; the exact
// Hessian of the Lagrangian from the second-order eigenvalue perturbation
//   d2 lambda_k = 2 sum_i (q_k^T M_i dv_i)^2 + 2 sum_{j != k} (q_j^T dG q_k)^2 / (lambda_k - lambda_j),
// whose pair terms enter as (w_k - w_j) / (lambda_k - lambda_j) for the eigenvalue weights w_k of the
// multipliers; a pair closer than kClusterGap (relative) counts as one cluster of equal weight (no term).
#pragma once

#include "aerowrench/optimise/rotor_geometry.hpp"
#include "aerowrench/optimise/started_nlp.hpp"

namespace aerowrench::optimise {

class TognonEigenNlp : public StartedNlp {
 public:
  // `directions`: 3n stacked v_i; a and b start just outside the extreme eigenvalues of F F^T.
  TognonEigenNlp(RotorGeometry geometry, const Eigen::VectorXd& directions);
  // The evaluated directions of least cond(F) with |v_i|^2 - 1 and F 1 below kNearFeasible (empty if
  // none): the iterates need not descend monotonically in cond(F).
  const Eigen::VectorXd& best() const { return best_; }
  static constexpr double kNearFeasible = 1e-7;
  static constexpr double kClusterGap = 1e-9;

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
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;

 private:
  int n_;
  RotorGeometry geometry_;
  Eigen::VectorXd best_;
  double best_cond_ = 0.0;
};

}  // namespace aerowrench::optimise
