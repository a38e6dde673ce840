// LCM aerowrench.drone_state_t (lcm/drone_state_t.lcm) on channel <prefix>DRONE_STATE,
// assembled from the plant's and the controller's variables (names of the aerowrench FMU
// contract, modelDescription/*.xml):
//   plant:      true_p_W[1..3], true_q_WB[1..4], true_v_W[1..3], true_omega_B[1..3],
//               thrust[i], body_force_B/body_torque_B[1..3], ft_force_B/ft_torque_B[1..3],
//               rotor_count
//   controller: thrust_cmd[i], wrench_cmd[1..6], ref_p_W[1..3], ref_q_WB[1..4]
// A variable that is absent leaves its field at zero. Rotor arrays have kMaxRotors (the design
// model's limit) elements.
#pragma once

#include <lcm/lcm.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "aerowrench/design/design.hpp"

namespace aerowrench::drone {

// Where each field's values come from: a pointer per element (nullptr: zero).
struct DroneStateSources {
  std::array<const double*, 3> p_W{}, v_W{}, omega_B{}, p_ref_W{};
  std::array<const double*, 4> q_WB{}, q_ref_WB{};
  std::array<const double*, 6> wrench_cmd_B{}, wrench_body_B{}, wrench_sensor_B{};
  std::array<const double*, kMaxRotors> thrust_cmd_N{}, thrust_N{};
  const double* rotor_count = nullptr;  // nullptr: the number of thrust[i] found
};

// Names the plant/controller variables each field reads; `find` returns the address of the
// observed value of component `role` ("plant" or "controller") variable `name`, or nullptr.
DroneStateSources drone_state_sources(
    const std::function<const double*(const std::string& role, const std::string& name)>& find);

class DroneStateTelemetry {
 public:
  DroneStateTelemetry(lcm_t* lcm, std::string channel, DroneStateSources sources);
  void publish(double sim_time_s);

 private:
  lcm_t* lcm_;
  std::string channel_;
  DroneStateSources sources_;
  std::array<double, kMaxRotors> thrust_cmd_{}, thrust_{};
  std::vector<unsigned char> buffer_;
};

}  // namespace aerowrench::drone
