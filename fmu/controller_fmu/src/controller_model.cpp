// DroneController adapter: value references <-> aerowrench::controller::FlightController.
// One control step per communication step, on the inputs at its start: the command computed
// in doStep(t, h) from the sensors at t is the output from t + h on. fmi2ExitInitializationMode
// computes the first command (dt = 0, integrators hold) so that a master has one at t0.
// FMU states: the controller's integrators are its whole mutable state (flight_controller.hpp);
// the glue saves the time and every variable value (the last outputs included), so the adapter
// saves just the integrators: a fixed-size state, nothing recorded in the control loop.
#include <optional>

#include "DroneController_variables.hpp"
#include "aerowrench/drone/design_parameter.hpp"
#include "aerowrench/fmu/model.hpp"
#include "controller_io.hpp"
#include "controller_parameters.hpp"

namespace aerowrench::fmu {

namespace {

namespace vr = DroneController::vr;

class ControllerModel final : public Model {
 public:
  explicit ControllerModel(const ModelContext& context)
      : resource_dir_(context.resource_dir), logger_(*context.logger) {
    designs_.load("", resource_dir_);  // instantiation fails when the packaged design is bad
  }

  void initialize(ValueStore& values, double start_time) override {
    io_.reset();
    controller_.reset();
    const Design& design = designs_.load(values.string(vr::design), resource_dir_);
    params_ = controller_params(values);
    logger_.log(fmi2OK, LogCategory::Events,
                design_summary(values.string(vr::design), resource_dir_, design) + ", controller " +
                    values.string(vr::controller) + ", allocator " + values.string(vr::allocator) +
                    ", reference " + values.string(vr::reference));
    controller_.emplace(design, params_);
    io_.emplace(controller_->rotor_count());
    values.set_integer(vr::rotor_count, controller_->rotor_count());
    step(values, start_time, 0.0);
  }

  // The first command again, from the new sensor values (the controller step at t0 with
  // dt = 0 holds the integrators).
  void inputs_changed(ValueStore& values, double start_time) override { step(values, start_time, 0.0); }

  const OutputTable* outputs() const override { return &io_->command_table(); }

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
  void step(ValueStore& values, double t, double dt) {
    const ControllerInputs& in = io_->read_inputs(values);
    io_->write_command(values, controller_->step(t, dt, in.sensors, in.external));
  }

  std::string resource_dir_;
  const Logger& logger_;
  DesignCache designs_;
  controller::FlightControllerParams params_;
  std::optional<controller::FlightController> controller_;
  std::optional<ControllerIo> io_;
};

}  // namespace

const ModelInfo& model_info() { return DroneController::kModelInfo; }

std::unique_ptr<Model> create_model(const ModelContext& context) {
  return std::make_unique<ControllerModel>(context);
}

}  // namespace aerowrench::fmu
