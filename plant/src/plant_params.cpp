#include "aerowrench/plant/plant_params.hpp"

#include "aerowrench/plant/ft_sensor.hpp"
#include "aerowrench/plant/measurement_noise.hpp"
#include "aerowrench/plant/rotor_dynamics.hpp"
#include "aerowrench/plant/wall_contact.hpp"
#include "checks.hpp"

#include <cmath>
#include <string>

namespace aerowrench {

void validate_plant_params(const Design& design, const PlantParams& params) {
  validate_design(design, "plant design '" + design.name + "'");
  const InitialState& initial = params.initial;
  require_finite(initial.p_W, "initial.p_W");
  require_finite(initial.v_W, "initial.v_W");
  require_finite(initial.omega_B, "initial.omega_B");
  require_finite(initial.q_WB.coeffs(), "initial.q_WB");
  if (!(initial.q_WB.norm() > 1e-9)) {
    throw PlantError("initial.q_WB", " must be a non-zero quaternion", initial.q_WB.coeffs().data(),
                     4);
  }
  require_finite(initial.thrust_N, "initial.thrust_N");
  check_rotor_timing(params.physics_step_s, params.motor_time_constant_s, params.motor_delay_s);
  const RotorVector initial_thrust_N =
      initial.thrust_N.size() > 0 ? initial.thrust_N : RotorVector::Zero(design.rotor_count());
  const RotorDynamics rotors(design, params.physics_step_s, params.motor_time_constant_s,
                             params.motor_delay_s, initial_thrust_N, params.motor_model);
  const RotorFaults faults(design, params.faults, params.physics_step_s);
  require_positive(params.mass_scale, "mass_scale");
  require_positive(params.inertia_scale, "inertia_scale");
  require_finite(params.com_offset_B_m, "com_offset_B_m");
  if (!(params.com_offset_B_m.norm() <= kMaxComOffset_m))
    throw PlantError(
        "com_offset_B_m",
        " must be at most " + number_text(kMaxComOffset_m) + " m from the design's centre",
        params.com_offset_B_m.data(), 3);
  if (!(params.rotor_direction_error_rad >= 0.0 && params.rotor_direction_error_rad <= M_PI_2))
    throw PlantError("rotor_direction_error_rad",
                     " must be in [0, pi/2], got " + number_text(params.rotor_direction_error_rad),
                     &params.rotor_direction_error_rad);
  const FtSensor ft_sensor(params.ft_sensor, params.physics_step_s);
  const MeasurementNoise noise(params.noise);

  require_finite(params.disturbance.force_W_N, "disturbance.force_W_N");
  require_finite(params.disturbance.point_B_m, "disturbance.point_B_m");
  require_finite(params.disturbance.start_s, "disturbance.start_s");
  require_finite(params.disturbance.end_s, "disturbance.end_s");
  const DivergenceLimits& limits = params.limits;
  require_positive(limits.max_distance_m, "limits.max_distance_m");
  require_positive(limits.max_speed_mps, "limits.max_speed_mps");
  require_positive(limits.max_angular_speed_radps, "limits.max_angular_speed_radps");
  require_positive(limits.max_contact_force_N, "limits.max_contact_force_N");
  require_positive(limits.max_penetration_m, "limits.max_penetration_m");

  if (params.tool.enabled) {
    require_finite(params.tool.tip_offset_B_m, "tool.tip_offset_B_m");
    require_positive(params.tool.tip_radius_m, "tool.tip_radius_m");
  }
  if (params.wall.enabled) {
    const Wall wall(params.wall, initial.p_W);
    if (params.tool.enabled) {
      const Eigen::Vector3d tip_W =
          initial.p_W + initial.q_WB.normalized() * params.tool.tip_offset_B_m;
      const double gap_m = wall.signed_distance_m(tip_W) - params.tool.tip_radius_m;
      if (gap_m < 0.0) {
        throw PlantError(
            "tool.tip_offset_B_m",
            ": the tool tip starts inside the wall (penetration " + number_text(-gap_m) + " m)",
            params.tool.tip_offset_B_m.data(), 3, &params.wall.distance_m, "wall.distance_m");
      }
    }
  }
}

}  // namespace aerowrench
