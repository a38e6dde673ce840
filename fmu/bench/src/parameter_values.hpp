// The values one FMU instance of an SSP system starts with, by variable name: the start
// attribute of every variable in its modelDescription.xml (the single source of truth for the
// FMU parameters' defaults), overridden by the SSD's parameter bindings for the component.
#pragma once

#include "model_description.hpp"
#include "ssp_system.hpp"
#include "start_value.hpp"

#include <Eigen/Core>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace aerowrench::bench {

class ParameterValues {
 public:
  // Throws std::invalid_argument naming the binding or start value that does not parse as its
  // variable's type (cosim::parse_start_value).
  ParameterValues(const cosim::ModelDescription& model, const std::string& component,
                  const std::vector<cosim::SspParameter>& bindings);

  // The value of `name`; throws std::invalid_argument naming the component and the variable
  // when it has no value or another type. Each read marks the variable as used.
  double real(const std::string& name);
  bool boolean(const std::string& name);
  int integer(const std::string& name);
  const std::string& text(const std::string& name);
  // name[1] .. name[N] (FMI structured naming).
  template <int N>
  Eigen::Matrix<double, N, 1> vector(const std::string& name) {
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = real(name + "[" + std::to_string(i + 1) + "]");
    return v;
  }

  // Marks parameters this loop deliberately does not map (with the reason in the caller).
  void ignore(const std::string& name);
  // Throws std::invalid_argument listing every parameter of the model description that was
  // neither read nor ignored: a parameter added to the FMU must be mapped here too.
  void require_every_parameter_used() const;

 private:
  const cosim::StartValue& value(const std::string& name, cosim::VarType type);

  std::string component_;
  std::vector<std::string> parameters_;  // causality parameter, in model description order
  std::map<std::string, cosim::StartValue> values_;
  std::set<std::string> used_;
};

}  // namespace aerowrench::bench
