#include "model_description.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace aerowrench::cosim;

namespace {

const char* kXml = R"(<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}">
  <CoSimulation modelIdentifier="Mid" canHandleVariableCommunicationStepSize="true"
      canBeInstantiatedOnlyOncePerProcess="true"/>
  <ModelVariables>
    <ScalarVariable name="p" valueReference="7" causality="parameter" variability="fixed"><Real start="2.5"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="1" causality="input"><Integer start="3"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="yl" valueReference="3" causality="output"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="c" valueReference="4" variability="constant"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="s" valueReference="5" causality="parameter" variability="tunable" initial="approx"><String start="x"/></ScalarVariable>
    <ScalarVariable name="cp" valueReference="6" causality="calculatedParameter" variability="fixed"><Real/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>)";

}  // namespace

TEST(ModelDescription, ParsesVariablesCapabilitiesAndDefaultInitial) {
  const ModelDescription md = parse_model_description(kXml, "test");
  EXPECT_EQ(md.guid, "{g}");
  EXPECT_EQ(md.co_simulation.model_identifier, "Mid");
  EXPECT_TRUE(md.co_simulation.can_handle_variable_communication_step_size);
  EXPECT_TRUE(md.co_simulation.can_be_instantiated_only_once_per_process);
  EXPECT_FALSE(md.co_simulation.needs_execution_tool);
  ASSERT_EQ(md.variables.size(), 7u);
  const ScalarVariable* p = md.find("p");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->value_reference, 7u);
  EXPECT_EQ(p->type, VarType::Real);
  EXPECT_EQ(p->causality, Causality::Parameter);
  EXPECT_EQ(p->variability, Variability::Fixed);
  EXPECT_EQ(p->initial, Initial::Exact);
  EXPECT_EQ(*p->start, "2.5");
  EXPECT_EQ(md.find("u")->type, VarType::Integer);
  EXPECT_EQ(md.find("u")->variability, Variability::Continuous);
  // FMI 2.0 Sec. 2.2.7: an output without start is calculated, with start exact.
  EXPECT_EQ(md.find("y")->initial, Initial::Calculated);
  EXPECT_EQ(md.find("yl")->initial, Initial::Exact);
  EXPECT_EQ(md.find("s")->initial, Initial::Approx);
  EXPECT_EQ(md.find("cp")->initial, Initial::Calculated);
  EXPECT_EQ(md.find("nope"), nullptr);
}

TEST(ModelDescription, SettableBeforeInitialization) {
  const ModelDescription md = parse_model_description(kXml, "test");
  EXPECT_TRUE(settable_before_initialization(*md.find("p")));
  EXPECT_TRUE(settable_before_initialization(*md.find("u")));
  EXPECT_TRUE(settable_before_initialization(*md.find("s")));
  EXPECT_TRUE(settable_before_initialization(*md.find("yl")));
  EXPECT_FALSE(settable_before_initialization(*md.find("y")));
  EXPECT_FALSE(settable_before_initialization(*md.find("c")));
  EXPECT_FALSE(settable_before_initialization(*md.find("cp")));
}

