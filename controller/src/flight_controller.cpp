#include "aerowrench/controller/flight_controller.hpp"

#include "aerowrench/controller/error.hpp"

#include <cmath>
#include <string>

namespace aerowrench::controller {
namespace {

const Design& validated(const Design& design) {
  validate_design(design, design.name.empty() ? "<design>" : design.name);
  return design;
}

template <typename Derived>
void require_finite_input(const Eigen::MatrixBase<Derived>& value, const char* name) {
  if (!value.allFinite())
    throw ControllerError(std::string("sensor input ") + name + " is not finite");
}

VehicleState to_state(const ControllerSensors& s) {
  require_finite_input(s.p_W, "p_W");
  require_finite_input(s.v_W, "v_W");
  require_finite_input(s.q_WB.coeffs(), "q_WB");
  require_finite_input(s.omega_B, "omega_B");
  require_finite_input(s.ft_force_B, "ft_force_B");
  require_finite_input(s.ft_torque_B, "ft_torque_B");
  const double norm = s.q_WB.norm();
  if (!(norm >= 0.5 && norm <= 2.0)) {
    throw ControllerError("sensor input q_WB",
                          " has norm " + std::to_string(norm) + ", expected a unit quaternion",
                          s.q_WB.coeffs().data(), 4);
  }
  VehicleState x;
  x.p_W = s.p_W;
  x.v_W = s.v_W;
  x.R_WB = s.q_WB.normalized().toRotationMatrix();
  x.omega_B = s.omega_B;
  x.contact_force_B = s.ft_force_B;
  x.contact_torque_B = s.ft_torque_B;
  return x;
}

void check_external(const Reference& r) {
  require_finite_input(r.p_W, "reference.p_W");
  require_finite_input(r.v_W, "reference.v_W");
  require_finite_input(r.a_W, "reference.a_W");
  require_finite_input(r.q_WB.coeffs(), "reference.q_WB");
  require_finite_input(r.omega_B, "reference.omega_B");
  require_finite_input(r.alpha_B, "reference.alpha_B");
  require_finite_input(r.contact_wrench_d, "reference.contact_wrench_d");
  if (!(r.q_WB.norm() >= 0.5 && r.q_WB.norm() <= 2.0)) {
    throw ControllerError(
        "reference.q_WB",
        " has norm " + std::to_string(r.q_WB.norm()) + ", expected a unit quaternion",
        r.q_WB.coeffs().data(), 4);
  }
}

}  // namespace

FlightController::FlightController(const Design& design, const FlightControllerParams& params)
    : design_(validated(design)),
      params_(params),
      reference_(make_reference(params.reference)),
      controller_(make_wrench_controller(params.controller, design_, params.pose_gains,
                                         params.hybrid_gains)),
      allocator_(design_, params.allocator, params.allocator_params) {}

ControllerCommand FlightController::step(double t_s, double dt_s, const ControllerSensors& sensors,
                                         const ExternalReference& external) {
  if (!std::isfinite(t_s)) throw ControllerError("time t is not finite");
  if (!(std::isfinite(dt_s) && dt_s >= 0.0))
    throw ControllerError("step dt = " + std::to_string(dt_s) + " must be finite and >= 0");
  const VehicleState state = to_state(sensors);
  return command_for(reference_at(t_s, external), state, dt_s);
}

ControllerCommand FlightController::step_on_reference(double t_s,
                                                      const ExternalReference& external) {
  if (!std::isfinite(t_s)) throw ControllerError("time t is not finite");
  const Reference reference = reference_at(t_s, external);
  VehicleState state;
  state.p_W = reference.p_W;
  state.v_W = reference.v_W;
  state.R_WB = reference.q_WB.toRotationMatrix();
  state.omega_B = reference.omega_B;
  return command_for(reference, state, 0.0);
}

Reference FlightController::reference_at(double t_s, const ExternalReference& external) const {
  Reference reference;
  if (external.use) {
    check_external(external.reference);
    reference = external.reference;
    reference.q_WB.normalize();
  } else {
    reference_->evaluate(t_s, reference);
  }
  return reference;
}

ControllerCommand FlightController::command_for(const Reference& reference,
                                                const VehicleState& state, double dt_s) {
  ControllerCommand command;
  command.reference = reference;
  command.wrench_cmd_B = controller_->update(command.reference, state, dt_s);
  allocator_.allocate(command.wrench_cmd_B, allocation_);
  command.thrust_cmd_N = allocation_.thrust_N;
  command.wrench_alloc_B = allocation_.wrench_B;
  command.saturated = allocation_.status == AllocationStatus::kSaturated;
  command.actuation = allocator_.actuation_state();
  return command;
}

void FlightController::reset() { controller_->reset(); }

IntegratorState FlightController::integrators() const { return controller_->integrators(); }

void FlightController::set_integrators(const IntegratorState& integrators) {
  if (!integrators.allFinite()) throw ControllerError("integrators are not finite");
  controller_->set_integrators(integrators);
}

}  // namespace aerowrench::controller
