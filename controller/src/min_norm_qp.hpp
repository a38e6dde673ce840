// Internal: min 1/2 ||z||^2 s.t. lo_i <= N_i z <= hi_i (rows i of N: m <= 12, z in R^k, k <= 6),
// the null-space form of the bounded minimum-norm allocation (Tognon eq. 11 with both bounds).
// Goldfarb & Idnani's dual active-set method with Hessian I: it starts at the unconstrained minimum
// z = 0, adds the most violated bound each step and keeps the multipliers >= 0, so it either ends at
// the exact optimum or proves the bounds infeasible. The active normals are kept as N_A = Q R
// (Gram-Schmidt, re-orthogonalised once). Plain fixed arrays: no heap, no dynamic-size overhead.
#pragma once

#include "allocation_data.hpp"

#include <Eigen/Core>

namespace aerowrench::controller {

class MinNormQp {
 public:
  static constexpr int kMaxDim = 6;
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDim, 1>;

  explicit MinNormQp(const NullBasis& N);
  // Returns true with the optimum z when the bounds are feasible (violations <= tol); false when
  // they are not (or after the iteration limit, never reached in practice).
  bool solve(const RotorVector& lo, const RotorVector& hi, double tol, Vector& z);

 private:
  // k = 1 (n = 7): the bounds cut an interval of z; the optimum is the point of it nearest 0.
  bool solve_1d(const RotorVector& lo, const RotorVector& hi, double tol, Vector& z) const;
  // n_j = +N_i for the lower bound j = 2i, -N_i for the upper bound j = 2i + 1.
  void load_normal(int constraint, double* out) const;
  // d = (I - Q Q^T) n and t = Q^T n; returns ||d||^2.
  double project(const double* n, double* d, double* t) const;
  void append(int constraint, double lambda, const double* d, const double* t, double d_norm);
  void drop(int position);  // removes an active bound and rebuilds Q R

  int m_ = 0;
  int k_ = 0;
  double N_[kMaxRotors][kMaxDim] = {};
  int q_ = 0;  // number of active bounds
  int active_[kMaxDim] = {};
  double lambda_[kMaxDim] = {};
  double Q_[kMaxDim][kMaxDim] = {};  // Q_[c] is the c-th orthonormal column
  double R_[kMaxDim][kMaxDim] = {};  // upper triangular, R_[row][col]
};

}  // namespace aerowrench::controller
