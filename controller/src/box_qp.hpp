// Internal: min 1/2 x^T H x + g^T x s.t. lo <= x <= hi, H symmetric positive definite, n <= 12.
// Primal active-set method on the bounds (a bound-constrained QP always has the feasible start
// clip(x0)); every iterate is feasible, so stopping early still gives a bounded, finite answer.
// Fixed-capacity workspace, no heap.
#pragma once

#include "aerowrench/design/allocation_matrix.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace aerowrench::controller {

class BoxQp {
 public:
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRotors, kMaxRotors>;

  explicit BoxQp(int n);
  // x holds the start on entry (it is clipped first) and the solution on exit. Returns true at a
  // verified optimum (KKT to tolerance), false when the iteration limit stopped it.
  bool solve(const Matrix& H, const RotorVector& g, const RotorVector& lo, const RotorVector& hi,
             RotorVector& x);

 private:
  const int n_;
  // bound_[i]: 0 free, -1 held at lo, +1 held at hi
  Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMaxRotors, 1> bound_;
  Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMaxRotors, 1> free_;
  Matrix Hff_;
  RotorVector gradient_;
  RotorVector rhs_;
  RotorVector step_;
  Eigen::LLT<Matrix> llt_;
};

}  // namespace aerowrench::controller
