// Internal: the constant data every allocator precomputes from the design.
#pragma once

#include "aerowrench/controller/allocator.hpp"

#include <Eigen/Core>

namespace aerowrench::controller {

using PseudoInverse = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxRotors, 6>;
// Orthonormal basis of null(F) for rank(F) = 6: n x (n - 6), at most 12 x 6.
using NullBasis = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRotors, 6>;

struct AllocationData {
  int n = 0;
  int rank = 0;
  AllocationMatrix F;
  PseudoInverse F_pinv;  // Moore-Penrose pseudo-inverse F^+ (SVD, relative tolerance 1e-9)
  RotorVector u_min_N;
  RotorVector u_max_N;
};

// Throws DesignError for an invalid design.
AllocationData make_allocation_data(const Design& design);
// Orthonormal null-space basis; throws ControllerError naming `who` unless rank(F) = 6.
NullBasis null_basis_rank6(const AllocationData& data, const char* who);

// u clamped into [u_min, u_max]; true when nothing had to move by more than tol_N.
bool clamp_to_bounds(const AllocationData& data, RotorVector& u, double tol_N);
// The answer to a non-finite request: u = u_min, F u, saturated.
void reject_non_finite(const AllocationData& data, AllocationResult& out);

}  // namespace aerowrench::controller
