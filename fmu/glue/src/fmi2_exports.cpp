// The exported fmi2 functions (co-simulation subset): each checks the call-sequence state,
// runs its body behind an exception barrier and folds the outcome into the instance status.
#include <algorithm>
#include <exception>
#include <string>
#include <vector>

#include "aerowrench/fmu/instance.hpp"
#include "aerowrench/fmu/status.hpp"
#include "fmi2Functions.h"

using aerowrench::fmu::Call;
using aerowrench::fmu::CallState;
using aerowrench::fmu::Instance;
using aerowrench::fmu::LogCategory;
using aerowrench::fmu::SavedState;
using aerowrench::fmu::VarType;

namespace {

void fail(Instance& inst, fmi2Status status, const std::string& message) {
  inst.logger().log(status, status == fmi2Fatal ? LogCategory::Fatal : LogCategory::Error, message);
}

// The outcome of a call that did not return fmi2OK: an error or a fatal error changes the state.
fmi2Status settle(Instance& inst, fmi2Status status) {
  if (status == fmi2Fatal) {
    inst.set_state(CallState::Fatal);
  } else if (aerowrench::fmu::failed(status) && inst.state() != CallState::Fatal) {
    inst.set_state(CallState::Error);
  }
  return status;
}

fmi2Status refuse_call(Instance& inst, const char* function) {
  const fmi2Status status = inst.state() == CallState::Fatal ? fmi2Fatal : fmi2Error;
  fail(inst, status,
       std::string(function) + " is not allowed in state " +
           aerowrench::fmu::state_name(inst.state()));
  return settle(inst, status);
}

void log_call(Instance& inst, const char* function) {
  inst.logger().log(fmi2OK, LogCategory::Calls, function);
}

// Called in a catch block: logs the exception being handled and returns its status.
fmi2Status fail_with_exception(Instance& inst, const char* function) {
  try {
    throw;
  } catch (const std::exception& e) {
    fail(inst, fmi2Error, e.what());
    return settle(inst, fmi2Error);
  } catch (...) {
    fail(inst, fmi2Fatal, std::string(function) + ": unknown exception; the instance is unusable");
    return settle(inst, fmi2Fatal);
  }
}

// `function` is the exported function's name (__func__), for the messages.
template <class Body>
fmi2Status guarded(fmi2Component c, Call call, const char* function, Body&& body) {
  if (c == nullptr) return fmi2Error;
  Instance& inst = *static_cast<Instance*>(c);
  if (!aerowrench::fmu::allowed(call, inst.state())) return refuse_call(inst, function);
  if (inst.logger().enabled(LogCategory::Calls)) log_call(inst, function);
  try {
    const fmi2Status status = body(inst);
    return status == fmi2OK ? status : settle(inst, status);
  } catch (...) {
    return fail_with_exception(inst, function);
  }
}

fmi2Status unsupported(fmi2Component c, Call call, const char* function, const char* why) {
  return guarded(c, call, function, [function, why](Instance&) -> fmi2Status {
    throw aerowrench::fmu::UsageError(std::string(function) + why +
                                      " is not supported by this FMU");
  });
}

void log_without_instance(const fmi2CallbackFunctions* f, fmi2String name,
                          const std::string& message) {
  if (f == nullptr || f->logger == nullptr) return;
  aerowrench::fmu::Logger(f->logger, f->componentEnvironment, name ? name : "", false)
      .log(fmi2Error, LogCategory::Error, message);
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions* functions, fmi2Boolean /*visible*/,
                              fmi2Boolean loggingOn) {
  try {
    if (functions == nullptr) return nullptr;
    if (fmuType != fmi2CoSimulation) {
      log_without_instance(functions, instanceName,
                           "fmi2Instantiate: this FMU supports co-simulation only");
      return nullptr;
    }
    return new Instance(instanceName, fmuGUID, fmuResourceLocation, *functions,
                        loggingOn != fmi2False);
  } catch (const std::exception& e) {
    log_without_instance(functions, instanceName,
                         std::string("fmi2Instantiate failed: ") + e.what());
  } catch (...) {
    log_without_instance(functions, instanceName, "fmi2Instantiate failed: unknown exception");
  }
  return nullptr;
}

void fmi2FreeInstance(fmi2Component c) { delete static_cast<Instance*>(c); }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
  return guarded(c, Call::SetDebugLogging, __func__, [&](Instance& i) {
    return i.set_debug_logging(loggingOn != fmi2False, nCategories, categories);
  });
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real, fmi2Real startTime,
                               fmi2Boolean, fmi2Real) {
  return guarded(c, Call::SetupExperiment, __func__, [&](Instance& i) {
    i.setup_experiment(startTime);
    return fmi2OK;
  });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return guarded(c, Call::EnterInitializationMode, __func__, [](Instance& i) {
    i.enter_initialization_mode();
    return fmi2OK;
  });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, Call::ExitInitializationMode, __func__, [](Instance& i) {
    i.exit_initialization_mode();
    return fmi2OK;
  });
}

fmi2Status fmi2Terminate(fmi2Component c) {
  return guarded(c, Call::Terminate, __func__, [](Instance& i) {
    i.terminate();
    return fmi2OK;
  });
}

fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, Call::Reset, __func__, [](Instance& i) {
    i.reset();
    return fmi2OK;
  });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
  return guarded(c, Call::Get, __func__, [&](Instance& i) {
    i.get_numbers(vr, nvr, VarType::Real, value);
    return fmi2OK;
  });
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
  return guarded(c, Call::Get, __func__, [&](Instance& i) {
    i.get_numbers(vr, nvr, VarType::Integer, value);
    return fmi2OK;
  });
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
  return guarded(c, Call::Get, __func__, [&](Instance& i) {
    i.get_numbers(vr, nvr, VarType::Boolean, value);
    return fmi2OK;
  });
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
  return guarded(c, Call::Get, __func__, [&](Instance& i) {
    i.get_strings(vr, nvr, value);
    return fmi2OK;
  });
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
  return guarded(c, Call::Set, __func__, [&](Instance& i) {
    i.set_numbers(vr, nvr, VarType::Real, value);
    return fmi2OK;
  });
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
  return guarded(c, Call::Set, __func__, [&](Instance& i) {
    i.set_numbers(vr, nvr, VarType::Integer, value);
    return fmi2OK;
  });
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
  return guarded(c, Call::Set, __func__, [&](Instance& i) {
    i.set_numbers(vr, nvr, VarType::Boolean, value);
    return fmi2OK;
  });
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
  return guarded(c, Call::Set, __func__, [&](Instance& i) {
    i.set_strings(vr, nvr, value);
    return fmi2OK;
  });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  return guarded(c, Call::FMUstate, __func__, [&](Instance& i) {
    if (FMUstate == nullptr) throw aerowrench::fmu::UsageError("fmi2GetFMUstate: null pointer");
    SavedState saved = i.save();
    if (*FMUstate != nullptr) {
      *static_cast<SavedState*>(*FMUstate) = std::move(saved);
    } else {
      *FMUstate = new SavedState(std::move(saved));
    }
    return fmi2OK;
  });
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
  return guarded(c, Call::FMUstate, __func__, [&](Instance& i) {
    if (FMUstate == nullptr) throw aerowrench::fmu::UsageError("fmi2SetFMUstate: null state");
    i.restore(*static_cast<const SavedState*>(FMUstate));
    return fmi2OK;
  });
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
  return guarded(c, Call::FMUstate, __func__, [&](Instance&) {
    if (FMUstate != nullptr) {
      delete static_cast<SavedState*>(*FMUstate);
      *FMUstate = nullptr;
    }
    return fmi2OK;
  });
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t* size) {
  return guarded(c, Call::FMUstate, __func__, [&](Instance&) {
    if (FMUstate == nullptr || size == nullptr) {
      throw aerowrench::fmu::UsageError("fmi2SerializedFMUstateSize: null argument");
    }
    *size = static_cast<const SavedState*>(FMUstate)->bytes.size();
    return fmi2OK;
  });
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                 size_t size) {
  return guarded(c, Call::FMUstate, __func__, [&](Instance&) {
    if (FMUstate == nullptr || serializedState == nullptr) {
      throw aerowrench::fmu::UsageError("fmi2SerializeFMUstate: null argument");
    }
    const auto& bytes = static_cast<const SavedState*>(FMUstate)->bytes;
    if (size != bytes.size()) {
      throw aerowrench::fmu::UsageError("fmi2SerializeFMUstate: size " + std::to_string(size) +
                                        " differs from the state's " +
                                        std::to_string(bytes.size()) + " bytes");
    }
    std::copy(bytes.begin(), bytes.end(), serializedState);
    return fmi2OK;
  });
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate* FMUstate) {
  return guarded(c, Call::FMUstate, __func__, [&](Instance& i) {
    if (serializedState == nullptr || FMUstate == nullptr) {
      throw aerowrench::fmu::UsageError("fmi2DeSerializeFMUstate: null argument");
    }
    i.check_serialised(serializedState, size);
    SavedState saved{std::vector<char>(serializedState, serializedState + size)};
    if (*FMUstate != nullptr) {
      *static_cast<SavedState*>(*FMUstate) = std::move(saved);
    } else {
      *FMUstate = new SavedState(std::move(saved));
    }
    return fmi2OK;
  });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2ValueReference[], size_t, const fmi2Real[],
                                        fmi2Real[]) {
  return unsupported(c, Call::GetDirectionalDerivative, __func__, "");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                       const fmi2Integer[], const fmi2Real[]) {
  return unsupported(c, Call::SetRealInputDerivatives, __func__, " (canInterpolateInputs=false)");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2Integer[], fmi2Real[]) {
  return unsupported(c, Call::GetRealOutputDerivatives, __func__, " (maxOutputDerivativeOrder=0)");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize, fmi2Boolean) {
  return guarded(c, Call::DoStep, __func__, [&](Instance& i) {
    i.do_step(currentCommunicationPoint, communicationStepSize);
    return fmi2OK;
  });
}

fmi2Status fmi2CancelStep(fmi2Component c) {
  return unsupported(c, Call::CancelStep, __func__, " (steps are synchronous)");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
  return guarded(c, Call::GetStatus, __func__, [&](Instance& i) {
    if (s != fmi2DoStepStatus || value == nullptr) return fmi2Discard;
    *value = i.last_step_status();
    return fmi2OK;
  });
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  return guarded(c, Call::GetStatus, __func__, [&](Instance& i) {
    if (s != fmi2LastSuccessfulTime || value == nullptr) return fmi2Discard;
    *value = i.time();
    return fmi2OK;
  });
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return guarded(c, Call::GetStatus, __func__, [](Instance&) { return fmi2Discard; });
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  return guarded(c, Call::GetStatus, __func__, [&](Instance&) {
    if (s != fmi2Terminated || value == nullptr) return fmi2Discard;
    *value = fmi2False;
    return fmi2OK;
  });
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return guarded(c, Call::GetStatus, __func__, [](Instance&) { return fmi2Discard; });
}

}  // extern "C"
