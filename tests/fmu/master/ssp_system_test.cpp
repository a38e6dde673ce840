#include "ssp_system.hpp"
#include "error_text.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

using namespace aerowrench::cosim;

namespace {

std::string ssd(const std::string& system_body, const std::string& after_system = "") {
  return std::string(R"(<?xml version="1.0"?>
<ssd:SystemStructureDescription version="1.0" name="s"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="sys">)") +
         system_body + "</ssd:System>" + after_system + "</ssd:SystemStructureDescription>";
}

std::string binding(const std::string& parameters, const std::string& prefix = "") {
  return "<ssd:ParameterBindings><ssd:ParameterBinding" +
         (prefix.empty() ? std::string() : " prefix=\"" + prefix + "\"") +
         "><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" name=\"p\"><ssv:Parameters>" +
         parameters +
         "</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues>"
         "</ssd:ParameterBinding></ssd:ParameterBindings>";
}

const char* kElements = R"(<ssd:Elements>
  <ssd:Component name="plant" source="resources/p.fmu">
    <ssd:Connectors><ssd:Connector name="x" kind="output"/><ssd:Connector name="f" kind="input"/></ssd:Connectors>
    <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
      <ssv:ParameterSet version="1.0" name="c"><ssv:Parameters>
        <ssv:Parameter name="m"><ssv:Real value="2"/></ssv:Parameter>
        <ssv:Parameter name="design"><ssv:String value="a.json"/></ssv:Parameter>
      </ssv:Parameters></ssv:ParameterSet>
    </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
  </ssd:Component>
  <ssd:Component name="plant2" source="/abs/q.fmu"/>
</ssd:Elements>)";

std::string error_of(const std::string& xml) {
  return aerowrench::test::error_text<std::runtime_error>(
      [&] { parse_ssd(xml, "/base", "sys.ssd"); });
}

}  // namespace

TEST(SspSystem, ParsesComponentsConnectionsBindingsAndExperiment) {
  const std::string xml =
      ssd(binding(R"(<ssv:Parameter name="plant.m"><ssv:Real value="3"/></ssv:Parameter>
                 <ssv:Parameter name="plant2.n"><ssv:Integer value="4"/></ssv:Parameter>
                 <ssv:Parameter name="ghost.z"><ssv:Real value="1"/></ssv:Parameter>)") +
              kElements +
              R"(<ssd:Connections>
            <ssd:Connection startElement="plant" startConnector="x" endElement="plant2" endConnector="u">
              <ssd:Annotations><ssc:Annotation type="org.aerowrench.cosim">
                <aw:Connection xmlns:aw="urn:x" delay="0.02"/></ssc:Annotation></ssd:Annotations>
            </ssd:Connection>
            <ssd:Connection startElement="plant2" startConnector="y" endElement="plant" endConnector="f"/>
          </ssd:Connections>)",
          R"(<ssd:DefaultExperiment startTime="1" stopTime="26"><ssd:Annotations>
           <ssc:Annotation type="org.aerowrench.cosim"><aw:Master xmlns:aw="urn:x" stepSize="0.001" algorithm="jacobi"/></ssc:Annotation>
         </ssd:Annotations></ssd:DefaultExperiment>)");
  const SspSystem s = parse_ssd(xml, "/base", "sys.ssd");
  EXPECT_EQ(s.name, "sys");
  ASSERT_EQ(s.components.size(), 2u);
  EXPECT_EQ(s.components[0].source, std::filesystem::path("/base/resources/p.fmu"));
  EXPECT_EQ(s.components[1].source, std::filesystem::path("/abs/q.fmu"));
  ASSERT_EQ(s.components[0].connectors.size(), 2u);
  EXPECT_EQ(s.components[0].connectors[1].name, "f");
  EXPECT_EQ(s.components[0].connectors[1].kind, "input");
  ASSERT_EQ(s.connections.size(), 2u);
  EXPECT_EQ(s.connections[0].end_connector, "u");
  EXPECT_DOUBLE_EQ(*s.connections[0].delay_s, 0.02);
  EXPECT_FALSE(s.connections[1].delay_s.has_value());
  // Component-level first, then system-level (which wins when applied in order).
  ASSERT_EQ(s.parameters.size(), 4u);
  EXPECT_EQ(s.parameters[0].component, "plant");
  EXPECT_EQ(s.parameters[0].variable, "m");
  EXPECT_EQ(s.parameters[0].value, "2");
  EXPECT_EQ(s.parameters[1].type, "String");
  EXPECT_EQ(s.parameters[1].value, "a.json");
  EXPECT_EQ(s.parameters[2].variable, "m");
  EXPECT_EQ(s.parameters[2].value, "3");
  // "plant2.n" belongs to plant2, not to plant (longest component-name match).
  EXPECT_EQ(s.parameters[3].component, "plant2");
  EXPECT_EQ(s.parameters[3].variable, "n");
  EXPECT_EQ(s.parameters[3].type, "Integer");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("ghost.z"), std::string::npos);
  EXPECT_DOUBLE_EQ(*s.start_time, 1.0);
  EXPECT_DOUBLE_EQ(*s.stop_time, 26.0);
  EXPECT_DOUBLE_EQ(*s.step_size, 0.001);
  EXPECT_EQ(*s.algorithm, "jacobi");
}

