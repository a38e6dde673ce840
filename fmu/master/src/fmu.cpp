#include "fmu.hpp"

#include "elf_check.hpp"
#include "fmu_description.hpp"
#include "library_probe.hpp"

#include "aerowrench/fmi2/status.hpp"

#include <dlfcn.h>

#include <cctype>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace aerowrench::cosim {
namespace {

using fmi2::status_name;

// fmi2CallbackLogger of every instance.
void logger(fmi2ComponentEnvironment environment, fmi2String, fmi2Status status,
            fmi2String category, fmi2String message, ...) {
  va_list args;
  va_start(args, message);
  const std::string text = log_message_text(message, args);
  va_end(args);
  if (environment != nullptr) {
    static_cast<FmuInstance*>(environment)->log(status, category, text.c_str());
  } else {
    std::fprintf(stderr, "[fmu] %s %s: %s\n", status_name(status), category ? category : "",
                 text.c_str());
  }
}

template <typename F>
F* resolve(void* library, const char* symbol, const std::filesystem::path& binary) {
  void* address = dlsym(library, symbol);
  if (address == nullptr) {
    throw std::runtime_error(binary.string() + " does not export " + symbol);
  }
  return reinterpret_cast<F*>(address);
}

}  // namespace

std::string log_message_text(fmi2String message, va_list args) {
  char text[4096];
  std::vsnprintf(text, sizeof text, message ? message : "", args);
  return text;
}

std::string file_uri(const std::filesystem::path& absolute_path) {
  static const char* kHex = "0123456789ABCDEF";
  std::string uri = "file://";
  for (const unsigned char c : absolute_path.string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '.' || c == '_' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      uri += '%';
      uri += kHex[c >> 4];
      uri += kHex[c & 15];
    }
  }
  return uri;
}

Fmu::Fmu(const std::filesystem::path& fmu_file) : file_(fmu_file), unzipped_("aerowrench-fmu-") {
  model_ = unzip_model_description(fmu_file, unzipped_.path());
  model_.variables.shrink_to_fit();
  if (model_.co_simulation.needs_execution_tool) {
    throw std::runtime_error("FMU " + fmu_file.string() +
                             " needs an execution tool (needsExecutionTool=true): not supported");
  }
  const auto binary =
      unzipped_.path() / "binaries" / "linux64" / (model_.co_simulation.model_identifier + ".so");
  if (!std::filesystem::is_regular_file(binary)) {
    throw std::runtime_error("FMU " + fmu_file.string() + " has no binaries/linux64/" +
                             model_.co_simulation.model_identifier + ".so");
  }
  check_shared_library(binary);
  probe_load(binary);
  library_ = dlopen(binary.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library_ == nullptr) {
    throw std::runtime_error("cannot load " + binary.string() + ": " + dlerror());
  }
  try {
    api_.getVersion = resolve<fmi2GetVersionTYPE>(library_, "fmi2GetVersion", binary);
    api_.getTypesPlatform =
        resolve<fmi2GetTypesPlatformTYPE>(library_, "fmi2GetTypesPlatform", binary);
    api_.instantiate = resolve<fmi2InstantiateTYPE>(library_, "fmi2Instantiate", binary);
    api_.freeInstance = resolve<fmi2FreeInstanceTYPE>(library_, "fmi2FreeInstance", binary);
    api_.setupExperiment =
        resolve<fmi2SetupExperimentTYPE>(library_, "fmi2SetupExperiment", binary);
    api_.enterInitializationMode =
        resolve<fmi2EnterInitializationModeTYPE>(library_, "fmi2EnterInitializationMode", binary);
    api_.exitInitializationMode =
        resolve<fmi2ExitInitializationModeTYPE>(library_, "fmi2ExitInitializationMode", binary);
    api_.terminate = resolve<fmi2TerminateTYPE>(library_, "fmi2Terminate", binary);
    api_.getReal = resolve<fmi2GetRealTYPE>(library_, "fmi2GetReal", binary);
    api_.getInteger = resolve<fmi2GetIntegerTYPE>(library_, "fmi2GetInteger", binary);
    api_.getBoolean = resolve<fmi2GetBooleanTYPE>(library_, "fmi2GetBoolean", binary);
    api_.getString = resolve<fmi2GetStringTYPE>(library_, "fmi2GetString", binary);
    api_.setReal = resolve<fmi2SetRealTYPE>(library_, "fmi2SetReal", binary);
    api_.setInteger = resolve<fmi2SetIntegerTYPE>(library_, "fmi2SetInteger", binary);
    api_.setBoolean = resolve<fmi2SetBooleanTYPE>(library_, "fmi2SetBoolean", binary);
    api_.setString = resolve<fmi2SetStringTYPE>(library_, "fmi2SetString", binary);
    api_.doStep = resolve<fmi2DoStepTYPE>(library_, "fmi2DoStep", binary);
    const std::string version = api_.getVersion();
    if (version != "2.0") {
      throw std::runtime_error(binary.string() + ": fmi2GetVersion returned '" + version + "'");
    }
    const std::string platform = api_.getTypesPlatform();
    if (platform != "default") {
      throw std::runtime_error(binary.string() + ": fmi2GetTypesPlatform returned '" + platform +
                               "', not 'default'");
    }
  } catch (...) {
    dlclose(library_);
    throw;
  }
  resource_uri_ = file_uri(std::filesystem::absolute(unzipped_.path() / "resources"));
}

