// The FMI vocabulary (fmu/fmi2/include/aerowrench/fmi2): names against the XML schema's words,
// the defaults of Sec. 2.2.7 and the settable rule of Sec. 4.2.4, each written out here by hand
// from the standard.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "aerowrench/fmi2/call_state.hpp"
#include "aerowrench/fmi2/number_format.hpp"
#include "aerowrench/fmi2/status.hpp"
#include "aerowrench/fmi2/variable.hpp"

namespace aerowrench::fmi2 {
namespace {

TEST(Vocabulary, NamesAreTheSchemaWordsAndParseBack) {
  EXPECT_STREQ(type_name(VarType::Enumeration), "Enumeration");
  EXPECT_STREQ(causality_name(Causality::CalculatedParameter), "calculatedParameter");
  EXPECT_STREQ(variability_name(Variability::Tunable), "tunable");
  EXPECT_STREQ(initial_name(Initial::Approx), "approx");
  for (const Causality c : kCausalities) EXPECT_EQ(parse_causality(causality_name(c)), c);
  for (const Variability v : kVariabilities) {
    EXPECT_EQ(parse_variability(variability_name(v)), v);
  }
  for (const Initial i : kInitials) EXPECT_EQ(parse_initial(initial_name(i)), i);
  EXPECT_FALSE(parse_causality("Output"));  // the schema's words are case-sensitive
  EXPECT_FALSE(parse_variability(""));
  EXPECT_FALSE(parse_initial(""));  // an absent attribute is not a value
  static_assert(*parse_causality("input") == Causality::Input, "usable at compile time");
}

TEST(Vocabulary, DefaultInitialFollowsTheTableOfSection2_2_7) {
  using C = Causality;
  using V = Variability;
  EXPECT_EQ(default_initial(C::Parameter, V::Fixed, true), Initial::Exact);
  EXPECT_EQ(default_initial(C::CalculatedParameter, V::Fixed, false), Initial::Calculated);
  EXPECT_EQ(default_initial(C::Input, V::Continuous, true), Initial::None);
  EXPECT_EQ(default_initial(C::Independent, V::Continuous, false), Initial::None);
  EXPECT_EQ(default_initial(C::Output, V::Continuous, false), Initial::Calculated);
  EXPECT_EQ(default_initial(C::Output, V::Discrete, true), Initial::Exact);
  EXPECT_EQ(default_initial(C::Local, V::Constant, true), Initial::Exact);
  EXPECT_EQ(kDefaultCausality, C::Local);
  EXPECT_EQ(kDefaultVariability, V::Continuous);
}

TEST(Vocabulary, SettableFollowsTheFootnotesOfSection4_2_4) {
  using C = Causality;
  using V = Variability;
  using I = Initial;
  using S = CallState;
  // Before initialisation: inputs and variables with a start value, never constants.
  EXPECT_TRUE(settable(C::Input, V::Continuous, I::None, S::Instantiated));
  EXPECT_TRUE(settable(C::Parameter, V::Fixed, I::Exact, S::Instantiated));
  EXPECT_TRUE(settable(C::Output, V::Continuous, I::Approx, S::Instantiated));
  EXPECT_FALSE(settable(C::Output, V::Continuous, I::Calculated, S::Instantiated));
  EXPECT_FALSE(settable(C::Output, V::Constant, I::Exact, S::Instantiated));
  // In initialisation mode: exact ones and inputs, not approx ones.
  EXPECT_TRUE(settable(C::Parameter, V::Fixed, I::Exact, S::InitializationMode));
  EXPECT_TRUE(settable(C::Input, V::Continuous, I::None, S::InitializationMode));
  EXPECT_FALSE(settable(C::Output, V::Continuous, I::Approx, S::InitializationMode));
  // While stepping: inputs and tunable parameters only.
  EXPECT_TRUE(settable(C::Input, V::Discrete, I::None, S::StepComplete));
  EXPECT_TRUE(settable(C::Parameter, V::Tunable, I::Exact, S::StepComplete));
  EXPECT_FALSE(settable(C::Parameter, V::Fixed, I::Exact, S::StepComplete));
  for (const S s : {S::StepFailed, S::Terminated, S::Error, S::Fatal}) {
    EXPECT_FALSE(settable(C::Input, V::Continuous, I::None, s)) << state_name(s);
  }
}

TEST(Vocabulary, StatusAndStateNames) {
  EXPECT_STREQ(status_name(fmi2Pending), "fmi2Pending");
  EXPECT_STREQ(state_name(CallState::InitializationMode), "initializationMode");
  EXPECT_TRUE(failed(fmi2Error));
  EXPECT_FALSE(failed(fmi2Discard));
}

TEST(Vocabulary, NumbersAreTheShortestTextThatReadsBack) {
  EXPECT_EQ(number_text(2147483647.0), "2147483647");
  EXPECT_EQ(number_text(0.1), "0.1");
  EXPECT_EQ(number_text(-1e-300), "-1e-300");
  EXPECT_EQ(number_text(std::numeric_limits<double>::infinity()), "inf");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(number_text(third)), third);
  std::string text = "x=";
  append_number(text, 2.5);
  EXPECT_EQ(text, "x=2.5");
}

}  // namespace
}  // namespace aerowrench::fmi2
