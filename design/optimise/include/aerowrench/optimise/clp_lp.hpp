// Dense linear programs solved by Clp (independent of the basis enumeration in box_lp.hpp).
#pragma once

#include <Eigen/Core>
#include <memory>

class ClpSimplex;

namespace aerowrench::optimise {

struct LpResult {
  bool optimal = false;
  double objective = 0.0;
  Eigen::VectorXd x;  // empty unless optimal
};

// min cost^T x s.t. row_lo <= A x <= row_hi, col_lo <= x <= col_hi (+-inf allowed), loaded once:
// a re-solve after set_row_bounds starts the dual simplex from the previous optimal basis and its
// factorisation (same matrix and cost, so that basis stays dual feasible).
class ClpLp {
 public:
  ClpLp(const Eigen::MatrixXd& A, const Eigen::VectorXd& row_lo, const Eigen::VectorXd& row_hi,
        const Eigen::VectorXd& cost, const Eigen::VectorXd& col_lo, const Eigen::VectorXd& col_hi);
  ~ClpLp();
  ClpLp(const ClpLp&) = delete;
  ClpLp& operator=(const ClpLp&) = delete;

  void set_row_bounds(int row, double lo, double hi);
  LpResult solve();

 private:
  std::unique_ptr<ClpSimplex> model_;
  bool solved_ = false;
};

// One cold solve of the LP above.
LpResult clp_minimise(const Eigen::MatrixXd& A, const Eigen::VectorXd& row_lo,
                      const Eigen::VectorXd& row_hi, const Eigen::VectorXd& cost,
                      const Eigen::VectorXd& col_lo, const Eigen::VectorXd& col_hi);

}  // namespace aerowrench::optimise
