#include "model_description.hpp"

#include <pugixml.hpp>

#include "aerowrench/fmi2/call_state.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>

namespace aerowrench::cosim {
namespace {

[[noreturn]] void fail(const std::string& origin, const std::string& what) {
  throw std::runtime_error(origin + ": " + what);
}

template <typename Enum>
Enum parse_attribute(const std::string& text, std::optional<Enum> (*parse)(std::string_view),
                     Enum absent, const char* attribute, const std::string& origin) {
  if (text.empty()) return absent;
  if (const std::optional<Enum> value = parse(text)) return *value;
  fail(origin, std::string("unknown ") + attribute + " '" + text + "'");
}

// fmi2ValueReference: unsigned decimal, 0 .. 2^32 - 1.
std::uint32_t parse_value_reference(const std::string& text, const std::string& origin) {
  std::uint32_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || ptr != end) {
    fail(origin, "valueReference '" + text + "' is not an unsigned 32-bit integer");
  }
  return value;
}

// A DefaultExperiment attribute: absent, or a finite number.
std::optional<double> experiment_time(const pugi::xml_node& experiment, const char* attribute,
                                      const std::string& origin) {
  const pugi::xml_attribute a = experiment.attribute(attribute);
  if (!a) return std::nullopt;
  const std::string text = a.as_string();
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value)) {
    fail(origin,
         std::string("DefaultExperiment ") + attribute + " '" + text + "' is not a finite number");
  }
  return value;
}

using Items = std::vector<std::pair<std::string, long>>;

// {SimpleType name: its Enumeration items}; an item without a name or an integer value fails.
std::map<std::string, Items> enumeration_types(const pugi::xml_node& root,
                                               const std::string& origin) {
  std::map<std::string, Items> types;
  for (const pugi::xml_node t : root.child("TypeDefinitions").children("SimpleType")) {
    const pugi::xml_node enumeration = t.child("Enumeration");
    if (!enumeration) continue;
    const std::string type = t.attribute("name").as_string();
    Items& items = types[type];
    for (const pugi::xml_node item : enumeration.children("Item")) {
      const std::string name = item.attribute("name").as_string();
      const std::string text = item.attribute("value").as_string();
      long value = 0;
      const char* end = text.data() + text.size();
      const auto [ptr, error] = std::from_chars(text.data(), end, value);
      if (name.empty() || text.empty() || error != std::errc() || ptr != end) {
        fail(origin, "Enumeration type '" + type + "' has an item without a name or integer value");
      }
      items.emplace_back(name, value);
    }
  }
  return types;
}

}  // namespace

