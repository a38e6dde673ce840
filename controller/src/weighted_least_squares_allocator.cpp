#include "aerowrench/controller/error.hpp"
#include "allocators.hpp"

#include <cmath>
#include <string>

namespace aerowrench::controller {
namespace {

const AllocatorParams& checked(const AllocatorParams& params) {
  auto positive = [](double value, const char* name) {
    if (!(std::isfinite(value) && value > 0.0))
      throw ControllerError(std::string("allocator_params.") + name +
                            " must be finite and > 0, got " + std::to_string(value));
  };
  positive(params.force_weight, "force_weight");
  positive(params.torque_weight, "torque_weight");
  positive(params.regularisation, "regularisation");
  return params;
}

}  // namespace

WeightedLeastSquaresAllocator::WeightedLeastSquaresAllocator(const Design& design,
                                                             const AllocatorParams& params)
    : data_(make_allocation_data(design)), qp_(data_.n) {
  checked(params);
  Wrench w2;
  w2 << Eigen::Vector3d::Constant(params.force_weight * params.force_weight),
      Eigen::Vector3d::Constant(params.torque_weight * params.torque_weight);
  FtW2_ = data_.F.transpose() * w2.asDiagonal();
  H_ = FtW2_ * data_.F;
  const double eps = params.regularisation * H_.trace();
  H_.diagonal().array() += eps;
}

void WeightedLeastSquaresAllocator::solve(const Wrench& w_B, AllocationResult& out) {
  RotorVector g = -(FtW2_ * w_B);
  out.thrust_N.noalias() = data_.F_pinv * w_B;  // start: the unconstrained minimum-norm answer
  qp_.solve(H_, g, data_.u_min_N, data_.u_max_N, out.thrust_N);
  out.wrench_B.noalias() = data_.F * out.thrust_N;
  out.status = AllocationStatus::kSaturated;
}

void WeightedLeastSquaresAllocator::allocate(const Wrench& w_B, AllocationResult& out) {
  if (!w_B.allFinite()) return reject_non_finite(data_, out);
  solve(w_B, out);
  if ((out.wrench_B - w_B).cwiseAbs().maxCoeff() <=
      kExactTolerance * (1.0 + w_B.cwiseAbs().maxCoeff()))
    out.status = AllocationStatus::kExact;
}

}  // namespace aerowrench::controller
