// Dense linear programs solved by Clp (independent of the basis enumeration in box_lp.hpp).
#pragma once

#include <Eigen/Core>

namespace aerowrench::optimise {

struct LpResult {
  bool optimal = false;
  double objective = 0.0;
  Eigen::VectorXd x;  // empty unless optimal
};

// min cost^T x s.t. row_lo <= A x <= row_hi, col_lo <= x <= col_hi (+-inf allowed).
LpResult clp_minimise(const Eigen::MatrixXd& A, const Eigen::VectorXd& row_lo, const Eigen::VectorXd& row_hi,
                      const Eigen::VectorXd& cost, const Eigen::VectorXd& col_lo, const Eigen::VectorXd& col_hi);

}  // namespace aerowrench::optimise
