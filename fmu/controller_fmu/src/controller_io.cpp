#include "controller_io.hpp"

#include "DroneController_variables.hpp"
#include "aerowrench/fmu/real_arrays.hpp"

namespace aerowrench::fmu {

namespace {
namespace vr = DroneController::vr;
}  // namespace

ControllerInputs read_inputs(const ValueStore& values) {
  ControllerInputs in;
  auto& s = in.sensors;
  get_reals(values, vr::p_W, s.p_W);
  get_reals(values, vr::v_W, s.v_W);
  s.q_WB = get_quaternion<Eigen::Quaterniond>(values, vr::q_WB);
  get_reals(values, vr::omega_B, s.omega_B);
  get_reals(values, vr::ft_force_B, s.ft_force_B);
  get_reals(values, vr::ft_torque_B, s.ft_torque_B);
  auto& e = in.external;
  e.use = values.boolean(vr::use_external_reference);
  get_reals(values, vr::ext_p_W, e.reference.p_W);
  get_reals(values, vr::ext_v_W, e.reference.v_W);
  get_reals(values, vr::ext_a_W, e.reference.a_W);
  e.reference.q_WB = get_quaternion<Eigen::Quaterniond>(values, vr::ext_q_WB);
  get_reals(values, vr::ext_omega_B, e.reference.omega_B);
  get_reals(values, vr::ext_alpha_B, e.reference.alpha_B);
  for (int i = 0; i < 3; ++i) {
    e.reference.contact_wrench_d[i] = values.real(vr::ext_contact_force_W[i]);
    e.reference.contact_wrench_d[3 + i] = values.real(vr::ext_contact_torque_B[i]);
  }
  return in;
}

void write_command(ValueStore& values, const controller::ControllerCommand& c) {
  for (int i = 0; i < kMaxRotors; ++i) {
    values.set_real(vr::thrust_cmd[i], i < c.thrust_cmd_N.size() ? c.thrust_cmd_N[i] : 0.0);
  }
  put_reals(values, vr::wrench_cmd, c.wrench_cmd_B);
  put_reals(values, vr::wrench_alloc, c.wrench_alloc_B);
  values.set_boolean(vr::saturated, c.saturated);
  const auto& r = c.reference;
  put_reals(values, vr::ref_p_W, r.p_W);
  put_reals(values, vr::ref_v_W, r.v_W);
  put_quaternion(values, vr::ref_q_WB, r.q_WB);
  put_reals(values, vr::ref_omega_B, r.omega_B);
  for (int i = 0; i < 3; ++i) {
    values.set_real(vr::ref_contact_force_W[i], r.contact_wrench_d[i]);
    values.set_real(vr::ref_contact_torque_B[i], r.contact_wrench_d[3 + i]);
  }
}

}  // namespace aerowrench::fmu