void* Fmu::symbol(const char* name) const { return dlsym(library_, name); }

Fmu::~Fmu() {
  if (library_ != nullptr && !fatal_) dlclose(library_);
}

FmuInstance::FmuInstance(std::shared_ptr<Fmu> fmu, std::string name, LogOptions log)
    : fmu_(std::move(fmu)), name_(std::move(name)), log_options_(log) {
  callbacks_.reset(new fmi2CallbackFunctions{logger, std::calloc, std::free, nullptr, this});
  const ModelDescription& md = fmu_->model();
  component_ = fmu_->api().instantiate(name_.c_str(), fmi2CoSimulation, md.guid.c_str(),
                                       fmu_->resource_uri().c_str(), callbacks_.get(), fmi2False,
                                       log.verbose ? fmi2True : fmi2False);
  if (component_ == nullptr) {
    throw FmuCallError(name_ + ": fmi2Instantiate of " + fmu_->file().string() + " failed" +
                           (last_message_.empty() ? "" : ": " + last_message_),
                       fmi2Error);
  }
}

FmuInstance::~FmuInstance() {
  if (component_ == nullptr || fmu_->fatal()) return;
  if (initialized_ && !failed_) fmu_->api().terminate(component_);
  fmu_->api().freeInstance(component_);
}

void FmuInstance::log(fmi2Status status, const char* category, const char* message) {
  if (status != fmi2OK) last_message_ = message;
  if (status == fmi2OK && !log_options_.verbose) return;
  std::fprintf(stderr, "[%s] %s %s: %s\n", name_.c_str(), status_name(status),
               category ? category : "", message);
}

void FmuInstance::check(fmi2Status status, const char* function) {
  if (status == fmi2OK || status == fmi2Warning) return;
  failed_ = true;
  if (status == fmi2Fatal) fmu_->mark_fatal();
  std::string message = name_ + ": " + function + " returned " + status_name(status);
  if (!last_message_.empty()) message += ": " + last_message_;
  throw FmuCallError(message, status);
}

void FmuInstance::setup_experiment(double start_time, double stop_time) {
  check(fmu_->api().setupExperiment(component_, fmi2False, 0.0, start_time, fmi2True, stop_time),
        "fmi2SetupExperiment");
}

void FmuInstance::enter_initialization_mode() {
  check(fmu_->api().enterInitializationMode(component_), "fmi2EnterInitializationMode");
}

void FmuInstance::exit_initialization_mode() {
  check(fmu_->api().exitInitializationMode(component_), "fmi2ExitInitializationMode");
  initialized_ = true;  // fmi2Terminate is allowed from here on, not in initialisation mode
}

void FmuInstance::fail_step(fmi2Status status, double current_time, double step) {
  char what[96];
  std::snprintf(what, sizeof what, "fmi2DoStep(t=%.9g s, h=%.9g s)", current_time, step);
  check(status, what);
}

void FmuInstance::terminate() {
  check(fmu_->api().terminate(component_), "fmi2Terminate");
  initialized_ = false;
}

std::string FmuInstance::get_string(fmi2ValueReference vr) {
  fmi2String value = nullptr;
  check(fmu_->api().getString(component_, &vr, 1, &value), "fmi2GetString");
  return value ? value : "";
}
void FmuInstance::set_string(fmi2ValueReference vr, const std::string& value) {
  const fmi2String text = value.c_str();
  check(fmu_->api().setString(component_, &vr, 1, &text), "fmi2SetString");
}

}  // namespace aerowrench::cosim
