// One FMU instance: the call-sequence state, the values and the model. Each member implements
// one fmi2 function after the state check done by the caller (fmi2_exports.cpp); errors are
// thrown as exceptions and turned into statuses there.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "aerowrench/fmu/call_state.hpp"
#include "aerowrench/fmu/logger.hpp"
#include "aerowrench/fmu/model.hpp"
#include "aerowrench/fmu/value_store.hpp"
#include "fmi2FunctionTypes.h"

namespace aerowrench::fmu {

// An error the master caused (bad argument, bad value, wrong variable): fmi2Error.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A declared range (min/max attributes of modelDescription.xml).
struct Range {
  double min, max;
  bool contains(double x) const { return x >= min && x <= max; }
};

// What a value reference allows: bits = 1 + VarType (0: no variable) | bit 4 + s when the
// variable can be set in CallState s; settable = the numbers fmi2Set accepts. One record
// checks a get or a set.
struct VariableAccess {
  std::uint16_t bits;
  bool input;
  Range settable;
};

// The data behind an fmi2FMUstate: the serialised instance.
struct SavedState {
  std::vector<char> bytes;
};

class Instance {
 public:
  Instance(const char* instance_name, const char* guid, const char* resource_location,
           const fmi2CallbackFunctions& callbacks, bool logging_on);

  Logger& logger() { return logger_; }
  CallState state() const { return state_; }
  void set_state(CallState s) { state_ = s; }

  fmi2Status set_debug_logging(bool on, size_t n, const fmi2String categories[]);
  void setup_experiment(double start_time);
  void enter_initialization_mode();
  void exit_initialization_mode();
  void terminate();
  void reset();

  // T is fmi2Real for Real and fmi2Integer for Integer and Boolean (explicitly instantiated).
  template <class T>
  void get_numbers(const fmi2ValueReference vr[], size_t n, VarType type, T out[]);
  template <class T>
  void set_numbers(const fmi2ValueReference vr[], size_t n, VarType type, const T in[]);
  void get_strings(const fmi2ValueReference vr[], size_t n, fmi2String out[]);
  void set_strings(const fmi2ValueReference vr[], size_t n, const fmi2String in[]);

  void do_step(double t, double h);
  double time() const { return time_; }
  fmi2Status last_step_status() const { return last_step_status_; }

  SavedState save() const;
  void restore(const SavedState& saved);
  // Checks the header of serialised bytes from another process or instance.
  void check_serialised(const char* bytes, size_t size) const;

 private:
  // Each throws UsageError naming the variable; the refusals are out of line.
  void check_type(fmi2ValueReference vr, VarType type, const char* action) const;
  void check_settable(fmi2ValueReference vr, VarType type) const;  // in the current state
  unsigned settable_bit() const;  // VariableAccess::bits flag of the current state
  [[noreturn]] void refuse_set_call(fmi2ValueReference vr, VarType type) const;
  [[noreturn]] void refuse_value(fmi2ValueReference vr, double x) const;  // outside VariableAccess::settable
  // A value set outside stepComplete: inputs alone in initialisation mode only refresh the
  // outputs (Model::inputs_changed), anything else initialises the model again.
  void mark_changed(const fmi2ValueReference vr[], size_t n);
  void update_if_dirty();
  // The model's outputs (Model::outputs) are read in place while bound; unbinding copies them
  // into values_ first, so it must come before the model's objects change.
  void bind_outputs();
  void unbind_outputs();
  void set_time(double t);

  Logger logger_;
  CallState state_ = CallState::Instantiated;
  ValueStore values_;
  std::vector<VariableAccess> access_;  // per value reference
  std::vector<const double*> read_from_;  // per value reference: where fmi2Get reads a number
  const OutputTable* bound_ = nullptr;    // the model's outputs read in place, if any
  std::unique_ptr<Model> model_;
  const VariableInfo* independent_ = nullptr;  // the variable `time`, if declared
  double start_time_ = 0.0;
  double time_ = 0.0;
  bool dirty_ = true;           // a value changed since the model was last initialised
  bool inputs_dirty_ = false;   // only inputs changed, in initialisation mode
  bool model_ready_ = false;    // initialize() succeeded for the current values
  fmi2Status last_step_status_ = fmi2OK;
};

}  // namespace aerowrench::fmu
