#include "monolithic_loop.hpp"

#include "drone_controller.hpp"
#include "drone_plant.hpp"
#include "model_description.hpp"
#include "ssp_system.hpp"
#include "start_value.hpp"
#include "zip_archive.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace aerowrench::bench {

struct MonolithicLoop::Component {
  std::string name;
  cosim::ModelDescription description;  // of the FMU in the system
  std::unique_ptr<fmu::Model> model;
  fmu::ValueStore values;
  std::map<std::string, const fmu::VariableInfo*> variables;  // by name
  std::vector<Link> inputs;                                   // connections into it

  Component(std::string n, cosim::ModelDescription d, const fmu::ModelInfo& info)
      : name(std::move(n)), description(std::move(d)), values(info) {
    for (size_t i = 0; i < info.variable_count; ++i)
      variables[info.variables[i].name] = &info.variables[i];
  }

  const fmu::VariableInfo& variable(const std::string& variable_name) const {
    const auto it = variables.find(variable_name);
    if (it == variables.end()) {
      throw std::invalid_argument(name + " (" + description.model_name + ") has no variable '" +
                                  variable_name + "'");
    }
    return *it->second;
  }
};

namespace {

struct LinkedModel {
  const char* name;
  const fmu::ModelInfo& (*info)();
  std::unique_ptr<fmu::Model> (*make)(const fmu::ModelContext&);
};

const LinkedModel kModels[] = {
    {"DronePlant", fmu::drone_plant::info, fmu::drone_plant::make_model},
    {"DroneController", fmu::drone_controller::info, fmu::drone_controller::make_model},
};

const LinkedModel& linked_model(const cosim::ModelDescription& md, const std::string& component) {
  for (const LinkedModel& m : kModels) {
    if (md.model_name != m.name) continue;
    if (md.guid != m.info().guid) {
      throw std::invalid_argument("component '" + component + "': its " + md.model_name +
                                  " FMU (GUID " + md.guid + ") is not the model this host runs (" +
                                  m.info().guid + "); rebuild both");
    }
    return m;
  }
  throw std::invalid_argument(
      "the monolithic loop runs DronePlant and DroneController models; "
      "component '" +
      component + "' is a " + md.model_name);
}

}  // namespace

