// The co-simulation call-sequence state machine (FMI 2.0 Sec. 4.2.4, Fig. 8 and its table).
// Asynchronous stepping is not supported, so stepInProgress and stepCanceled never occur.
#pragma once

namespace aerowrench::fmu {

enum class CallState {
  Instantiated,
  InitializationMode,
  StepComplete,
  StepFailed,
  Terminated,
  Error,
  Fatal
};

enum class Call {
  SetDebugLogging,
  FreeInstance,
  SetupExperiment,
  EnterInitializationMode,
  ExitInitializationMode,
  Terminate,
  Reset,
  Get,
  Set,
  FMUstate,
  GetDirectionalDerivative,
  SetRealInputDerivatives,
  GetRealOutputDerivatives,
  DoStep,
  CancelStep,
  GetStatus
};

// Whether the standard allows `call` in `state` (before the per-variable rules of fmi2SetXXX).
bool allowed(Call call, CallState state);
const char* state_name(CallState state);

}  // namespace aerowrench::fmu
