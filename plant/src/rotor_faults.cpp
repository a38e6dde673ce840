#include "aerowrench/plant/rotor_faults.hpp"

#include "checks.hpp"

#include <cmath>
#include <string>

namespace aerowrench {
namespace {

void check_fault(const Design& design, const RotorFault& f, const std::string& name) {
  const int n = design.rotor_count();
  if (f.rotor < 0 || f.rotor > n) {
    throw PlantError(name + ".rotor = " + std::to_string(f.rotor) + " is not a rotor of design '" +
                     design.name + "' (1.." + std::to_string(n) + ", 0 = unused)");
  }
  const int kind = static_cast<int>(f.kind);
  if (kind < 0 || kind > static_cast<int>(RotorFaultKind::loss_of_effectiveness)) {
    throw PlantError(name + ".kind = " + std::to_string(kind) +
                     " is not a fault kind (0 none, 1 stopped, 2 stuck, 3 loss_of_effectiveness)");
  }
  require_non_negative(f.start_s, name + ".start_s");
  require_finite(f.stuck_thrust_N, name + ".stuck_thrust_N");
  if (f.rotor > 0 && f.kind == RotorFaultKind::stuck) {
    const Rotor& r = design.rotors[f.rotor - 1];
    if (!(f.stuck_thrust_N >= r.thrust_min_N && f.stuck_thrust_N <= r.thrust_max_N)) {
      throw PlantError(name + ".stuck_thrust_N",
                       " = " + number_text(f.stuck_thrust_N) + " N is outside rotor " +
                           std::to_string(f.rotor) + "'s limits [" + number_text(r.thrust_min_N) +
                           ", " + number_text(r.thrust_max_N) + "] N",
                       &f.stuck_thrust_N);
    }
  }
  if (!(f.effectiveness >= 0.0 && f.effectiveness <= 1.0)) {
    throw PlantError(name + ".effectiveness",
                     " = " + number_text(f.effectiveness) + " is not in [0, 1]", &f.effectiveness);
  }
}

}  // namespace

RotorFaults::RotorFaults(const Design& design, const RotorFaultSlots& faults, double physics_step_s)
    : faults_(faults), tolerance_s_(1e-6 * physics_step_s) {
  for (int k = 0; k < kRotorFaultSlots; ++k) {
    check_fault(design, faults[k], "faults[" + std::to_string(k) + "]");
  }
  const int n = design.rotor_count();
  thrust_coefficient_.resize(n);
  for (int i = 0; i < n; ++i) thrust_coefficient_[i] = design.rotors[i].thrust_coefficient;
}

const RotorFault* RotorFaults::acting(int rotor_index, double t_s) const {
  const RotorFault* found = nullptr;
  for (const RotorFault& f : faults_) {
    if (f.rotor != rotor_index + 1 || f.kind == RotorFaultKind::none) continue;
    if (t_s < f.start_s - tolerance_s_) continue;
    if (found == nullptr || f.start_s >= found->start_s) found = &f;
  }
  return found;
}

void RotorFaults::apply_thrust(double t_s, RotorVector& thrust_N) const {
  for (Eigen::Index i = 0; i < thrust_N.size(); ++i) {
    const RotorFault* f = acting(static_cast<int>(i), t_s);
    if (f == nullptr) continue;
    switch (f->kind) {
      case RotorFaultKind::stopped: thrust_N[i] = 0.0; break;
      case RotorFaultKind::stuck: thrust_N[i] = f->stuck_thrust_N; break;
      case RotorFaultKind::loss_of_effectiveness: thrust_N[i] *= f->effectiveness; break;
      case RotorFaultKind::none: break;
    }
  }
}

void RotorFaults::apply_speed(double t_s, const RotorVector& thrust_N,
                              RotorVector& speed_radps) const {
  for (Eigen::Index i = 0; i < thrust_N.size(); ++i) {
    if (acting(static_cast<int>(i), t_s) == nullptr) continue;
    speed_radps[i] = std::sqrt(std::fmax(thrust_N[i], 0.0) / thrust_coefficient_[i]);
  }
}

void RotorFaults::health(double t_s, RotorVector& health) const {
  health.setOnes(thrust_coefficient_.size());
  for (Eigen::Index i = 0; i < health.size(); ++i) {
    const RotorFault* f = acting(static_cast<int>(i), t_s);
    if (f == nullptr) continue;
    health[i] = f->kind == RotorFaultKind::loss_of_effectiveness ? f->effectiveness : 0.0;
  }
}

}  // namespace aerowrench
