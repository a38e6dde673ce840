#include "aerowrench/plant/rotor_dynamics.hpp"

#include "checks.hpp"

#include <cmath>
#include <string>

namespace aerowrench {
namespace {

// A restored rotor state's values: commands finite, the lag state within the design's limits
// (step() keeps it there). Throws PlantError naming the entry.
void check_rotor_state_values(const RotorDynamicsState& state, const RotorVector& thrust_min_N,
                              const RotorVector& thrust_max_N) {
  for (std::size_t k = 0; k < state.delay_line.size(); ++k) {
    if (!std::isfinite(state.delay_line[k])) {
      throw PlantError("rotor state: delay_line[" + std::to_string(k) +
                       "] = " + number_text(state.delay_line[k]) + " is not finite");
    }
  }
  for (Eigen::Index i = 0; i < state.thrust_N.size(); ++i) {
    const double T = state.thrust_N[i];
    if (!(T >= thrust_min_N[i] && T <= thrust_max_N[i])) {
      throw PlantError("rotor state: thrust_N[" + std::to_string(i) + "] = " + number_text(T) +
                       " N is outside the rotor's limits [" + number_text(thrust_min_N[i]) + ", " +
                       number_text(thrust_max_N[i]) + "] N");
    }
  }
}

}  // namespace

void check_rotor_timing(const double& physics_step_s, const double& time_constant_s,
                        const double& delay_s) {
  require_positive(physics_step_s, "physics_step_s");
  require_non_negative(time_constant_s, "motor_time_constant_s");
  require_non_negative(delay_s, "motor_delay_s");
  if (delay_s > RotorDynamics::kMaxMotorDelay_s) {
    throw PlantError("motor_delay_s",
                     " = " + number_text(delay_s) + " exceeds " +
                         number_text(RotorDynamics::kMaxMotorDelay_s) + " s",
                     &delay_s);
  }
}

RotorDynamics::RotorDynamics(const Design& design, double physics_step_s, double time_constant_s,
                             double delay_s, const RotorVector& initial_thrust_N)
    : step_s_(physics_step_s), time_constant_s_(time_constant_s) {
  check_rotor_timing(physics_step_s, time_constant_s, delay_s);
  const int n = design.rotor_count();
  if (initial_thrust_N.size() != n) {
    throw PlantError("initial.thrust_N has " + std::to_string(initial_thrust_N.size()) +
                     " entries, the design has " + std::to_string(n) + " rotors");
  }
  delay_steps_ = static_cast<int>(std::lround(delay_s / physics_step_s));
  if (time_constant_s == 0.0) {
    alpha_ = 1.0;
    beta_ = 0.0;
  } else {
    const double decay = -std::expm1(-physics_step_s / time_constant_s);
    alpha_ = decay;
    beta_ = time_constant_s / physics_step_s * decay;
  }
  thrust_min_N_.resize(n);
  thrust_max_N_.resize(n);
  thrust_coefficient_.resize(n);
  for (int i = 0; i < n; ++i) {
    thrust_min_N_[i] = design.rotors[i].thrust_min_N;
    thrust_max_N_[i] = design.rotors[i].thrust_max_N;
    thrust_coefficient_[i] = design.rotors[i].thrust_coefficient;
  }
  state_.thrust_N = initial_thrust_N.cwiseMax(thrust_min_N_).cwiseMin(thrust_max_N_);
  state_.delay_line.resize(static_cast<std::size_t>(delay_steps_) * n);
  for (int k = 0; k < delay_steps_; ++k) {
    for (int i = 0; i < n; ++i) {
      state_.delay_line[static_cast<std::size_t>(k) * n + i] = initial_thrust_N[i];
    }
  }
  applied_N_ = state_.thrust_N;
}

const RotorVector& RotorDynamics::step(const RotorVector& command_N, double dt_s, bool ends_step) {
  double alpha = alpha_, beta = beta_;
  if (dt_s != step_s_ && time_constant_s_ > 0.0) {
    alpha = -std::expm1(-dt_s / time_constant_s_);
    beta = time_constant_s_ / dt_s * alpha;
  }
  const int n = rotor_count();
  for (int i = 0; i < n; ++i) {
    double target = command_N[i];
    if (delay_steps_ > 0) {
      double& slot = state_.delay_line[static_cast<std::size_t>(state_.delay_head) * n + i];
      target = slot;
      if (ends_step) slot = command_N[i];
    }
    const double start = state_.thrust_N[i];
    const double mean = target - beta * (target - start);
    const double end = start + alpha * (target - start);
    applied_N_[i] = std::fmin(std::fmax(mean, thrust_min_N_[i]), thrust_max_N_[i]);
    state_.thrust_N[i] = std::fmin(std::fmax(end, thrust_min_N_[i]), thrust_max_N_[i]);
  }
  if (delay_steps_ > 0 && ends_step) {
    state_.delay_head = (state_.delay_head + 1) % delay_steps_;
  }
  return applied_N_;
}

RotorVector RotorDynamics::rotor_speed_radps() const {
  return (state_.thrust_N.array() / thrust_coefficient_.array()).cwiseMax(0.0).sqrt().matrix();
}

void RotorDynamics::set_state(const RotorDynamicsState& state) {
  if (state.thrust_N.size() != rotor_count() ||
      state.delay_line.size() != state_.delay_line.size() || state.delay_head < 0 ||
      (delay_steps_ > 0 && state.delay_head >= delay_steps_)) {
    throw PlantError("rotor state does not fit this plant (rotor count or motor_delay_s differ)");
  }
  check_rotor_state_values(state, thrust_min_N_, thrust_max_N_);
  state_ = state;
}

}  // namespace aerowrench
