#include "aerowrench/optimise/failure_null_margin.hpp"

#include "aerowrench/optimise/clp_lp.hpp"

#include <cmath>
#include <stdexcept>

namespace aerowrench::optimise {

FailureNullMargin failure_null_margin(const RotorGeometry& geometry, const Eigen::VectorXd& v,
                                      int r) {
  const int n = geometry.rotor_count();
  if (r < 0 || r >= n) throw std::out_of_range("failure_null_margin: no such rotor");
  // Columns [y (n), s]; rows F y = 0 (6), 1^T y = n - 1, y_i - s >= 0 (i != r).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6 + 1 + n - 1, n + 1);
  A.topLeftCorner(6, n) = allocation_from(geometry, v);
  A.block(6, 0, 1, n).setOnes();
  Eigen::VectorXd row_lo = Eigen::VectorXd::Zero(A.rows());
  Eigen::VectorXd row_hi = Eigen::VectorXd::Zero(A.rows());
  row_lo(6) = row_hi(6) = n - 1;
  for (int i = 0, row = 7; i < n; ++i) {
    if (i == r) continue;
    A(row, i) = 1.0;
    A(row, n) = -1.0;
    row_hi(row++) = INFINITY;
  }
  Eigen::VectorXd cost = Eigen::VectorXd::Zero(n + 1);
  cost(n) = -1.0;
  Eigen::VectorXd col_lo = Eigen::VectorXd::Constant(n + 1, -INFINITY);
  Eigen::VectorXd col_hi = Eigen::VectorXd::Constant(n + 1, INFINITY);
  col_lo(r) = col_hi(r) = 0.0;
  col_hi(n) = 1.0;  // the mean of the entries bounds their least
  const LpResult lp = clp_minimise(A, row_lo, row_hi, cost, col_lo, col_hi);
  FailureNullMargin out;
  if (!lp.optimal) return out;
  out.margin = lp.x(n);
  out.y = lp.x.head(n);
  return out;
}

bool keeps_tolerated_failures(const RotorGeometry& geometry, const Eigen::VectorXd& v,
                              const std::vector<int>& tolerated, double margin, double tolerance) {
  for (const int k : tolerated)
    if (!(failure_null_margin(geometry, v, k).margin >= margin - tolerance)) return false;
  return true;
}

}  // namespace aerowrench::optimise
