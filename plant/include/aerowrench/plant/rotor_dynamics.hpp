// Rotor dynamics per rotor: transport delay (whole physics steps) on the command, then a
// first-order lag discretised exactly (zero-order hold), and the design's thrust limits.
// Two motor models (MotorModel):
//  - rotor_speed (Tognon tech. report Sec. D, E): the command is clipped to the thrust limits,
//    omega_cmd = sqrt(T_cmd / c_f), omega' = (omega_cmd - omega) / tau, thrust T = c_f omega^2
//    (and the drag torque k_i T = c_d omega^2 from the same omega);
//  - thrust: T' = (u - T) / tau on the unclipped command u, the lag state clipped to the limits
//    (no wind-up), rotor speed from T = c_f omega^2.
// With tau = 0 both give T = clip(u) bit for bit.
#pragma once

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/design.hpp"

#include <vector>

namespace aerowrench {

// The FMU's motor_model Integer takes these values.
enum class MotorModel : int {
  rotor_speed = 0,  // lag and delay on the commanded rotor speed (the report's model)
  thrust = 1,       // lag and delay on the commanded thrust
};

struct RotorDynamicsState {
  std::vector<double> delay_line;  // delay_steps x n commands, ring buffer
  int delay_head = 0;
  RotorVector thrust_N;  // thrust at the current time (within the limits)
  // MotorModel::rotor_speed only (empty for MotorModel::thrust): the lag state omega at the
  // current time, with thrust_N = c_f omega^2.
  RotorVector speed_radps;
};

// The checks of RotorDynamics' timing arguments (step > 0, tau >= 0, 0 <= delay <= 10 s): throws
// PlantError naming the parameter and pointing at the argument, so pass the parameters
// themselves (validate_plant_params passes PlantParams' fields).
void check_rotor_timing(const double& physics_step_s, const double& time_constant_s,
                        const double& delay_s);
// Throws PlantError naming motor_model when `model` is not one of MotorModel's values.
void check_motor_model(MotorModel model);

class RotorDynamics {
 public:
  // Throws PlantError for tau < 0, delay < 0, step <= 0, an unknown model. initial_thrust_N
  // sizes n and fills the delay line (the command "before" time 0).
  RotorDynamics(const Design& design, double physics_step_s, double time_constant_s, double delay_s,
                const RotorVector& initial_thrust_N, MotorModel model = MotorModel::rotor_speed);

  // One physics step with the command held over it. Returns the mean thrust over the step (the
  // exact integral of the lag response), which is what the plant applies; thrust_N() is then
  // the thrust at the end of the step.
  const RotorVector& step(const RotorVector& command_N) { return step(command_N, step_s_, true); }
  // A part of dt_s <= physics_step_s of a physics step (the plant ends a communication step
  // that is not a multiple of the physics step with one). The delay line moves once per
  // physics step: every part applies the command delayed by the whole step, and the command
  // of the part that ends the step (ends_step) enters the line.
  const RotorVector& step(const RotorVector& command_N, double dt_s, bool ends_step);

  const RotorVector& thrust_N() const { return state_.thrust_N; }
  const RotorVector& applied_thrust_N() const { return applied_N_; }
  RotorVector rotor_speed_radps() const;  // the lag state, or sqrt(T / c_f) for the thrust model
  int delay_steps() const { return delay_steps_; }
  double delay_s() const { return delay_steps_ * step_s_; }
  MotorModel model() const { return model_; }
  static constexpr double kMaxMotorDelay_s = 10.0;
  int rotor_count() const { return static_cast<int>(thrust_min_N_.size()); }

  const RotorDynamicsState& state() const { return state_; }
  void set_state(const RotorDynamicsState& state);  // throws PlantError on a size mismatch

 private:
  // The lag's weights over a step of dt: decay = exp(-dt / tau), mean_1 = (1/dt) int_0^dt
  // exp(-s / tau) ds and mean_2 the same of exp(-2 s / tau); all 0 for tau = 0.
  struct LagWeights {
    double decay = 0.0;
    double mean_1 = 0.0;
    double mean_2 = 0.0;
  };
  LagWeights weights(double dt_s) const;
  void step_thrust(int i, double target_N, const LagWeights& w);
  void step_speed(int i, double target_N, const LagWeights& w);

  double step_s_;
  int delay_steps_;
  double time_constant_s_;
  MotorModel model_;
  LagWeights step_weights_;  // for a whole physics step
  RotorVector thrust_min_N_, thrust_max_N_, thrust_coefficient_;
  RotorDynamicsState state_;
  RotorVector applied_N_;
};

}  // namespace aerowrench
