// The per-variable rules of fmi2SetXXX (footnotes 1, 3 and 6 of the table in FMI 2.0
// Sec. 4.2.4) on the built FMUs: a literal table, written from the standard, of one variable of
// every kind the FMUs declare and whether fmi2SetXXX may set it in instantiated,
// initializationMode and stepComplete; each case on a fresh instance.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "state_machine.hpp"

namespace aerowrench::conformance {
namespace {

struct Expected {
  const char* fmu;
  const char* variable;
  const char* kind;
  bool instantiated, initialization_mode, step_complete;
};

// Inputs: always (1: they have a start value; 3 and 6: inputs). Fixed parameters with
// initial="exact": until initialisation ends (1, 3), not after (6: only tunable ones).
// Outputs, calculated parameters and the independent variable: never.
constexpr Expected kTable[] = {
    {"DronePlant", "thrust_cmd[1]", "Real input", true, true, true},
    {"DronePlant", "physics_step", "fixed Real parameter", true, true, false},
    {"DronePlant", "seed", "fixed Integer parameter", true, true, false},
    {"DronePlant", "fault_kind[1]", "fixed Integer parameter", true, true, false},
    {"DronePlant", "fault_start[4]", "fixed Real parameter", true, true, false},
    {"DronePlant", "wall_enabled", "fixed Boolean parameter", true, true, false},
    {"DronePlant", "design", "fixed String parameter", true, true, false},
    {"DronePlant", "packaged_design", "fixed Enumeration parameter", true, true, false},
    {"DronePlant", "p_W[1]", "Real output", false, false, false},
    {"DronePlant", "in_contact", "Boolean output", false, false, false},
    {"DronePlant", "rotor_health[1]", "Real output", false, false, false},
    {"DronePlant", "rotor_count", "calculated parameter", false, false, false},
    {"DronePlant", "design_fingerprint", "Integer output", false, false, false},
    {"DronePlant", "time", "independent", false, false, false},
    {"DroneController", "p_W[1]", "Real input", true, true, true},
    {"DroneController", "use_external_reference", "Boolean input", true, true, true},
    {"DroneController", "design_fingerprint", "Integer input", true, true, true},
    {"DroneController", "rotor_health[1]", "Real input", true, true, true},
    {"DroneController", "actuation_state", "Integer output", false, false, false},
    {"DroneController", "pose_kp_position[1]", "fixed Real parameter", true, true, false},
    {"DroneController", "design", "fixed String parameter", true, true, false},
    {"DroneController", "controller", "fixed Enumeration parameter", true, true, false},
    {"DroneController", "thrust_cmd[1]", "Real output", false, false, false},
    {"DroneController", "saturated", "Boolean output", false, false, false},
    {"DroneController", "rotor_count", "calculated parameter", false, false, false},
    {"DroneController", "time", "independent", false, false, false},
};

const cosim::ScalarVariable& named(const cosim::ModelDescription& md, const std::string& name) {
  for (const cosim::ScalarVariable& v : md.variables) {
    if (v.name == name) return v;
  }
  throw std::invalid_argument("no variable " + name);
}

class Settable : public ::testing::TestWithParam<std::string> {};

TEST_P(Settable, EveryKindOfVariableFollowsTheFootnotes) {
  for (const Expected& row : kTable) {
    if (row.fmu != GetParam()) continue;
    const BuiltFmu& fmu = BuiltFmu::get(row.fmu);
    const cosim::ScalarVariable& v = named(fmu.model(), row.variable);
    const std::pair<State, bool> cases[] = {{State::Instantiated, row.instantiated},
                                            {State::InitializationMode, row.initialization_mode},
                                            {State::StepComplete, row.step_complete}};
    for (const auto& [state, settable] : cases) {
      SCOPED_TRACE(std::string(row.fmu) + "." + row.variable + " (" + row.kind + ") in state " +
                   state_name(state));
      Component c(fmu, "settable");
      ASSERT_EQ(bring_to(c, state), "");
      const fmi2Status status = set_to_start(c, v);
      if (settable) {
        EXPECT_EQ(status, fmi2OK) << c.log_text();
      } else {
        EXPECT_EQ(status, fmi2Error);
        EXPECT_TRUE(c.logged(fmi2Error, {"'" + v.name + "'", state_name(state)})) << c.log_text();
      }
    }
  }
}

// The table covers every kind (type, causality, variability, initial) the FMUs declare.
TEST_P(Settable, TheTableHasEveryKindOfVariable) {
  const std::string& id = GetParam();
  const cosim::ModelDescription& md = BuiltFmu::get(id).model();
  for (const cosim::ScalarVariable& v : md.variables) {
    bool covered = false;
    for (const Expected& row : kTable) {
      if (row.fmu != id) continue;
      const cosim::ScalarVariable& r = named(md, row.variable);
      covered = covered || (r.type == v.type && r.causality == v.causality &&
                            r.variability == v.variability && r.initial == v.initial);
    }
    EXPECT_TRUE(covered) << id << "." << v.name << " is of a kind the table does not hold";
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltFmus, Settable, ::testing::Values("DronePlant", "DroneController"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace aerowrench::conformance
