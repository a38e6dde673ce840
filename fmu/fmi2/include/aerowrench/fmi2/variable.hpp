// The attributes of a ScalarVariable (FMI 2.0 Sec. 2.2.7): type, causality, variability and
// initial, their names as written in modelDescription.xml, and the defaults of the standard.
#pragma once

#include <optional>
#include <string_view>

namespace aerowrench::fmi2 {

enum class VarType { Real, Integer, Boolean, String, Enumeration };
enum class Causality { Parameter, CalculatedParameter, Input, Output, Local, Independent };
enum class Variability { Constant, Fixed, Tunable, Discrete, Continuous };
enum class Initial { None, Exact, Approx, Calculated };

inline constexpr VarType kVarTypes[] = {VarType::Real, VarType::Integer, VarType::Boolean,
                                        VarType::String, VarType::Enumeration};
inline constexpr Causality kCausalities[] = {Causality::Parameter, Causality::CalculatedParameter,
                                             Causality::Input,     Causality::Output,
                                             Causality::Local,     Causality::Independent};
inline constexpr Variability kVariabilities[] = {Variability::Constant, Variability::Fixed,
                                                 Variability::Tunable, Variability::Discrete,
                                                 Variability::Continuous};
// The values of the initial attribute (Initial::None is its absence).
inline constexpr Initial kInitials[] = {Initial::Exact, Initial::Approx, Initial::Calculated};

// The element name (Real, Integer, ...) and the attribute values, as in the XML schema.
constexpr const char* type_name(VarType type) {
  switch (type) {
    case VarType::Real: return "Real";
    case VarType::Integer: return "Integer";
    case VarType::Boolean: return "Boolean";
    case VarType::String: return "String";
    case VarType::Enumeration: return "Enumeration";
  }
  return "unknown";
}

constexpr const char* causality_name(Causality causality) {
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

constexpr const char* variability_name(Variability variability) {
  switch (variability) {
    case Variability::Constant: return "constant";
    case Variability::Fixed: return "fixed";
    case Variability::Tunable: return "tunable";
    case Variability::Discrete: return "discrete";
    case Variability::Continuous: return "continuous";
  }
  return "unknown";
}

// Initial::None stands for "no initial attribute" and has no name in the XML.
constexpr const char* initial_name(Initial initial) {
  switch (initial) {
    case Initial::None: return "";
    case Initial::Exact: return "exact";
    case Initial::Approx: return "approx";
    case Initial::Calculated: return "calculated";
  }
  return "unknown";
}

// The enumerator whose name is `text`, or nullopt: the inverse of the *_name functions.
template <typename Enum, std::size_t N>
constexpr std::optional<Enum> parse_name(std::string_view text, const Enum (&all)[N],
                                         const char* (*name)(Enum)) {
  for (const Enum e : all) {
    if (text == name(e)) return e;
  }
  return std::nullopt;
}

constexpr std::optional<Causality> parse_causality(std::string_view text) {
  return parse_name(text, kCausalities, causality_name);
}
constexpr std::optional<Variability> parse_variability(std::string_view text) {
  return parse_name(text, kVariabilities, variability_name);
}
constexpr std::optional<Initial> parse_initial(std::string_view text) {
  return parse_name(text, kInitials, initial_name);
}

// Defaults of absent attributes (Sec. 2.2.7): causality local, variability continuous.
inline constexpr Causality kDefaultCausality = Causality::Local;
inline constexpr Variability kDefaultVariability = Variability::Continuous;

// The initial of a variable without the attribute (the table of Sec. 2.2.7): exact for
// parameters and constants, calculated for calculated parameters, none for inputs and the
// independent variable; an output or local is exact when it has a start value, else calculated.
constexpr Initial default_initial(Causality causality, Variability variability, bool has_start) {
  switch (causality) {
    case Causality::Parameter: return Initial::Exact;
    case Causality::CalculatedParameter: return Initial::Calculated;
    case Causality::Input:
    case Causality::Independent: return Initial::None;
    case Causality::Output:
    case Causality::Local:
      if (variability == Variability::Constant || has_start) return Initial::Exact;
      return Initial::Calculated;
  }
  return Initial::None;
}

}  // namespace aerowrench::fmi2
