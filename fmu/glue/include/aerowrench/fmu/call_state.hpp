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

namespace call_state_detail {
using S = CallState;
constexpr unsigned bit(S s) { return 1u << static_cast<unsigned>(s); }
// Rows of the table in FMI 2.0 Sec. 4.2.4 (columns stepInProgress and stepCanceled dropped).
constexpr unsigned kResettable = bit(S::Instantiated) | bit(S::InitializationMode) |
                                 bit(S::StepComplete) | bit(S::StepFailed) |
                                 bit(S::Terminated) | bit(S::Error);
constexpr unsigned kReadable = bit(S::InitializationMode) | bit(S::StepComplete) |
                               bit(S::StepFailed) | bit(S::Terminated) | bit(S::Error);
}  // namespace call_state_detail

// Whether the standard allows `call` in `state` (before the per-variable rules of fmi2SetXXX);
// inline: every fmi2 call checks it.
inline bool allowed(Call call, CallState state) {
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

const char* state_name(CallState state);

}  // namespace aerowrench::fmu
