#include "start_value.hpp"
#include "error_text.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace aerowrench::cosim;

namespace {

const char* kXml =
    R"(<fmiModelDescription fmiVersion="2.0" guid="g"><CoSimulation modelIdentifier="m"/>
<ModelVariables>
  <ScalarVariable name="r" valueReference="1" causality="parameter" variability="fixed"><Real start="0"/></ScalarVariable>
  <ScalarVariable name="i" valueReference="2" causality="parameter" variability="fixed"><Integer start="0"/></ScalarVariable>
  <ScalarVariable name="b" valueReference="3" causality="parameter" variability="fixed"><Boolean start="false"/></ScalarVariable>
  <ScalarVariable name="s" valueReference="4" causality="parameter" variability="fixed"><String start=""/></ScalarVariable>
  <ScalarVariable name="y" valueReference="5" causality="output"><Real/></ScalarVariable>
</ModelVariables></fmiModelDescription>)";

std::string error_of(const ModelDescription& md, const std::string& var, const std::string& text) {
  return aerowrench::test::error_text<std::invalid_argument>(
      [&] { parse_start_value(md, "c", var, text, "--set"); });
}

}  // namespace

TEST(StartValue, ParsesByTheVariablesType) {
  const ModelDescription md = parse_model_description(kXml, "t");
  const StartValue r = parse_start_value(md, "c", "r", "-2.5e-3", "--set");
  EXPECT_EQ(r.vr, 1u);
  EXPECT_EQ(r.type, VarType::Real);
  EXPECT_EQ(r.number, -2.5e-3);
  EXPECT_EQ(parse_start_value(md, "c", "i", "-42", "--set").number, -42.0);
  EXPECT_EQ(parse_start_value(md, "c", "b", "true", "--set").number, 1.0);
  EXPECT_EQ(parse_start_value(md, "c", "b", "0", "--set").number, 0.0);
  EXPECT_EQ(parse_start_value(md, "c", "s", "designs/a b.json", "--set").text, "designs/a b.json");
}

TEST(StartValue, RejectsBadValuesNamingTheCause) {
  const ModelDescription md = parse_model_description(kXml, "t");
  EXPECT_EQ(error_of(md, "r", "1.5x"), "--set: '1.5x' is not a valid Real for c.r");
  EXPECT_EQ(error_of(md, "r", "nan"), "--set: 'nan' is not a valid Real for c.r");
  EXPECT_EQ(error_of(md, "i", "1.5"), "--set: '1.5' is not a valid Integer for c.i");
  EXPECT_EQ(error_of(md, "i", "99999999999"),
            "--set: '99999999999' is not a valid Integer for c.i");
  EXPECT_EQ(error_of(md, "b", "yes"), "--set: 'yes' is not a valid Boolean for c.b");
  EXPECT_EQ(error_of(md, "q", "1"), "--set: component 'c' has no variable 'q'");
  EXPECT_NE(error_of(md, "y", "1").find("c.y (causality output) cannot be set"), std::string::npos);
}

namespace {

const char* kEnumerationXml =
    R"(<fmiModelDescription fmiVersion="2.0" guid="g"><CoSimulation modelIdentifier="m"/>
<TypeDefinitions><SimpleType name="Mode"><Enumeration>
  <Item name="slow" value="1"/><Item name="fast" value="4"/>
</Enumeration></SimpleType></TypeDefinitions>
<ModelVariables>
  <ScalarVariable name="e" valueReference="6" causality="parameter" variability="fixed"><Enumeration declaredType="Mode" start="1"/></ScalarVariable>
</ModelVariables></fmiModelDescription>)";

}  // namespace

TEST(StartValue, AnEnumerationTakesAnItemsNameOrValue) {
  const ModelDescription md = parse_model_description(kEnumerationXml, "t");
  const StartValue fast = parse_start_value(md, "c", "e", "fast", "--set");
  EXPECT_EQ(fast.type, VarType::Enumeration);
  EXPECT_EQ(fast.number, 4.0);
  EXPECT_EQ(parse_start_value(md, "c", "e", "4", "--set").number, 4.0);
  EXPECT_EQ(parse_start_value(md, "c", "e", "slow", "--set").number, 1.0);
  for (const char* bad : {"2", "Fast", "", "fast ", "4.0", "-2147483648"}) {
    EXPECT_EQ(error_of(md, "e", bad), std::string("--set: '") + bad +
                                          "' is not a valid Enumeration for c.e: not one of its "
                                          "items (1 slow, 4 fast)");
  }
}

TEST(StartValue, AnEnumerationOfAnUndeclaredTypeIsRefusedWhenRead) {
  std::string xml = kEnumerationXml;
  xml.replace(xml.find("declaredType=\"Mode\""), 19, "declaredType=\"Gear\"");
  const std::string error = aerowrench::test::error_text<std::runtime_error>(
      [&] { parse_model_description(xml, "t.xml"); });
  EXPECT_EQ(error, "t.xml: variable 'e' declares no known Enumeration type");
}
