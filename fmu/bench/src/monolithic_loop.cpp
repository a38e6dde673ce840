#include "monolithic_loop.hpp"

#include "aerowrench/drone/design_parameter.hpp"
#include "library_parameters.hpp"
#include "model_description.hpp"
#include "ssp_system.hpp"
#include "zip_archive.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace aerowrench::bench {

namespace {

// The sensor outputs of DronePlant wired to the DroneController inputs of the same name.
const char* const kSensors[] = {"p_W", "v_W", "q_WB", "omega_B", "ft_force_B", "ft_torque_B"};
const int kSensorSizes[] = {3, 3, 4, 3, 3, 3};

struct UnpackedFmu {
  cosim::ModelDescription model;
  std::filesystem::path resources;
};

UnpackedFmu unpack(const std::filesystem::path& fmu, const std::filesystem::path& folder) {
  cosim::extract_zip(fmu, folder);
  return {cosim::read_model_description(folder / "modelDescription.xml"), folder / "resources"};
}

std::string link(const std::string& from, const std::string& out, const std::string& to,
                 const std::string& in) {
  return from + "." + out + " -> " + to + "." + in;
}

// Exactly the connections of pk_contact: every sensor plant -> controller and every thrust
// command controller -> plant, without delays.
void check_connections(const cosim::SspSystem& system, const std::string& plant,
                       const std::string& controller) {
  std::set<std::string> expected, actual;
  for (size_t s = 0; s < std::size(kSensors); ++s) {
    for (int i = 1; i <= kSensorSizes[s]; ++i) {
      const std::string name = std::string(kSensors[s]) + "[" + std::to_string(i) + "]";
      expected.insert(link(plant, name, controller, name));
    }
  }
  for (int i = 1; i <= kMaxRotors; ++i) {
    const std::string name = "thrust_cmd[" + std::to_string(i) + "]";
    expected.insert(link(controller, name, plant, name));
  }
  for (const cosim::SspConnection& c : system.connections) {
    const std::string label = link(c.start_element, c.start_connector, c.end_element, c.end_connector);
    if (c.delay_s && *c.delay_s != 0.0) {
      throw std::invalid_argument("the monolithic loop has no connection delays: " + label);
    }
    actual.insert(label);
  }
  for (const std::string& e : expected) {
    if (!actual.count(e)) throw std::invalid_argument("the monolithic loop needs the connection " + e);
  }
  for (const std::string& a : actual) {
    if (!expected.count(a)) throw std::invalid_argument("the monolithic loop cannot run the connection " + a);
  }
}

// The inputs the loop does not drive must be inert: no disturbance, no external reference.
void check_inert_inputs(ParameterValues& plant, ParameterValues& controller) {
  if (plant.vector<3>("disturbance_force_W") != Eigen::Vector3d::Zero()) {
    throw std::invalid_argument("the monolithic loop has no disturbance: disturbance_force_W must be 0");
  }
  if (controller.boolean("use_external_reference")) {
    throw std::invalid_argument("the monolithic loop has no external reference: use_external_reference must be false");
  }
}

}  // namespace

