// DronePlant adapter: value references <-> aerowrench::Plant inputs, parameters and outputs.
#include <optional>
#include <stdexcept>

#include "DronePlant_variables.hpp"
#include "aerowrench/fmu/design_parameter.hpp"
#include "aerowrench/fmu/model.hpp"
#include "aerowrench/fmu/real_arrays.hpp"
#include "aerowrench/plant/plant.hpp"
#include "plant_parameters.hpp"
#include "plant_state_io.hpp"

namespace aerowrench::fmu {

namespace {

namespace vr = DronePlant::vr;

// Rotor channels beyond the design's rotor count are zero.
void put_rotors(ValueStore& values, const fmi2ValueReference (&refs)[kMaxRotors],
                const RotorVector& v) {
  for (int i = 0; i < kMaxRotors; ++i) values.set_real(refs[i], i < v.size() ? v[i] : 0.0);
}

class PlantModel final : public Model {
 public:
  explicit PlantModel(const ModelContext& context)
      : resource_dir_(context.resource_dir), logger_(*context.logger) {
    load_design("", resource_dir_);  // instantiation fails when the packaged design is bad
  }

  void initialize(ValueStore& values, double start_time) override {
    plant_.reset();
    Design design = load_design(values.string(vr::design), resource_dir_);
    logger_.log(fmi2OK, LogCategory::Events,
                design_summary(values.string(vr::design), resource_dir_, design));
    start_time_ = start_time;
    if (!(values.real(vr::disturbance_end) >= values.real(vr::disturbance_start)))
      throw PlantError("disturbance_end must not be before disturbance_start");
    try {
      plant_.emplace(design, plant_params(values));
    } catch (const PlantError& e) {
      throw PlantError(with_fmu_names(e.what()));
    }
    values.set_integer(vr::rotor_count, plant_->rotor_count());
    command_N_.setZero(plant_->rotor_count());
    write_outputs(values);
  }

  void do_step(ValueStore& values, double t, double h) override {
    for (int i = 0; i < command_N_.size(); ++i) command_N_[i] = values.real(vr::thrust_cmd[i]);
    plant_->set_thrust_commands(command_N_);
    // The disturbance inputs hold over the step and act inside [disturbance_start,
    // disturbance_end), in plant time.
    const double t_plant = t - start_time_;
    DisturbanceParams d;
    for (int i = 0; i < 3; ++i) {
      d.force_W_N[i] = values.real(vr::disturbance_force_W[i]);
      d.point_B_m[i] = values.real(vr::disturbance_point_B[i]);
    }
    d.start_s = values.real(vr::disturbance_start) - start_time_;
    d.end_s = values.real(vr::disturbance_end) - start_time_;
    plant_->set_disturbance(d);
    if (plant_->advance_to(t_plant + h) != PlantStatus::ok) {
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
    plant_->restore_state(read_plant_state(in));
  }

 private:
  void write_outputs(ValueStore& values) const {
    const PlantOutputs& o = plant_->outputs();
    put_reals(values, vr::p_W, o.measured.p_W);
    put_reals(values, vr::v_W, o.measured.v_W);
    put_quaternion(values, vr::q_WB, o.measured.q_WB);
    put_reals(values, vr::omega_B, o.measured.omega_B);
    put_reals(values, vr::true_p_W, o.truth.p_W);
    put_reals(values, vr::true_v_W, o.truth.v_W);
    put_quaternion(values, vr::true_q_WB, o.truth.q_WB);
    put_reals(values, vr::true_omega_B, o.truth.omega_B);
    put_reals(values, vr::ft_force_B, o.ft_force_B_N);
    put_reals(values, vr::ft_torque_B, o.ft_torque_B_Nm);
    put_rotors(values, vr::thrust, o.thrust_N);
    put_rotors(values, vr::rotor_speed, o.rotor_speed_radps);
    put_reals(values, vr::body_force_B, o.body_force_B_N);
    put_reals(values, vr::body_torque_B, o.body_torque_B_Nm);
    values.set_boolean(vr::in_contact, o.in_contact);
  }

  std::string resource_dir_;
  const Logger& logger_;
  double start_time_ = 0.0;
  std::optional<Plant> plant_;
  RotorVector command_N_;
};

}  // namespace

const ModelInfo& model_info() { return DronePlant::kModelInfo; }

std::unique_ptr<Model> create_model(const ModelContext& context) {
  return std::make_unique<PlantModel>(context);
}

}  // namespace aerowrench::fmu
