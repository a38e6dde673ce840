#include "controller_io.hpp"

#include "DroneController_variables.hpp"

namespace aerowrench::fmu {

namespace {

namespace vr = DroneController::vr;

template <int N, class Vec>
void get(const ValueStore& values, const fmi2ValueReference (&refs)[N], Vec& v) {
  for (int i = 0; i < N; ++i) v[i] = values.real(refs[i]);
}

template <int N, class Vec>
void put(ValueStore& values, const fmi2ValueReference (&refs)[N], const Vec& v) {
  for (int i = 0; i < N; ++i) values.set_real(refs[i], v[i]);
}

Eigen::Quaterniond get_quaternion(const ValueStore& values, const fmi2ValueReference (&r)[4]) {
  return {values.real(r[0]), values.real(r[1]), values.real(r[2]), values.real(r[3])};
}

void put_quaternion(ValueStore& values, const fmi2ValueReference (&r)[4],
                    const Eigen::Quaterniond& q) {
  const double wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
  put(values, r, wxyz);
}

// The order of the values in a step record; the same list packs and unpacks.
template <class Visit>
void visit_record(ControllerInputs& in, Visit&& visit) {
  auto& s = in.sensors;
  auto& r = in.external.reference;
  visit(s.p_W.data(), 3);
  visit(s.v_W.data(), 3);
  visit(s.q_WB.coeffs().data(), 4);
  visit(s.omega_B.data(), 3);
  visit(s.ft_force_B.data(), 3);
  visit(s.ft_torque_B.data(), 3);
  visit(r.p_W.data(), 3);
  visit(r.v_W.data(), 3);
  visit(r.a_W.data(), 3);
  visit(r.q_WB.coeffs().data(), 4);
  visit(r.omega_B.data(), 3);
  visit(r.alpha_B.data(), 3);
  visit(r.contact_wrench_d.data(), 6);
}

}  // namespace

ControllerInputs read_inputs(const ValueStore& values) {
  ControllerInputs in;
  auto& s = in.sensors;
  get(values, vr::p_W, s.p_W);
  get(values, vr::v_W, s.v_W);
  s.q_WB = get_quaternion(values, vr::q_WB);
  get(values, vr::omega_B, s.omega_B);
  get(values, vr::ft_force_B, s.ft_force_B);
  get(values, vr::ft_torque_B, s.ft_torque_B);
  auto& e = in.external;
  e.use = values.boolean(vr::use_external_reference);
  get(values, vr::ext_p_W, e.reference.p_W);
  get(values, vr::ext_v_W, e.reference.v_W);
  get(values, vr::ext_a_W, e.reference.a_W);
  e.reference.q_WB = get_quaternion(values, vr::ext_q_WB);
  get(values, vr::ext_omega_B, e.reference.omega_B);
  get(values, vr::ext_alpha_B, e.reference.alpha_B);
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
  put(values, vr::wrench_cmd, c.wrench_cmd_B);
  put(values, vr::wrench_alloc, c.wrench_alloc_B);
  values.set_boolean(vr::saturated, c.saturated);
  const auto& r = c.reference;
  put(values, vr::ref_p_W, r.p_W);
  put(values, vr::ref_v_W, r.v_W);
  put_quaternion(values, vr::ref_q_WB, r.q_WB);
  put(values, vr::ref_omega_B, r.omega_B);
  for (int i = 0; i < 3; ++i) {
    values.set_real(vr::ref_contact_force_W[i], r.contact_wrench_d[i]);
    values.set_real(vr::ref_contact_torque_B[i], r.contact_wrench_d[3 + i]);
  }
}

void pack_step(double t_s, double dt_s, const ControllerInputs& in, double* record) {
  record[0] = t_s;
  record[1] = dt_s;
  double* out = record + 2;
  ControllerInputs copy = in;
  visit_record(copy, [&out](const double* p, int n) {
    for (int i = 0; i < n; ++i) *out++ = p[i];
  });
  *out = in.external.use ? 1.0 : 0.0;
}

ControllerInputs unpack_step(const double* record, double* t_s, double* dt_s) {
  *t_s = record[0];
  *dt_s = record[1];
  const double* in = record + 2;
  ControllerInputs result;
  visit_record(result, [&in](double* p, int n) {
    for (int i = 0; i < n; ++i) p[i] = *in++;
  });
  result.external.use = *in != 0.0;
  return result;
}

}  // namespace aerowrench::fmu
