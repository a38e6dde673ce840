#include "state_machine.hpp"

namespace aerowrench::conformance {

namespace {

using cosim::Causality;
using cosim::Initial;
using cosim::Variability;

std::string expect(Component& c, const char* call, fmi2Status got, fmi2Status wanted) {
  if (got == wanted) return "";
  return std::string(call) + " returned " + std::to_string(got) + ", expected " +
         std::to_string(wanted) + "\n" + c.log_text();
}

}  // namespace

const char* state_name(State s) {
  switch (s) {
    case State::Instantiated: return "instantiated";
    case State::InitializationMode: return "initializationMode";
    case State::StepComplete: return "stepComplete";
    case State::StepInProgress: return "stepInProgress";
    case State::StepFailed: return "stepFailed";
    case State::StepCanceled: return "stepCanceled";
    case State::Terminated: return "terminated";
    case State::Error: return "error";
    case State::Fatal: return "fatal";
  }
  return "?";
}

const std::vector<State>& reachable_states() {
  static const std::vector<State> states = {State::Instantiated, State::InitializationMode,
                                            State::StepComplete, State::Terminated, State::Error};
  return states;
}

std::string bring_to(Component& c, State s) {
  const Fmi2& f = c.fmi2();
  const fmi2Component x = c.get();
  std::string e;
  if (s == State::Instantiated) return e;
  e += expect(c, "fmi2SetupExperiment",
              f.fmi2SetupExperiment(x, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
  e += expect(c, "fmi2EnterInitializationMode", f.fmi2EnterInitializationMode(x), fmi2OK);
  if (s == State::InitializationMode || !e.empty()) return e;
  e += expect(c, "fmi2ExitInitializationMode", f.fmi2ExitInitializationMode(x), fmi2OK);
  e += expect(c, "fmi2DoStep", f.fmi2DoStep(x, 0.0, kStep, fmi2True), fmi2OK);
  if (s == State::Terminated) e += expect(c, "fmi2Terminate", f.fmi2Terminate(x), fmi2OK);
  if (s == State::Error) {
    e += expect(c, "fmi2DoStep at a wrong time", f.fmi2DoStep(x, 0.5, kStep, fmi2True), fmi2Error);
  }
  c.clear_log();
  return e;
}

bool settable_in(const cosim::ScalarVariable& v, State s) {
  const bool input = v.causality == Causality::Input;
  const bool variable = v.variability != Variability::Constant;
  switch (s) {
    case State::Instantiated:  // footnote 1; inputs carry a start value too (Sec. 2.2.7)
      return variable && (v.initial == Initial::Exact || v.initial == Initial::Approx || input);
    case State::InitializationMode:  // footnote 3
      return (variable && v.initial == Initial::Exact) || input;
    case State::StepComplete:  // footnote 6
      return input ||
             (v.causality == Causality::Parameter && v.variability == Variability::Tunable);
    default: return false;
  }
}

bool gettable_in(const cosim::ScalarVariable& v, State s) {
  switch (s) {
    case State::Instantiated:
    case State::StepInProgress:
    case State::Fatal: return false;
    case State::InitializationMode:
      return v.causality == Causality::Output || v.causality == Causality::CalculatedParameter;
    default: return true;
  }
}

fmi2Status set_to_start(Component& c, const cosim::ScalarVariable& v) {
  const Fmi2& f = c.fmi2();
  const fmi2ValueReference vr = v.value_reference;
  const std::string start = v.start.value_or(v.type == cosim::VarType::String ? "" : "0");
  switch (v.type) {
    case cosim::VarType::Real: {
      const fmi2Real x = std::stod(start);
      return f.fmi2SetReal(c.get(), &vr, 1, &x);
    }
    case cosim::VarType::Integer:
    case cosim::VarType::Enumeration: {
      const fmi2Integer x = std::stoi(start);
      return f.fmi2SetInteger(c.get(), &vr, 1, &x);
    }
    case cosim::VarType::Boolean: {
      const fmi2Boolean x = start == "true" || start == "1";
      return f.fmi2SetBoolean(c.get(), &vr, 1, &x);
    }
    case cosim::VarType::String: {
      const fmi2String x = start.c_str();
      return f.fmi2SetString(c.get(), &vr, 1, &x);
    }
  }
  return fmi2Fatal;
}

}  // namespace aerowrench::conformance
