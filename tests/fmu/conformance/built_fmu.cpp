#include "built_fmu.hpp"

#include <cstdarg>
#include <cstdlib>
#include <map>
#include <stdexcept>

namespace aerowrench::conformance {

namespace {

template <class F>
F* resolve(const cosim::Fmu& fmu, const char* name) {
  auto* f = reinterpret_cast<F*>(fmu.symbol(name));
  if (f == nullptr) throw std::runtime_error(fmu.file().string() + " does not export " + name);
  return f;
}

void record_message(fmi2ComponentEnvironment environment, fmi2String, fmi2Status status,
                    fmi2String category, fmi2String message, ...) {
  va_list args;
  va_start(args, message);
  const std::string text = cosim::log_message_text(message, args);
  va_end(args);
  static_cast<Component*>(environment)->record(status, category ? category : "", text.c_str());
}

}  // namespace

#define AW_RESOLVE(function) fmi2_.function = resolve<function##TYPE>(*fmu_, #function)

BuiltFmu::BuiltFmu(const std::string& id)
    : fmu_(std::make_unique<cosim::Fmu>(std::string(AEROWRENCH_FMU_DIR) + "/" + id + ".fmu")) {
  AW_RESOLVE(fmi2Instantiate);
  AW_RESOLVE(fmi2FreeInstance);
  AW_RESOLVE(fmi2SetDebugLogging);
  AW_RESOLVE(fmi2SetupExperiment);
  AW_RESOLVE(fmi2EnterInitializationMode);
  AW_RESOLVE(fmi2ExitInitializationMode);
  AW_RESOLVE(fmi2Terminate);
  AW_RESOLVE(fmi2Reset);
  AW_RESOLVE(fmi2GetReal);
  AW_RESOLVE(fmi2GetInteger);
  AW_RESOLVE(fmi2GetBoolean);
  AW_RESOLVE(fmi2GetString);
  AW_RESOLVE(fmi2SetReal);
  AW_RESOLVE(fmi2SetInteger);
  AW_RESOLVE(fmi2SetBoolean);
  AW_RESOLVE(fmi2SetString);
  AW_RESOLVE(fmi2GetFMUstate);
  AW_RESOLVE(fmi2SetFMUstate);
  AW_RESOLVE(fmi2FreeFMUstate);
  AW_RESOLVE(fmi2SerializedFMUstateSize);
  AW_RESOLVE(fmi2SerializeFMUstate);
  AW_RESOLVE(fmi2DeSerializeFMUstate);
  AW_RESOLVE(fmi2GetDirectionalDerivative);
  AW_RESOLVE(fmi2SetRealInputDerivatives);
  AW_RESOLVE(fmi2GetRealOutputDerivatives);
  AW_RESOLVE(fmi2DoStep);
  AW_RESOLVE(fmi2CancelStep);
  AW_RESOLVE(fmi2GetStatus);
  AW_RESOLVE(fmi2GetRealStatus);
  AW_RESOLVE(fmi2GetIntegerStatus);
  AW_RESOLVE(fmi2GetBooleanStatus);
  AW_RESOLVE(fmi2GetStringStatus);
}

#undef AW_RESOLVE

const BuiltFmu& BuiltFmu::get(const std::string& id) {
  static std::map<std::string, std::unique_ptr<BuiltFmu>> loaded;
  auto& slot = loaded[id];
  if (!slot) slot.reset(new BuiltFmu(id));
  return *slot;
}

const cosim::ScalarVariable& BuiltFmu::variable(const std::string& name) const {
  const cosim::ScalarVariable* v = model().find(name);
  if (v == nullptr) throw std::runtime_error(model().model_name + " has no variable " + name);
  return *v;
}

Component::Component(const BuiltFmu& fmu, const std::string& name)
    : fmu_(fmu), callbacks_{record_message, std::calloc, std::free, nullptr, this} {
  component_ =
      fmi2().fmi2Instantiate(name.c_str(), fmi2CoSimulation, fmu.model().guid.c_str(),
                             fmu.resource_uri().c_str(), &callbacks_, fmi2False, fmi2False);
  if (component_ == nullptr) {
    throw std::runtime_error("fmi2Instantiate of " + fmu.model().model_name +
                             " failed: " + log_text());
  }
}

Component::~Component() { fmi2().fmi2FreeInstance(component_); }

void Component::record(fmi2Status status, const char* category, const char* message) {
  log_.push_back({status, category, message});
}

bool Component::logged(fmi2Status status, const std::vector<std::string>& fragments) const {
  for (const LogRecord& r : log_) {
    if (r.status != status) continue;
    bool all = true;
    for (const std::string& f : fragments) all = all && r.message.find(f) != std::string::npos;
    if (all) return true;
  }
  return false;
}

std::string Component::log_text() const {
  std::string text;
  for (const LogRecord& r : log_) {
    text += "[" + std::to_string(r.status) + "] " + r.category + ": " + r.message + "\n";
  }
  return text;
}

}  // namespace aerowrench::conformance
