#include "plant_state_io.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>

namespace aerowrench::fmu::drone_plant {

namespace {

// The exceeded limit travels as its index in kLimits (-1: none), never as a member pointer.
using Limit = double DivergenceLimits::*;
constexpr Limit kLimits[] = {&DivergenceLimits::max_distance_m, &DivergenceLimits::max_speed_mps,
                             &DivergenceLimits::max_angular_speed_radps,
                             &DivergenceLimits::max_contact_force_N,
                             &DivergenceLimits::max_penetration_m};
constexpr int kLimitCount = static_cast<int>(sizeof kLimits / sizeof kLimits[0]);

int limit_index(Limit limit) {
  for (int i = 0; i < kLimitCount; ++i)
    if (kLimits[i] == limit) return i;
  return -1;
}

Limit limit_at(int index) {
  if (index < -1 || index >= kLimitCount)
    throw std::runtime_error("FMU state: divergence limit index " + std::to_string(index) +
                             " is not one of the plant's limits");
  return index < 0 ? nullptr : kLimits[index];
}

// A bool as one byte 0 or 1 and the random generator field by field: a crafted byte never
// becomes a bool that is neither (the plant checks the status' range itself).
bool get_bool(StateReader& in, const char* field) {
  const auto byte = in.get<unsigned char>();
  if (byte > 1) {
    throw std::runtime_error(std::string("FMU state: ") + field + " = " + std::to_string(byte) +
                             " is not a boolean (0 or 1)");
  }
  return byte == 1;
}

void put_random(StateWriter& out, const RandomState& r) {
  for (const std::uint64_t word : r.s) out.put(word);
  out.put(r.spare_normal);
  out.put(static_cast<unsigned char>(r.has_spare));
}

RandomState get_random(StateReader& in) {
  RandomState r;
  for (std::uint64_t& word : r.s) word = in.get<std::uint64_t>();
  r.spare_normal = in.get<double>();
  r.has_spare = get_bool(in, "random.has_spare");
  return r;
}

template <class Derived>
void put_matrix(StateWriter& out, const Eigen::MatrixBase<Derived>& m) {
  out.put(static_cast<std::int64_t>(m.size()));
  for (Eigen::Index i = 0; i < m.size(); ++i) out.put(m(i));
}

template <class M>
void get_matrix(StateReader& in, M& m) {
  const auto n = in.get<std::int64_t>();
  if constexpr (M::SizeAtCompileTime == Eigen::Dynamic) {
    if (n < 0 || n > M::MaxSizeAtCompileTime)
      throw std::runtime_error("FMU state: bad vector size");
    m.resize(static_cast<Eigen::Index>(n));
  } else if (n != M::SizeAtCompileTime) {
    throw std::runtime_error("FMU state: bad vector size");
  }
  for (Eigen::Index i = 0; i < m.size(); ++i) m(i) = in.get<double>();
}

void put_body(StateWriter& out, const RigidBodyState& b) {
  put_matrix(out, b.p_W);
  put_matrix(out, b.v_W);
  put_matrix(out, b.q_WB.coeffs());
  put_matrix(out, b.omega_B);
}

void get_body(StateReader& in, RigidBodyState& b) {
  get_matrix(in, b.p_W);
  get_matrix(in, b.v_W);
  get_matrix(in, b.q_WB.coeffs());
  get_matrix(in, b.omega_B);
}

}  // namespace

void write_plant_state(const PlantState& s, StateWriter& out) {
  out.put(s.step_index);
  out.put(s.open_step_s);
  for (double x : s.body_p_W) out.put(x);
  for (double x : s.body_q_WB) out.put(x);
  for (double x : s.body_v_W) out.put(x);
  for (double x : s.body_omega_W) out.put(x);
  out.put_doubles(s.rotors.delay_line);
  out.put(s.rotors.delay_head);
  put_matrix(out, s.rotors.thrust_N);
  put_matrix(out, s.rotors.speed_radps);  // the rotor-speed model's lag state (empty otherwise)
  put_matrix(out, s.command_N);
  put_matrix(out, s.ft_sensor.force_B_N);
  put_matrix(out, s.ft_sensor.torque_B_Nm);
  put_random(out, s.random);
  put_matrix(out, s.disturbance.force_W_N);
  put_matrix(out, s.disturbance.point_B_m);
  out.put(s.disturbance.start_s);
  out.put(s.disturbance.end_s);
  out.put(static_cast<std::underlying_type_t<PlantStatus>>(s.status));
  out.put_string(s.error_message);
  out.put(s.divergence.t_s);
  out.put_string(s.divergence.reason);
  out.put(limit_index(s.divergence.limit));
  const PlantOutputs& o = s.outputs;
  put_body(out, o.measured);
  put_body(out, o.truth);
  put_matrix(out, o.ft_force_B_N);
  put_matrix(out, o.ft_torque_B_Nm);
  put_matrix(out, o.ft_true_force_B_N);
  put_matrix(out, o.ft_true_torque_B_Nm);
  put_matrix(out, o.thrust_N);
  put_matrix(out, o.rotor_speed_radps);
  put_matrix(out, o.body_force_B_N);
  put_matrix(out, o.body_torque_B_Nm);
  put_matrix(out, o.tip_position_W_m);
  out.put(static_cast<unsigned char>(o.in_contact));
  out.put(o.penetration_m);
  put_matrix(out, o.rotor_health);
}

PlantState read_plant_state(StateReader& in) {
  PlantState s;
  s.step_index = in.get<std::int64_t>();
  s.open_step_s = in.get<double>();
  for (double& x : s.body_p_W) x = in.get<double>();
  for (double& x : s.body_q_WB) x = in.get<double>();
  for (double& x : s.body_v_W) x = in.get<double>();
  for (double& x : s.body_omega_W) x = in.get<double>();
  s.rotors.delay_line = in.get_doubles();
  s.rotors.delay_head = in.get<int>();
  get_matrix(in, s.rotors.thrust_N);
  get_matrix(in, s.rotors.speed_radps);
  get_matrix(in, s.command_N);
  get_matrix(in, s.ft_sensor.force_B_N);
  get_matrix(in, s.ft_sensor.torque_B_Nm);
  s.random = get_random(in);
  get_matrix(in, s.disturbance.force_W_N);
  get_matrix(in, s.disturbance.point_B_m);
  s.disturbance.start_s = in.get<double>();
  s.disturbance.end_s = in.get<double>();
  s.status = static_cast<PlantStatus>(in.get<std::underlying_type_t<PlantStatus>>());
  s.error_message = in.get_string();
  s.divergence.t_s = in.get<double>();
  s.divergence.reason = in.get_string();
  s.divergence.limit = limit_at(in.get<int>());
  PlantOutputs& o = s.outputs;
  get_body(in, o.measured);
  get_body(in, o.truth);
  get_matrix(in, o.ft_force_B_N);
  get_matrix(in, o.ft_torque_B_Nm);
  get_matrix(in, o.ft_true_force_B_N);
  get_matrix(in, o.ft_true_torque_B_Nm);
  get_matrix(in, o.thrust_N);
  get_matrix(in, o.rotor_speed_radps);
  get_matrix(in, o.body_force_B_N);
  get_matrix(in, o.body_torque_B_Nm);
  get_matrix(in, o.tip_position_W_m);
  o.in_contact = get_bool(in, "outputs.in_contact");
  o.penetration_m = in.get<double>();
  get_matrix(in, o.rotor_health);
  return s;
}

}  // namespace aerowrench::fmu::drone_plant
