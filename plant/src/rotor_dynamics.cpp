#include "aerowrench/plant/rotor_dynamics.hpp"

#include "checks.hpp"

#include <cmath>
#include <string>

namespace aerowrench {
namespace {

// A restored rotor state's values: commands finite, the lag states (thrust and, for the
// rotor-speed model, speed) within the design's limits (step() keeps them there; the speed, a
// convex combination of speeds within them, up to rounding: 1e-9 relative). Throws PlantError
// naming the entry.
void check_rotor_state_values(const RotorDynamicsState& state, const RotorVector& thrust_min_N,
                              const RotorVector& thrust_max_N,
                              const RotorVector& thrust_coefficient) {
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
  for (Eigen::Index i = 0; i < state.speed_radps.size(); ++i) {
    const double w = state.speed_radps[i];
    const double w_min = std::sqrt(thrust_min_N[i] / thrust_coefficient[i]) * (1.0 - 1e-9);
    const double w_max = std::sqrt(thrust_max_N[i] / thrust_coefficient[i]) * (1.0 + 1e-9);
    if (!(w >= w_min && w <= w_max)) {
      throw PlantError("rotor state: speed_radps[" + std::to_string(i) + "] = " + number_text(w) +
                       " rad/s is outside the rotor's limits [" + number_text(w_min) + ", " +
                       number_text(w_max) + "] rad/s");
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

void check_motor_model(MotorModel model) {
  if (model != MotorModel::rotor_speed && model != MotorModel::thrust) {
    throw PlantError("motor_model = " + std::to_string(static_cast<int>(model)) +
                     " is not a motor model (0 = rotor_speed, 1 = thrust)");
  }
}

RotorDynamics::RotorDynamics(const Design& design, double physics_step_s, double time_constant_s,
                             double delay_s, const RotorVector& initial_thrust_N, MotorModel model)
    : step_s_(physics_step_s), time_constant_s_(time_constant_s), model_(model) {
  check_rotor_timing(physics_step_s, time_constant_s, delay_s);
  check_motor_model(model);
  const int n = design.rotor_count();
  if (initial_thrust_N.size() != n) {
    throw PlantError("initial.thrust_N has " + std::to_string(initial_thrust_N.size()) +
                     " entries, the design has " + std::to_string(n) + " rotors");
  }
  delay_steps_ = static_cast<int>(std::lround(delay_s / physics_step_s));
  step_weights_ = weights(physics_step_s);
  thrust_min_N_.resize(n);
  thrust_max_N_.resize(n);
  thrust_coefficient_.resize(n);
  for (int i = 0; i < n; ++i) {
    thrust_min_N_[i] = design.rotors[i].thrust_min_N;
    thrust_max_N_[i] = design.rotors[i].thrust_max_N;
    thrust_coefficient_[i] = design.rotors[i].thrust_coefficient;
  }
  state_.thrust_N = initial_thrust_N.cwiseMax(thrust_min_N_).cwiseMin(thrust_max_N_);
  if (model_ == MotorModel::rotor_speed) {
    state_.speed_radps = (state_.thrust_N.array() / thrust_coefficient_.array()).sqrt().matrix();
  }
  state_.delay_line.resize(static_cast<std::size_t>(delay_steps_) * n);
  for (int k = 0; k < delay_steps_; ++k) {
    for (int i = 0; i < n; ++i) {
      state_.delay_line[static_cast<std::size_t>(k) * n + i] = initial_thrust_N[i];
    }
  }
  applied_N_ = state_.thrust_N;
}

RotorDynamics::LagWeights RotorDynamics::weights(double dt_s) const {
  LagWeights w;
  if (time_constant_s_ > 0.0) {
    const double x = dt_s / time_constant_s_;
    w.decay = std::exp(-x);
    w.mean_1 = -std::expm1(-x) / x;
    w.mean_2 = -std::expm1(-2.0 * x) / (2.0 * x);
  }
  return w;
}

const RotorVector& RotorDynamics::step(const RotorVector& command_N, double dt_s, bool ends_step) {
  const LagWeights w = dt_s == step_s_ ? step_weights_ : weights(dt_s);
  const int n = rotor_count();
  for (int i = 0; i < n; ++i) {
    double target = command_N[i];
    if (delay_steps_ > 0) {
      double& slot = state_.delay_line[static_cast<std::size_t>(state_.delay_head) * n + i];
      target = slot;
      if (ends_step) slot = command_N[i];
    }
    if (model_ == MotorModel::rotor_speed) {
      step_speed(i, target, w);
    } else {
      step_thrust(i, target, w);
    }
  }
  if (delay_steps_ > 0 && ends_step) {
    state_.delay_head = (state_.delay_head + 1) % delay_steps_;
  }
  return applied_N_;
}

// T(s) = u + (T0 - u) exp(-s / tau): the end value, and its mean over the step, both clipped.
void RotorDynamics::step_thrust(int i, double target_N, const LagWeights& w) {
  const double start = state_.thrust_N[i];
  const double mean = target_N - w.mean_1 * (target_N - start);
  const double end = target_N - w.decay * (target_N - start);
  applied_N_[i] = std::fmin(std::fmax(mean, thrust_min_N_[i]), thrust_max_N_[i]);
  state_.thrust_N[i] = std::fmin(std::fmax(end, thrust_min_N_[i]), thrust_max_N_[i]);
}

// omega(s) = a + b exp(-s / tau) with a = omega_cmd, b = omega0 - a, so
// T(s) = c_f omega(s)^2 = T_cmd + c_f (2 a b exp(-s / tau) + b^2 exp(-2 s / tau)) and its mean
// over the step replaces the exponentials by mean_1 and mean_2. T_cmd stands for c_f a^2, so
// that tau = 0 gives T_cmd exactly. omega stays between omega0 and a, within the limits; the
// clip only removes round-off.
void RotorDynamics::step_speed(int i, double target_N, const LagWeights& w) {
  const double c_f = thrust_coefficient_[i];
  const double command_N = std::fmin(std::fmax(target_N, thrust_min_N_[i]), thrust_max_N_[i]);
  const double a = std::sqrt(command_N / c_f);
  const double b = state_.speed_radps[i] - a;
  const double mean = command_N + c_f * b * (2.0 * a * w.mean_1 + b * w.mean_2);
  const double end = command_N + c_f * b * w.decay * (2.0 * a + b * w.decay);
  state_.speed_radps[i] = a + b * w.decay;
  applied_N_[i] = std::fmin(std::fmax(mean, thrust_min_N_[i]), thrust_max_N_[i]);
  state_.thrust_N[i] = std::fmin(std::fmax(end, thrust_min_N_[i]), thrust_max_N_[i]);
}

RotorVector RotorDynamics::rotor_speed_radps() const {
  if (model_ == MotorModel::rotor_speed) return state_.speed_radps;
  return (state_.thrust_N.array() / thrust_coefficient_.array()).cwiseMax(0.0).sqrt().matrix();
}

void RotorDynamics::set_state(const RotorDynamicsState& state) {
  if (state.thrust_N.size() != rotor_count() ||
      state.delay_line.size() != state_.delay_line.size() || state.delay_head < 0 ||
      (delay_steps_ > 0 && state.delay_head >= delay_steps_)) {
    throw PlantError("rotor state does not fit this plant (rotor count or motor_delay_s differ)");
  }
  if (state.speed_radps.size() != state_.speed_radps.size()) {
    throw PlantError("rotor state does not fit this plant (motor_model differs)");
  }
  check_rotor_state_values(state, thrust_min_N_, thrust_max_N_, thrust_coefficient_);
  state_ = state;
}

}  // namespace aerowrench
