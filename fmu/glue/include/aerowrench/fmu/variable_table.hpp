// The scalar variables of one FMU as declared in its modelDescription.xml. The tables are
// generated at build time from modelDescription/<id>.xml by generate_variables.py.
#pragma once

#include <cstddef>
#include <limits>

#include "aerowrench/fmi2/variable.hpp"
#include "fmi2TypesPlatform.h"

namespace aerowrench::fmu {

using fmi2::Causality;
using fmi2::causality_name;
using fmi2::Initial;
using fmi2::type_name;
using fmi2::Variability;
using fmi2::VarType;

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

struct VariableInfo {
  const char* name;
  fmi2ValueReference vr;
  VarType type;
  Causality causality;
  Variability variability;
  Initial initial;
  double start_number;       // Real, Integer and Boolean start values
  const char* start_string;  // String start value
  double min;                // declared range (min/max attributes), +-kUnbounded if none
  double max;
};

// One item of an Enumeration type (FMI 2.0 Sec. 2.2.3): the Integer value and its name.
struct EnumerationItem {
  int value;
  const char* name;
};

struct ModelInfo {
  const char* model_identifier;
  const char* guid;
  const VariableInfo* variables;
  std::size_t variable_count;
  const int* index_of_vr;  // vr -> index into variables, -1 for an unused vr
  std::size_t vr_count;    // max vr + 1
};

// The variable with this value reference, or nullptr.
inline const VariableInfo* find_variable(const ModelInfo& info, fmi2ValueReference vr) {
  if (vr >= info.vr_count || info.index_of_vr[vr] < 0) return nullptr;
  return &info.variables[info.index_of_vr[vr]];
}

}  // namespace aerowrench::fmu
