// Rotor dynamics per rotor: transport delay (whole physics steps), first-order lag
// T' = (u - T) / tau discretised exactly (zero-order hold), then the design's thrust limits.
// The lag state is clipped to the limits (no wind-up). Rotor speed from T = c_f omega^2.
#pragma once

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/design.hpp"

#include <vector>

namespace aerowrench {

struct RotorDynamicsState {
  std::vector<double> delay_line;  // delay_steps x n commands, ring buffer
  int delay_head = 0;
  RotorVector thrust_N;  // lag state at the current time (within the limits)
};

// The checks of RotorDynamics' timing arguments (step > 0, tau >= 0, 0 <= delay <= 10 s): throws
// PlantError naming the parameter and pointing at the argument, so pass the parameters
// themselves (validate_plant_params passes PlantParams' fields).
void check_rotor_timing(const double& physics_step_s, const double& time_constant_s,
                        const double& delay_s);

class RotorDynamics {
 public:
  // Throws PlantError for tau < 0, delay < 0, step <= 0. initial_thrust_N sizes n and fills the
  // delay line (the command "before" time 0).
  RotorDynamics(const Design& design, double physics_step_s, double time_constant_s, double delay_s,
                const RotorVector& initial_thrust_N);

  // One physics step with the command held over it. Returns the mean thrust over the step (the
  // exact integral of the lag response, clipped), which is what the plant applies; thrust_N()
  // is then the thrust at the end of the step.
  const RotorVector& step(const RotorVector& command_N) { return step(command_N, step_s_, true); }
  // A part of dt_s <= physics_step_s of a physics step (the plant ends a communication step
  // that is not a multiple of the physics step with one). The delay line moves once per
  // physics step: every part applies the command delayed by the whole step, and the command
  // of the part that ends the step (ends_step) enters the line.
  const RotorVector& step(const RotorVector& command_N, double dt_s, bool ends_step);

  const RotorVector& thrust_N() const { return state_.thrust_N; }
  const RotorVector& applied_thrust_N() const { return applied_N_; }
  RotorVector rotor_speed_radps() const;  // sqrt(T / c_f)
  int delay_steps() const { return delay_steps_; }
  double delay_s() const { return delay_steps_ * step_s_; }
  static constexpr double kMaxMotorDelay_s = 10.0;
  int rotor_count() const { return static_cast<int>(thrust_min_N_.size()); }

  const RotorDynamicsState& state() const { return state_; }
  void set_state(const RotorDynamicsState& state);  // throws PlantError on a size mismatch

 private:
  double step_s_;
  int delay_steps_;
  double time_constant_s_;
  double alpha_;  // 1 - exp(-h / tau): end-of-step gain
  double beta_;   // tau / h * (1 - exp(-h / tau)): weight of the start value in the step mean
  RotorVector thrust_min_N_, thrust_max_N_, thrust_coefficient_;
  RotorDynamicsState state_;
  RotorVector applied_N_;
};

}  // namespace aerowrench
