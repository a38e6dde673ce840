#include "controller_io.hpp"

#include "DroneController_variables.hpp"

namespace aerowrench::fmu {

namespace {
namespace vr = DroneController::vr;
const double kZero = 0.0;
}  // namespace

ControllerIo::ControllerIo(int rotor_count) {
  auto& s = inputs_.sensors;
  sensor_table_.add(vr::p_W, s.p_W.data());
  sensor_table_.add(vr::v_W, s.v_W.data());
  sensor_table_.add_wxyz(vr::q_WB, s.q_WB.coeffs().data());
  sensor_table_.add(vr::omega_B, s.omega_B.data());
  sensor_table_.add(vr::ft_force_B, s.ft_force_B.data());
  sensor_table_.add(vr::ft_torque_B, s.ft_torque_B.data());
  auto& e = inputs_.external.reference;
  reference_table_.add(vr::ext_p_W, e.p_W.data());
  reference_table_.add(vr::ext_v_W, e.v_W.data());
  reference_table_.add(vr::ext_a_W, e.a_W.data());
  reference_table_.add_wxyz(vr::ext_q_WB, e.q_WB.coeffs().data());
  reference_table_.add(vr::ext_omega_B, e.omega_B.data());
  reference_table_.add(vr::ext_alpha_B, e.alpha_B.data());
  reference_table_.add(vr::ext_contact_force_W, e.contact_wrench_d.data());
  reference_table_.add(vr::ext_contact_torque_B, e.contact_wrench_d.data() + 3);

  command_.thrust_cmd_N.setZero(rotor_count);
  for (int i = 0; i < kMaxRotors; ++i) {
    command_table_.add(vr::thrust_cmd[i], i < rotor_count ? command_.thrust_cmd_N.data() + i : &kZero);
  }
  command_table_.add(vr::wrench_cmd, command_.wrench_cmd_B.data());
  command_table_.add(vr::wrench_alloc, command_.wrench_alloc_B.data());
  const auto& r = command_.reference;
  command_table_.add(vr::ref_p_W, r.p_W.data());
  command_table_.add(vr::ref_v_W, r.v_W.data());
  command_table_.add_wxyz(vr::ref_q_WB, r.q_WB.coeffs().data());
  command_table_.add(vr::ref_omega_B, r.omega_B.data());
  command_table_.add(vr::ref_contact_force_W, r.contact_wrench_d.data());
  command_table_.add(vr::ref_contact_torque_B, r.contact_wrench_d.data() + 3);
}

const ControllerInputs& ControllerIo::read_inputs(const ValueStore& values) {
  sensor_table_.read(values);
  inputs_.external.use = values.boolean(vr::use_external_reference);
  if (inputs_.external.use) reference_table_.read(values);
  return inputs_;
}

void ControllerIo::write_command(ValueStore& values, const controller::ControllerCommand& command) {
  command_ = command;
  values.set_boolean(vr::saturated, command_.saturated);
}

}  // namespace aerowrench::fmu
