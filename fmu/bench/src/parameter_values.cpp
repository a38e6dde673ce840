#include "parameter_values.hpp"

#include <stdexcept>

namespace aerowrench::bench {

ParameterValues::ParameterValues(const cosim::ModelDescription& model, const std::string& component,
                                 const std::vector<cosim::SspParameter>& bindings)
    : component_(component) {
  for (const cosim::ScalarVariable& v : model.variables) {
    if (v.causality == cosim::Causality::Parameter) parameters_.push_back(v.name);
    if (v.start && cosim::settable_before_initialization(v)) {
      values_[v.name] = cosim::parse_start_value(model, component, v.name, *v.start,
                                                 model.model_name + " modelDescription.xml start value");
    }
  }
  for (const cosim::SspParameter& p : bindings) {
    if (p.component != component) continue;
    values_[p.variable] = cosim::parse_start_value(model, component, p.variable, p.value, "parameter binding");
  }
}

const cosim::StartValue& ParameterValues::value(const std::string& name, cosim::VarType type) {
  const auto it = values_.find(name);
  if (it == values_.end()) {
    throw std::invalid_argument(component_ + "." + name + ": no such variable with a start value");
  }
  if (it->second.type != type) {
    throw std::invalid_argument(component_ + "." + name + " is a " + cosim::type_name(it->second.type) +
                                ", not a " + cosim::type_name(type));
  }
  used_.insert(name);
  return it->second;
}

double ParameterValues::real(const std::string& name) { return value(name, cosim::VarType::Real).number; }

bool ParameterValues::boolean(const std::string& name) {
  return value(name, cosim::VarType::Boolean).number != 0.0;
}

int ParameterValues::integer(const std::string& name) {
  return static_cast<int>(value(name, cosim::VarType::Integer).number);
}

const std::string& ParameterValues::text(const std::string& name) {
  return value(name, cosim::VarType::String).text;
}

void ParameterValues::ignore(const std::string& name) { used_.insert(name); }

void ParameterValues::require_every_parameter_used() const {
  std::string missing;
  for (const std::string& name : parameters_) {
    if (used_.count(name) == 0) missing += (missing.empty() ? "" : ", ") + name;
  }
  if (!missing.empty()) {
    throw std::invalid_argument("the monolithic loop does not map these " + component_ +
                                " parameters: " + missing);
  }
}

}  // namespace aerowrench::bench
