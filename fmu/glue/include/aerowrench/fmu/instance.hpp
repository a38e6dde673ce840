// One FMU instance: the call-sequence state, the values and the model. Each member implements
// one fmi2 function after the state check done by the caller (fmi2_exports.cpp); errors are
// thrown as exceptions and turned into statuses there.
#pragma once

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

inline constexpr int kCallStateCount = static_cast<int>(CallState::Fatal) + 1;

// What fmi2Get and fmi2Set check for one value reference.
struct VariableRecord {
  const VariableInfo* variable = nullptr;  // nullptr: no variable has this value reference
  VarType type = VarType::Real;
  bool settable[kCallStateCount] = {};  // fmi2Set allowed in each CallState
  double min = 0.0, max = 0.0;          // the numbers fmi2Set accepts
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
  // Each throws UsageError naming the variable.
  void check_type(fmi2ValueReference vr, VarType type, const char* action) const;
  void check_settable(fmi2ValueReference vr, VarType type) const;  // in the current state
  [[noreturn]] void refuse_set_call(fmi2ValueReference vr, VarType type) const;
  [[noreturn]] void refuse_value(fmi2ValueReference vr, double x) const;  // outside min/max
  // Builds the model from the current values unless it is built for them already.
  void build_model();
  // A value set before stepping: the model is built again when it is next needed.
  void values_changed();
  void set_time(double t);

  Logger logger_;
  CallState state_ = CallState::Instantiated;
  ValueStore values_;
  std::vector<VariableRecord> records_;  // per value reference
  std::unique_ptr<Model> model_;
  const VariableInfo* independent_ = nullptr;  // the variable `time`, if declared
  double start_time_ = 0.0;
  double time_ = 0.0;
  bool built_ = false;  // model_ is initialised from the current values
  fmi2Status last_step_status_ = fmi2OK;
};

}  // namespace aerowrench::fmu
