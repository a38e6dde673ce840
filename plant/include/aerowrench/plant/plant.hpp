// The drone plant: an ODE rigid body (design mass and inertia, gravity along -z_W) driven by
// the rotor wrench w = F(design) T (Park & Kim eqs. 1-4; F from aerowrench::allocation_column),
// rotor dynamics and rotor faults, a wall touched by a tool bar with a force/torque sensor, measurement noise
// and an external disturbance. No global state: several plants may step in one process, each
// on any thread (one thread at a time per plant). Same parameters, seed and call sequence give
// bit-identical outputs.
#pragma once

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/design.hpp"
#include "aerowrench/plant/ft_sensor.hpp"
#include "aerowrench/plant/plant_params.hpp"
#include "aerowrench/plant/random.hpp"
#include "aerowrench/plant/rigid_body_state.hpp"
#include "aerowrench/plant/rotor_dynamics.hpp"
#include "aerowrench/plant/rotor_faults.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace aerowrench {

enum class PlantStatus { ok, diverged };

struct PlantOutputs {
  RigidBodyState measured;  // with NoiseParams noise
  RigidBodyState truth;
  Eigen::Vector3d ft_force_B_N = Eigen::Vector3d::Zero();  // sensor: force the tool exerts on
  Eigen::Vector3d ft_torque_B_Nm =
      Eigen::Vector3d::Zero();  // the wall, about the bar root, body frame
  Eigen::Vector3d ft_true_force_B_N = Eigen::Vector3d::Zero();  // the same without noise/filter
  Eigen::Vector3d ft_true_torque_B_Nm = Eigen::Vector3d::Zero();
  RotorVector thrust_N;           // rotor thrust at the current time, faults applied
  RotorVector rotor_speed_radps;  // from T = c_f omega^2
  RotorVector rotor_health;  // 1 healthy, 0 stopped or stuck, the effectiveness (rotor_faults.hpp)
  Eigen::Vector3d body_force_B_N = Eigen::Vector3d::Zero();    // rotor wrench F T applied over
  Eigen::Vector3d body_torque_B_Nm = Eigen::Vector3d::Zero();  // the last physics step
  Eigen::Vector3d tip_position_W_m = Eigen::Vector3d::Zero();  // centre of the tool tip sphere
  bool in_contact = false;     // the tip touched the wall in the last physics step
  double penetration_m = 0.0;  // tip depth into the wall in the last physics step
};

// Why the plant diverged, at plant time t_s: `reason` says what left its bounds and `limit` is
// the DivergenceLimits field it exceeded (nullptr when the state became non-finite).
// Plant::error_message() says the same in one sentence, naming the field.
struct Divergence {
  double t_s = 0.0;
  std::string reason;
  double DivergenceLimits::*limit = nullptr;
};

// Everything needed to resume bit for bit (for fmi2GetFMUstate / fmi2SetFMUstate).
struct PlantState {
  std::int64_t step_index = 0;  // whole physics steps taken
  double open_step_s = 0.0;     // time taken of the physics step under way
  double body_p_W[3] = {0, 0, 0};
  double body_q_WB[4] = {1, 0, 0, 0};  // ODE order w, x, y, z
  double body_v_W[3] = {0, 0, 0};
  double body_omega_W[3] = {0, 0, 0};
  RotorDynamicsState rotors;
  RotorVector command_N;
  FtSensorState ft_sensor;
  RandomState random;
  DisturbanceParams disturbance;
  PlantStatus status = PlantStatus::ok;
  std::string error_message;
  Divergence divergence;
  PlantOutputs outputs;
};

class Plant {
 public:
  // Throws PlantError (or DesignError) naming the invalid parameter.
  Plant(const Design& design, const PlantParams& params);
  ~Plant();
  Plant(Plant&&) noexcept;
  Plant& operator=(Plant&&) noexcept;
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  // Thrust commands in N, one per rotor (size = rotor_count()), held until the next call.
  // Throws PlantError for a wrong size or a non-finite entry.
  void set_thrust_commands(const RotorVector& command_N);
  // Replaces the disturbance (times are absolute plant times). Throws PlantError if not finite.
  void set_disturbance(const DisturbanceParams& disturbance);

  // Advances by h_s and updates outputs(): physics steps on the grid k physics_step_s, counted
  // with integers, and a shorter part of a step where h_s ends between two grid points (a
  // point within 1e-6 step counts as that point), so that time() grows by exactly h_s.
  // Returns diverged (and stays there, see error_message()) when the state becomes
  // non-finite, leaves DivergenceLimits, or the contact explodes. Throws PlantError for a
  // negative or non-finite h_s, or one whose physics steps would take time() past 2^53 steps.
  PlantStatus advance_by(double h_s);
  // advance_by(t_s - time()); a t_s in the past does nothing. Throws PlantError for a
  // non-finite t_s.
  PlantStatus advance_to(double t_s);

  double time() const;  // step_index * physics_step_s + the open step's part
  PlantStatus status() const;
  const std::string& error_message() const;
  const Divergence& divergence() const;
  // The limit the state exceeded (inside params().limits), nullptr if none.
  const double* exceeded_limit() const;
  const PlantOutputs& outputs() const;
  int rotor_count() const;
  double motor_delay_s() const;  // the delay actually applied (whole physics steps)
  const PlantParams& params() const;
  const Design& design() const;

  PlantState save_state() const;
  // Throws PlantError when the snapshot does not fit this plant (rotor count, delay length).
  void restore_state(const PlantState& state);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aerowrench
