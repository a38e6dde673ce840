// DroneController adapter: value references <-> aerowrench::controller::FlightController.
// One control step per communication step, on the inputs at its start: the command computed
// in doStep(t, h) from the sensors at t is the output from t + h on. fmi2ExitInitializationMode
// computes the first command (dt = 0, integrators hold) so that a master has one at t0.
// FMU states: FlightController does not expose its integrator state, so the adapter keeps the
// record of every step since initialisation and replays it into a fresh controller on restore.
#include <optional>
#include <vector>

#include "DroneController_variables.hpp"
#include "aerowrench/fmu/design_parameter.hpp"
#include "aerowrench/fmu/model.hpp"
#include "controller_io.hpp"
#include "controller_parameters.hpp"

namespace aerowrench::fmu {

namespace {

namespace vr = DroneController::vr;

// Record capacity reserved at initialisation (5 s at 1 kHz, 1.9 MB); beyond it the record
// grows geometrically (a reallocation every doubling).
constexpr std::size_t kReservedSteps = 5000;

class ControllerModel final : public Model {
 public:
  explicit ControllerModel(const ModelContext& context)
      : resource_dir_(context.resource_dir), logger_(*context.logger) {
    load_design("", resource_dir_);  // instantiation fails when the packaged design is bad
  }

  void initialize(ValueStore& values, double start_time) override {
    controller_.reset();
    design_.emplace(load_design(values.string(vr::design), resource_dir_));
    params_ = controller_params(values);
    logger_.log(fmi2OK, LogCategory::Events,
                "design '" + design_path(values.string(vr::design), resource_dir_) + "' (" +
                    design_->name + ", " + std::to_string(design_->rotor_count()) +
                    " rotors), controller " + values.string(vr::controller) + ", allocator " +
                    values.string(vr::allocator) + ", reference " + values.string(vr::reference));
    controller_.emplace(*design_, params_);
    values.set_integer(vr::rotor_count, controller_->rotor_count());
    history_.clear();
    history_.reserve(kReservedSteps * kStepRecordSize);
    step(values, start_time, 0.0);
  }

  void do_step(ValueStore& values, double t, double h) override { step(values, t, h); }

  void save(StateWriter& out) const override { out.put_doubles(history_); }

  void restore(StateReader& in) override {
    std::vector<double> history = in.get_doubles();
    if (history.size() % kStepRecordSize != 0) {
      throw std::runtime_error("DroneController FMU state: corrupt step history");
    }
    controller_.reset();
    controller_.emplace(*design_, params_);
    for (std::size_t k = 0; k < history.size(); k += kStepRecordSize) {
      double t = 0.0, dt = 0.0;
      const ControllerInputs in = unpack_step(&history[k], &t, &dt);
      controller_->step(t, dt, in.sensors, in.external);
    }
    history_ = std::move(history);
  }

 private:
  void step(ValueStore& values, double t, double dt) {
    const ControllerInputs in = read_inputs(values);
    write_command(values, controller_->step(t, dt, in.sensors, in.external));
    history_.resize(history_.size() + kStepRecordSize);
    pack_step(t, dt, in, &history_[history_.size() - kStepRecordSize]);
  }

  std::string resource_dir_;
  const Logger& logger_;
  std::optional<Design> design_;
  controller::FlightControllerParams params_;
  std::optional<controller::FlightController> controller_;
  std::vector<double> history_;
};

}  // namespace

const ModelInfo& model_info() { return DroneController::kModelInfo; }

std::unique_ptr<Model> create_model(const ModelContext& context) {
  return std::make_unique<ControllerModel>(context);
}

}  // namespace aerowrench::fmu
