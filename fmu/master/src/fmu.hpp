// An FMI 2.0 co-simulation FMU loaded by the master: unzipped, described, dlopened
// (FMI 2.0 standard, Secs. 2.1, 4.2), and its instances driven through the standard's
// call sequence with status checks.
#pragma once

#include "model_description.hpp"
#include "temp_dir.hpp"

#include <fmi2FunctionTypes.h>

#include <cstdarg>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace aerowrench::cosim {

// A call that returned fmi2Discard/Error/Fatal/Pending; what() names the instance, the
// function, the status and the FMU's last logged message.
class FmuCallError : public std::runtime_error {
 public:
  FmuCallError(const std::string& message, fmi2Status status)
      : std::runtime_error(message), status_(status) {}
  fmi2Status status() const { return status_; }

 private:
  fmi2Status status_;
};

// The functions a co-simulation master calls, resolved with dlsym.
struct Fmi2Api {
  fmi2GetVersionTYPE* getVersion = nullptr;
  fmi2GetTypesPlatformTYPE* getTypesPlatform = nullptr;
  fmi2InstantiateTYPE* instantiate = nullptr;
  fmi2FreeInstanceTYPE* freeInstance = nullptr;
  fmi2SetupExperimentTYPE* setupExperiment = nullptr;
  fmi2EnterInitializationModeTYPE* enterInitializationMode = nullptr;
  fmi2ExitInitializationModeTYPE* exitInitializationMode = nullptr;
  fmi2TerminateTYPE* terminate = nullptr;
  fmi2GetRealTYPE* getReal = nullptr;
  fmi2GetIntegerTYPE* getInteger = nullptr;
  fmi2GetBooleanTYPE* getBoolean = nullptr;
  fmi2GetStringTYPE* getString = nullptr;
  fmi2SetRealTYPE* setReal = nullptr;
  fmi2SetIntegerTYPE* setInteger = nullptr;
  fmi2SetBooleanTYPE* setBoolean = nullptr;
  fmi2SetStringTYPE* setString = nullptr;
  fmi2DoStepTYPE* doStep = nullptr;
};

// One unzipped and loaded .fmu. Several instances may share it unless the FMU declares
// canBeInstantiatedOnlyOncePerProcess (then load it once per instance: each load unzips
// its own copy of the binary).
class Fmu {
 public:
  explicit Fmu(const std::filesystem::path& fmu_file);
  ~Fmu();
  Fmu(const Fmu&) = delete;
  Fmu& operator=(const Fmu&) = delete;

  const ModelDescription& model() const { return model_; }
  const Fmi2Api& api() const { return api_; }
  // Any other exported function (dlsym), or nullptr when the binary does not export it.
  void* symbol(const char* name) const;
  const std::filesystem::path& file() const { return file_; }
  // file:// URI of the unzipped resources folder (no trailing slash, percent-encoded).
  const std::string& resource_uri() const { return resource_uri_; }
  // Set after an fmi2Fatal: no further call may reach this FMU (FMI 2.0 Sec. 2.1.3).
  bool fatal() const { return fatal_; }
  void mark_fatal() { fatal_ = true; }

 private:
  std::filesystem::path file_;
  TempDir unzipped_;
  ModelDescription model_;
  void* library_ = nullptr;
  Fmi2Api api_;
  std::string resource_uri_;
  bool fatal_ = false;
};

// The text of an fmi2CallbackLogger message: `message` is a printf format for `args`.
std::string log_message_text(fmi2String message, va_list args);

// Percent-encodes a local absolute path into a file:/// URI (RFC 3986 unreserved and '/' kept).
std::string file_uri(const std::filesystem::path& absolute_path);

struct LogOptions {
  bool verbose = false;  // also print fmi2OK messages (warnings and errors always print)
};

// One instance of an FMU: a component of the system.
class FmuInstance {
 public:
  FmuInstance(std::shared_ptr<Fmu> fmu, std::string name, LogOptions log);
  ~FmuInstance();
  FmuInstance(const FmuInstance&) = delete;
  FmuInstance& operator=(const FmuInstance&) = delete;

  const std::string& name() const { return name_; }
  const ModelDescription& model() const { return fmu_->model(); }

  void setup_experiment(double start_time, double stop_time);
  void enter_initialization_mode();
  void exit_initialization_mode();
  // The calls of every step are inline; a failed one throws FmuCallError out of line.
  void do_step(double current_time, double step) {
    const fmi2Status s = fmu_->api().doStep(component_, current_time, step, fmi2True);
    if (!succeeded(s)) fail_step(s, current_time, step);
  }
  void terminate();

  void get_real(const fmi2ValueReference* vr, size_t n, fmi2Real* out) {
    if (n) check_fast(fmu_->api().getReal(component_, vr, n, out), "fmi2GetReal");
  }
  void get_integer(const fmi2ValueReference* vr, size_t n, fmi2Integer* out) {
    if (n) check_fast(fmu_->api().getInteger(component_, vr, n, out), "fmi2GetInteger");
  }
  void get_boolean(const fmi2ValueReference* vr, size_t n, fmi2Boolean* out) {
    if (n) check_fast(fmu_->api().getBoolean(component_, vr, n, out), "fmi2GetBoolean");
  }
  std::string get_string(fmi2ValueReference vr);
  void set_real(const fmi2ValueReference* vr, size_t n, const fmi2Real* in) {
    if (n) check_fast(fmu_->api().setReal(component_, vr, n, in), "fmi2SetReal");
  }
  void set_integer(const fmi2ValueReference* vr, size_t n, const fmi2Integer* in) {
    if (n) check_fast(fmu_->api().setInteger(component_, vr, n, in), "fmi2SetInteger");
  }
  void set_boolean(const fmi2ValueReference* vr, size_t n, const fmi2Boolean* in) {
    if (n) check_fast(fmu_->api().setBoolean(component_, vr, n, in), "fmi2SetBoolean");
  }
  void set_string(fmi2ValueReference vr, const std::string& value);

  // Called by the logger callback.
  void log(fmi2Status status, const char* category, const char* message);

 private:
  static bool succeeded(fmi2Status s) { return s == fmi2OK || s == fmi2Warning; }
  void check_fast(fmi2Status status, const char* function) {
    if (!succeeded(status)) check(status, function);
  }
  // Throws FmuCallError for a status other than fmi2OK and fmi2Warning.
  void check(fmi2Status status, const char* function);
  void fail_step(fmi2Status status, double current_time, double step);

  std::shared_ptr<Fmu> fmu_;
  std::string name_;
  LogOptions log_options_;
  std::string last_message_;
  std::unique_ptr<fmi2CallbackFunctions> callbacks_;
  fmi2Component component_ = nullptr;
  bool initialized_ = false;
  bool failed_ = false;
};

}  // namespace aerowrench::cosim
