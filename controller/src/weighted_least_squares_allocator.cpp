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

Wrench axis_weights(const AllocatorParams& params) {
  Wrench w;
  w << Eigen::Vector3d::Constant(params.force_weight),
      Eigen::Vector3d::Constant(params.torque_weight);
  return w;
}

}  // namespace

WeightedLeastSquaresAllocator::WeightedLeastSquaresAllocator(const Design& design,
                                                             const AllocatorParams& params)
    : WeightedLeastSquaresAllocator(design, axis_weights(checked(params)), params.regularisation) {}

WeightedLeastSquaresAllocator::WeightedLeastSquaresAllocator(const Design& design,
                                                             const Wrench& axis_weight,
                                                             double regularisation)
    : data_(make_allocation_data(design)), qp_(data_.n) {
  FtW2_ = data_.F.transpose() * axis_weight.cwiseAbs2().asDiagonal();
  H_ = FtW2_ * data_.F;
  const double eps = regularisation * H_.trace();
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

std::unique_ptr<Allocator> make_degraded_allocator(const Design& design,
                                                   const AllocatorParams& params) {
  Wrench weight = axis_weights(checked(params));
  weight[5] = 0.0;
  if (design.rotor_count() > 6 && matrix_rank(allocation_matrix(design)) == 6)
    return std::make_unique<BoundedMinNormAllocator>(design, weight, params.regularisation);
  return std::make_unique<WeightedLeastSquaresAllocator>(design, weight, params.regularisation);
}

}  // namespace aerowrench::controller
