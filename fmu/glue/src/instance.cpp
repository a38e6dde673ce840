#include "aerowrench/fmu/instance.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <type_traits>

#include "aerowrench/fmu/resource_uri.hpp"

namespace aerowrench::fmu {

namespace {

constexpr char kStateMagic[] = "aerowrench-fmu-state/4";

constexpr CallState kCallStates[] = {CallState::Instantiated, CallState::InitializationMode,
                                     CallState::StepComplete, CallState::StepFailed,
                                     CallState::Terminated,   CallState::Error,
                                     CallState::Fatal};

// fmi2Set accepts finite numbers, for an input within its declared range (inputs change while
// stepping; parameters are checked when the model is built).
std::vector<VariableRecord> variable_records(const ModelInfo& info) {
  constexpr double kFinite = std::numeric_limits<double>::max();
  std::vector<VariableRecord> records(info.vr_count);
  for (size_t i = 0; i < info.variable_count; ++i) {
    const VariableInfo& v = info.variables[i];
    VariableRecord& r = records[v.vr];
    r.variable = &v;
    r.type = v.type;
    for (const CallState s : kCallStates)
      r.settable[static_cast<int>(s)] = settable(v.causality, v.variability, v.initial, s);
    const bool input = v.causality == Causality::Input;
    r.min = input ? std::max(v.min, -kFinite) : -kFinite;
    r.max = input ? std::min(v.max, kFinite) : kFinite;
  }
  return records;
}

[[noreturn]] void refuse_variable(const ModelInfo& info, fmi2ValueReference vr, VarType type,
                                  const char* action) {
  const VariableInfo* v = find_variable(info, vr);
  if (v == nullptr) {
    throw UsageError(std::string(action) + ": no variable has value reference " +
                     std::to_string(vr));
  }
  throw UsageError(std::string(action) + ": " + describe(*v) + " is a " + type_name(v->type) +
                   ", not a " + type_name(type));
}

[[noreturn]] void refuse_set(const VariableInfo& v, CallState state) {
  throw UsageError(std::string("fmi2Set: ") + describe(v) + " (causality " +
                   causality_name(v.causality) + ") cannot be set in state " + state_name(state));
}

// FMI 2.0 passes strings UTF-8 encoded: the offset of the first byte of a malformed
// sequence, or -1.
long invalid_utf8(const unsigned char* s) {
  for (const unsigned char* p = s; *p != 0;) {
    const unsigned char c = *p;
    const int more = c < 0x80 ? 0 : c < 0xC2 ? -1 : c < 0xE0 ? 1 : c < 0xF0 ? 2 : c < 0xF5 ? 3 : -1;
    // The second byte's range excludes overlong forms, surrogates and code points > U+10FFFF.
    const unsigned char low = c == 0xE0 ? 0xA0 : c == 0xF0 ? 0x90 : 0x80;
    const unsigned char high = c == 0xED ? 0x9F : c == 0xF4 ? 0x8F : 0xBF;
    if (more < 0) return p - s;
    for (int k = 1; k <= more; ++k) {
      if (p[k] < (k == 1 ? low : 0x80) || p[k] > (k == 1 ? high : 0xBF)) return p - s;
    }
    p += more + 1;
  }
  return -1;
}

// The values of a saved state are ones fmi2Set and the model could have left: Reals finite,
// Booleans 0 or 1, Integers whole, inputs within their declared ranges (fmi2Set checks them),
// parameters too once the model was built from them, strings UTF-8. Throws naming the variable.
void check_saved_values(const ModelInfo& info, const std::vector<double>& numbers,
                        const std::vector<std::string>& strings, bool built) {
  for (size_t i = 0; i < info.variable_count; ++i) {
    const VariableInfo& v = info.variables[i];
    const double x = numbers[v.vr];
    const auto refuse = [&](const std::string& why) {
      throw UsageError("FMU state: " + describe(v) + " = " + number_text(x) + " " + why);
    };
    if (v.type == VarType::String) {
      if (invalid_utf8(reinterpret_cast<const unsigned char*>(strings[v.vr].c_str())) >= 0 ||
          strings[v.vr].find('\0') != std::string::npos) {
        throw UsageError("FMU state: " + describe(v) + " is not a UTF-8 string");
      }
      continue;
    }
    if (!std::isfinite(x)) refuse("is not finite");
    if (v.type == VarType::Boolean && x != 0.0 && x != 1.0) refuse("is not a Boolean (0 or 1)");
    if (v.type == VarType::Integer &&
        (x != std::trunc(x) || x < std::numeric_limits<fmi2Integer>::min() ||
         x > std::numeric_limits<fmi2Integer>::max())) {
      refuse("is not an Integer");
    }
    const bool checked =
        v.causality == Causality::Input || (built && v.causality == Causality::Parameter);
    if (checked && !(x >= v.min && x <= v.max)) {
      refuse("is outside its declared range [" + number_text(v.min) + ", " + number_text(v.max) +
             "]");
    }
  }
}

}  // namespace

Instance::Instance(const char* instance_name, const char* guid, const char* resource_location,
                   const fmi2CallbackFunctions& callbacks, bool logging_on)
    : logger_(callbacks.logger, callbacks.componentEnvironment,
              instance_name == nullptr ? "" : instance_name, logging_on),
      values_(model_info()),
      records_(variable_records(model_info())) {
  const ModelInfo& info = model_info();
  if (instance_name == nullptr || *instance_name == '\0') {
    throw UsageError("fmi2Instantiate: instanceName must be a non-empty string");
  }
  if (guid == nullptr || std::strcmp(guid, info.guid) != 0) {
    throw UsageError(std::string("fmi2Instantiate: GUID '") + (guid ? guid : "(null)") +
                     "' does not match " + info.model_identifier + "'s '" + info.guid + "'");
  }
  const std::string dir = resource_directory(resource_location);
  if (!std::filesystem::is_directory(dir)) {
    throw UsageError("fmi2Instantiate: resource directory '" + dir + "' (from '" +
                     resource_location + "') does not exist");
  }
  model_ = create_model(ModelContext{dir, &logger_});
  for (size_t i = 0; i < info.variable_count; ++i) {
    if (info.variables[i].causality == Causality::Independent) independent_ = &info.variables[i];
  }
  logger_.log(fmi2OK, LogCategory::Events,
              std::string(info.model_identifier) + " instantiated, resources in '" + dir + "'");
}

fmi2Status Instance::set_debug_logging(bool on, size_t n, const fmi2String categories[]) {
  std::string unknown;
  if (logger_.set_categories(on, n, categories, &unknown)) return fmi2OK;
  logger_.log(fmi2Warning, LogCategory::Warning,
              "fmi2SetDebugLogging: unknown log category '" + unknown + "' ignored");
  return fmi2Warning;
}

void Instance::setup_experiment(double start_time) {
  if (!std::isfinite(start_time)) {
    throw UsageError("fmi2SetupExperiment: startTime " + number_text(start_time) +
                     " is not finite");
  }
  start_time_ = start_time;
  set_time(start_time);
}

void Instance::set_time(double t) {
  time_ = t;
  if (independent_ != nullptr) values_.set_real(independent_->vr, t);
}

void Instance::enter_initialization_mode() { state_ = CallState::InitializationMode; }

void Instance::exit_initialization_mode() {
  build_model();
  set_time(start_time_);
  state_ = CallState::StepComplete;
}

void Instance::terminate() { state_ = CallState::Terminated; }

void Instance::reset() {
  values_.reset_to_start();
  start_time_ = 0.0;
  time_ = 0.0;
  built_ = false;
  last_step_status_ = fmi2OK;
  state_ = CallState::Instantiated;
}

void Instance::build_model() {
  if (built_) return;
  check_parameter_ranges(values_);
  model_->initialize(values_, start_time_);
  built_ = true;
}

void Instance::values_changed() {
  if (state_ != CallState::StepComplete) built_ = false;
}

void Instance::check_type(fmi2ValueReference vr, VarType type, const char* action) const {
  if (vr >= records_.size() || records_[vr].variable == nullptr || records_[vr].type != type) {
    refuse_variable(values_.info(), vr, type, action);
  }
}

void Instance::refuse_set_call(fmi2ValueReference vr, VarType type) const {
  check_type(vr, type, "fmi2Set");
  refuse_set(*records_[vr].variable, state_);
}

void Instance::check_settable(fmi2ValueReference vr, VarType type) const {
  if (vr >= records_.size() || records_[vr].variable == nullptr || records_[vr].type != type ||
      !records_[vr].settable[static_cast<int>(state_)]) {
    refuse_set_call(vr, type);
  }
}

void Instance::refuse_value(fmi2ValueReference vr, double x) const {
  const VariableInfo& v = *records_[vr].variable;
  if (!std::isfinite(x)) {
    throw UsageError("fmi2SetReal: " + describe(v) + " = " + number_text(x) + " is not finite");
  }
  throw UsageError("fmi2Set: " + describe(v) + " = " + number_text(x) +
                   " is outside its declared range [" + number_text(v.min) + ", " +
                   number_text(v.max) + "]");
}

template <class T>
void Instance::get_numbers(const fmi2ValueReference vr[], size_t n, VarType type, T out[]) {
  if (n > 0 && (vr == nullptr || out == nullptr)) throw UsageError("fmi2Get: null array");
  for (size_t i = 0; i < n; ++i) check_type(vr[i], type, "fmi2Get");
  if (state_ == CallState::InitializationMode) build_model();  // outputs of the current values
  const double* numbers = values_.numbers().data();
  for (size_t i = 0; i < n; ++i) out[i] = static_cast<T>(numbers[vr[i]]);
}

void Instance::get_strings(const fmi2ValueReference vr[], size_t n, fmi2String out[]) {
  if (n > 0 && (vr == nullptr || out == nullptr)) throw UsageError("fmi2GetString: null array");
  for (size_t i = 0; i < n; ++i) check_type(vr[i], VarType::String, "fmi2GetString");
  if (state_ == CallState::InitializationMode) build_model();
  for (size_t i = 0; i < n; ++i) out[i] = values_.string(vr[i]).c_str();
}

template <class T>
void Instance::set_numbers(const fmi2ValueReference vr[], size_t n, VarType type, const T in[]) {
  if (n > 0 && (vr == nullptr || in == nullptr)) throw UsageError("fmi2Set: null array");
  const bool boolean = type == VarType::Boolean;
  double* numbers = values_.numbers().data();
  // A refusal ends the call with the values before it set: the instance is then in the error
  // state, which only fmi2Reset or fmi2SetFMUstate (both set every value) leave.
  for (size_t i = 0; i < n; ++i) {
    const fmi2ValueReference r = vr[i];
    const double x = boolean ? (in[i] != 0 ? 1.0 : 0.0) : static_cast<double>(in[i]);
    check_settable(r, type);
    if (!(x >= records_[r].min && x <= records_[r].max)) refuse_value(r, x);
    numbers[r] = x;
  }
  if (n > 0) values_changed();
}

void Instance::set_strings(const fmi2ValueReference vr[], size_t n, const fmi2String in[]) {
  if (n > 0 && (vr == nullptr || in == nullptr)) throw UsageError("fmi2SetString: null array");
  for (size_t i = 0; i < n; ++i) {
    check_settable(vr[i], VarType::String);
    const VariableInfo& v = *records_[vr[i]].variable;
    if (in[i] == nullptr) throw UsageError("fmi2SetString: " + describe(v) + " = NULL");
    const long bad = invalid_utf8(reinterpret_cast<const unsigned char*>(in[i]));
    if (bad >= 0) {
      throw UsageError("fmi2SetString: " + describe(v) + " is not UTF-8 (malformed at byte " +
                       std::to_string(bad) + ")");
    }
  }
  for (size_t i = 0; i < n; ++i) values_.set_string(vr[i], in[i]);
  if (n > 0) values_changed();
}

void Instance::do_step(double t, double h) {
  if (!std::isfinite(h) || h <= 0.0) {
    throw UsageError("fmi2DoStep: communicationStepSize " + number_text(h) +
                     " must be positive and finite");
  }
  if (!std::isfinite(t) || std::abs(t - time_) > 1e-9 * std::max(1.0, std::abs(time_))) {
    throw UsageError("fmi2DoStep: currentCommunicationPoint " + number_text(t) +
                     " differs from the FMU's time " + number_text(time_));
  }
  last_step_status_ = fmi2Error;
  model_->do_step(values_, t, h);  // the master's communication point, not a running sum
  set_time(t + h);
  last_step_status_ = fmi2OK;
}

SavedState Instance::save() const {
  const ModelInfo& info = values_.info();
  StateWriter w;
  w.put_string(kStateMagic);
  w.put_string(info.model_identifier);
  w.put_string(info.guid);
  w.put(static_cast<int>(state_));
  w.put(start_time_);
  w.put(time_);
  w.put(built_);
  w.put(last_step_status_);
  w.put_doubles(values_.numbers());
  w.put(values_.strings().size());
  for (const auto& s : values_.strings()) w.put_string(s);
  if (built_) model_->save(w);
  w.seal();
  return SavedState{std::move(w.bytes())};
}

void Instance::check_serialised(const char* bytes, size_t size) const {
  const ModelInfo& info = values_.info();
  StateReader r(bytes, checked_state_size(bytes, size));
  if (r.get_string() != kStateMagic) throw UsageError("FMU state: not an aerowrench FMU state");
  if (r.get_string() != info.model_identifier || r.get_string() != info.guid) {
    throw UsageError(std::string("FMU state: saved by another FMU than ") + info.model_identifier +
                     " " + info.guid);
  }
}

void Instance::restore(const SavedState& saved) {
  check_serialised(saved.bytes.data(), saved.bytes.size());
  StateReader r(saved.bytes.data(), saved.bytes.size() - kStateChecksumSize);
  r.get_string();
  r.get_string();
  r.get_string();
  const int state_value = r.get<int>();
  const double start_time = r.get<double>();
  const double time = r.get<double>();
  const auto built_byte = r.get<unsigned char>();
  const auto last_step_value = r.get<std::underlying_type_t<fmi2Status>>();
  // Only a state fmi2GetFMUstate can have saved: fmi2GetFMUstate is refused in Fatal, and a
  // stepping state needs the model that was built.
  if (state_value < 0 || state_value >= static_cast<int>(CallState::Fatal)) {
    throw UsageError("FMU state: call state " + std::to_string(state_value) +
                     " is not one to save");
  }
  const auto state = static_cast<CallState>(state_value);
  if (built_byte > 1) throw UsageError("FMU state: the model-built flag is not a boolean");
  const bool built = built_byte == 1;
  const bool stepping = state == CallState::StepComplete || state == CallState::StepFailed ||
                        state == CallState::Terminated;
  if (stepping && !built) throw UsageError("FMU state: a stepping state without a built model");
  if (!std::isfinite(start_time) || !std::isfinite(time)) {
    throw UsageError("FMU state: a start time or time that is not finite");
  }
  if (last_step_value < fmi2OK || last_step_value > fmi2Pending) {
    throw UsageError("FMU state: step status " + std::to_string(last_step_value) +
                     " is not an fmi2Status");
  }
  const auto last_step = static_cast<fmi2Status>(last_step_value);
  std::vector<double> numbers = r.get_doubles();
  const auto n_strings = r.get<size_t>();
  if (numbers.size() != values_.numbers().size() || n_strings != values_.strings().size()) {
    throw UsageError("FMU state: variable count does not match this FMU");
  }
  std::vector<std::string> strings(n_strings);
  for (auto& s : strings) s = r.get_string();
  check_saved_values(values_.info(), numbers, strings, built);

  values_.strings() = strings;
  values_.numbers() = numbers;
  built_ = false;
  if (built) {
    model_->initialize(values_, start_time);  // rebuild from the saved parameters
    model_->restore(r);
    values_.numbers() = numbers;  // the outputs as saved
  }
  if (!r.at_end()) throw UsageError("FMU state: trailing bytes");
  state_ = state;
  start_time_ = start_time;
  time_ = time;
  built_ = built;
  last_step_status_ = last_step;
}

template void Instance::get_numbers<fmi2Real>(const fmi2ValueReference[], size_t, VarType,
                                              fmi2Real[]);
template void Instance::get_numbers<fmi2Integer>(const fmi2ValueReference[], size_t, VarType,
                                                 fmi2Integer[]);
template void Instance::set_numbers<fmi2Real>(const fmi2ValueReference[], size_t, VarType,
                                              const fmi2Real[]);
template void Instance::set_numbers<fmi2Integer>(const fmi2ValueReference[], size_t, VarType,
                                                 const fmi2Integer[]);

}  // namespace aerowrench::fmu
