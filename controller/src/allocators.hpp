// Internal: the concrete allocators behind make_allocator().
#pragma once

#include "allocation_data.hpp"
#include "box_qp.hpp"
#include "min_norm_qp.hpp"

namespace aerowrench::controller {

// Bound violations below this (N) count as inside; they are clamped away.
constexpr double kBoundToleranceN = 1e-9;

// u = clip(F^+ w); exact when F^+ w is already within the bounds.
class PseudoInverseAllocator final : public Allocator {
 public:
  explicit PseudoInverseAllocator(const Design& design);
  void allocate(const Wrench& w_B, AllocationResult& out) override;
  AllocatorKind kind() const override { return AllocatorKind::kPseudoInverse; }

 private:
  const AllocationData data_;
};

// Tognon Problem 2: u° = u* + lambda° b, u* = F^+ w, lambda° = max(0, max_i (u_min_i - u*_i) / b_i)
// (eq. 12; the max with 0 keeps lambda >= 0 as Problem 2 asks, and is never active for u_min >= 0
// by Prop. 4). b = 1 for balanced designs, else the positive null vector of check_omniplus.
// Saturated (and clipped) when u° exceeds thrust_max.
class NullSpaceShiftAllocator final : public Allocator {
 public:
  explicit NullSpaceShiftAllocator(const Design& design);
  void allocate(const Wrench& w_B, AllocationResult& out) override;
  AllocatorKind kind() const override { return AllocatorKind::kNullSpaceShift; }

 private:
  const AllocationData data_;
  RotorVector b_;
};

// Closest achievable wrench: min ||W (F u - w)||^2 + eps ||u||^2 over the thrust box (AllocatorParams).
// Exact when max |F u - w| <= kExactTolerance (1 + max |w|): the regularisation biases F u by about
// regularisation * |u| / sigma_min^2 inside the available set.
class WeightedLeastSquaresAllocator final : public Allocator {
 public:
  static constexpr double kExactTolerance = 1e-6;
  WeightedLeastSquaresAllocator(const Design& design, const AllocatorParams& params);
  // The same with one weight per wrench axis (>= 0; a zero weight gives that axis up).
  WeightedLeastSquaresAllocator(const Design& design, const Wrench& axis_weight,
                                double regularisation);
  void allocate(const Wrench& w_B, AllocationResult& out) override;
  AllocatorKind kind() const override { return AllocatorKind::kWeightedLeastSquares; }
  // The same solve with the status forced (used as the fallback of the bounded allocator).
  void solve(const Wrench& w_B, AllocationResult& out);

 private:
  const AllocationData data_;
  BoxQp::Matrix H_;                                                  // F^T W^2 F + eps I
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxRotors, 6> FtW2_;  // F^T W^2
  BoxQp qp_;
};

// Tognon Problem 1 with both bounds, solved exactly: u = u* + N z with N an orthonormal basis of
// null(F) (u* ⊥ N z, so ||u||^2 = ||u*||^2 + ||z||^2) and z = argmin ||z|| s.t.
// u_min - u* <= N z <= u_max - u*, a dual active-set QP in n - 6 <= 6 unknowns. When that box is empty
// (w outside the available wrench set) it falls back to the weighted least squares, saturated.
class BoundedMinNormAllocator final : public Allocator {
 public:
  BoundedMinNormAllocator(const Design& design, const AllocatorParams& params);
  // The same with the fallback's per-axis weights (WeightedLeastSquaresAllocator).
  BoundedMinNormAllocator(const Design& design, const Wrench& fallback_weight,
                          double regularisation);
  void allocate(const Wrench& w_B, AllocationResult& out) override;
  AllocatorKind kind() const override { return AllocatorKind::kBoundedMinNorm; }

 private:
  const AllocationData data_;
  const NullBasis N_;
  MinNormQp qp_;
  WeightedLeastSquaresAllocator fallback_;
};

// The degraded allocation of FaultTolerantAllocator (fault_tolerant_allocator.hpp): with rank 6
// and at least 7 rotors the bounded minimum-norm allocation, exact when w is reachable; otherwise,
// or with fewer rotors, the weighted least squares of params with the yaw weight 0.
std::unique_ptr<Allocator> make_degraded_allocator(const Design& design,
                                                   const AllocatorParams& params);

}  // namespace aerowrench::controller
