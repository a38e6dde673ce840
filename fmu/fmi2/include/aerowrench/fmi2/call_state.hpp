// The co-simulation call-sequence state machine (FMI 2.0 Sec. 4.2.4, Fig. 8 and its table)
// and the rule that says which variables fmi2SetXXX may set in which state. Asynchronous
// stepping is not supported, so stepInProgress and stepCanceled never occur.
#pragma once

#include "aerowrench/fmi2/variable.hpp"

namespace aerowrench::fmi2 {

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

namespace call_state_detail {
using S = CallState;
constexpr unsigned bit(S s) { return 1u << static_cast<unsigned>(s); }
// Rows of the table in FMI 2.0 Sec. 4.2.4 (columns stepInProgress and stepCanceled dropped).
constexpr unsigned kResettable = bit(S::Instantiated) | bit(S::InitializationMode) |
                                 bit(S::StepComplete) | bit(S::StepFailed) | bit(S::Terminated) |
                                 bit(S::Error);
constexpr unsigned kReadable = bit(S::InitializationMode) | bit(S::StepComplete) |
                               bit(S::StepFailed) | bit(S::Terminated) | bit(S::Error);
}  // namespace call_state_detail

// Whether the standard allows `call` in `state` (before the per-variable rule of settable());
// inline: every fmi2 call checks it.
constexpr bool allowed(Call call, CallState state) {
  using namespace call_state_detail;
  unsigned mask = 0;
  switch (call) {
    case Call::SetDebugLogging:
    case Call::FreeInstance:
    case Call::Reset:
    case Call::FMUstate: mask = kResettable; break;
    case Call::SetupExperiment:
    case Call::EnterInitializationMode: mask = bit(S::Instantiated); break;
    case Call::ExitInitializationMode: mask = bit(S::InitializationMode); break;
    case Call::Terminate: mask = bit(S::StepComplete) | bit(S::StepFailed); break;
    case Call::Get:
    case Call::GetDirectionalDerivative: mask = kReadable; break;
    case Call::Set:
    case Call::SetRealInputDerivatives:
      mask = bit(S::Instantiated) | bit(S::InitializationMode) | bit(S::StepComplete);
      break;
    case Call::GetRealOutputDerivatives:
      mask = bit(S::StepComplete) | bit(S::StepFailed) | bit(S::Terminated) | bit(S::Error);
      break;
    case Call::DoStep: mask = bit(S::StepComplete); break;
    case Call::CancelStep: mask = 0; break;  // only in stepInProgress
    case Call::GetStatus:
      mask = bit(S::StepComplete) | bit(S::StepFailed) | bit(S::Terminated);
      break;
  }
  return (mask & bit(state)) != 0;
}

// Whether fmi2SetXXX may set a variable in `state`: footnotes 1, 3 and 6 of the table in
// Sec. 4.2.4. Before initialisation (Instantiated): not constant, and an input or a variable
// with a start value (initial exact or approx); in initialisation mode: exact or an input;
// while stepping: inputs and tunable parameters.
constexpr bool settable(Causality causality, Variability variability, Initial initial,
                        CallState state) {
  const bool input = causality == Causality::Input;
  switch (state) {
    case CallState::Instantiated:
      return variability != Variability::Constant &&
             (input || initial == Initial::Exact || initial == Initial::Approx);
    case CallState::InitializationMode:
      return input || (variability != Variability::Constant && initial == Initial::Exact);
    case CallState::StepComplete:
      return input || (causality == Causality::Parameter && variability == Variability::Tunable);
    default: return false;
  }
}

// The state's name as in Fig. 8 of the standard.
constexpr const char* state_name(CallState state) {
  switch (state) {
    case CallState::Instantiated: return "instantiated";
    case CallState::InitializationMode: return "initializationMode";
    case CallState::StepComplete: return "stepComplete";
    case CallState::StepFailed: return "stepFailed";
    case CallState::Terminated: return "terminated";
    case CallState::Error: return "error";
    case CallState::Fatal: return "fatal";
  }
  return "unknown";
}

}  // namespace aerowrench::fmi2
