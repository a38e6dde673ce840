// DronePlant adapter: the plant_binding.hpp tables <-> aerowrench::Plant. The FMU's times are
// absolute, the plant's start at 0 at the start time: the disturbance window and the fault
// starts are shifted (a fault start before the start time acts from the start).
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "DronePlant_variables.hpp"
#include "aerowrench/design/design_fingerprint.hpp"
#include "aerowrench/drone/design_parameter.hpp"
#include "aerowrench/fmu/enumeration_items.hpp"
#include "drone_plant.hpp"
#include "plant_binding.hpp"
#include "plant_state_io.hpp"

namespace aerowrench::fmu::drone_plant {

namespace {

namespace vr = DronePlant::vr;

bool same(const DisturbanceParams& a, const DisturbanceParams& b) {
  return a.force_W_N == b.force_W_N && a.point_B_m == b.point_B_m && a.start_s == b.start_s &&
         a.end_s == b.end_s;
}

// The plant checks the same; this names the FMU's Integer, which the binding cannot point at.
void check_fault_rotors(const Design& design, const PlantParams& params) {
  for (int k = 0; k < kRotorFaultSlots; ++k) {
    const int rotor = params.faults[k].rotor;
    if (rotor > design.rotor_count()) {
      throw std::invalid_argument("fault_rotor[" + std::to_string(k + 1) +
                                  "] = " + std::to_string(rotor) + " is not a rotor of design '" +
                                  design.name + "' (1.." + std::to_string(design.rotor_count()) +
                                  ", 0 = unused)");
    }
  }
}

class PlantModel final : public Model {
 public:
  explicit PlantModel(const ModelContext& context)
      : resource_dir_(context.resource_dir), logger_(*context.logger) {
    designs_.load("", resource_dir_);  // instantiation fails when the packaged design is bad
  }

  void initialize(ValueStore& values, double start_time) override {
    plant_.reset();
    const std::string selected =
        selected_design(values.string(vr::design),
                        item_name(vr::items::packaged_design, values.integer(vr::packaged_design),
                                  "packaged_design"));
    const Design& design = designs_.load(selected, resource_dir_);
    logger_.log(fmi2OK, LogCategory::Events, design_summary(selected, resource_dir_, design));
    start_time_ = start_time;
    PlantParams params;
    parameters().read(values, params);
    if (!(params.disturbance.end_s >= params.disturbance.start_s)) {
      throw std::invalid_argument("disturbance_end must not be before disturbance_start");
    }
    params.disturbance.start_s -= start_time;
    params.disturbance.end_s -= start_time;
    check_fault_rotors(design, params);
    for (RotorFault& fault : params.faults) {
      fault.start_s = std::fmax(0.0, fault.start_s - start_time);
    }
    inputs_.thrust_cmd_N.setZero(design.rotor_count());
    inputs_.disturbance = params.disturbance;
    inputs().read(values, inputs_);
    params.disturbance = inputs_.disturbance;
    rethrow_named<PlantError>(parameters(), params, [&] { plant_.emplace(design, params); });
    values.set_integer(vr::rotor_count, plant_->rotor_count());
    values.set_integer(vr::design_fingerprint, design_fingerprint(design));
    outputs().write(plant_->outputs(), values);
  }

  void do_step(ValueStore& values, double, double h) override {
    const DisturbanceParams before = inputs_.disturbance;
    inputs().read(values, inputs_);
    plant_->set_thrust_commands(inputs_.thrust_cmd_N);
    if (!same(inputs_.disturbance, before)) plant_->set_disturbance(inputs_.disturbance);
    // By h, not to the communication point minus the start: plant time counts from 0 exactly
    // even for a large start time.
    if (plant_->advance_by(h) != PlantStatus::ok) throw diverged();
    outputs().write(plant_->outputs(), values);
  }

  void save(StateWriter& out) const override {
    out.put(start_time_);
    write_plant_state(plant_->save_state(), out);
  }

  void restore(StateReader& in) override {
    const double start_time = in.get<double>();
    if (!std::isfinite(start_time))
      throw std::runtime_error("FMU state: the plant's start time is not finite");
    const PlantState state = read_plant_state(in);
    plant_->restore_state(state);
    start_time_ = start_time;
    inputs_.disturbance = state.disturbance;
  }

 private:
  // Plant::divergence() with the FMU's time and the FMU's name of the exceeded limit.
  std::runtime_error diverged() const {
    const Divergence& d = plant_->divergence();
    const double* limit = plant_->exceeded_limit();
    return std::runtime_error(
        "DronePlant: plant diverged at t = " + number_text(start_time_ + d.t_s) + " s: " +
        d.reason + (limit != nullptr ? " " + parameters().name(plant_->params(), limit) : ""));
  }

  std::string resource_dir_;
  const Logger& logger_;
  DesignCache designs_;
  double start_time_ = 0.0;
  std::optional<Plant> plant_;
  PlantInputs inputs_;  // the last inputs; its disturbance is the plant's
};

}  // namespace

const ModelInfo& info() { return DronePlant::kModelInfo; }

std::unique_ptr<Model> make_model(const ModelContext& context) {
  return std::make_unique<PlantModel>(context);
}

}  // namespace aerowrench::fmu::drone_plant
