// The per-variable rules of fmi2SetXXX (footnotes 1, 3 and 6 of the table in FMI 2.0
// Sec. 4.2.4) on the built FMUs: one variable of every kind (type, causality, variability,
// initial) in each state where fmi2SetXXX is allowed, each on a fresh instance.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "state_machine.hpp"

namespace aerowrench::conformance {
namespace {

std::vector<const cosim::ScalarVariable*> one_of_each_kind(const cosim::ModelDescription& md) {
  std::set<std::tuple<int, int, int, int>> seen;
  std::vector<const cosim::ScalarVariable*> picked;
  for (const cosim::ScalarVariable& v : md.variables) {
    const auto kind = std::make_tuple(static_cast<int>(v.type), static_cast<int>(v.causality),
                                      static_cast<int>(v.variability),
                                      static_cast<int>(v.initial));
    if (seen.insert(kind).second) picked.push_back(&v);
  }
  return picked;
}

class Settable : public ::testing::TestWithParam<std::string> {};

TEST_P(Settable, EveryKindOfVariableFollowsTheFootnotes) {
  const BuiltFmu& fmu = BuiltFmu::get(GetParam());
  const auto picked = one_of_each_kind(fmu.model());
  ASSERT_GE(picked.size(), 6u);
  for (const cosim::ScalarVariable* v : picked) {
    for (const State state :
         {State::Instantiated, State::InitializationMode, State::StepComplete}) {
      SCOPED_TRACE(v->name + " (" + cosim::to_string(v->causality) + ") in state " +
                   state_name(state));
      Component c(fmu, "settable");
      ASSERT_EQ(bring_to(c, state), "");
      const fmi2Status status = set_to_start(c, *v);
      if (settable_in(*v, state)) {
        EXPECT_EQ(status, fmi2OK) << c.log_text();
      } else {
        EXPECT_EQ(status, fmi2Error);
        EXPECT_TRUE(c.logged(fmi2Error, {"'" + v->name + "'", state_name(state)})) << c.log_text();
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltFmus, Settable, ::testing::Values("DronePlant", "DroneController"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace aerowrench::conformance