const ScalarVariable* ModelDescription::find(const std::string& name) const {
  for (const auto& v : variables) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

std::string item_list(const std::vector<std::pair<std::string, long>>& items) {
  std::string out;
  for (const auto& [name, value] : items)
    out += (out.empty() ? "" : ", ") + std::to_string(value) + " " + name;
  return out;
}

bool settable_before_initialization(const ScalarVariable& v) {
  return fmi2::settable(v.causality, v.variability, v.initial, fmi2::CallState::Instantiated);
}

ModelDescription parse_model_description(const std::string& xml_text, const std::string& origin) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_string(xml_text.c_str());
  if (!parsed) fail(origin, std::string("XML error: ") + parsed.description());
  const pugi::xml_node root = doc.child("fmiModelDescription");
  if (!root) fail(origin, "no fmiModelDescription element");

  ModelDescription md;
  md.fmi_version = root.attribute("fmiVersion").as_string();
  if (md.fmi_version != "2.0") fail(origin, "fmiVersion is '" + md.fmi_version + "', not 2.0");
  md.model_name = root.attribute("modelName").as_string();
  md.guid = root.attribute("guid").as_string();
  if (md.guid.empty()) fail(origin, "no guid");

  const pugi::xml_node cs = root.child("CoSimulation");
  if (!cs) fail(origin, "no CoSimulation element: not a co-simulation FMU");
  auto& cap = md.co_simulation;
  cap.model_identifier = cs.attribute("modelIdentifier").as_string();
  if (cap.model_identifier.empty()) fail(origin, "CoSimulation has no modelIdentifier");
  cap.needs_execution_tool = cs.attribute("needsExecutionTool").as_bool(false);
  cap.can_handle_variable_communication_step_size =
      cs.attribute("canHandleVariableCommunicationStepSize").as_bool(false);
  cap.can_be_instantiated_only_once_per_process =
      cs.attribute("canBeInstantiatedOnlyOncePerProcess").as_bool(false);
  cap.can_get_and_set_fmu_state = cs.attribute("canGetAndSetFMUstate").as_bool(false);

  const pugi::xml_node experiment = root.child("DefaultExperiment");
  md.default_experiment = {experiment_time(experiment, "startTime", origin),
                           experiment_time(experiment, "stopTime", origin),
                           experiment_time(experiment, "stepSize", origin)};

  const auto enumerations = enumeration_types(root, origin);
  std::map<std::string, std::string> unit_of_type;  // TypeDefinitions: SimpleType -> unit
  for (const pugi::xml_node t : root.child("TypeDefinitions").children("SimpleType")) {
    unit_of_type[t.attribute("name").as_string()] = t.child("Real").attribute("unit").as_string();
  }
  for (const pugi::xml_node sv : root.child("ModelVariables").children("ScalarVariable")) {
    ScalarVariable v;
    v.name = sv.attribute("name").as_string();
    v.description = sv.attribute("description").as_string();
    if (v.name.empty()) fail(origin, "a ScalarVariable has no name");
    const std::string where = "variable '" + v.name + "'";
    const pugi::xml_attribute vr = sv.attribute("valueReference");
    if (!vr) fail(origin, where + " has no valueReference");
    v.value_reference = parse_value_reference(vr.as_string(), origin + ": " + where);
    v.causality = parse_attribute(sv.attribute("causality").as_string(), fmi2::parse_causality,
                                  fmi2::kDefaultCausality, "causality", origin + ": " + where);
    v.variability =
        parse_attribute(sv.attribute("variability").as_string(), fmi2::parse_variability,
                        fmi2::kDefaultVariability, "variability", origin + ": " + where);
    bool typed = false;
    pugi::xml_node type_node;
    for (const VarType type : fmi2::kVarTypes) {
      if ((type_node = sv.child(type_name(type)))) {
        v.type = type;
        typed = true;
        break;
      }
    }
    if (!typed) fail(origin, where + " has no Real/Integer/Boolean/String/Enumeration element");
    if (const pugi::xml_attribute start = type_node.attribute("start")) v.start = start.as_string();
    if (v.type == VarType::Enumeration) {
      const auto items = enumerations.find(type_node.attribute("declaredType").as_string());
      if (items == enumerations.end()) fail(origin, where + " declares no known Enumeration type");
      v.items = items->second;
    }
    v.unit = type_node.attribute("unit").as_string();
    if (const auto declared = unit_of_type.find(type_node.attribute("declaredType").as_string());
        v.unit.empty() && declared != unit_of_type.end()) {
      v.unit = declared->second;
    }
    const std::string initial = sv.attribute("initial").as_string();
    v.initial =
        parse_attribute(initial, fmi2::parse_initial,
                        fmi2::default_initial(v.causality, v.variability, v.start.has_value()),
                        "initial", origin + ": " + where);
    md.variables.push_back(std::move(v));
  }
  return md;
}

ModelDescription read_model_description(const std::filesystem::path& xml_file) {
  std::FILE* f = std::fopen(xml_file.c_str(), "rb");
  if (f == nullptr) fail(xml_file.string(), "cannot open");
  std::string text;
  char buffer[8192];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) text.append(buffer, n);
  std::fclose(f);
  return parse_model_description(text, xml_file.string());
}

}  // namespace aerowrench::cosim
