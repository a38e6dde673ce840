#include "plant_binding.hpp"

#include <cstdint>
#include <iterator>

#include "DronePlant_variables.hpp"

namespace aerowrench::fmu::drone_plant {

namespace {
namespace vr = DronePlant::vr;
using P = Binding<PlantParams>;
using I = Binding<PlantInputs>;
using O = Binding<PlantOutputs>;

int live_commands(const PlantInputs& in) { return static_cast<int>(in.thrust_cmd_N.size()); }
int live_thrusts(const PlantOutputs& o) { return static_cast<int>(o.thrust_N.size()); }
int live_speeds(const PlantOutputs& o) { return static_cast<int>(o.rotor_speed_radps.size()); }
int live_health(const PlantOutputs& o) { return static_cast<int>(o.rotor_health.size()); }

void read_seed(const ValueStore& values, fmi2ValueReference ref, PlantParams& p) {
  p.seed = static_cast<std::uint64_t>(values.integer(ref));  // declared range [0, 2^31 - 1]
}
void write_seed(const PlantParams& p, fmi2ValueReference ref, ValueStore& values) {
  values.set_integer(ref, static_cast<int>(p.seed));
}
void read_motor_model(const ValueStore& values, fmi2ValueReference ref, PlantParams& p) {
  p.motor_model = static_cast<MotorModel>(values.integer(ref));  // checked by the plant
}
void write_motor_model(const PlantParams& p, fmi2ValueReference ref, ValueStore& values) {
  values.set_integer(ref, static_cast<int>(p.motor_model));
}

// Fault slot K (0-based) of PlantParams::faults as fault_rotor[K + 1] ... fault_effectiveness[K + 1].
template <int K>
void read_fault_rotor(const ValueStore& values, fmi2ValueReference ref, PlantParams& p) {
  p.faults[K].rotor = values.integer(ref);  // declared range [0, 12], the design's by the plant
}
template <int K>
void write_fault_rotor(const PlantParams& p, fmi2ValueReference ref, ValueStore& values) {
  values.set_integer(ref, p.faults[K].rotor);
}
template <int K>
void read_fault_kind(const ValueStore& values, fmi2ValueReference ref, PlantParams& p) {
  p.faults[K].kind = static_cast<RotorFaultKind>(values.integer(ref));  // checked by the plant
}
template <int K>
void write_fault_kind(const PlantParams& p, fmi2ValueReference ref, ValueStore& values) {
  values.set_integer(ref, static_cast<int>(p.faults[K].kind));
}
template <int K>
double* fault_start(PlantParams& p) {
  return &p.faults[K].start_s;
}
template <int K>
double* fault_stuck_thrust(PlantParams& p) {
  return &p.faults[K].stuck_thrust_N;
}
template <int K>
double* fault_effectiveness(PlantParams& p) {
  return &p.faults[K].effectiveness;
}

}  // namespace

const Binding<PlantParams>& parameters() {
  static const P binding(
      DronePlant::kModelInfo,
      {
          P::real(vr::physics_step, [](PlantParams& p) { return &p.physics_step_s; }),
          P::real(vr::motor_time_constant, [](PlantParams& p) { return &p.motor_time_constant_s; }),
          P::real(vr::motor_delay, [](PlantParams& p) { return &p.motor_delay_s; }),
          P::converted(vr::motor_model, read_motor_model, write_motor_model),
          P::real(vr::mass_scale, [](PlantParams& p) { return &p.mass_scale; }),
          P::real(vr::inertia_scale, [](PlantParams& p) { return &p.inertia_scale; }),
          P::real(vr::com_offset_B, [](PlantParams& p) { return p.com_offset_B_m.data(); }),
          P::real(vr::rotor_direction_error,
                  [](PlantParams& p) { return &p.rotor_direction_error_rad; }),
          P::converted(vr::fault_rotor[0], read_fault_rotor<0>, write_fault_rotor<0>),
          P::real(vr::fault_start[0], fault_start<0>),
          P::converted(vr::fault_kind[0], read_fault_kind<0>, write_fault_kind<0>),
          P::real(vr::fault_stuck_thrust[0], fault_stuck_thrust<0>),
          P::real(vr::fault_effectiveness[0], fault_effectiveness<0>),
          P::converted(vr::fault_rotor[1], read_fault_rotor<1>, write_fault_rotor<1>),
          P::real(vr::fault_start[1], fault_start<1>),
          P::converted(vr::fault_kind[1], read_fault_kind<1>, write_fault_kind<1>),
          P::real(vr::fault_stuck_thrust[1], fault_stuck_thrust<1>),
          P::real(vr::fault_effectiveness[1], fault_effectiveness<1>),
          P::converted(vr::fault_rotor[2], read_fault_rotor<2>, write_fault_rotor<2>),
          P::real(vr::fault_start[2], fault_start<2>),
          P::converted(vr::fault_kind[2], read_fault_kind<2>, write_fault_kind<2>),
          P::real(vr::fault_stuck_thrust[2], fault_stuck_thrust<2>),
          P::real(vr::fault_effectiveness[2], fault_effectiveness<2>),
          P::converted(vr::fault_rotor[3], read_fault_rotor<3>, write_fault_rotor<3>),
          P::real(vr::fault_start[3], fault_start<3>),
          P::converted(vr::fault_kind[3], read_fault_kind<3>, write_fault_kind<3>),
          P::real(vr::fault_stuck_thrust[3], fault_stuck_thrust<3>),
          P::real(vr::fault_effectiveness[3], fault_effectiveness<3>),
          P::boolean(vr::wall_enabled, [](PlantParams& p) { return &p.wall.enabled; }),
          P::real(vr::wall_distance, [](PlantParams& p) { return &p.wall.distance_m; }),
          P::real(vr::wall_normal_W, [](PlantParams& p) { return p.wall.normal_W.data(); }),
          P::real(vr::wall_stiffness, [](PlantParams& p) { return &p.wall.stiffness_Npm; }),
          P::real(vr::wall_damping, [](PlantParams& p) { return &p.wall.damping_Nspm; }),
          P::real(vr::wall_friction, [](PlantParams& p) { return &p.wall.friction_coefficient; }),
          P::boolean(vr::tool_enabled, [](PlantParams& p) { return &p.tool.enabled; }),
          P::real(vr::tool_offset_B, [](PlantParams& p) { return p.tool.tip_offset_B_m.data(); }),
          P::real(vr::tool_tip_radius, [](PlantParams& p) { return &p.tool.tip_radius_m; }),
          P::real(vr::ft_force_sigma, [](PlantParams& p) { return &p.ft_sensor.force_sigma_N; }),
          P::real(vr::ft_torque_sigma, [](PlantParams& p) { return &p.ft_sensor.torque_sigma_Nm; }),
          P::real(vr::ft_filter_time_constant,
                  [](PlantParams& p) { return &p.ft_sensor.filter_time_constant_s; }),
          P::real(vr::noise_position_sigma,
                  [](PlantParams& p) { return &p.noise.position_sigma_m; }),
          P::real(vr::noise_velocity_sigma,
                  [](PlantParams& p) { return &p.noise.velocity_sigma_mps; }),
          P::real(vr::noise_attitude_sigma,
                  [](PlantParams& p) { return &p.noise.attitude_sigma_rad; }),
          P::real(vr::noise_angular_velocity_sigma,
                  [](PlantParams& p) { return &p.noise.angular_velocity_sigma_radps; }),
          P::converted(vr::seed, read_seed, write_seed),
          P::real(vr::initial_p_W, [](PlantParams& p) { return p.initial.p_W.data(); }),
          P::wxyz(vr::initial_q_WB, [](PlantParams& p) { return p.initial.q_WB.coeffs().data(); }),
          P::real(vr::disturbance_start, [](PlantParams& p) { return &p.disturbance.start_s; }),
          P::real(vr::disturbance_end, [](PlantParams& p) { return &p.disturbance.end_s; }),
          P::real(vr::divergence_max_distance,
                  [](PlantParams& p) { return &p.limits.max_distance_m; }),
          P::real(vr::divergence_max_speed, [](PlantParams& p) { return &p.limits.max_speed_mps; }),
          P::real(vr::divergence_max_angular_speed,
                  [](PlantParams& p) { return &p.limits.max_angular_speed_radps; }),
          P::real(vr::divergence_max_contact_force,
                  [](PlantParams& p) { return &p.limits.max_contact_force_N; }),
          P::real(vr::divergence_max_penetration,
                  [](PlantParams& p) { return &p.limits.max_penetration_m; }),
      });
  return binding;
}

const Binding<PlantInputs>& inputs() {
  static const I binding(
      DronePlant::kModelInfo,
      {
          I::channels(
              vr::thrust_cmd, [](PlantInputs& in) { return in.thrust_cmd_N.data(); },
              live_commands),
          I::real(vr::disturbance_force_W,
                  [](PlantInputs& in) { return in.disturbance.force_W_N.data(); }),
          I::real(vr::disturbance_point_B,
                  [](PlantInputs& in) { return in.disturbance.point_B_m.data(); }),
      });
  return binding;
}

const Binding<PlantOutputs>& outputs() {
  static const O binding(
      DronePlant::kModelInfo,
      {
          O::real(vr::p_W, [](PlantOutputs& o) { return o.measured.p_W.data(); }),
          O::real(vr::v_W, [](PlantOutputs& o) { return o.measured.v_W.data(); }),
          O::wxyz(vr::q_WB, [](PlantOutputs& o) { return o.measured.q_WB.coeffs().data(); }),
          O::real(vr::omega_B, [](PlantOutputs& o) { return o.measured.omega_B.data(); }),
          O::real(vr::true_p_W, [](PlantOutputs& o) { return o.truth.p_W.data(); }),
          O::real(vr::true_v_W, [](PlantOutputs& o) { return o.truth.v_W.data(); }),
          O::wxyz(vr::true_q_WB, [](PlantOutputs& o) { return o.truth.q_WB.coeffs().data(); }),
          O::real(vr::true_omega_B, [](PlantOutputs& o) { return o.truth.omega_B.data(); }),
          O::real(vr::ft_force_B, [](PlantOutputs& o) { return o.ft_force_B_N.data(); }),
          O::real(vr::ft_torque_B, [](PlantOutputs& o) { return o.ft_torque_B_Nm.data(); }),
          O::channels(
              vr::thrust, [](PlantOutputs& o) { return o.thrust_N.data(); }, live_thrusts),
          O::channels(
              vr::rotor_speed, [](PlantOutputs& o) { return o.rotor_speed_radps.data(); },
              live_speeds),
          O::channels(
              vr::rotor_health, [](PlantOutputs& o) { return o.rotor_health.data(); }, live_health),
          O::real(vr::body_force_B, [](PlantOutputs& o) { return o.body_force_B_N.data(); }),
          O::real(vr::body_torque_B, [](PlantOutputs& o) { return o.body_torque_B_Nm.data(); }),
          O::boolean(vr::in_contact, [](PlantOutputs& o) { return &o.in_contact; }),
      });
  return binding;
}

const StartValueDifference kStartValueDifferences[] = {
    {"disturbance_end",
     "the FMU's disturbance inputs act until 1e30 s unless limited; DisturbanceParams' window "
     "[0, 0) applies no disturbance because its force defaults to zero anyway"},
    {"wall_enabled",
     "the FMU flies free unless a system adds the wall, so that systems bind only true "
     "(FMPy's simulate_ssp sets every Boolean binding, false too, to true)"},
    {"tool_enabled", "the FMU has no tool bar unless a system adds it, as wall_enabled"},
};
const int kStartValueDifferenceCount = std::size(kStartValueDifferences);

const NotExposed kNotExposed[] = {
    {"initial.v_W", "the FMU starts at rest"},
    {"initial.omega_B", "the FMU starts at rest"},
    {"initial.thrust_N", "the FMU starts at the design's hover thrust"},
};
const int kNotExposedCount = std::size(kNotExposed);

}  // namespace aerowrench::fmu::drone_plant
