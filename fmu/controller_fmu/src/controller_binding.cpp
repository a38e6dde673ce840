#include "controller_binding.hpp"

#include <iterator>
#include <stdexcept>

#include "DroneController_variables.hpp"
#include "aerowrench/fmu/enumeration_items.hpp"

namespace aerowrench::fmu::drone_controller {

namespace {
namespace vr = DroneController::vr;
using controller::ControllerCommand;
using controller::FlightControllerParams;
using P = Binding<FlightControllerParams>;
using I = Binding<ControllerInputs>;
using O = Binding<ControllerCommand>;

// An Enumeration parameter for the library kind at(p): its item names are the library's names
// (parse, to_string), so a value outside the items or an item the library does not know is
// refused naming the FMU variable.
template <class Kind, Kind& (*at)(FlightControllerParams&), Kind (*parse)(const std::string&),
          const auto& items>
P::Field kind(const fmi2ValueReference& ref) {
  return P::converted(
      ref,
      [](const ValueStore& v, fmi2ValueReference r, FlightControllerParams& p) {
        const char* variable = find_variable(v.info(), r)->name;
        try {
          at(p) = parse(item_name(items, v.integer(r), variable));
        } catch (const controller::ControllerError& e) {
          throw std::invalid_argument(std::string(variable) + ": " + e.what());
        }
      },
      [](const FlightControllerParams& p, fmi2ValueReference r, ValueStore& v) {
        const Kind k = at(const_cast<FlightControllerParams&>(p));  // read only
        v.set_integer(r, item_value(items, to_string(k), find_variable(v.info(), r)->name));
      });
}
controller::ControllerKind& controller_kind(FlightControllerParams& p) { return p.controller; }
controller::AllocatorKind& allocator_kind(FlightControllerParams& p) { return p.allocator; }
controller::ReferenceKind& reference_kind(FlightControllerParams& p) { return p.reference.kind; }

int live_commands(const ControllerCommand& c) { return static_cast<int>(c.thrust_cmd_N.size()); }
}  // namespace

const Binding<FlightControllerParams>& parameters() {
  using namespace controller;
  static const P binding(
      DroneController::kModelInfo,
      {
          kind<ControllerKind, controller_kind, parse_controller_kind, vr::items::controller>(
              vr::controller),
          kind<AllocatorKind, allocator_kind, parse_allocator_kind, vr::items::allocator>(
              vr::allocator),
          kind<ReferenceKind, reference_kind, parse_reference_kind, vr::items::reference>(
              vr::reference),
          P::real(vr::pose_kp_position,
                  [](FlightControllerParams& p) { return p.pose_gains.kp_position.data(); }),
          P::real(vr::pose_kd_position,
                  [](FlightControllerParams& p) { return p.pose_gains.kd_position.data(); }),
          P::real(vr::pose_ki_position,
                  [](FlightControllerParams& p) { return p.pose_gains.ki_position.data(); }),
          P::real(vr::pose_kp_attitude,
                  [](FlightControllerParams& p) { return p.pose_gains.kp_attitude.data(); }),
          P::real(vr::pose_kd_attitude,
                  [](FlightControllerParams& p) { return p.pose_gains.kd_attitude.data(); }),
          P::real(vr::pose_ki_attitude,
                  [](FlightControllerParams& p) { return p.pose_gains.ki_attitude.data(); }),
          P::real(vr::hybrid_selection_wrench,
                  [](FlightControllerParams& p) { return p.hybrid_gains.selection_wrench.data(); }),
          P::real(vr::hybrid_selection_pose,
                  [](FlightControllerParams& p) { return p.hybrid_gains.selection_pose.data(); }),
          P::real(vr::hybrid_kp_force,
                  [](FlightControllerParams& p) { return p.hybrid_gains.kp_force.data(); }),
          P::real(vr::hybrid_ki_force,
                  [](FlightControllerParams& p) { return p.hybrid_gains.ki_force.data(); }),
          P::real(vr::hybrid_kp_moment,
                  [](FlightControllerParams& p) { return p.hybrid_gains.kp_moment.data(); }),
          P::real(vr::hybrid_ki_moment,
                  [](FlightControllerParams& p) { return p.hybrid_gains.ki_moment.data(); }),
          P::real(vr::hybrid_kp_position,
                  [](FlightControllerParams& p) { return p.hybrid_gains.kp_position.data(); }),
          P::real(vr::hybrid_kd_position,
                  [](FlightControllerParams& p) { return p.hybrid_gains.kd_position.data(); }),
          P::real(vr::hybrid_kp_attitude,
                  [](FlightControllerParams& p) { return p.hybrid_gains.kp_attitude.data(); }),
          P::real(vr::hybrid_kd_attitude,
                  [](FlightControllerParams& p) { return p.hybrid_gains.kd_attitude.data(); }),
          P::real(vr::hybrid_damping_wrench,
                  [](FlightControllerParams& p) { return p.hybrid_gains.damping_wrench.data(); }),
          P::real(vr::tool_offset_B,
                  [](FlightControllerParams& p) { return p.hybrid_gains.tool_offset_B_m.data(); }),
          P::real(vr::hover_p_W,
                  [](FlightControllerParams& p) { return p.reference.hover.p_W.data(); }),
          P::wxyz(vr::hover_q_WB,
                  [](FlightControllerParams& p) { return p.reference.hover.q_WB.coeffs().data(); }),
          P::real(vr::contact_ramp_start,
                  [](FlightControllerParams& p) { return &p.reference.contact.t_ramp_start_s; }),
          P::real(vr::contact_ramp_end,
                  [](FlightControllerParams& p) { return &p.reference.contact.t_ramp_end_s; }),
          P::real(vr::contact_final_force_W,
                  [](FlightControllerParams& p) {
                    return p.reference.contact.final_contact_wrench.data();
                  }),
          P::real(vr::contact_final_torque_B,
                  [](FlightControllerParams& p) {
                    return p.reference.contact.final_contact_wrench.data() + 3;
                  }),
          P::real(vr::contact_p_W,
                  [](FlightControllerParams& p) { return p.reference.contact.p_W.data(); }),
          P::real(vr::tognon_duration,
                  [](FlightControllerParams& p) { return &p.reference.tognon.duration_s; }),
          P::real(vr::tognon_p_start_W,
                  [](FlightControllerParams& p) { return p.reference.tognon.p_start_W.data(); }),
          P::real(vr::tognon_p_final_W,
                  [](FlightControllerParams& p) { return p.reference.tognon.p_final_W.data(); }),
          P::real(vr::tognon_azimuth_turns,
                  [](FlightControllerParams& p) { return &p.reference.tognon.azimuth_turns; }),
          P::real(vr::tognon_polar_cycles,
                  [](FlightControllerParams& p) { return &p.reference.tognon.polar_cycles; }),
          P::real(
              vr::tognon_polar_amplitude,
              [](FlightControllerParams& p) { return &p.reference.tognon.polar_amplitude_rad; }),
      });
  return binding;
}

const Binding<ControllerInputs>& inputs() {
  static const I binding(
      DroneController::kModelInfo,
      {
          I::real(vr::p_W, [](ControllerInputs& in) { return in.sensors.p_W.data(); }),
          I::real(vr::v_W, [](ControllerInputs& in) { return in.sensors.v_W.data(); }),
          I::wxyz(vr::q_WB, [](ControllerInputs& in) { return in.sensors.q_WB.coeffs().data(); }),
          I::real(vr::omega_B, [](ControllerInputs& in) { return in.sensors.omega_B.data(); }),
          I::real(vr::ft_force_B,
                  [](ControllerInputs& in) { return in.sensors.ft_force_B.data(); }),
          I::real(vr::ft_torque_B,
                  [](ControllerInputs& in) { return in.sensors.ft_torque_B.data(); }),
          I::boolean(vr::use_external_reference,
                     [](ControllerInputs& in) { return &in.external.use; }),
          I::real(vr::ext_p_W,
                  [](ControllerInputs& in) { return in.external.reference.p_W.data(); }),
          I::real(vr::ext_v_W,
                  [](ControllerInputs& in) { return in.external.reference.v_W.data(); }),
          I::real(vr::ext_a_W,
                  [](ControllerInputs& in) { return in.external.reference.a_W.data(); }),
          I::wxyz(vr::ext_q_WB,
                  [](ControllerInputs& in) { return in.external.reference.q_WB.coeffs().data(); }),
          I::real(vr::ext_omega_B,
                  [](ControllerInputs& in) { return in.external.reference.omega_B.data(); }),
          I::real(vr::ext_alpha_B,
                  [](ControllerInputs& in) { return in.external.reference.alpha_B.data(); }),
          I::real(
              vr::ext_contact_force_W,
              [](ControllerInputs& in) { return in.external.reference.contact_wrench_d.data(); }),
          I::real(vr::ext_contact_torque_B,
                  [](ControllerInputs& in) {
                    return in.external.reference.contact_wrench_d.data() + 3;
                  }),
          I::real(vr::rotor_health, [](ControllerInputs& in) { return in.rotor_health.data(); }),
      });
  return binding;
}

const Binding<ControllerCommand>& outputs() {
  static const O binding(
      DroneController::kModelInfo,
      {
          O::channels(
              vr::thrust_cmd, [](ControllerCommand& c) { return c.thrust_cmd_N.data(); },
              live_commands),
          O::real(vr::wrench_cmd, [](ControllerCommand& c) { return c.wrench_cmd_B.data(); }),
          O::real(vr::wrench_alloc, [](ControllerCommand& c) { return c.wrench_alloc_B.data(); }),
          O::boolean(vr::saturated, [](ControllerCommand& c) { return &c.saturated; }),
          O::real(vr::ref_p_W, [](ControllerCommand& c) { return c.reference.p_W.data(); }),
          O::real(vr::ref_v_W, [](ControllerCommand& c) { return c.reference.v_W.data(); }),
          O::wxyz(vr::ref_q_WB,
                  [](ControllerCommand& c) { return c.reference.q_WB.coeffs().data(); }),
          O::real(vr::ref_omega_B, [](ControllerCommand& c) { return c.reference.omega_B.data(); }),
          O::real(vr::ref_contact_force_W,
                  [](ControllerCommand& c) { return c.reference.contact_wrench_d.data(); }),
          O::real(vr::ref_contact_torque_B,
                  [](ControllerCommand& c) { return c.reference.contact_wrench_d.data() + 3; }),
      });
  return binding;
}

const StartValueDifference kStartValueDifferences[] = {
    {"tool_offset_B[1]",
     "DronePlant's force/torque sensor measures the torque about the centre of mass, so eq. 29's "
     "r_tool x f_c term is in ft_torque_B already; HybridGains' 0.5 m is Park & Kim's bar for a "
     "sensor at the tool tip"},
};
const int kStartValueDifferenceCount = std::size(kStartValueDifferences);

const NotExposed kNotExposed[] = {
    {"allocator_params.force_weight",
     "weighted least squares priorities: fixed by the design of the allocator"},
    {"allocator_params.torque_weight",
     "weighted least squares priorities: fixed by the design of the allocator"},
    {"allocator_params.regularisation", "a numerical tie-break, not a tuning parameter"},
    {"pose_gains.integral_limit_position", "anti-windup bound, library default (1 m s)"},
    {"pose_gains.integral_limit_attitude", "anti-windup bound, library default (1 rad s)"},
    {"hybrid_gains.integral_limit_force", "anti-windup bound, library default (50 N s)"},
    {"hybrid_gains.integral_limit_moment", "anti-windup bound, library default (10 N m s)"},
    {"reference.contact.q_WB", "Park & Kim's contact scenario holds R_d = I"},
};
const int kNotExposedCount = std::size(kNotExposed);

}  // namespace aerowrench::fmu::drone_controller
