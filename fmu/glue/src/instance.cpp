#include "aerowrench/fmu/instance.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "aerowrench/fmi2/number_format.hpp"
#include "aerowrench/fmu/resource_uri.hpp"

namespace aerowrench::fmu {

namespace {

constexpr char kStateMagic[] = "aerowrench-fmu-state/2";

std::string describe(const VariableInfo& v) {
  return std::string("'") + v.name + "' (vr " + std::to_string(v.vr) + ")";
}

using fmi2::number_text;

constexpr int kSettableShift = 4;
constexpr CallState kCallStates[] = {CallState::Instantiated, CallState::InitializationMode,
                                     CallState::StepComplete, CallState::StepFailed,
                                     CallState::Terminated, CallState::Error, CallState::Fatal};

// fmi2Set accepts finite numbers, for an input within its declared range (inputs change while
// stepping; parameters are checked when the model is initialised).
std::vector<VariableAccess> access_table(const ModelInfo& info) {
  constexpr double kFinite = std::numeric_limits<double>::max();
  std::vector<VariableAccess> access(info.vr_count,
                                     VariableAccess{0, false, Range{-kFinite, kFinite}});
  for (size_t i = 0; i < info.variable_count; ++i) {
    const VariableInfo& v = info.variables[i];
    VariableAccess& a = access[v.vr];
    a.bits = static_cast<std::uint16_t>(1 + static_cast<int>(v.type));
    for (const CallState s : kCallStates) {
      if (settable(v.causality, v.variability, v.initial, s)) a.bits |= static_cast<std::uint16_t>(1u << (kSettableShift + int(s)));
    }
    if (v.causality == Causality::Input) {
      a.input = true;
      a.settable = Range{std::max(v.min, -kFinite), std::min(v.max, kFinite)};
    }
  }
  return access;
}

// The refusals are out of line so that the checks of every get and set stay small.
[[noreturn]] __attribute__((noinline)) void refuse_variable(const ModelInfo& info,
                                                            fmi2ValueReference vr, VarType type,
                                                            const char* action) {
  const VariableInfo* v = find_variable(info, vr);
  if (v == nullptr) {
    throw UsageError(std::string(action) + ": no variable has value reference " +
                     std::to_string(vr));
  }
  throw UsageError(std::string(action) + ": " + describe(*v) + " is a " + type_name(v->type) +
                   ", not a " + type_name(type));
}

[[noreturn]] __attribute__((noinline)) void refuse_set(const VariableInfo& v, CallState state) {
  throw UsageError(std::string("fmi2Set: ") + describe(v) + " (causality " +
                   causality_name(v.causality) + ") cannot be set in state " + state_name(state));
}


[[noreturn]] __attribute__((noinline)) void refuse_out_of_range(const char* action,
                                                                const VariableInfo& v, double x) {
  throw UsageError(std::string(action) + ": " + describe(v) + " = " + number_text(x) +
                   " is outside its declared range [" + number_text(v.min) + ", " +
                   number_text(v.max) + "]");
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

}  // namespace

Instance::Instance(const char* instance_name, const char* guid, const char* resource_location,
                   const fmi2CallbackFunctions& callbacks, bool logging_on)
    : logger_(callbacks.logger, callbacks.componentEnvironment,
              instance_name == nullptr ? "" : instance_name, logging_on),
      values_(model_info()),
      access_(access_table(model_info())),
      read_from_(model_info().vr_count) {
  for (size_t vr = 0; vr < read_from_.size(); ++vr) read_from_[vr] = &values_.numbers()[vr];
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

void Instance::enter_initialization_mode() {
  state_ = CallState::InitializationMode;
  dirty_ = true;
  update_if_dirty();
}

void Instance::exit_initialization_mode() {
  update_if_dirty();
  set_time(start_time_);
  state_ = CallState::StepComplete;
}

void Instance::terminate() { state_ = CallState::Terminated; }

void Instance::reset() {
  unbind_outputs();
  values_.reset_to_start();
  start_time_ = 0.0;
  time_ = 0.0;
  dirty_ = true;
  inputs_dirty_ = false;
  model_ready_ = false;
  last_step_status_ = fmi2OK;
  state_ = CallState::Instantiated;
}

void Instance::bind_outputs() {
  bound_ = model_->outputs();
  if (bound_ == nullptr) return;
  for (const OutputTable::Entry& e : bound_->entries()) read_from_[e.vr] = e.source;
}

void Instance::unbind_outputs() {
  if (bound_ == nullptr) return;
  for (const OutputTable::Entry& e : bound_->entries()) {
    values_.set_real(e.vr, *e.source);
    read_from_[e.vr] = &values_.numbers()[e.vr];
  }
  bound_ = nullptr;
}


void Instance::check_type(fmi2ValueReference vr, VarType type, const char* action) const {
  if (vr >= access_.size() || (access_[vr].bits & 0xFu) != 1u + static_cast<unsigned>(type)) {
    refuse_variable(values_.info(), vr, type, action);
  }
}

unsigned Instance::settable_bit() const {
  return 1u << (kSettableShift + static_cast<int>(state_));
}

__attribute__((noinline)) void Instance::refuse_set_call(fmi2ValueReference vr, VarType type) const {
  check_type(vr, type, "fmi2Set");
  refuse_set(*find_variable(values_.info(), vr), state_);
}

void Instance::check_settable(fmi2ValueReference vr, VarType type) const {
  const unsigned settable = settable_bit();
  const unsigned wanted = (1u + static_cast<unsigned>(type)) | settable;
  if (vr >= access_.size() || (access_[vr].bits & (0xFu | settable)) != wanted) {
    refuse_set_call(vr, type);
  }
}

__attribute__((noinline)) void Instance::refuse_value(fmi2ValueReference vr, double x) const {
  const VariableInfo& v = *find_variable(values_.info(), vr);
  if (!std::isfinite(x)) {
    throw UsageError("fmi2SetReal: " + describe(v) + " = " + number_text(x) + " is not finite");
  }
  refuse_out_of_range("fmi2Set", v, x);
}

void Instance::mark_changed(const fmi2ValueReference vr[], size_t n) {
  bool inputs_only = state_ == CallState::InitializationMode;
  for (size_t i = 0; i < n && inputs_only; ++i) inputs_only = access_[vr[i]].input;
  (inputs_only ? inputs_dirty_ : dirty_) = true;
}

void Instance::update_if_dirty() {
  if (dirty_) {
    model_ready_ = false;
    const ModelInfo& info = values_.info();
    for (size_t i = 0; i < info.variable_count; ++i) {  // parameters (inputs: at fmi2Set)
      const VariableInfo& v = info.variables[i];
      if (v.causality != Causality::Parameter) continue;
      const double x = values_.real(v.vr);
      if (!(x >= v.min && x <= v.max)) refuse_out_of_range("initialisation", v, x);
    }
    unbind_outputs();
    model_->initialize(values_, start_time_);
    model_ready_ = true;
  } else if (inputs_dirty_) {
    unbind_outputs();
    model_->inputs_changed(values_, start_time_);
  } else {
    return;
  }
  bind_outputs();
  dirty_ = false;
  inputs_dirty_ = false;
}

template <class T>
void Instance::get_numbers(const fmi2ValueReference vr[], size_t n, VarType type, T out[]) {
  if (n > 0 && (vr == nullptr || out == nullptr)) throw UsageError("fmi2Get: null array");
  const VariableAccess* access = access_.data();
  const size_t count = access_.size();
  const unsigned tag = 1u + static_cast<unsigned>(type);
  if (state_ == CallState::InitializationMode) {  // outputs of the current values
    for (size_t i = 0; i < n; ++i) check_type(vr[i], type, "fmi2Get");
    update_if_dirty();
  }
  const double* const* from = read_from_.data();
  for (size_t i = 0; i < n; ++i) {
    const fmi2ValueReference r = vr[i];
    if (r >= count || (access[r].bits & 0xFu) != tag) check_type(r, type, "fmi2Get");
    out[i] = static_cast<T>(*from[r]);
  }
}

void Instance::get_strings(const fmi2ValueReference vr[], size_t n, fmi2String out[]) {
  if (n > 0 && (vr == nullptr || out == nullptr)) throw UsageError("fmi2GetString: null array");
  for (size_t i = 0; i < n; ++i) check_type(vr[i], VarType::String, "fmi2GetString");
  for (size_t i = 0; i < n; ++i) out[i] = values_.string(vr[i]).c_str();
}

template <class T>
void Instance::set_numbers(const fmi2ValueReference vr[], size_t n, VarType type,
                           const T in[]) {
  if (n > 0 && (vr == nullptr || in == nullptr)) throw UsageError("fmi2Set: null array");
  const VariableAccess* access = access_.data();
  const size_t count = access_.size();
  const unsigned settable = settable_bit();
  const unsigned mask = 0xFu | settable, wanted = (1u + static_cast<unsigned>(type)) | settable;
  const bool boolean = type == VarType::Boolean;
  double* numbers = values_.numbers().data();
  // A refusal ends the call with the values before it set: the instance is then in the error
  // state, which only fmi2Reset or fmi2SetFMUstate (both set every value) leave.
  for (size_t i = 0; i < n; ++i) {
    const fmi2ValueReference r = vr[i];
    const double x = boolean ? (in[i] != 0 ? 1.0 : 0.0) : static_cast<double>(in[i]);
    if (r >= count || (access[r].bits & mask) != wanted) refuse_set_call(r, type);
    if (!access[r].settable.contains(x)) refuse_value(r, x);
    numbers[r] = x;
  }
  if (n > 0 && state_ != CallState::StepComplete) mark_changed(vr, n);
}

void Instance::set_strings(const fmi2ValueReference vr[], size_t n, const fmi2String in[]) {
  if (n > 0 && (vr == nullptr || in == nullptr)) throw UsageError("fmi2SetString: null array");
  for (size_t i = 0; i < n; ++i) {
    check_settable(vr[i], VarType::String);
    const VariableInfo& v = *find_variable(values_.info(), vr[i]);
    if (in[i] == nullptr) throw UsageError("fmi2SetString: " + describe(v) + " = NULL");
    const long bad = invalid_utf8(reinterpret_cast<const unsigned char*>(in[i]));
    if (bad >= 0) {
      throw UsageError("fmi2SetString: " + describe(v) + " is not UTF-8 (malformed at byte " +
                       std::to_string(bad) + ")");
    }
  }
  for (size_t i = 0; i < n; ++i) values_.set_string(vr[i], in[i]);
  if (n > 0 && state_ != CallState::StepComplete) mark_changed(vr, n);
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
  if (bound_ == nullptr) bind_outputs();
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
  w.put(dirty_);
  w.put(inputs_dirty_);
  w.put(model_ready_);
  w.put(last_step_status_);
  std::vector<double> numbers = values_.numbers();
  if (bound_ != nullptr) {
    for (const OutputTable::Entry& e : bound_->entries()) numbers[e.vr] = *e.source;
  }
  w.put_doubles(numbers);
  w.put(values_.strings().size());
  for (const auto& s : values_.strings()) w.put_string(s);
  if (model_ready_) model_->save(w);
  return SavedState{std::move(w.bytes())};
}

void Instance::check_serialised(const char* bytes, size_t size) const {
  const ModelInfo& info = values_.info();
  StateReader r(bytes, size);
  if (r.get_string() != kStateMagic) throw UsageError("FMU state: not an aerowrench FMU state");
  if (r.get_string() != info.model_identifier || r.get_string() != info.guid) {
    throw UsageError(std::string("FMU state: saved by another FMU than ") +
                     info.model_identifier + " " + info.guid);
  }
}

void Instance::restore(const SavedState& saved) {
  check_serialised(saved.bytes.data(), saved.bytes.size());
  StateReader r(saved.bytes.data(), saved.bytes.size());
  r.get_string();
  r.get_string();
  r.get_string();
  const auto state = static_cast<CallState>(r.get<int>());
  const double start_time = r.get<double>();
  const double time = r.get<double>();
  const bool dirty = r.get<bool>();
  const bool inputs_dirty = r.get<bool>();
  const bool ready = r.get<bool>();
  const auto last_step = r.get<fmi2Status>();
  std::vector<double> numbers = r.get_doubles();
  const auto n_strings = r.get<size_t>();
  if (numbers.size() != values_.numbers().size() || n_strings != values_.strings().size()) {
    throw UsageError("FMU state: variable count does not match this FMU");
  }
  std::vector<std::string> strings(n_strings);
  for (auto& s : strings) s = r.get_string();

  // Until the next step the outputs are the saved ones, in values_ (the read_from_ pointers
  // stay valid: the store is copied into, never reallocated).
  unbind_outputs();
  values_.strings() = strings;
  std::copy(numbers.begin(), numbers.end(), values_.numbers().begin());
  model_ready_ = false;
  if (ready) {
    model_->initialize(values_, start_time);  // rebuild from the saved parameters
    model_->restore(r);
    std::copy(numbers.begin(), numbers.end(), values_.numbers().begin());
  }
  if (!r.at_end()) throw UsageError("FMU state: trailing bytes");
  state_ = state;
  start_time_ = start_time;
  time_ = time;
  dirty_ = dirty;
  inputs_dirty_ = inputs_dirty;
  model_ready_ = ready;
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