TEST(SspSystem, BindingPrefixIsPrepended) {
  const std::string xml =
      ssd(binding(R"(<ssv:Parameter name="m"><ssv:Real value="5"/></ssv:Parameter>)", "plant.") +
          kElements);
  const SspSystem s = parse_ssd(xml, "/base", "sys.ssd");
  ASSERT_EQ(s.parameters.size(), 3u);
  EXPECT_EQ(s.parameters[2].component, "plant");
  EXPECT_EQ(s.parameters[2].variable, "m");
  EXPECT_EQ(s.parameters[2].value, "5");
  EXPECT_FALSE(s.stop_time.has_value());
  EXPECT_FALSE(s.step_size.has_value());
}

TEST(SspSystem, UnsupportedFeaturesAreErrorsNamingTheCause) {
  EXPECT_NE(error_of("<x/>").find("not ssd:SystemStructureDescription"), std::string::npos);
  EXPECT_NE(error_of(ssd("")).find("no components"), std::string::npos);
  EXPECT_NE(error_of(ssd("<ssd:Elements><ssd:System name=\"n\"/></ssd:Elements>")).find("nested"),
            std::string::npos);
  EXPECT_NE(
      error_of(ssd(std::string(kElements) +
                   "<ssd:Connections><ssd:Connection startConnector=\"a\" endElement=\"plant\" "
                   "endConnector=\"f\"/></ssd:Connections>"))
          .find("system connector"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          ssd(std::string(kElements) +
              "<ssd:Connections><ssd:Connection startElement=\"plant\" startConnector=\"x\" "
              "endElement=\"plant\" endConnector=\"f\"><ssc:LinearTransformation factor=\"2\"/>"
              "</ssd:Connection></ssd:Connections>"))
          .find("transformations are not supported"),
      std::string::npos);
  EXPECT_NE(error_of(ssd("<ssd:Elements><ssd:Component name=\"a\" source=\"a.fmu\"/>"
                         "<ssd:Component name=\"a\" source=\"b.fmu\"/></ssd:Elements>"))
                .find("two components are named 'a'"),
            std::string::npos);
  EXPECT_NE(
      error_of(ssd(std::string(kElements) +
                   "<ssd:Connections><ssd:Connection startElement=\"plant\" "
                   "startConnector=\"x\" endElement=\"plant2\" endConnector=\"u\"><ssd:Annotations>"
                   "<ssc:Annotation type=\"org.aerowrench.cosim\"><Connection delay=\"soon\"/>"
                   "</ssc:Annotation></ssd:Annotations></ssd:Connection></ssd:Connections>"))
          .find("'soon' is not a number"),
      std::string::npos);
}