MonolithicLoop::MonolithicLoop(const LoopOptions& options)
    : unpacked_(std::make_unique<cosim::TempDir>("aerowrench-monolithic-")),
      logger_(nullptr, nullptr, "monolithic", false) {
  const cosim::LoadedSystem loaded = cosim::load_system(options.system_file);
  const cosim::SspSystem& system = loaded.system;
  if (system.algorithm && *system.algorithm != "gauss-seidel") {
    throw std::invalid_argument("the monolithic loop runs Gauss-Seidel; the system asks for " +
                                *system.algorithm);
  }
  std::map<std::string, Component*> by_name;
  for (const cosim::SspComponent& c : system.components) {
    const std::filesystem::path folder = unpacked_->path() / c.name;
    cosim::extract_zip(c.source, folder);
    cosim::ModelDescription md = cosim::read_model_description(folder / "modelDescription.xml");
    const LinkedModel& linked = linked_model(md, c.name);
    auto component = std::make_unique<Component>(c.name, std::move(md), linked.info());
    component->model = linked.make(fmu::ModelContext{(folder / "resources").string(), &logger_});
    by_name[c.name] = component.get();
    components_.push_back(std::move(component));
  }
  auto find = [&](const std::string& name) -> Component& {
    const auto it = by_name.find(name);
    if (it == by_name.end())
      throw std::invalid_argument("no component '" + name + "' in the system");
    return *it->second;
  };

  for (const cosim::SspParameter& p : system.parameters) {
    Component& c = find(p.component);
    const cosim::StartValue v =
        cosim::parse_start_value(c.description, c.name, p.variable, p.value, "parameter binding");
    c.values.numbers()[v.vr] = v.number;
    if (v.type == cosim::VarType::String) c.values.strings()[v.vr] = v.text;
  }
  for (const cosim::SspConnection& link : system.connections) {
    const std::string label = link.start_element + "." + link.start_connector + " -> " +
                              link.end_element + "." + link.end_connector;
    if (link.delay_s && *link.delay_s != 0.0) {
      throw std::invalid_argument("the monolithic loop has no connection delays: " + label);
    }
    Component& from = find(link.start_element);
    Component& to = find(link.end_element);
    const fmu::VariableInfo& out = from.variable(link.start_connector);
    const fmu::VariableInfo& in = to.variable(link.end_connector);
    if (out.causality != fmu::Causality::Output || in.causality != fmu::Causality::Input) {
      throw std::invalid_argument("the connection " + label + " is not from an output to an input");
    }
    to.inputs.push_back(Link{&from.values.numbers()[out.vr], &to.values.numbers()[in.vr], &in});
  }

  start_ = system.start_time.value_or(0.0);
  const std::optional<double> stop = options.stop_time ? options.stop_time : system.stop_time;
  if (!stop || !system.step_size) {
    throw std::invalid_argument(
        "the system needs a stop time (or --stop) and a step size annotation");
  }
  step_ = *system.step_size;
  if (!(step_ > 0.0) || !std::isfinite(step_)) throw std::invalid_argument("the step must be > 0");
  if (!std::isfinite(start_) || !std::isfinite(*stop)) {
    throw std::invalid_argument("the start and stop times must be finite");
  }
  if (!(*stop >= start_)) throw std::invalid_argument("the stop time is before the start time");
  const double n = (*stop - start_) / step_;
  if (!(n <= 9007199254740992.0)) {  // 2^53: step counts stay exact
    throw std::invalid_argument("stop - start is more than 2^53 steps");
  }
  steps_ = std::lround(n);
  if (std::fabs(n - static_cast<double>(steps_)) > 1e-9 * std::max(1.0, n)) {
    throw std::invalid_argument("stop - start is not a multiple of the step");
  }

  auto add = [&](Component& c, const std::string& variable) {
    const std::string name = c.name + "." + variable;
    if (std::find(column_names_.begin(), column_names_.end(), name) != column_names_.end()) return;
    const auto it = c.variables.find(variable);
    const fmu::VariableInfo* v = it == c.variables.end() ? nullptr : it->second;
    if (v == nullptr || v->causality != fmu::Causality::Output || v->type == fmu::VarType::String) {
      throw std::invalid_argument("the monolithic loop has no " + c.description.model_name +
                                  " output '" + variable + "'");
    }
    columns_.push_back(&c.values.numbers()[v->vr]);
    column_names_.push_back(name);
  };
  auto all_outputs = [&](Component& c) {
    for (const cosim::ScalarVariable& v : c.description.variables) {
      if (v.causality == cosim::Causality::Output && v.type != cosim::VarType::String)
        add(c, v.name);
    }
  };
  if (options.outputs.empty()) {
    for (const auto& c : components_) all_outputs(*c);
  }
  for (const std::string& spec : options.outputs) {
    const size_t dot = spec.find('.');
    if (dot == std::string::npos || by_name.count(spec.substr(0, dot)) == 0) {
      throw std::invalid_argument("--output '" + spec + "' is not COMPONENT.VAR or COMPONENT.*");
    }
    Component& c = find(spec.substr(0, dot));
    const std::string variable = spec.substr(dot + 1);
    if (variable == "*")
      all_outputs(c);
    else
      add(c, variable);
  }
  values_.assign(columns_.size(), 0.0);
}

MonolithicLoop::~MonolithicLoop() = default;

void MonolithicLoop::send_inputs(const Component& c) {
  for (const Link& link : c.inputs) {
    const double x = *link.from;
    if (!(x >= link.input->min && x <= link.input->max)) {  // as fmi2Set refuses it
      throw std::runtime_error(c.name + ": input " + fmu::describe(*link.input) + " = " +
                               fmu::number_text(x) + " is outside its declared range");
    }
    *link.to = x;
  }
}

void MonolithicLoop::initialise() {
  if (ran_) throw std::logic_error("MonolithicLoop::run: the loop has already run");
  ran_ = true;
  for (const auto& c : components_) {
    fmu::check_parameter_ranges(c->values);
    c->model->initialize(c->values, start_);
  }
  for (size_t pass = 0; pass < components_.size(); ++pass) {
    for (const auto& c : components_) {
      send_inputs(*c);
      c->model->initialize(c->values, start_);
    }
  }
}

void MonolithicLoop::step(long k) {
  const double t = start_ + static_cast<double>(k) * step_;  // the master's grid t_k
  for (const auto& c : components_) {
    send_inputs(*c);
    c->model->do_step(c->values, t, step_);
  }
}

}  // namespace aerowrench::bench
