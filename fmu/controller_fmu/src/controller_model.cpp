// DroneController adapter: the controller_binding.hpp tables <-> FlightController.
// One control step per communication step, on the inputs at its start: the command computed
// in doStep(t, h) from the sensors at t is the output from t + h on. Building the model (when
// the glue first needs its outputs in initialisation mode) computes the first command (dt = 0,
// integrators hold) so that a master has one at t0.
// FMU states: the controller's integrators are its whole mutable state (flight_controller.hpp);
// the glue saves the time and every variable value (the last outputs included), so the adapter
// saves just the integrators: a fixed-size state, nothing recorded in the control loop.
// Rotor health: every control step hands rotor_health[1..rotor_count] to the controller, which
// re-plans its allocation only when the health changed (fault_tolerant_allocator.hpp).
// Inputs not set: a zero quaternion at the start time gives the command on the reference
// (FlightController::step_on_reference) with the rotor healths unchanged.
// Design check: every control step (the first included) refuses a design_fingerprint input
// other than 0 (its start value: nothing connected yet) and this design's own fingerprint.
#include <optional>
#include <stdexcept>

#include "DroneController_variables.hpp"
#include "aerowrench/design/design_fingerprint.hpp"
#include "aerowrench/drone/design_parameter.hpp"
#include "aerowrench/fmu/enumeration_items.hpp"
#include "controller_binding.hpp"
#include "drone_controller.hpp"

namespace aerowrench::fmu::drone_controller {

namespace {

namespace vr = DroneController::vr;

class ControllerModel final : public Model {
 public:
  explicit ControllerModel(const ModelContext& context)
      : resource_dir_(context.resource_dir), logger_(*context.logger) {
    designs_.load("", resource_dir_);  // instantiation fails when the packaged design is bad
  }

  void initialize(ValueStore& values, double start_time) override {
    controller_.reset();
    const std::string selected =
        selected_design(values.string(vr::design),
                        item_name(vr::items::packaged_design, values.integer(vr::packaged_design),
                                  "packaged_design"));
    const Design& design = designs_.load(selected, resource_dir_);
    controller::FlightControllerParams params;
    parameters().read(values, params);
    design_ = design_summary(selected, resource_dir_, design);
    fingerprint_ = design_fingerprint(design);
    logger_.log(fmi2OK, LogCategory::Events,
                design_ + ", controller " + to_string(params.controller) + ", allocator " +
                    to_string(params.allocator) + ", reference " +
                    to_string(params.reference.kind));
    rethrow_named<controller::ControllerError>(parameters(), params,
                                               [&] { controller_.emplace(design, params); });
    values.set_integer(vr::rotor_count, controller_->rotor_count());
    start_time_ = start_time;
    step(values, start_time, 0.0);
  }

  void do_step(ValueStore& values, double t, double h) override { step(values, t, h); }

  void save(StateWriter& out) const override {
    const controller::IntegratorState x = controller_->integrators();
    for (Eigen::Index i = 0; i < x.size(); ++i) out.put(x[i]);
  }

  // Throws ControllerError when a saved integrator is not finite.
  void restore(StateReader& in) override {
    controller::IntegratorState x;
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = in.get<double>();
    controller_->set_integrators(x);
  }

 private:
  // A refused input (a quaternion far from unit norm) is named with the FMU's name.
  void step(ValueStore& values, double t, double dt) {
    check_plant_design(values.integer(vr::design_fingerprint));
    inputs().read(values, inputs_);
    rethrow_named<controller::ControllerError>(inputs(), inputs_, [&] {
      controller::ControllerCommand command;
      if (sensors_unset(t)) {
        command = controller_->step_on_reference(t, inputs_.external);
      } else {
        controller_->set_rotor_health(inputs_.rotor_health.head(controller_->rotor_count()));
        command = controller_->step(t, dt, inputs_.sensors, inputs_.external);
      }
      outputs().write(command, values);
      values.set_integer(vr::actuation_state, static_cast<int>(command.actuation));
    });
  }

  // A quaternion of exactly 0 at the start time: a master that starts every input at 0 (FMPy's
  // simulate_ssp) has not set the inputs yet, so the rotor healths (0 too) keep their values.
  // Any other time the quaternion is refused as degenerate.
  bool sensors_unset(double t) const {
    return t == start_time_ && inputs_.sensors.q_WB.coeffs().isZero(0.0);
  }

  void check_plant_design(int plant_fingerprint) const {
    if (plant_fingerprint == 0 || plant_fingerprint == fingerprint_) return;
    throw std::runtime_error("design_fingerprint: the plant's design has fingerprint " +
                             std::to_string(plant_fingerprint) + ", this controller's " + design_ +
                             " has fingerprint " + std::to_string(fingerprint_) +
                             ": plant and controller must load the same design");
  }

  std::string resource_dir_;
  const Logger& logger_;
  DesignCache designs_;
  std::string design_;  // design_summary() of the loaded design
  std::int32_t fingerprint_ = 0;
  double start_time_ = 0.0;
  std::optional<controller::FlightController> controller_;
  ControllerInputs inputs_;
};

}  // namespace

const ModelInfo& info() { return DroneController::kModelInfo; }

std::unique_ptr<Model> make_model(const ModelContext& context) {
  return std::make_unique<ControllerModel>(context);
}

}  // namespace aerowrench::fmu::drone_controller