TEST(SspSystem, LoadsTheTestSspArchive) {
  const LoadedSystem loaded = load_system(AW_TEST_SSP);
  ASSERT_TRUE(loaded.unzipped);
  ASSERT_EQ(loaded.system.components.size(), 2u);
  EXPECT_TRUE(std::filesystem::is_regular_file(loaded.system.components[0].source));
  EXPECT_DOUBLE_EQ(*loaded.system.step_size, 0.01);
  EXPECT_THROW(load_system("/nonexistent.ssp"), std::runtime_error);
}

namespace {

std::string bound_to(const std::string& source) {
  return ssd(std::string("<ssd:Elements><ssd:Component name=\"a\" source=\"a.fmu\">"
                         "<ssd:ParameterBindings><ssd:ParameterBinding source=\"") +
             source + "\"/></ssd:ParameterBindings></ssd:Component></ssd:Elements>");
}

std::string error_in(const std::string& xml, const std::filesystem::path& folder) {
  return aerowrench::test::error_text<std::runtime_error>(
      [&] { parse_ssd(xml, folder, "sys.ssd"); });
}

}  // namespace

// An .ssv source is read only when it is a regular file of at most 64 MiB (fuzz input
// crash-ssd-ssv-dev-zero.ssd read /dev/zero until out of memory).
TEST(SspSystem, ParameterSourceMustBeASmallRegularFile) {
  EXPECT_NE(error_of(bound_to("/dev/zero")).find("/dev/zero is not a regular file"),
            std::string::npos);
  TempDir dir;
  std::filesystem::create_directory(dir.path() / "folder.ssv");
  EXPECT_NE(error_in(bound_to("folder.ssv"), dir.path()).find("folder.ssv is not a regular file"),
            std::string::npos);
  const std::filesystem::path big = dir.path() / "big.ssv";
  std::ofstream(big).put('<');
  std::filesystem::resize_file(big, kMaxTextBytes + 1);  // sparse: no 64 MiB written
  EXPECT_NE(error_in(bound_to("big.ssv"), dir.path())
                .find((dir.path() / "big.ssv").string() +
                      " has 67108865 bytes, more than 67108864 (64 MiB)"),
            std::string::npos);
  std::ofstream(dir.path() / "ok.ssv")
      << "<ssv:ParameterSet "
         "xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" "
         "version=\"1.0\" name=\"p\"><ssv:Parameters><ssv:Parameter name=\"k\"><ssv:Real "
         "value=\"2.5\"/>"
         "</ssv:Parameter></ssv:Parameters></ssv:ParameterSet>";
  const SspSystem s = parse_ssd(bound_to("ok.ssv"), dir.path(), "sys.ssd");
  ASSERT_EQ(s.parameters.size(), 1u);
  EXPECT_EQ(s.parameters[0].variable, "k");
  EXPECT_EQ(s.parameters[0].value, "2.5");
}

TEST(SspSystem, NumbersMustBeFinite) {
  const auto delayed = [](const std::string& delay) {
    return ssd(std::string(kElements) +
               "<ssd:Connections><ssd:Connection startElement=\"plant\" "
               "startConnector=\"x\" endElement=\"plant2\" endConnector=\"u\"><ssd:Annotations>"
               "<ssc:Annotation type=\"org.aerowrench.cosim\"><Connection delay=\"" +
               delay +
               "\"/></ssc:Annotation></ssd:Annotations></ssd:Connection></ssd:Connections>");
  };
  for (const std::string bad : {"nan", "NAN", "inf", "-inf", "infinity"}) {
    EXPECT_NE(error_of(delayed(bad)).find("delay: '" + bad + "' is not finite"), std::string::npos)
        << bad;
  }
  EXPECT_NE(error_of(delayed("1e999")).find("'1e999' is not a number"), std::string::npos);
  EXPECT_DOUBLE_EQ(*parse_ssd(delayed("0.25"), "/base", "sys.ssd").connections.at(0).delay_s, 0.25);
  EXPECT_NE(error_of(ssd(kElements, "<ssd:DefaultExperiment stopTime=\"inf\"/>"))
                .find("DefaultExperiment stopTime: 'inf' is not finite"),
            std::string::npos);
}
