// Parameters of the ODE drone plant. All const after construction; SI units.
#pragma once

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/design.hpp"
#include "aerowrench/design/parameter_error.hpp"
#include "aerowrench/plant/rotor_dynamics.hpp"
#include "aerowrench/plant/rotor_faults.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace aerowrench {

// Thrown for invalid plant parameters and misuse; the message names the parameter, and a
// parameter check says which value failed (parameter_error.hpp).
class PlantError : public ParameterError<std::runtime_error> {
 public:
  using ParameterError::ParameterError;
};

// A static plane n . x = n . P with outward normal n (pointing from the wall toward the drone).
// P = p0 - distance_m * n, p0 = initial position: the default wall faces -x, distance_m ahead in +x.
// Contact: spring-damper (stiffness, damping) mapped to ODE's ERP/CFM at the physics step,
// Coulomb friction (ODE friction pyramid, dContactApprox1).
struct WallParams {
  bool enabled = true;
  double distance_m = 1.0;
  Eigen::Vector3d normal_W = -Eigen::Vector3d::UnitX();
  double stiffness_Npm = 1e5;
  double damping_Nspm = 1e3;
  double friction_coefficient = 0.5;
};

// A massless rigid bar from the centre of mass (its root, where the F/T sensor sits) to a
// spherical tip at tip_offset_B_m (Park & Kim Sec. IV-B). Only the tip touches the wall.
struct ToolParams {
  bool enabled = true;
  Eigen::Vector3d tip_offset_B_m{0.6, 0.0, 0.0};
  double tip_radius_m = 0.02;
};

// Force/torque sensor at the bar root: Gaussian noise per physics step, then a first-order
// low-pass filter (time constant 0 = no filter).
struct FtSensorParams {
  double force_sigma_N = 0.0;
  double torque_sigma_Nm = 0.0;
  double filter_time_constant_s = 0.0;
};

// Gaussian measurement noise per channel (Tognon tech. report Sec. B: sigma_p = 0.01 m,
// sigma_v = 0.02 m/s, sigma_R = 3 deg = 0.05236 rad, sigma_omega = 0.1 rad/s).
// The attitude noise is a body-frame rotation vector with this sigma per axis, in radians.
struct NoiseParams {
  double position_sigma_m = 0.0;
  double velocity_sigma_mps = 0.0;
  double attitude_sigma_rad = 0.0;
  double angular_velocity_sigma_radps = 0.0;
};

// The start state. thrust_N: the rotors' initial thrust (and the command held before the first
// set_thrust_commands); empty = the design's hover thrust if it has one, else zeros.
struct InitialState {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();
  RotorVector thrust_N;
};

// A world-frame force applied at a body-frame point while start_s <= t < end_s
// (Tognon tech. report Sec. F: [2, 2, 2] N at d_7 from 2 s to 10 s).
struct DisturbanceParams {
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_B_m = Eigen::Vector3d::Zero();
  double start_s = 0.0;
  double end_s = 0.0;
};

// Divergence detection: beyond any of these the plant stops in the error state.
struct DivergenceLimits {
  double max_distance_m = 1e4;           // |p_W - p0|
  double max_speed_mps = 1e3;            // |v_W|
  double max_angular_speed_radps = 1e4;  // |omega|
  double max_contact_force_N = 1e5;      // |contact force|, "contact explosion"
  double max_penetration_m = 0.05;       // tip depth inside the wall
};

constexpr double kMaxComOffset_m = 1.0;  // |com_offset_B_m| allowed

struct PlantParams {
  double physics_step_s = 1e-3;
  double motor_time_constant_s = 0.0;  // first-order lag, 0 = ideal motor
  double motor_delay_s = 0.0;          // transport delay, rounded to whole physics steps
  MotorModel motor_model = MotorModel::rotor_speed;  // what the lag and the delay act on
  // The true body's mass and inertia over the design's (a model error: a controller built from
  // the design then misjudges them; Tognon tech. report Sec. B uses 5 %).
  double mass_scale = 1.0;
  double inertia_scale = 1.0;
  // The true centre of mass minus the design's centre, body frame (the controller's model puts
  // it at the centre; model_errors.hpp). The pose outputs stay those of the design's centre.
  Eigen::Vector3d com_offset_B_m = Eigen::Vector3d::Zero();
  // Every rotor's true direction is the design's turned by this angle (with_direction_errors,
  // axes drawn from `seed`); in [0, pi/2].
  double rotor_direction_error_rad = 0.0;
  WallParams wall;
  ToolParams tool;
  FtSensorParams ft_sensor;
  NoiseParams noise;
  InitialState initial;
  DisturbanceParams disturbance;
  RotorFaultSlots faults;  // rotor fault injection (rotor_faults.hpp), all slots unused by default
  DivergenceLimits limits;
  std::uint64_t seed = 1;
};

// Throws PlantError naming the first invalid parameter (negative time constant or delay,
// non-positive step, tool tip inside the wall at start, ...). Also checks the design
// (validate_design: DesignError, e.g. for a non-positive thrust coefficient).
void validate_plant_params(const Design& design, const PlantParams& params);

}  // namespace aerowrench
