#include "plant_state_checks.hpp"

#include "checks.hpp"

#include <cmath>
#include <string>

namespace aerowrench {
namespace {

[[noreturn]] void refuse(const std::string& field, const std::string& why) {
  throw PlantError("restore_state: " + field + " " + why);
}

void finite(const double* x, int n, const std::string& field) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(x[i])) {
      refuse(field + "[" + std::to_string(i) + "]", "= " + number_text(x[i]) + " is not finite");
    }
  }
}

void finite(double x, const std::string& field) {
  if (!std::isfinite(x)) refuse(field, "= " + number_text(x) + " is not finite");
}

void finite(const Eigen::Ref<const Eigen::VectorXd>& x, const std::string& field) {
  finite(x.data(), static_cast<int>(x.size()), field);
}

// w, x, y, z in any order: only the norm matters.
void unit_quaternion(const double* q, const std::string& field) {
  finite(q, 4, field);
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(std::abs(norm - 1.0) <= kUnitQuaternionTolerance)) {
    refuse(field, "has norm " + number_text(norm) + ", not 1 (tolerance " +
                      number_text(kUnitQuaternionTolerance) + ")");
  }
}

void body(const RigidBodyState& b, const std::string& field) {
  finite(b.p_W, field + ".p_W");
  finite(b.v_W, field + ".v_W");
  unit_quaternion(b.q_WB.coeffs().data(), field + ".q_WB");
  finite(b.omega_B, field + ".omega_B");
}

}  // namespace

void check_plant_state(const PlantState& s) {
  finite(s.body_p_W, 3, "body_p_W");
  unit_quaternion(s.body_q_WB, "body_q_WB");
  finite(s.body_v_W, 3, "body_v_W");
  finite(s.body_omega_W, 3, "body_omega_W");
  finite(s.command_N, "command_N");
  finite(s.ft_sensor.force_B_N, "ft_sensor.force_B_N");
  finite(s.ft_sensor.torque_B_Nm, "ft_sensor.torque_B_Nm");
  if (s.random.s[0] == 0 && s.random.s[1] == 0 && s.random.s[2] == 0 && s.random.s[3] == 0) {
    refuse("random.s", "is all zero, a state xoshiro256** never reaches");
  }
  finite(s.random.spare_normal, "random.spare_normal");
  finite(s.disturbance.force_W_N, "disturbance.force_W_N");
  finite(s.disturbance.point_B_m, "disturbance.point_B_m");
  finite(s.disturbance.start_s, "disturbance.start_s");
  finite(s.disturbance.end_s, "disturbance.end_s");
  if (!(s.disturbance.end_s >= s.disturbance.start_s)) {
    refuse("disturbance.end_s", "is before disturbance.start_s");
  }
  if (s.status != PlantStatus::ok && s.status != PlantStatus::diverged) {
    refuse("status", std::to_string(static_cast<int>(s.status)) + " is not a PlantStatus");
  }
  finite(s.divergence.t_s, "divergence.t_s");
  const PlantOutputs& o = s.outputs;
  body(o.measured, "outputs.measured");
  body(o.truth, "outputs.truth");
  finite(o.ft_force_B_N, "outputs.ft_force_B_N");
  finite(o.ft_torque_B_Nm, "outputs.ft_torque_B_Nm");
  finite(o.ft_true_force_B_N, "outputs.ft_true_force_B_N");
  finite(o.ft_true_torque_B_Nm, "outputs.ft_true_torque_B_Nm");
  finite(o.thrust_N, "outputs.thrust_N");
  finite(o.rotor_speed_radps, "outputs.rotor_speed_radps");
  finite(o.body_force_B_N, "outputs.body_force_B_N");
  finite(o.body_torque_B_Nm, "outputs.body_torque_B_Nm");
  finite(o.tip_position_W_m, "outputs.tip_position_W_m");
  finite(o.penetration_m, "outputs.penetration_m");
  for (Eigen::Index i = 0; i < o.rotor_health.size(); ++i) {
    if (!(o.rotor_health[i] >= 0.0 && o.rotor_health[i] <= 1.0)) {
      refuse("outputs.rotor_health[" + std::to_string(i) + "]",
             "= " + number_text(o.rotor_health[i]) + " is not in [0, 1]");
    }
  }
}

}  // namespace aerowrench
