#include "aerowrench/drone/drone_state_telemetry.hpp"

#include "aerowrench_drone_state_t.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aerowrench::drone {
namespace {

template <size_t N>
void fill(double (&out)[N], const std::array<const double*, N>& in) {
  for (size_t i = 0; i < N; ++i) out[i] = in[i] ? *in[i] : 0.0;
}

template <size_t N>
void name_range(std::array<const double*, N>& out, size_t first, size_t count,
                const std::function<const double*(const std::string&, const std::string&)>& find,
                const std::string& role, const std::string& name) {
  for (size_t i = 0; i < count; ++i)
    out[first + i] = find(role, name + "[" + std::to_string(i + 1) + "]");
}

}  // namespace

DroneStateSources drone_state_sources(
    const std::function<const double*(const std::string&, const std::string&)>& find) {
  DroneStateSources s;
  name_range(s.p_W, 0, 3, find, "plant", "true_p_W");
  name_range(s.q_WB, 0, 4, find, "plant", "true_q_WB");
  name_range(s.v_W, 0, 3, find, "plant", "true_v_W");
  name_range(s.omega_B, 0, 3, find, "plant", "true_omega_B");
  name_range(s.thrust_N, 0, kMaxRotors, find, "plant", "thrust");
  name_range(s.wrench_body_B, 0, 3, find, "plant", "body_force_B");
  name_range(s.wrench_body_B, 3, 3, find, "plant", "body_torque_B");
  name_range(s.wrench_sensor_B, 0, 3, find, "plant", "ft_force_B");
  name_range(s.wrench_sensor_B, 3, 3, find, "plant", "ft_torque_B");
  s.rotor_count = find("plant", "rotor_count");
  name_range(s.thrust_cmd_N, 0, kMaxRotors, find, "controller", "thrust_cmd");
  name_range(s.wrench_cmd_B, 0, 6, find, "controller", "wrench_cmd");
  name_range(s.p_ref_W, 0, 3, find, "controller", "ref_p_W");
  name_range(s.q_ref_WB, 0, 4, find, "controller", "ref_q_WB");
  return s;
}

DroneStateTelemetry::DroneStateTelemetry(lcm_t* lcm, std::string channel, DroneStateSources sources)
    : lcm_(lcm), channel_(std::move(channel)), sources_(sources) {
  aerowrench_drone_state_t msg{};
  msg.num_rotors = kMaxRotors;
  msg.thrust_cmd_N = thrust_cmd_.data();
  msg.thrust_N = thrust_.data();
  buffer_.resize(static_cast<size_t>(aerowrench_drone_state_t_encoded_size(&msg)));
}

void DroneStateTelemetry::publish(double sim_time_s) {
  aerowrench_drone_state_t msg{};
  msg.sim_time_s = sim_time_s;
  fill(msg.p_W, sources_.p_W);
  fill(msg.q_WB, sources_.q_WB);
  fill(msg.v_W, sources_.v_W);
  fill(msg.omega_B, sources_.omega_B);
  fill(msg.wrench_cmd_B, sources_.wrench_cmd_B);
  fill(msg.wrench_body_B, sources_.wrench_body_B);
  fill(msg.wrench_sensor_B, sources_.wrench_sensor_B);
  fill(msg.p_ref_W, sources_.p_ref_W);
  fill(msg.q_ref_WB, sources_.q_ref_WB);
  int rotors = 0;
  if (sources_.rotor_count) {
    rotors = static_cast<int>(std::lround(*sources_.rotor_count));
  } else {
    while (rotors < kMaxRotors && (sources_.thrust_N[rotors] || sources_.thrust_cmd_N[rotors]))
      ++rotors;
  }
  rotors = std::clamp(rotors, 0, kMaxRotors);
  for (int i = 0; i < rotors; ++i) {
    thrust_cmd_[i] = sources_.thrust_cmd_N[i] ? *sources_.thrust_cmd_N[i] : 0.0;
    thrust_[i] = sources_.thrust_N[i] ? *sources_.thrust_N[i] : 0.0;
  }
  msg.num_rotors = rotors;
  msg.thrust_cmd_N = thrust_cmd_.data();
  msg.thrust_N = thrust_.data();
  const int size =
      aerowrench_drone_state_t_encode(buffer_.data(), 0, static_cast<int>(buffer_.size()), &msg);
  if (size < 0 ||
      lcm_publish(lcm_, channel_.c_str(), buffer_.data(), static_cast<unsigned int>(size)) != 0) {
    throw std::runtime_error("LCM publish on channel " + channel_ + " failed");
  }
}

}  // namespace aerowrench::drone
