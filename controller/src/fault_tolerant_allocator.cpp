#include "aerowrench/controller/fault_tolerant_allocator.hpp"

#include "aerowrench/controller/error.hpp"
#include "aerowrench/design/rotor_subset.hpp"
#include "allocators.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace aerowrench::controller {
namespace {

void check_health(const RotorVector& health, int n) {
  if (health.size() != n)
    throw ControllerError("rotor_health has " + std::to_string(health.size()) +
                          " entries, the design has " + std::to_string(n) + " rotors");
  for (int i = 0; i < n; ++i) {
    if (!(std::isfinite(health[i]) && health[i] >= 0.0 && health[i] <= 1.0))
      throw ControllerError("rotor_health[" + std::to_string(i + 1) + "]",
                            " must be in [0, 1], got " + std::to_string(health[i]), &health[i]);
  }
}

// The healthy rotors as a design of their own, with the actual-thrust limits h_i [u_min, u_max].
Design healthy_design(const Design& design, const RotorVector& health) {
  std::vector<int> failed;
  for (int i = 0; i < design.rotor_count(); ++i)
    if (health[i] == 0.0) failed.push_back(i);
  Design reduced = without_rotors(design, failed);
  for (int i = 0, k = 0; i < design.rotor_count(); ++i) {
    if (health[i] == 0.0) continue;
    reduced.rotors[k].thrust_min_N *= health[i];
    reduced.rotors[k++].thrust_max_N *= health[i];
  }
  return reduced;
}

}  // namespace

const char* to_string(ActuationState state) {
  switch (state) {
    case ActuationState::kFull: return "full";
    case ActuationState::kDegraded: return "degraded";
    case ActuationState::kNone: return "none";
  }
  return "unknown";
}

FaultTolerantAllocator::FaultTolerantAllocator(const Design& design, AllocatorKind kind,
                                               const AllocatorParams& params)
    : design_(design),
      kind_(kind),
      params_(params),
      u_min_N_(design.thrust_min_N()),
      health_(RotorVector::Ones(design.rotor_count())),
      healthy_(Eigen::VectorXi::LinSpaced(design.rotor_count(), 0, design.rotor_count() - 1)),
      inner_(make_allocator(design, kind, params)) {
  inner_out_.thrust_N.resize(design.rotor_count());
}

void FaultTolerantAllocator::set_rotor_health(const RotorVector& health) {
  check_health(health, design_.rotor_count());
  if (health == health_) return;
  const Design reduced = healthy_design(design_, health);
  std::unique_ptr<Allocator> inner;
  ActuationState state = ActuationState::kNone;
  if (reduced.rotor_count() > 0) {
    const bool full = check_omniplus(allocation_matrix(reduced)).omniplus;
    state = full ? ActuationState::kFull : ActuationState::kDegraded;
    inner =
        full ? make_allocator(reduced, kind_, params_) : make_degraded_allocator(reduced, params_);
  }
  healthy_.resize(reduced.rotor_count());
  for (int i = 0, k = 0; i < design_.rotor_count(); ++i)
    if (health[i] != 0.0) healthy_[k++] = i;
  health_ = health;
  state_ = state;
  inner_ = std::move(inner);
  inner_out_.thrust_N.resize(reduced.rotor_count());
}

void FaultTolerantAllocator::allocate(const Wrench& w_B, AllocationResult& out) {
  out.thrust_N = u_min_N_;
  if (!inner_) {
    out.wrench_B.setZero();
    out.status = AllocationStatus::kSaturated;
    return;
  }
  inner_->allocate(w_B, inner_out_);
  for (int k = 0; k < healthy_.size(); ++k) {
    const int i = healthy_[k];
    const Rotor& rotor = design_.rotors[i];
    out.thrust_N[i] =
        std::clamp(inner_out_.thrust_N[k] / health_[i], rotor.thrust_min_N, rotor.thrust_max_N);
  }
  out.wrench_B = inner_out_.wrench_B;  // sum of F_i t_i = F diag(h) u
  out.status = inner_out_.status;
}

}  // namespace aerowrench::controller
