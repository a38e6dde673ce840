// DronePlant adapter: value references <-> aerowrench::Plant inputs, parameters and outputs.
#include <optional>
#include <stdexcept>

#include "DronePlant_variables.hpp"
#include "aerowrench/fmu/design_parameter.hpp"
#include "aerowrench/fmu/model.hpp"
#include "aerowrench/fmu/value_tables.hpp"
#include "aerowrench/plant/plant.hpp"
#include "plant_parameters.hpp"
#include "plant_state_io.hpp"

namespace aerowrench::fmu {

namespace {

namespace vr = DronePlant::vr;

const double kZero = 0.0;

// Rotor channels beyond the design's rotor count are zero.
void add_rotors(OutputTable& table, const fmi2ValueReference (&refs)[kMaxRotors],
                const RotorVector& v, int rotor_count) {
  for (int i = 0; i < kMaxRotors; ++i) table.add(refs[i], i < rotor_count ? v.data() + i : &kZero);
}

// Where the Real outputs are in `o`.
OutputTable output_table(const PlantOutputs& o, int rotor_count) {
  OutputTable t;
  t.add(vr::p_W, o.measured.p_W.data());
  t.add(vr::v_W, o.measured.v_W.data());
  t.add_wxyz(vr::q_WB, o.measured.q_WB.coeffs().data());
  t.add(vr::omega_B, o.measured.omega_B.data());
  t.add(vr::true_p_W, o.truth.p_W.data());
  t.add(vr::true_v_W, o.truth.v_W.data());
  t.add_wxyz(vr::true_q_WB, o.truth.q_WB.coeffs().data());
  t.add(vr::true_omega_B, o.truth.omega_B.data());
  t.add(vr::ft_force_B, o.ft_force_B_N.data());
  t.add(vr::ft_torque_B, o.ft_torque_B_Nm.data());
  add_rotors(t, vr::thrust, o.thrust_N, rotor_count);
  add_rotors(t, vr::rotor_speed, o.rotor_speed_radps, rotor_count);
  t.add(vr::body_force_B, o.body_force_B_N.data());
  t.add(vr::body_torque_B, o.body_torque_B_Nm.data());
  return t;
}

bool same(const DisturbanceParams& a, const DisturbanceParams& b) {
  return a.force_W_N == b.force_W_N && a.point_B_m == b.point_B_m && a.start_s == b.start_s &&
         a.end_s == b.end_s;
}

class PlantModel final : public Model {
 public:
  explicit PlantModel(const ModelContext& context)
      : resource_dir_(context.resource_dir), logger_(*context.logger) {
    designs_.load("", resource_dir_);  // instantiation fails when the packaged design is bad
  }

  void initialize(ValueStore& values, double start_time) override {
    outputs_ = OutputTable();
    plant_.reset();
    const Design& design = designs_.load(values.string(vr::design), resource_dir_);
    logger_.log(fmi2OK, LogCategory::Events,
                design_summary(values.string(vr::design), resource_dir_, design));
    start_time_ = start_time;
    if (!(values.real(vr::disturbance_end) >= values.real(vr::disturbance_start)))
      throw PlantError("disturbance_end must not be before disturbance_start");
    PlantParams params;
    try {
      params = plant_params(values);
      plant_.emplace(design, params);
    } catch (const PlantError& e) {
      throw PlantError(with_fmu_names(e.what()));
    }
    disturbance_ = params.disturbance;
    outputs_ = output_table(plant_->outputs(), plant_->rotor_count());
    values.set_integer(vr::rotor_count, plant_->rotor_count());
    command_N_.setZero(plant_->rotor_count());
    write_outputs(values);
  }

  // No output at the start depends on the thrust commands or the disturbance.
  void inputs_changed(ValueStore&, double) override {}

  const OutputTable* outputs() const override { return &outputs_; }

  void do_step(ValueStore& values, double t, double h) override {
    for (int i = 0; i < command_N_.size(); ++i) command_N_[i] = values.real(vr::thrust_cmd[i]);
    plant_->set_thrust_commands(command_N_);
    // The disturbance inputs hold over the step and act inside [disturbance_start,
    // disturbance_end), in plant time.
    DisturbanceParams d;
    for (int i = 0; i < 3; ++i) {
      d.force_W_N[i] = values.real(vr::disturbance_force_W[i]);
      d.point_B_m[i] = values.real(vr::disturbance_point_B[i]);
    }
    d.start_s = values.real(vr::disturbance_start) - start_time_;
    d.end_s = values.real(vr::disturbance_end) - start_time_;
    if (!same(d, disturbance_)) {  // set (and checked) when an input changed
      plant_->set_disturbance(d);
      disturbance_ = d;
    }
    // By h, not to t + h - start: plant time counts from 0 exactly even for a large start.
    if (plant_->advance_by(h) != PlantStatus::ok) {
      throw std::runtime_error("DronePlant: the simulation diverged at t = " +
                               std::to_string(t + h) +
                               " s: " + with_fmu_names(plant_->error_message()));
    }
    write_outputs(values);
  }

  void save(StateWriter& out) const override {
    out.put(start_time_);
    write_plant_state(plant_->save_state(), out);
  }

  void restore(StateReader& in) override {
    start_time_ = in.get<double>();
    const PlantState state = read_plant_state(in);
    plant_->restore_state(state);
    disturbance_ = state.disturbance;
  }

 private:
  // The other outputs are read in place (outputs()).
  void write_outputs(ValueStore& values) const {
    values.set_boolean(vr::in_contact, plant_->outputs().in_contact);
  }

  std::string resource_dir_;
  const Logger& logger_;
  DesignCache designs_;
  double start_time_ = 0.0;
  std::optional<Plant> plant_;
  RotorVector command_N_;
  DisturbanceParams disturbance_;  // the plant's current one
  OutputTable outputs_;            // points into plant_
};

}  // namespace

const ModelInfo& model_info() { return DronePlant::kModelInfo; }

std::unique_ptr<Model> create_model(const ModelContext& context) {
  return std::make_unique<PlantModel>(context);
}

}  // namespace aerowrench::fmu
