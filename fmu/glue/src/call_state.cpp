#include "aerowrench/fmu/call_state.hpp"

namespace aerowrench::fmu {

using S = CallState;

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
