#include "aerowrench/fmu/variable_table.hpp"

namespace aerowrench::fmu {

const char* type_name(VarType type) {
  switch (type) {
    case VarType::Real: return "Real";
    case VarType::Integer: return "Integer";
    case VarType::Boolean: return "Boolean";
    case VarType::String: return "String";
  }
  return "unknown";
}

const char* causality_name(Causality causality) {
  switch (causality) {
    case Causality::Parameter: return "parameter";
    case Causality::CalculatedParameter: return "calculatedParameter";
    case Causality::Input: return "input";
    case Causality::Output: return "output";
    case Causality::Local: return "local";
    case Causality::Independent: return "independent";
  }
  return "unknown";
}

}  // namespace aerowrench::fmu
