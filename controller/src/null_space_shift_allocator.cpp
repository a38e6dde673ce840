#include "aerowrench/controller/error.hpp"
#include "allocators.hpp"

#include <algorithm>

namespace aerowrench::controller {

NullSpaceShiftAllocator::NullSpaceShiftAllocator(const Design& design)
    : data_(make_allocation_data(design)) {
  const Eigen::MatrixXd F = data_.F;
  if (is_balanced(F)) {
    b_ = RotorVector::Ones(data_.n);
    return;
  }
  const OmniplusReport report = check_omniplus(F);
  if (!report.omniplus)
    throw ControllerError("null_space_shift allocator needs an omniplus design (Tognon Prop. 1): " +
                          report.reason);
  b_ = report.null_vector;
}

void NullSpaceShiftAllocator::allocate(const Wrench& w_B, AllocationResult& out) {
  if (!w_B.allFinite()) return reject_non_finite(data_, out);
  out.thrust_N.noalias() = data_.F_pinv * w_B;  // u*
  double lambda = 0.0;                          // eq. 12, kept >= 0 (Problem 2)
  for (int i = 0; i < data_.n; ++i)
    lambda = std::max(lambda, (data_.u_min_N[i] - out.thrust_N[i]) / b_[i]);
  out.thrust_N += lambda * b_;  // eq. 13
  const bool inside = clamp_to_bounds(data_, out.thrust_N, kBoundToleranceN);
  out.wrench_B.noalias() = data_.F * out.thrust_N;
  const bool reached =
      (out.wrench_B - w_B).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + w_B.cwiseAbs().maxCoeff());
  out.status = inside && reached ? AllocationStatus::kExact : AllocationStatus::kSaturated;
}

}  // namespace aerowrench::controller
