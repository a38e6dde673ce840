// The parts of an FMI 2.0 modelDescription.xml a co-simulation master needs
// (FMI 2.0 standard, Secs. 2.2.1, 2.2.7, 4.3.1).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "aerowrench/fmi2/variable.hpp"

namespace aerowrench::cosim {

using fmi2::Causality;
using fmi2::causality_name;
using fmi2::Initial;
using fmi2::type_name;
using fmi2::Variability;
using fmi2::VarType;

struct ScalarVariable {
  std::string name;
  std::uint32_t value_reference = 0;
  VarType type = VarType::Real;
  Causality causality = Causality::Local;
  Variability variability = Variability::Continuous;
  Initial initial = Initial::None;
  std::optional<std::string> start;  // the start attribute as written
  std::string unit;                  // the type element's unit, else its declaredType's; "" if none
  std::string description;           // the description attribute; "" if none
  // An Enumeration's items {name, value} from its declaredType (FMI 2.0 Sec. 2.2.3).
  std::vector<std::pair<std::string, long>> items;
};

struct CoSimulationCapabilities {
  std::string model_identifier;
  bool needs_execution_tool = false;
  bool can_handle_variable_communication_step_size = false;
  bool can_be_instantiated_only_once_per_process = false;
  bool can_get_and_set_fmu_state = false;
};

// The DefaultExperiment element's attributes (each nullopt when absent).
struct DefaultExperiment {
  std::optional<double> start_time, stop_time, step_size;
};

struct ModelDescription {
  std::string fmi_version;
  std::string model_name;
  std::string guid;
  CoSimulationCapabilities co_simulation;
  DefaultExperiment default_experiment;
  std::vector<ScalarVariable> variables;

  // The variable called `name`, or nullptr.
  const ScalarVariable* find(const std::string& name) const;
};

// Parses an FMI 2.0 model description; throws std::runtime_error naming the file and the
// cause (not FMI 2.0, no CoSimulation element, a variable without a name, reference or type,
// an unknown causality/variability/initial, a DefaultExperiment attribute that is not a finite
// number, an Enumeration whose declaredType is not a
// TypeDefinitions Enumeration).
ModelDescription read_model_description(const std::filesystem::path& xml_file);
ModelDescription parse_model_description(const std::string& xml_text, const std::string& origin);

// "1 pose, 2 hybrid": an Enumeration's items as messages and listings show them.
std::string item_list(const std::vector<std::pair<std::string, long>>& items);

// True when the master may set the variable before initialisation (fmi2::settable in
// state Instantiated).
bool settable_before_initialization(const ScalarVariable& variable);

}  // namespace aerowrench::cosim
