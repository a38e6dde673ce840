// Control allocation: rotor thrusts u (N) for a desired body wrench w = [f_B; tau_B] = F u
// (Tognon & Franchi Sec. IV, Park & Kim eq. 2). One interface, one factory.
#pragma once

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/design.hpp"

#include <memory>
#include <string>

namespace aerowrench::controller {

enum class AllocatorKind {
  kPseudoInverse,   // "pseudo_inverse": u = clip(F^+ w)
  kNullSpaceShift,  // "null_space_shift": Tognon Problem 2, u = F^+ w + lambda° b (eqs. 12-13)
  kBoundedMinNorm,  // "bounded_min_norm": min ||u|| s.t. F u = w, u_min <= u <= u_max (Problem 1,
  //   both bounds), falling back to the weighted least squares below when infeasible
  kWeightedLeastSquares  // "weighted_least_squares": closest achievable wrench (see AllocatorParams)
};

// "pseudo_inverse", "null_space_shift", "bounded_min_norm", "weighted_least_squares";
// throws ControllerError listing the valid names.
AllocatorKind parse_allocator_kind(const std::string& name);
const char* to_string(AllocatorKind kind);

enum class AllocationStatus {
  kExact,     // F u = w within the bounds
  kSaturated  // w not reachable by this allocator within the bounds: u is bounded, F u != w
};

struct AllocationResult {
  RotorVector thrust_N;  // always within [thrust_min, thrust_max] and finite
  Wrench wrench_B;       // the wrench u actually produces: F u
  AllocationStatus status = AllocationStatus::kExact;
};

struct AllocatorParams {
  // Priority outside the available wrench set: u minimises
  //   ||W (F u - w)||^2 + eps ||u||^2, u_min <= u <= u_max, eps = regularisation * trace(F^T W^2 F),
  // W = diag(force_weight * 1_3, torque_weight * 1_3); torque above force keeps the attitude
  // loop alive while the translation lags. Solved exactly (active set on the thrust box).
  double force_weight = 1.0;      // 1/N
  double torque_weight = 10.0;    // 1/(N m)
  double regularisation = 1e-10;  // picks the smallest u among equally close wrenches
};

class Allocator {
 public:
  virtual ~Allocator() = default;
  // No heap allocation; `out` is fully overwritten. A non-finite w gives u = thrust_min, saturated.
  virtual void allocate(const Wrench& w_B, AllocationResult& out) = 0;
  virtual AllocatorKind kind() const = 0;
};

// Precomputes F, F^+, null-space data and bounds from the design. Throws ControllerError when the
// design cannot serve this kind: null_space_shift needs an omniplus design (rank 6 and a positive
// null vector, b = 1 when balanced); bounded_min_norm needs rank(F) = 6; bad params.
std::unique_ptr<Allocator> make_allocator(const Design& design, AllocatorKind kind,
                                          const AllocatorParams& params = {});

}  // namespace aerowrench::controller
