#include "controller_parameters.hpp"

#include "DroneController_variables.hpp"

namespace aerowrench::fmu {

namespace {

namespace vr = DroneController::vr;

template <int N>
Eigen::Matrix<double, N, 1> vector(const ValueStore& values,
                                   const fmi2ValueReference (&refs)[N]) {
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = values.real(refs[i]);
  return v;
}

Eigen::Quaterniond quaternion(const ValueStore& values, const fmi2ValueReference (&refs)[4]) {
  return {values.real(refs[0]), values.real(refs[1]), values.real(refs[2]), values.real(refs[3])};
}

}  // namespace

controller::FlightControllerParams controller_params(const ValueStore& values) {
  using namespace controller;
  FlightControllerParams p;
  p.controller = parse_controller_kind(values.string(vr::controller));
  p.allocator = parse_allocator_kind(values.string(vr::allocator));
  p.reference.kind = parse_reference_kind(values.string(vr::reference));

  PoseGains& g = p.pose_gains;
  g.kp_position = vector(values, vr::pose_kp_position);
  g.kd_position = vector(values, vr::pose_kd_position);
  g.ki_position = vector(values, vr::pose_ki_position);
  g.kp_attitude = vector(values, vr::pose_kp_attitude);
  g.kd_attitude = vector(values, vr::pose_kd_attitude);
  g.ki_attitude = vector(values, vr::pose_ki_attitude);

  HybridGains& h = p.hybrid_gains;
  h.selection_wrench = vector(values, vr::hybrid_selection_wrench);
  h.selection_pose = vector(values, vr::hybrid_selection_pose);
  h.kp_force = vector(values, vr::hybrid_kp_force);
  h.ki_force = vector(values, vr::hybrid_ki_force);
  h.kp_moment = vector(values, vr::hybrid_kp_moment);
  h.ki_moment = vector(values, vr::hybrid_ki_moment);
  h.kp_position = vector(values, vr::hybrid_kp_position);
  h.kd_position = vector(values, vr::hybrid_kd_position);
  h.kp_attitude = vector(values, vr::hybrid_kp_attitude);
  h.kd_attitude = vector(values, vr::hybrid_kd_attitude);
  h.damping_wrench = vector(values, vr::hybrid_damping_wrench);
  h.tool_offset_B_m = vector(values, vr::tool_offset_B);

  ReferenceParams& r = p.reference;
  r.hover.p_W = vector(values, vr::hover_p_W);
  r.hover.q_WB = quaternion(values, vr::hover_q_WB);
  r.contact.t_ramp_start_s = values.real(vr::contact_ramp_start);
  r.contact.t_ramp_end_s = values.real(vr::contact_ramp_end);
  r.contact.final_contact_wrench << vector(values, vr::contact_final_force_W),
      vector(values, vr::contact_final_torque_B);
  r.contact.p_W = vector(values, vr::contact_p_W);
  r.tognon.duration_s = values.real(vr::tognon_duration);
  r.tognon.p_start_W = vector(values, vr::tognon_p_start_W);
  r.tognon.p_final_W = vector(values, vr::tognon_p_final_W);
  r.tognon.azimuth_turns = values.real(vr::tognon_azimuth_turns);
  r.tognon.polar_cycles = values.real(vr::tognon_polar_cycles);
  r.tognon.polar_amplitude_rad = values.real(vr::tognon_polar_amplitude);
  return p;
}

}  // namespace aerowrench::fmu
