// Extra LCM telemetry messages plugged into the generic master: a plug-in adds one
// command-line option to aerowrench-cosim; its value makes a TelemetryExtension that reads
// variables of named components and publishes its own message at the telemetry rate.
// The master knows no message but signals_t (lcm_telemetry.hpp); an executable that links a
// plug-in registers it before main() runs.
#pragma once

#include <lcm/lcm.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace aerowrench::cosim {

// The observed value of `variable` of `component`: its address, or nullptr when the
// component has no such numeric variable. Throws std::invalid_argument naming the option
// when there is no such component.
using VariableLookup =
    std::function<const double*(const std::string& component, const std::string& variable)>;

// The causality of `variable` of `component` as its modelDescription declares it ("output",
// "input", "calculatedParameter", ...), or "" when the component has no numeric variable of
// that name. Throws std::invalid_argument naming the option when there is no such component.
using CausalityLookup =
    std::function<std::string(const std::string& component, const std::string& variable)>;

class TelemetryExtension {
 public:
  virtual ~TelemetryExtension() = default;
  // Called once, before bind: throws std::invalid_argument naming the component and the
  // variable when a component lacks a variable (or its causality) that the extension needs.
  virtual void check(const CausalityLookup& causality) = 0;
  // Called twice with the same lookups: before the system is sealed `find` only marks the
  // variables as observed and returns nullptr; once sealed it returns the addresses to keep.
  virtual void bind(const VariableLookup& find) = 0;
  virtual void publish(lcm_t* lcm, const std::string& channel_prefix, double sim_time_s) = 0;
};

struct TelemetryPlugin {
  std::string option;      // e.g. "--lcm-state"
  std::string value_name;  // e.g. "COMPONENT", shown in the usage
  std::string help;        // the usage text after the option, lines joined by '\n'
  // Makes the extension from the option's value; throws std::invalid_argument naming the
  // option when the value is bad.
  std::function<std::shared_ptr<TelemetryExtension>(const std::string& value)> make;
  bool at_most_once = false;  // the option given twice is an error
};

// An extension made from a plug-in's option (named in error messages).
struct TelemetryOption {
  std::string option;
  std::shared_ptr<TelemetryExtension> extension;
};

// Adds a plug-in to the list aerowrench-cosim's command line offers; returns true so that a
// plug-in can register from a namespace-scope initialiser.
bool register_telemetry_plugin(TelemetryPlugin plugin);
const std::vector<TelemetryPlugin>& registered_telemetry_plugins();

}  // namespace aerowrench::cosim
