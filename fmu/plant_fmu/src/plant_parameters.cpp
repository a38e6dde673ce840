#include "plant_parameters.hpp"

#include <utility>

#include "DronePlant_variables.hpp"
#include "aerowrench/fmu/real_arrays.hpp"

namespace aerowrench::fmu {

namespace {
namespace vr = DronePlant::vr;

// The fields plant_params() fills, as the library names them in its messages.
constexpr std::pair<const char*, const char*> kFmuNames[] = {
    {"physics_step_s", "physics_step"},
    {"motor_time_constant_s", "motor_time_constant"},
    {"motor_delay_s", "motor_delay"},
    {"wall.distance_m", "wall_distance"},
    {"wall.normal_W", "wall_normal_W"},
    {"wall.stiffness_Npm", "wall_stiffness"},
    {"wall.damping_Nspm", "wall_damping"},
    {"wall.friction_coefficient", "wall_friction"},
    {"tool.tip_offset_B_m", "tool_offset_B"},
    {"tool.tip_radius_m", "tool_tip_radius"},
    {"ft_sensor.force_sigma_N", "ft_force_sigma"},
    {"ft_sensor.torque_sigma_Nm", "ft_torque_sigma"},
    {"ft_sensor.filter_time_constant_s", "ft_filter_time_constant"},
    {"noise.position_sigma_m", "noise_position_sigma"},
    {"noise.velocity_sigma_mps", "noise_velocity_sigma"},
    {"noise.attitude_sigma_rad", "noise_attitude_sigma"},
    {"noise.angular_velocity_sigma_radps", "noise_angular_velocity_sigma"},
    {"initial.p_W", "initial_p_W"},
    {"initial.q_WB", "initial_q_WB"},
    {"limits.max_distance_m", "divergence_max_distance"},
    {"limits.max_speed_mps", "divergence_max_speed"},
    {"limits.max_angular_speed_radps", "divergence_max_angular_speed"},
    {"limits.max_contact_force_N", "divergence_max_contact_force"},
    {"limits.max_penetration_m", "divergence_max_penetration"},
};
}  // namespace

std::string with_fmu_names(std::string message) {
  for (const auto& [library, fmu] : kFmuNames) {
    const std::string from = library, to = fmu;
    for (size_t at = message.find(from); at != std::string::npos;
         at = message.find(from, at + to.size())) {
      message.replace(at, from.size(), to);
    }
  }
  return message;
}

PlantParams plant_params(const ValueStore& values) {
  PlantParams p;
  p.physics_step_s = values.real(vr::physics_step);
  p.motor_time_constant_s = values.real(vr::motor_time_constant);
  p.motor_delay_s = values.real(vr::motor_delay);
  p.wall.enabled = values.boolean(vr::wall_enabled);
  p.wall.distance_m = values.real(vr::wall_distance);
  get_reals(values, vr::wall_normal_W, p.wall.normal_W);
  p.wall.stiffness_Npm = values.real(vr::wall_stiffness);
  p.wall.damping_Nspm = values.real(vr::wall_damping);
  p.wall.friction_coefficient = values.real(vr::wall_friction);
  p.tool.enabled = values.boolean(vr::tool_enabled);
  get_reals(values, vr::tool_offset_B, p.tool.tip_offset_B_m);
  p.tool.tip_radius_m = values.real(vr::tool_tip_radius);
  p.ft_sensor.force_sigma_N = values.real(vr::ft_force_sigma);
  p.ft_sensor.torque_sigma_Nm = values.real(vr::ft_torque_sigma);
  p.ft_sensor.filter_time_constant_s = values.real(vr::ft_filter_time_constant);
  p.noise.position_sigma_m = values.real(vr::noise_position_sigma);
  p.noise.velocity_sigma_mps = values.real(vr::noise_velocity_sigma);
  p.noise.attitude_sigma_rad = values.real(vr::noise_attitude_sigma);
  p.noise.angular_velocity_sigma_radps = values.real(vr::noise_angular_velocity_sigma);
  const int seed = values.integer(vr::seed);
  if (seed < 0) throw PlantError("seed " + std::to_string(seed) + " must be >= 0");
  p.seed = static_cast<std::uint64_t>(seed);
  get_reals(values, vr::initial_p_W, p.initial.p_W);
  const auto& q = vr::initial_q_WB;
  p.initial.q_WB = Eigen::Quaterniond(values.real(q[0]), values.real(q[1]), values.real(q[2]),
                                      values.real(q[3]));
  p.limits.max_distance_m = values.real(vr::divergence_max_distance);
  p.limits.max_speed_mps = values.real(vr::divergence_max_speed);
  p.limits.max_angular_speed_radps = values.real(vr::divergence_max_angular_speed);
  p.limits.max_contact_force_N = values.real(vr::divergence_max_contact_force);
  p.limits.max_penetration_m = values.real(vr::divergence_max_penetration);
  if (p.initial.q_WB.norm() < 1e-9) throw PlantError("initial_q_WB must not be zero");
  p.initial.q_WB.normalize();
  return p;
}

}  // namespace aerowrench::fmu
