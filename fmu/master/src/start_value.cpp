#include "start_value.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

namespace aerowrench::cosim {
namespace {

bool parse_boolean(const std::string& text, bool& out) {
  if (text == "true" || text == "1") return out = true, true;
  if (text == "false" || text == "0") return out = false, true;
  return false;
}

// An Enumeration's value from an item's name or its integer value.
std::optional<long> enumeration_value(const ScalarVariable& v, const std::string& text) {
  for (const auto& [name, value] : v.items) {
    if (text == name || text == std::to_string(value)) return value;
  }
  return std::nullopt;
}

}  // namespace

StartValue parse_start_value(const ModelDescription& model, const std::string& component,
                             const std::string& variable, const std::string& text,
                             const std::string& origin) {
  const ScalarVariable* found = model.find(variable);
  if (found == nullptr) {
    throw std::invalid_argument(origin + ": component '" + component + "' has no variable '" +
                                variable + "'");
  }
  const ScalarVariable& v = *found;
  if (!settable_before_initialization(v)) {
    throw std::invalid_argument(origin + ": " + component + "." + variable + " (causality " +
                                causality_name(v.causality) +
                                ") cannot be set before initialisation (FMI 2.0 Sec. 2.2.7)");
  }
  const std::string bad = origin + ": '" + text + "' is not a valid " + type_name(v.type) +
                          " for " + component + "." + variable;
  StartValue out{0, v.value_reference, v.type, 0.0, text};
  if (v.type == VarType::Enumeration) {
    const std::optional<long> value = enumeration_value(v, text);
    if (!value)
      throw std::invalid_argument(bad + ": not one of its items (" + item_list(v.items) + ")");
    out.number = static_cast<double>(*value);
    return out;
  }
  try {
    size_t used = 0;
    switch (v.type) {
      case VarType::Real:
        out.number = std::stod(text, &used);
        if (used != text.size() || !std::isfinite(out.number)) throw std::invalid_argument(bad);
        break;
      case VarType::Integer: {
        const long value = std::stol(text, &used);
        if (used != text.size() || value != static_cast<fmi2Integer>(value))
          throw std::invalid_argument(bad);
        out.number = static_cast<double>(value);
        break;
      }
      case VarType::Enumeration: break;
      case VarType::Boolean: {
        bool value = false;
        if (!parse_boolean(text, value)) throw std::invalid_argument(bad);
        out.number = value ? 1.0 : 0.0;
        break;
      }
      case VarType::String: break;
    }
  } catch (const std::logic_error&) {
    throw std::invalid_argument(bad);
  }
  return out;
}

void apply_start_value(FmuInstance& instance, const StartValue& s) {
  switch (s.type) {
    case VarType::Real: instance.set_real(&s.vr, 1, &s.number); return;
    case VarType::Integer:
    case VarType::Enumeration: {
      const fmi2Integer value = static_cast<fmi2Integer>(s.number);
      instance.set_integer(&s.vr, 1, &value);
      return;
    }
    case VarType::Boolean: {
      const fmi2Boolean value = s.number != 0.0 ? fmi2True : fmi2False;
      instance.set_boolean(&s.vr, 1, &value);
      return;
    }
    case VarType::String: instance.set_string(s.vr, s.text); return;
  }
}

}  // namespace aerowrench::cosim