TEST(ModelDescription, RejectsBadInputNamingTheCause) {
  auto message = [](const std::string& xml) {
    try {
      parse_model_description(xml, "file.xml");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("<fmiModelDescription fmiVersion=\"1.0\" guid=\"g\"/>").find("not 2.0"),
            std::string::npos);
  EXPECT_NE(message("<fmiModelDescription fmiVersion=\"2.0\" guid=\"g\"><ModelExchange "
                    "modelIdentifier=\"m\"/></fmiModelDescription>")
                .find("no CoSimulation"),
            std::string::npos);
  EXPECT_NE(
      message(
          "<fmiModelDescription fmiVersion=\"2.0\" guid=\"g\"><CoSimulation modelIdentifier=\"m\"/>"
          "<ModelVariables><ScalarVariable name=\"a\" valueReference=\"1\" "
          "causality=\"sideways\"><Real/></ScalarVariable>"
          "</ModelVariables></fmiModelDescription>")
          .find("unknown causality 'sideways'"),
      std::string::npos);
  EXPECT_NE(
      message(
          "<fmiModelDescription fmiVersion=\"2.0\" guid=\"g\"><CoSimulation modelIdentifier=\"m\"/>"
          "<ModelVariables><ScalarVariable name=\"a\"><Real/></ScalarVariable>"
          "</ModelVariables></fmiModelDescription>")
          .find("'a' has no valueReference"),
      std::string::npos);
  EXPECT_NE(message("<oops").find("file.xml: XML error"), std::string::npos);
}

// pugixml's as_uint() turns "abc" into 0; a bad valueReference must be an error instead.
TEST(ModelDescription, ValueReferenceMustBeAnUnsigned32BitInteger) {
  auto parse = [](const std::string& vr) {
    return parse_model_description(
        "<fmiModelDescription fmiVersion=\"2.0\" guid=\"g\"><CoSimulation modelIdentifier=\"m\"/>"
        "<ModelVariables><ScalarVariable name=\"a\" valueReference=\"" +
            vr +
            "\"><Real/></ScalarVariable>"
            "</ModelVariables></fmiModelDescription>",
        "file.xml");
  };
  EXPECT_EQ(parse("4294967295").variables.at(0).value_reference, 4294967295u);
  EXPECT_EQ(parse("17").variables.at(0).value_reference, 17u);
  for (const std::string bad : {"abc", "", "-1", "4294967296", "1.5", " 3", "3x", "+3"}) {
    try {
      parse(bad);
      ADD_FAILURE() << "valueReference '" << bad << "' was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("file.xml: variable 'a': valueReference '" + bad +
                                           "' is not an unsigned 32-bit integer"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(ModelDescription, UnitsFromTheTypeOrItsDeclaredTypeAndDescriptions) {
  const ModelDescription md = parse_model_description(R"(<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}">
  <CoSimulation modelIdentifier="Mid"/>
  <UnitDefinitions><Unit name="N"/><Unit name="rad/s"/></UnitDefinitions>
  <TypeDefinitions><SimpleType name="Speed"><Real unit="rad/s"/></SimpleType></TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="f" valueReference="1" description="force"><Real unit="N"/></ScalarVariable>
    <ScalarVariable name="w" valueReference="2"><Real declaredType="Speed"/></ScalarVariable>
    <ScalarVariable name="v" valueReference="3"><Real declaredType="Speed" unit="N"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="4"><Integer/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>)",
                                                      "test");
  EXPECT_EQ(md.find("f")->unit, "N");
  EXPECT_EQ(md.find("f")->description, "force");
  EXPECT_EQ(md.find("w")->unit, "rad/s");
  EXPECT_EQ(md.find("v")->unit, "N");  // the variable's own unit wins
  EXPECT_EQ(md.find("n")->unit, "");
  EXPECT_EQ(md.find("n")->description, "");
}

TEST(ModelDescription, ReadsTheDefaultExperiment) {
  EXPECT_FALSE(parse_model_description(kXml, "test").default_experiment.stop_time.has_value());
  std::string xml = kXml;
  const std::string at = "  <ModelVariables>";
  xml.insert(xml.find(at), "  <DefaultExperiment startTime=\"0.5\" stopTime=\"2\"/>\n");
  const DefaultExperiment e = parse_model_description(xml, "test").default_experiment;
  EXPECT_EQ(e.start_time, 0.5);
  EXPECT_EQ(e.stop_time, 2.0);
  EXPECT_FALSE(e.step_size.has_value());
  xml.replace(xml.find("stopTime=\"2\""), std::string("stopTime=\"2\"").size(), "stopTime=\"x\"");
  try {
    parse_model_description(xml, "test");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "test: DefaultExperiment stopTime 'x' is not a finite number");
  }
}
