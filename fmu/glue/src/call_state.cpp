#include "aerowrench/fmu/call_state.hpp"

namespace aerowrench::fmu {

namespace {
using S = CallState;
constexpr unsigned bit(S s) { return 1u << static_cast<unsigned>(s); }
// Rows of the table in FMI 2.0 Sec. 4.2.4 (columns stepInProgress and stepCanceled dropped).
constexpr unsigned kResettable = bit(S::Instantiated) | bit(S::InitializationMode) |
                                 bit(S::StepComplete) | bit(S::StepFailed) |
                                 bit(S::Terminated) | bit(S::Error);
constexpr unsigned kReadable = bit(S::InitializationMode) | bit(S::StepComplete) |
                               bit(S::StepFailed) | bit(S::Terminated) | bit(S::Error);
}  // namespace

bool allowed(Call call, CallState state) {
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

const char* state_name(CallState state) {
  switch (state) {
    case S::Instantiated: return "instantiated";
    case S::InitializationMode: return "initializationMode";
    case S::StepComplete: return "stepComplete";
    case S::StepFailed: return "stepFailed";
    case S::Terminated: return "terminated";
    case S::Error: return "error";
    case S::Fatal: return "fatal";
  }
  return "unknown";
}

}  // namespace aerowrench::fmu
