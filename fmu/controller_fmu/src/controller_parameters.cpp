#include "controller_parameters.hpp"

#include "DroneController_variables.hpp"
#include "aerowrench/fmu/real_arrays.hpp"

namespace aerowrench::fmu {

namespace {
namespace vr = DroneController::vr;
}  // namespace

controller::FlightControllerParams controller_params(const ValueStore& values) {
  using namespace controller;
  FlightControllerParams p;
  p.controller = parse_controller_kind(values.string(vr::controller));
  p.allocator = parse_allocator_kind(values.string(vr::allocator));
  p.reference.kind = parse_reference_kind(values.string(vr::reference));

  PoseGains& g = p.pose_gains;
  get_reals(values, vr::pose_kp_position, g.kp_position);
  get_reals(values, vr::pose_kd_position, g.kd_position);
  get_reals(values, vr::pose_ki_position, g.ki_position);
  get_reals(values, vr::pose_kp_attitude, g.kp_attitude);
  get_reals(values, vr::pose_kd_attitude, g.kd_attitude);
  get_reals(values, vr::pose_ki_attitude, g.ki_attitude);

  HybridGains& h = p.hybrid_gains;
  get_reals(values, vr::hybrid_selection_wrench, h.selection_wrench);
  get_reals(values, vr::hybrid_selection_pose, h.selection_pose);
  get_reals(values, vr::hybrid_kp_force, h.kp_force);
  get_reals(values, vr::hybrid_ki_force, h.ki_force);
  get_reals(values, vr::hybrid_kp_moment, h.kp_moment);
  get_reals(values, vr::hybrid_ki_moment, h.ki_moment);
  get_reals(values, vr::hybrid_kp_position, h.kp_position);
  get_reals(values, vr::hybrid_kd_position, h.kd_position);
  get_reals(values, vr::hybrid_kp_attitude, h.kp_attitude);
  get_reals(values, vr::hybrid_kd_attitude, h.kd_attitude);
  get_reals(values, vr::hybrid_damping_wrench, h.damping_wrench);
  get_reals(values, vr::tool_offset_B, h.tool_offset_B_m);

  ReferenceParams& r = p.reference;
  get_reals(values, vr::hover_p_W, r.hover.p_W);
  r.hover.q_WB = get_quaternion<Eigen::Quaterniond>(values, vr::hover_q_WB);
  r.contact.t_ramp_start_s = values.real(vr::contact_ramp_start);
  r.contact.t_ramp_end_s = values.real(vr::contact_ramp_end);
  Eigen::Vector3d final_force_W, final_torque_B;
  get_reals(values, vr::contact_final_force_W, final_force_W);
  get_reals(values, vr::contact_final_torque_B, final_torque_B);
  r.contact.final_contact_wrench << final_force_W, final_torque_B;
  get_reals(values, vr::contact_p_W, r.contact.p_W);
  r.tognon.duration_s = values.real(vr::tognon_duration);
  get_reals(values, vr::tognon_p_start_W, r.tognon.p_start_W);
  get_reals(values, vr::tognon_p_final_W, r.tognon.p_final_W);
  r.tognon.azimuth_turns = values.real(vr::tognon_azimuth_turns);
  r.tognon.polar_cycles = values.real(vr::tognon_polar_cycles);
  r.tognon.polar_amplitude_rad = values.real(vr::tognon_polar_amplitude);
  return p;
}

}  // namespace aerowrench::fmu
