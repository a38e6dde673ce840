#include "output_columns.hpp"

#include <stdexcept>
#include <vector>

namespace aerowrench::bench {

namespace {

const double kZero = 0.0;

enum class Shape { Vector, QuaternionWxyz, Rotors, Flag };

struct Output {
  const char* name;
  Shape shape;
  const double* data;  // Vector: `size` values; QuaternionWxyz: Eigen's x, y, z, w; Rotors: kMaxRotors
  int size;
  const bool* flag = nullptr;
};

Output vector(const char* name, const double* data, int size) { return {name, Shape::Vector, data, size}; }
Output quaternion(const char* name, const Eigen::Quaterniond& q) {
  return {name, Shape::QuaternionWxyz, q.coeffs().data(), 4};
}
Output rotors(const char* name, const RotorVector& v) { return {name, Shape::Rotors, v.data(), kMaxRotors}; }
Output flag(const char* name, const bool& b) { return {name, Shape::Flag, nullptr, 1, &b}; }

// "thrust[3]" -> ("thrust", 3); "in_contact" -> ("in_contact", 0).
std::pair<std::string, int> split_index(const std::string& name) {
  const size_t open = name.find('[');
  if (open == std::string::npos || name.back() != ']') return {name, 0};
  try {
    size_t used = 0;
    const std::string digits = name.substr(open + 1, name.size() - open - 2);
    const int index = std::stoi(digits, &used);
    if (used == digits.size() && index >= 1) return {name.substr(0, open), index};
  } catch (const std::logic_error&) {
  }
  return {name, 0};
}

ColumnSource locate(const std::vector<Output>& table, int rotor_count, const std::string& component,
                    const std::string& name) {
  const auto [base, index] = split_index(name);
  for (const Output& o : table) {
    if (base != o.name) continue;
    if (o.shape == Shape::Flag && index == 0) return ColumnSource(o.flag);
    if (o.shape != Shape::Flag && index >= 1 && index <= o.size) {
      const int i = index - 1;
      switch (o.shape) {
        case Shape::QuaternionWxyz: return ColumnSource(o.data + (i + 3) % 4);
        case Shape::Rotors: return ColumnSource(i < rotor_count ? o.data + i : &kZero);
        default: return ColumnSource(o.data + i);
      }
    }
  }
  throw std::invalid_argument("the monolithic loop has no " + component + " output '" + name + "'");
}

}  // namespace

ColumnSource plant_output(const PlantOutputs& o, int rotor_count, const std::string& name) {
  const std::vector<Output> table = {
      vector("p_W", o.measured.p_W.data(), 3),
      vector("v_W", o.measured.v_W.data(), 3),
      quaternion("q_WB", o.measured.q_WB),
      vector("omega_B", o.measured.omega_B.data(), 3),
      vector("true_p_W", o.truth.p_W.data(), 3),
      vector("true_v_W", o.truth.v_W.data(), 3),
      quaternion("true_q_WB", o.truth.q_WB),
      vector("true_omega_B", o.truth.omega_B.data(), 3),
      vector("ft_force_B", o.ft_force_B_N.data(), 3),
      vector("ft_torque_B", o.ft_torque_B_Nm.data(), 3),
      rotors("thrust", o.thrust_N),
      rotors("rotor_speed", o.rotor_speed_radps),
      vector("body_force_B", o.body_force_B_N.data(), 3),
      vector("body_torque_B", o.body_torque_B_Nm.data(), 3),
      flag("in_contact", o.in_contact),
  };
  return locate(table, rotor_count, "DronePlant", name);
}

ColumnSource controller_output(const controller::ControllerCommand& c, int rotor_count,
                               const std::string& name) {
  const controller::Reference& r = c.reference;
  const std::vector<Output> table = {
      rotors("thrust_cmd", c.thrust_cmd_N),
      vector("wrench_cmd", c.wrench_cmd_B.data(), 6),
      vector("wrench_alloc", c.wrench_alloc_B.data(), 6),
      flag("saturated", c.saturated),
      vector("ref_p_W", r.p_W.data(), 3),
      vector("ref_v_W", r.v_W.data(), 3),
      quaternion("ref_q_WB", r.q_WB),
      vector("ref_omega_B", r.omega_B.data(), 3),
      vector("ref_contact_force_W", r.contact_wrench_d.data(), 3),
      vector("ref_contact_torque_B", r.contact_wrench_d.data() + 3, 3),
  };
  return locate(table, rotor_count, "DroneController", name);
}

}  // namespace aerowrench::bench
