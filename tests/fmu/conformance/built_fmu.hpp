// The built DronePlant.fmu and DroneController.fmu as any master sees them: unzipped and
// dlopened once per process by the bundled master's loader, with every fmi2 co-simulation
// function resolved, and instances that record what they log.
#pragma once

#include <fmi2FunctionTypes.h>

#include <memory>
#include <string>
#include <vector>

#include "fmu.hpp"

namespace aerowrench::conformance {

// Every function of the FMI 2.0 co-simulation API.
struct Fmi2 {
  fmi2InstantiateTYPE* fmi2Instantiate;
  fmi2FreeInstanceTYPE* fmi2FreeInstance;
  fmi2SetDebugLoggingTYPE* fmi2SetDebugLogging;
  fmi2SetupExperimentTYPE* fmi2SetupExperiment;
  fmi2EnterInitializationModeTYPE* fmi2EnterInitializationMode;
  fmi2ExitInitializationModeTYPE* fmi2ExitInitializationMode;
  fmi2TerminateTYPE* fmi2Terminate;
  fmi2ResetTYPE* fmi2Reset;
  fmi2GetRealTYPE* fmi2GetReal;
  fmi2GetIntegerTYPE* fmi2GetInteger;
  fmi2GetBooleanTYPE* fmi2GetBoolean;
  fmi2GetStringTYPE* fmi2GetString;
  fmi2SetRealTYPE* fmi2SetReal;
  fmi2SetIntegerTYPE* fmi2SetInteger;
  fmi2SetBooleanTYPE* fmi2SetBoolean;
  fmi2SetStringTYPE* fmi2SetString;
  fmi2GetFMUstateTYPE* fmi2GetFMUstate;
  fmi2SetFMUstateTYPE* fmi2SetFMUstate;
  fmi2FreeFMUstateTYPE* fmi2FreeFMUstate;
  fmi2SerializedFMUstateSizeTYPE* fmi2SerializedFMUstateSize;
  fmi2SerializeFMUstateTYPE* fmi2SerializeFMUstate;
  fmi2DeSerializeFMUstateTYPE* fmi2DeSerializeFMUstate;
  fmi2GetDirectionalDerivativeTYPE* fmi2GetDirectionalDerivative;
  fmi2SetRealInputDerivativesTYPE* fmi2SetRealInputDerivatives;
  fmi2GetRealOutputDerivativesTYPE* fmi2GetRealOutputDerivatives;
  fmi2DoStepTYPE* fmi2DoStep;
  fmi2CancelStepTYPE* fmi2CancelStep;
  fmi2GetStatusTYPE* fmi2GetStatus;
  fmi2GetRealStatusTYPE* fmi2GetRealStatus;
  fmi2GetIntegerStatusTYPE* fmi2GetIntegerStatus;
  fmi2GetBooleanStatusTYPE* fmi2GetBooleanStatus;
  fmi2GetStringStatusTYPE* fmi2GetStringStatus;
};

class BuiltFmu {
 public:
  // <build>/fmu/<id>.fmu, loaded on first use; throws when it is missing or incomplete.
  static const BuiltFmu& get(const std::string& id);

  const cosim::ModelDescription& model() const { return fmu_->model(); }
  const Fmi2& fmi2() const { return fmi2_; }
  const std::string& resource_uri() const { return fmu_->resource_uri(); }
  // The variable called `name`; throws when there is none.
  const cosim::ScalarVariable& variable(const std::string& name) const;

 private:
  explicit BuiltFmu(const std::string& id);
  std::unique_ptr<cosim::Fmu> fmu_;
  Fmi2 fmi2_{};
};

struct LogRecord {
  fmi2Status status;
  std::string category;
  std::string message;  // formatted as the printf format and arguments the FMU passed
};

// One instance, freed with fmi2FreeInstance on destruction.
class Component {
 public:
  Component(const BuiltFmu& fmu, const std::string& name);
  ~Component();
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  fmi2Component get() const { return component_; }
  const Fmi2& fmi2() const { return fmu_.fmi2(); }
  const std::vector<LogRecord>& log() const { return log_; }
  void clear_log() { log_.clear(); }
  // Whether a message with this status contains every fragment.
  bool logged(fmi2Status status, const std::vector<std::string>& fragments) const;
  std::string log_text() const;

  // Called by the logger callback.
  void record(fmi2Status status, const char* category, const char* message);

 private:
  const BuiltFmu& fmu_;
  const fmi2CallbackFunctions callbacks_;
  std::vector<LogRecord> log_;
  fmi2Component component_ = nullptr;
};

}  // namespace aerowrench::conformance
