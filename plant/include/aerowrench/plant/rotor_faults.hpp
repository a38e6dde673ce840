// Rotor fault injection: from its start time on, a fault replaces what one rotor produces after
// the rotor dynamics (delay, lag, limits), which keep running underneath:
//  - stopped: thrust 0 and rotor speed 0 (so no drag torque either);
//  - stuck: thrust fixed at stuck_thrust_N whatever the command (the value must lie within
//    the rotor's limits), rotor speed sqrt(T / c_f);
//  - loss_of_effectiveness: effectiveness x the healthy thrust, rotor speed sqrt(T / c_f); the
//    drag torque k_i T follows from the same reduced thrust (column i of F).
// The body wrench is so F T with the failed rotor's entry replaced. A fault acts on every
// physics step (or part of one) that starts at or after start_s, and on the outputs at times
// >= start_s; a start within 1e-6 physics step of a time counts as that time. Several faults
// on one rotor: the one that started last acts (at equal starts, the later slot).
// Health per rotor: 1 healthy, 0 stopped, 0 stuck (it no longer follows commands), the
// effectiveness for a loss of effectiveness.
#pragma once

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/design.hpp"

#include <array>

namespace aerowrench {

// The FMU's fault_kind Integer takes these values.
enum class RotorFaultKind : int { none = 0, stopped = 1, stuck = 2, loss_of_effectiveness = 3 };

struct RotorFault {
  int rotor = 0;  // 1-based rotor number; 0 = slot unused
  double start_s = 0.0;
  RotorFaultKind kind = RotorFaultKind::none;
  double stuck_thrust_N = 0.0;  // stuck only
  double effectiveness = 1.0;   // loss_of_effectiveness only, in [0, 1]
};

inline constexpr int kRotorFaultSlots = 4;
using RotorFaultSlots = std::array<RotorFault, kRotorFaultSlots>;

class RotorFaults {
 public:
  // Throws PlantError naming the slot's field: rotor outside 0..n, an unknown kind, start_s not
  // finite and >= 0, stuck_thrust_N outside the rotor's limits, effectiveness outside [0, 1].
  RotorFaults(const Design& design, const RotorFaultSlots& faults, double physics_step_s);

  // The healthy thrust turned into what the rotors produce at time t_s.
  void apply_thrust(double t_s, RotorVector& thrust_N) const;
  // The faulted rotors' speed from the thrust apply_thrust produced (healthy ones keep theirs).
  void apply_speed(double t_s, const RotorVector& thrust_N, RotorVector& speed_radps) const;
  // Health at time t_s, in [0, 1] per rotor (see above); sized to the rotor count.
  void health(double t_s, RotorVector& health) const;

 private:
  const RotorFault* acting(int rotor_index, double t_s) const;  // nullptr: healthy

  RotorFaultSlots faults_;
  RotorVector thrust_coefficient_;
  double tolerance_s_;
};

}  // namespace aerowrench
