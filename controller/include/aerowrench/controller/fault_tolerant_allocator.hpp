// Fault-aware control allocation over the healthy rotors.
//
// Health model: rotor i with health h_i in [0, 1] produces h_i times its commanded thrust u_i,
// so the wrench is F diag(h) u with u_min_i <= u_i <= u_max_i. Allocation runs over the actual
// thrusts t_i = h_i u_i of the rotors with h_i > 0 (columns F_i, limits [h_i u_min_i, h_i u_max_i])
// and commands u_i = t_i / h_i: a rotor at half health is commanded twice the thrust a healthy
// one would be. A failed rotor (h_i = 0) is left out and commanded its thrust_min_N.
//
// Full actuation of the healthy set: rank 6 and a strictly positive null vector of its columns
// (Tognon & Franchi Prop. 1, Cor. 2; check_omniplus). Then the configured allocator kind serves the
// healthy set. Otherwise the allocation is degraded, whatever the kind: with rank 6 and at least
// 7 healthy rotors the bounded minimum-norm allocation (Problem 1 with both bounds) still gives
// F t = w exactly when w is reachable; when it is not (or with rank < 6 or fewer than 7 healthy
// rotors) it degrades by the priority force > roll/pitch torque > yaw torque: yaw is given up,
// t minimises ||W5 (F5 t - w5)||^2 + eps ||t||^2 over the thrust box, F5 the force and roll/pitch
// rows (weights of AllocatorParams), so force and roll/pitch are exact whenever the healthy rotors
// can reach them and the yaw torque is whatever that t produces.
#pragma once

#include "aerowrench/controller/allocator.hpp"

#include <memory>

namespace aerowrench::controller {

enum class ActuationState {
  kFull = 0,      // the healthy rotors are fully actuated: the configured allocator serves them
  kDegraded = 1,  // not fully actuated: w exact when reachable, else force and roll/pitch kept and
                  // yaw given up
  kNone = 2       // no healthy rotor: every command at thrust_min, zero wrench
};
// "full", "degraded", "none"
const char* to_string(ActuationState state);

class FaultTolerantAllocator final : public Allocator {
 public:
  // All rotors healthy; throws like make_allocator(design, kind, params).
  FaultTolerantAllocator(const Design& design, AllocatorKind kind, const AllocatorParams& params);

  // One entry per rotor of the design. Throws ControllerError naming rotor_health[i] (1-based)
  // when an entry is not finite or outside [0, 1], or the size is wrong; nothing changes then.
  // Rebuilds the allocator (heap) only when the health differs from the current one.
  void set_rotor_health(const RotorVector& health);
  const RotorVector& rotor_health() const { return health_; }
  ActuationState actuation_state() const { return state_; }

  // No heap allocation. thrust_N is the command u (within the design's limits), wrench_B the
  // wrench the rotors produce with this health, F diag(h) u.
  void allocate(const Wrench& w_B, AllocationResult& out) override;
  AllocatorKind kind() const override { return kind_; }

 private:
  const Design design_;
  const AllocatorKind kind_;
  const AllocatorParams params_;
  const RotorVector u_min_N_;  // the command of a failed rotor
  RotorVector health_;
  ActuationState state_ = ActuationState::kFull;
  Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMaxRotors, 1> healthy_;  // design index per column
  std::unique_ptr<Allocator> inner_;                                 // over the healthy rotors
  AllocationResult inner_out_;
};

}  // namespace aerowrench::controller
