#include "allocators.hpp"

namespace aerowrench::controller {

BoundedMinNormAllocator::BoundedMinNormAllocator(const Design& design,
                                                 const AllocatorParams& params)
    : data_(make_allocation_data(design)),
      N_(null_basis_rank6(data_, "bounded_min_norm")),
      qp_(N_),
      fallback_(design, params) {}

BoundedMinNormAllocator::BoundedMinNormAllocator(const Design& design,
                                                 const Wrench& fallback_weight,
                                                 double regularisation)
    : data_(make_allocation_data(design)),
      N_(null_basis_rank6(data_, "bounded_min_norm")),
      qp_(N_),
      fallback_(design, fallback_weight, regularisation) {}

void BoundedMinNormAllocator::allocate(const Wrench& w_B, AllocationResult& out) {
  if (!w_B.allFinite()) return reject_non_finite(data_, out);
  out.thrust_N.noalias() = data_.F_pinv * w_B;  // u*
  const RotorVector lo = data_.u_min_N - out.thrust_N;
  const RotorVector hi = data_.u_max_N - out.thrust_N;
  MinNormQp::Vector z;
  if (!qp_.solve(lo, hi, kBoundToleranceN, z)) return fallback_.solve(w_B, out);
  out.thrust_N.noalias() += N_ * z;
  clamp_to_bounds(data_, out.thrust_N, kBoundToleranceN);
  out.wrench_B.noalias() = data_.F * out.thrust_N;
  out.status = AllocationStatus::kExact;
}

}  // namespace aerowrench::controller
