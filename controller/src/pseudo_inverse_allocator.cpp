#include "allocators.hpp"

namespace aerowrench::controller {

PseudoInverseAllocator::PseudoInverseAllocator(const Design& design)
    : data_(make_allocation_data(design)) {}

void PseudoInverseAllocator::allocate(const Wrench& w_B, AllocationResult& out) {
  if (!w_B.allFinite()) return reject_non_finite(data_, out);
  out.thrust_N.noalias() = data_.F_pinv * w_B;
  const bool inside = clamp_to_bounds(data_, out.thrust_N, kBoundToleranceN);
  out.wrench_B.noalias() = data_.F * out.thrust_N;
  const bool reached =
      (out.wrench_B - w_B).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + w_B.cwiseAbs().maxCoeff());
  out.status = inside && reached ? AllocationStatus::kExact : AllocationStatus::kSaturated;
}

}  // namespace aerowrench::controller
