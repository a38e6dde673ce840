// The co-simulation state machine of FMI 2.0 Sec. 4.2.4 as the standard prints it (Fig. 8,
// the table and its footnotes), written for these tests independently of the glue's
// fmu/glue/src/call_state.cpp, and the legal call sequences into each state.
#pragma once

#include <string>
#include <vector>

#include "built_fmu.hpp"

namespace aerowrench::conformance {

// The columns of the table (start/end omitted: no instance exists there).
enum class State {
  Instantiated,
  InitializationMode,
  StepComplete,
  StepInProgress,
  StepFailed,
  StepCanceled,
  Terminated,
  Error,
  Fatal
};

// The standard's name of the state ("stepComplete").
const char* state_name(State s);

// The states a master can drive these FMUs into. Not reachable: stepInProgress and
// stepCanceled (canRunAsynchronuously="false": fmi2DoStep never returns fmi2Pending),
// stepFailed (a failed fmi2DoStep returns fmi2Error, never fmi2Discard; checked on the way
// into `error`) and fatal (no call of a master corrupts these FMUs).
const std::vector<State>& reachable_states();

constexpr double kStep = 1e-3;  // communication step of the legal paths

// Drives a fresh instance into `s`: instantiated; + fmi2SetupExperiment(0) and
// fmi2EnterInitializationMode; + fmi2ExitInitializationMode and fmi2DoStep(0, kStep);
// + fmi2Terminate, or + fmi2DoStep at a wrong communication point (error). Returns "" or
// what went wrong.
std::string bring_to(Component& c, State s);

// Footnotes 1, 3 and 6 of the table: whether fmi2SetXXX may set `v` in `s`.
bool settable_in(const cosim::ScalarVariable& v, State s);
// Footnote 2: in initializationMode only outputs and calculated parameters (the initial
// unknowns of Sec. 2.2.8) may be read; in the other readable states every variable.
bool gettable_in(const cosim::ScalarVariable& v, State s);

// fmi2Set<type> of `v` to its start value (0 or "" when it has none).
fmi2Status set_to_start(Component& c, const cosim::ScalarVariable& v);

}  // namespace aerowrench::conformance