MonolithicLoop::MonolithicLoop(const LoopOptions& options)
    : unpacked_(std::make_unique<cosim::TempDir>("aerowrench-monolithic-")) {
  const cosim::LoadedSystem loaded = cosim::load_system(options.system_file);
  const cosim::SspSystem& system = loaded.system;
  if (system.algorithm && *system.algorithm != "gauss-seidel") {
    throw std::invalid_argument("the monolithic loop runs Gauss-Seidel; the system asks for " + *system.algorithm);
  }
  std::optional<UnpackedFmu> plant_fmu, controller_fmu;
  std::string plant_name, controller_name;
  for (size_t i = 0; i < system.components.size(); ++i) {
    const cosim::SspComponent& c = system.components[i];
    UnpackedFmu fmu = unpack(c.source, unpacked_->path() / c.name);
    if (fmu.model.model_name == "DronePlant" && !plant_fmu) {
      plant_fmu.emplace(std::move(fmu));
      plant_name = c.name;
    } else if (fmu.model.model_name == "DroneController" && !controller_fmu) {
      if (plant_fmu) {
        throw std::invalid_argument("the monolithic loop steps the controller first: component '" +
                                    c.name + "' must come before '" + plant_name + "' in the SSD");
      }
      controller_fmu.emplace(std::move(fmu));
      controller_name = c.name;
    } else {
      throw std::invalid_argument("the monolithic loop runs one DroneController and one DronePlant; "
                                  "component '" + c.name + "' is a " + fmu.model.model_name);
    }
  }
  if (!plant_fmu || !controller_fmu) {
    throw std::invalid_argument("the monolithic loop needs a DroneController and a DronePlant component");
  }
  check_connections(system, plant_name, controller_name);

  start_ = system.start_time.value_or(0.0);
  const std::optional<double> stop = options.stop_time ? options.stop_time : system.stop_time;
  if (!stop || !system.step_size) {
    throw std::invalid_argument("the system needs a stop time (or --stop) and a step size annotation");
  }
  step_ = *system.step_size;
  if (!(step_ > 0.0) || !std::isfinite(step_)) throw std::invalid_argument("the step must be > 0");
  if (!(*stop >= start_)) throw std::invalid_argument("the stop time is before the start time");
  const double n = (*stop - start_) / step_;
  steps_ = std::lround(n);
  if (std::fabs(n - static_cast<double>(steps_)) > 1e-9 * std::max(1.0, n)) {
    throw std::invalid_argument("stop - start is not a multiple of the step");
  }

  ParameterValues plant_values(plant_fmu->model, plant_name, system.parameters);
  ParameterValues controller_values(controller_fmu->model, controller_name, system.parameters);
  check_inert_inputs(plant_values, controller_values);
  plant_design_.emplace(fmu::load_design(plant_values.text("design"), plant_fmu->resources.string()));
  controller_design_.emplace(
      fmu::load_design(controller_values.text("design"), controller_fmu->resources.string()));
  plant_params_ = plant_params(plant_values);
  controller_params_ = controller_params(controller_values);
  plant_.emplace(*plant_design_, plant_params_);
  controller_.emplace(*controller_design_, controller_params_);

  auto add = [&](const std::string& component, const std::string& variable) {
    const std::string name = component + "." + variable;
    if (std::find(column_names_.begin(), column_names_.end(), name) != column_names_.end()) return;
    columns_.push_back(component == plant_name
                           ? plant_output(plant_->outputs(), plant_->rotor_count(), variable)
                           : controller_output(command_, controller_->rotor_count(), variable));
    column_names_.push_back(name);
  };
  auto all_outputs = [&](const std::string& component) {
    const cosim::ModelDescription& model = component == plant_name ? plant_fmu->model : controller_fmu->model;
    for (const cosim::ScalarVariable& v : model.variables) {
      if (v.causality == cosim::Causality::Output && v.type != cosim::VarType::String) add(component, v.name);
    }
  };
  if (options.outputs.empty()) {
    for (const cosim::SspComponent& c : system.components) all_outputs(c.name);
  }
  for (const std::string& spec : options.outputs) {
    const size_t dot = spec.find('.');
    const std::string component = spec.substr(0, dot);
    if (dot == std::string::npos || (component != plant_name && component != controller_name)) {
      throw std::invalid_argument("--output '" + spec + "' is not " + plant_name + ".VAR, " +
                                  controller_name + ".VAR or COMPONENT.*");
    }
    const std::string variable = spec.substr(dot + 1);
    if (variable == "*") all_outputs(component);
    else add(component, variable);
  }
  values_.assign(columns_.size(), 0.0);
}

MonolithicLoop::~MonolithicLoop() = default;

controller::ControllerSensors MonolithicLoop::sensors() const {
  const PlantOutputs& o = plant_->outputs();
  controller::ControllerSensors s;
  s.p_W = o.measured.p_W;
  s.v_W = o.measured.v_W;
  s.q_WB = o.measured.q_WB;
  s.omega_B = o.measured.omega_B;
  s.ft_force_B = o.ft_force_B_N;
  s.ft_torque_B = o.ft_torque_B_Nm;
  return s;
}

void MonolithicLoop::initialise() {
  if (ran_) throw std::logic_error("MonolithicLoop::run: the loop has already run");
  ran_ = true;
  command_ = controller_->step(start_, 0.0, sensors());
}

void MonolithicLoop::step(long k) {
  const double t = start_ + static_cast<double>(k) * step_;  // the master's grid t_k
  command_ = controller_->step(t, step_, sensors());
  plant_->set_thrust_commands(command_.thrust_cmd_N);
  if (plant_->advance_to((t - start_) + step_) != PlantStatus::ok) {
    throw std::runtime_error("the plant diverged at t = " + std::to_string(t + step_) + " s: " +
                             plant_->error_message());
  }
}

}  // namespace aerowrench::bench
