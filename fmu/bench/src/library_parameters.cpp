#include "library_parameters.hpp"

namespace aerowrench::bench {

namespace {

Eigen::Quaterniond quaternion_wxyz(ParameterValues& values, const std::string& name) {
  const Eigen::Vector4d q = values.vector<4>(name);
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

}  // namespace

PlantParams plant_params(ParameterValues& values) {
  PlantParams p;
  values.ignore("design");  // loaded by the caller (resolved against the FMU's resources)
  // The disturbance window gates the disturbance inputs, which the loop leaves at zero.
  values.ignore("disturbance_start");
  values.ignore("disturbance_end");
  p.physics_step_s = values.real("physics_step");
  p.motor_time_constant_s = values.real("motor_time_constant");
  p.motor_delay_s = values.real("motor_delay");

  p.wall.enabled = values.boolean("wall_enabled");
  p.wall.distance_m = values.real("wall_distance");
  p.wall.normal_W = values.vector<3>("wall_normal_W");
  p.wall.stiffness_Npm = values.real("wall_stiffness");
  p.wall.damping_Nspm = values.real("wall_damping");
  p.wall.friction_coefficient = values.real("wall_friction");

  p.tool.enabled = values.boolean("tool_enabled");
  p.tool.tip_offset_B_m = values.vector<3>("tool_offset_B");
  p.tool.tip_radius_m = values.real("tool_tip_radius");

  p.ft_sensor.force_sigma_N = values.real("ft_force_sigma");
  p.ft_sensor.torque_sigma_Nm = values.real("ft_torque_sigma");
  p.ft_sensor.filter_time_constant_s = values.real("ft_filter_time_constant");

  p.noise.position_sigma_m = values.real("noise_position_sigma");
  p.noise.velocity_sigma_mps = values.real("noise_velocity_sigma");
  p.noise.attitude_sigma_rad = values.real("noise_attitude_sigma");
  p.noise.angular_velocity_sigma_radps = values.real("noise_angular_velocity_sigma");

  const int seed = values.integer("seed");
  if (seed < 0) throw PlantError("seed " + std::to_string(seed) + " must be >= 0");
  p.seed = static_cast<std::uint64_t>(seed);

  p.initial.p_W = values.vector<3>("initial_p_W");
  p.initial.q_WB = quaternion_wxyz(values, "initial_q_WB");
  if (p.initial.q_WB.norm() < 1e-9) throw PlantError("initial_q_WB must not be zero");
  p.initial.q_WB.normalize();
  p.limits.max_distance_m = values.real("divergence_max_distance");
  p.limits.max_speed_mps = values.real("divergence_max_speed");
  p.limits.max_angular_speed_radps = values.real("divergence_max_angular_speed");
  p.limits.max_contact_force_N = values.real("divergence_max_contact_force");
  p.limits.max_penetration_m = values.real("divergence_max_penetration");
  values.require_every_parameter_used();
  return p;
}

controller::FlightControllerParams controller_params(ParameterValues& values) {
  using namespace controller;
  FlightControllerParams p;
  values.ignore("design");
  p.controller = parse_controller_kind(values.text("controller"));
  p.allocator = parse_allocator_kind(values.text("allocator"));

  PoseGains& pose = p.pose_gains;
  pose.kp_position = values.vector<3>("pose_kp_position");
  pose.kd_position = values.vector<3>("pose_kd_position");
  pose.ki_position = values.vector<3>("pose_ki_position");
  pose.kp_attitude = values.vector<3>("pose_kp_attitude");
  pose.kd_attitude = values.vector<3>("pose_kd_attitude");
  pose.ki_attitude = values.vector<3>("pose_ki_attitude");

  HybridGains& hybrid = p.hybrid_gains;
  hybrid.selection_wrench = values.vector<6>("hybrid_selection_wrench");
  hybrid.selection_pose = values.vector<6>("hybrid_selection_pose");
  hybrid.kp_force = values.vector<3>("hybrid_kp_force");
  hybrid.ki_force = values.vector<3>("hybrid_ki_force");
  hybrid.kp_moment = values.vector<3>("hybrid_kp_moment");
  hybrid.ki_moment = values.vector<3>("hybrid_ki_moment");
  hybrid.kp_position = values.vector<3>("hybrid_kp_position");
  hybrid.kd_position = values.vector<3>("hybrid_kd_position");
  hybrid.kp_attitude = values.vector<3>("hybrid_kp_attitude");
  hybrid.kd_attitude = values.vector<3>("hybrid_kd_attitude");
  hybrid.damping_wrench = values.vector<3>("hybrid_damping_wrench");
  hybrid.tool_offset_B_m = values.vector<3>("tool_offset_B");

  ReferenceParams& r = p.reference;
  r.kind = parse_reference_kind(values.text("reference"));
  r.hover.p_W = values.vector<3>("hover_p_W");
  r.hover.q_WB = quaternion_wxyz(values, "hover_q_WB");
  r.contact.t_ramp_start_s = values.real("contact_ramp_start");
  r.contact.t_ramp_end_s = values.real("contact_ramp_end");
  r.contact.final_contact_wrench << values.vector<3>("contact_final_force_W"),
      values.vector<3>("contact_final_torque_B");
  r.contact.p_W = values.vector<3>("contact_p_W");
  r.tognon.duration_s = values.real("tognon_duration");
  r.tognon.p_start_W = values.vector<3>("tognon_p_start_W");
  r.tognon.p_final_W = values.vector<3>("tognon_p_final_W");
  r.tognon.azimuth_turns = values.real("tognon_azimuth_turns");
  r.tognon.polar_cycles = values.real("tognon_polar_cycles");
  r.tognon.polar_amplitude_rad = values.real("tognon_polar_amplitude");
  values.require_every_parameter_used();
  return p;
}

}  // namespace aerowrench::bench
