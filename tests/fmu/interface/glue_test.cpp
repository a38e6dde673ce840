// Unit tests of the generic FMU glue (fmu/glue), the exported fmi2 functions driven through
// a fake model (fake_model.cpp, FakeModel.xml).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "aerowrench/fmu/call_state.hpp"
#include "aerowrench/fmu/logger.hpp"
#include "aerowrench/fmu/real_arrays.hpp"
#include "aerowrench/fmu/value_tables.hpp"
#include "aerowrench/fmu/resource_uri.hpp"
#include "aerowrench/fmu/state_buffer.hpp"
#include "aerowrench/fmu/status.hpp"
#include "FakeModel_variables.hpp"
#include "fmi2Functions.h"

namespace aerowrench::fmu {
namespace {

std::vector<std::string> g_log;  // messages seen by the test logger (tests run serially)

void test_logger(fmi2ComponentEnvironment, fmi2String, fmi2Status status, fmi2String category,
                 fmi2String message, ...) {
  g_log.push_back(std::to_string(status) + " " + category + " " + message);
}

bool logged(const std::string& fragment) {
  for (const auto& m : g_log)
    if (m.find(fragment) != std::string::npos) return true;
  return false;
}

TEST(ResourceUri, AcceptsTheCommonForms) {
  EXPECT_EQ(resource_directory("file:///tmp/a%20b/resources"), "/tmp/a b/resources");
  EXPECT_EQ(resource_directory("file:///tmp/a%20b/resources/"), "/tmp/a b/resources");
  EXPECT_EQ(resource_directory("file:/tmp/x/"), "/tmp/x");
  EXPECT_EQ(resource_directory("file:/tmp/x"), "/tmp/x");
  EXPECT_EQ(resource_directory("file://localhost/tmp/x"), "/tmp/x");
  EXPECT_EQ(resource_directory("FILE:///x//"), "/x");
  EXPECT_EQ(resource_directory("file:///caf%C3%a9"), "/caf\xC3\xA9");
  EXPECT_EQ(resource_directory("file:///"), "/");
}

TEST(ResourceUri, RefusesWithTheReason) {
  const std::vector<std::pair<const char*, const char*>> bad = {
      {"", "empty"},
      {"http://host/x", "file: scheme"},
      {"/tmp/x", "file: scheme"},
      {"file://host/x", "not local"},
      {"file:x", "absolute"},
      {"file://", "absolute"},
      {"file:///a%2", "truncated"},
      {"file:///a%zz", "bad percent"},
      {"file:///a%00b", "bad percent"},
      {"file:///a?b", "query"}};
  for (const auto& [uri, reason] : bad) {
    try {
      resource_directory(uri);
      ADD_FAILURE() << uri;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << uri << ": " << e.what();
    }
  }
  EXPECT_THROW(resource_directory(nullptr), std::invalid_argument);
}

TEST(Status, RanksBySeverity) {
  EXPECT_LT(severity(fmi2OK), severity(fmi2Warning));
  EXPECT_EQ(severity(fmi2Pending), severity(fmi2Warning));  // not an outcome of a finished call
  EXPECT_LT(severity(fmi2Warning), severity(fmi2Discard));
  EXPECT_LT(severity(fmi2Discard), severity(fmi2Error));
  EXPECT_LT(severity(fmi2Error), severity(fmi2Fatal));
  for (const fmi2Status s : {fmi2OK, fmi2Warning, fmi2Discard, fmi2Pending}) EXPECT_FALSE(failed(s)) << s;
  EXPECT_TRUE(failed(fmi2Error));
  EXPECT_TRUE(failed(fmi2Fatal));
  EXPECT_STREQ(status_name(fmi2Discard), "fmi2Discard");
}

TEST(CallState, FollowsTheTableOfSection4_2_4) {
  using S = CallState;
  const S all[] = {S::Instantiated, S::InitializationMode, S::StepComplete, S::StepFailed,
                   S::Terminated, S::Error, S::Fatal};
  auto states = [&](Call c) {
    std::string s;
    for (S st : all) s += allowed(c, st) ? '1' : '0';
    return s;
  };
  // Columns: instantiated, initializationMode, stepComplete, stepFailed, terminated, error, fatal.
  EXPECT_EQ(states(Call::DoStep), "0010000");
  EXPECT_EQ(states(Call::Set), "1110000");
  EXPECT_EQ(states(Call::Get), "0111110");
  EXPECT_EQ(states(Call::Reset), "1111110");
  EXPECT_EQ(states(Call::FreeInstance), "1111110");
  EXPECT_EQ(states(Call::FMUstate), "1111110");
  EXPECT_EQ(states(Call::SetupExperiment), "1000000");
  EXPECT_EQ(states(Call::EnterInitializationMode), "1000000");
  EXPECT_EQ(states(Call::ExitInitializationMode), "0100000");
  EXPECT_EQ(states(Call::Terminate), "0011000");
  EXPECT_EQ(states(Call::GetStatus), "0011100");
  EXPECT_EQ(states(Call::GetRealOutputDerivatives), "0011110");
  EXPECT_EQ(states(Call::CancelStep), "0000000");
  EXPECT_STREQ(state_name(S::StepComplete), "stepComplete");
}

// A stand-in with the (w, x, y, z) constructor of Eigen::Quaterniond.
struct Wxyz {
  Wxyz(double w_, double x_, double y_, double z_) : v{w_, x_, y_, z_} {}
  std::array<double, 4> v;
};

TEST(RealArrays, VectorsAndQuaternionsFollowTheValueReferences) {
  ValueStore values(FakeModel::kModelInfo);
  values.set_real(7, 1.5);
  values.set_real(8, -2.25);
  std::array<double, 2> y{};
  get_reals(values, FakeModel::vr::y, y);
  EXPECT_EQ(y, (std::array<double, 2>{1.5, -2.25}));
  values.set_real(0, -0.5);
  values.set_real(2, 0.75);
  constexpr fmi2ValueReference q_refs[4] = {8, 0, 7, 2};  // w -> y[2], x -> x, y -> y[1], z -> offset
  EXPECT_EQ(get_quaternion<Wxyz>(values, q_refs).v, (std::array<double, 4>{-2.25, -0.5, 1.5, 0.75}));
}

TEST(ValueTables, PairEachValueReferenceWithItsAddress) {
  const std::array<double, 2> y{1.5, -2.25};
  const std::array<double, 4> xyzw{0.25, -0.5, 0.125, 0.75};  // Eigen's coefficient order
  const double offset = 3.0;
  constexpr fmi2ValueReference q_refs[4] = {8, 0, 7, 2};      // (w, x, y, z)
  OutputTable out;
  out.add(FakeModel::vr::y, y.data());
  out.add(2, &offset);
  out.add_wxyz(q_refs, xyzw.data());
  ASSERT_EQ(out.size(), 7u);
  const std::vector<std::pair<fmi2ValueReference, const double*>> expected = {
      {7, &y[0]}, {8, &y[1]}, {2, &offset}, {8, &xyzw[3]}, {0, &xyzw[0]}, {7, &xyzw[1]}, {2, &xyzw[2]}};
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(out.entries()[i].vr, expected[i].first) << i;
    EXPECT_EQ(out.entries()[i].source, expected[i].second) << i;
  }

  ValueStore values(FakeModel::kModelInfo);
  values.set_real(7, -0.5);
  values.set_real(8, 0.75);
  values.set_real(0, 0.25);
  values.set_real(2, 0.125);
  std::array<double, 2> y_in{};
  std::array<double, 4> q_in{};
  InputTable in;
  in.add(FakeModel::vr::y, y_in.data());
  in.add_wxyz(q_refs, q_in.data());
  EXPECT_EQ(in.size(), 6u);
  in.read(values);
  EXPECT_EQ(y_in, (std::array<double, 2>{-0.5, 0.75}));
  EXPECT_EQ(q_in, xyzw);
  values.set_real(7, 9.0);  // a table reads the store as it is when read() runs
  in.read(values);
  EXPECT_EQ(y_in[0], 9.0);
}

TEST(StateBuffer, RoundTripsAndDetectsTruncation) {
  StateWriter w;
  w.put(42);
  w.put(-1.5);
  w.put_string("a%b");
  w.put_doubles({1.0, 2.0, 3.0});
  StateReader r(w.bytes().data(), w.bytes().size());
  EXPECT_EQ(r.get<int>(), 42);
  EXPECT_EQ(r.get<double>(), -1.5);
  EXPECT_EQ(r.get_string(), "a%b");
  EXPECT_EQ(r.get_doubles(), (std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_TRUE(r.at_end());
  StateReader short_reader(w.bytes().data(), w.bytes().size() - 1);
  short_reader.get<int>();
  short_reader.get<double>();
  short_reader.get_string();
  EXPECT_THROW(short_reader.get_doubles(), std::runtime_error);
}

TEST(Logger, CategoriesEscapingAndErrorsAlwaysForwarded) {
  g_log.clear();
  Logger off(test_logger, nullptr, "i", false);
  off.log(fmi2OK, LogCategory::Events, "hidden");
  off.log(fmi2Error, LogCategory::Error, "100% broken");
  ASSERT_EQ(g_log.size(), 1u);
  EXPECT_EQ(g_log[0], "3 logStatusError 100%% broken");
  const fmi2String names[] = {"logEvents", "noSuchCategory"};
  std::string unknown;
  EXPECT_FALSE(off.set_categories(true, 2, names, &unknown));
  EXPECT_EQ(unknown, "noSuchCategory");
  EXPECT_TRUE(off.enabled(LogCategory::Events));
  EXPECT_FALSE(off.enabled(LogCategory::Calls));
  EXPECT_TRUE(off.set_categories(true, 0, nullptr, &unknown));
  EXPECT_TRUE(off.enabled(LogCategory::Calls));
  EXPECT_TRUE(off.set_categories(false, 0, nullptr, &unknown));
  EXPECT_FALSE(off.enabled(LogCategory::Warning));
}

// --- the exported functions with the fake model ---------------------------------------------

constexpr fmi2ValueReference kX = 0, kGain = 1, kOffset = 2, kLabel = 3, kCount = 4,
                             kEnabled = 5, kY1 = 7, kY2 = 8, kTime = 9;

class Fmi2Api : public ::testing::Test {
 protected:
  void SetUp() override {
    g_log.clear();
    c_ = fmi2Instantiate("fake", fmi2CoSimulation, "{fake-model-guid}", "file:///tmp/",
                         &callbacks_, fmi2False, fmi2False);
    ASSERT_NE(c_, nullptr);
  }
  void TearDown() override { fmi2FreeInstance(c_); }
  void initialise() {
    ASSERT_EQ(fmi2SetupExperiment(c_, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
    ASSERT_EQ(fmi2EnterInitializationMode(c_), fmi2OK);
    ASSERT_EQ(fmi2ExitInitializationMode(c_), fmi2OK);
  }
  double get(fmi2ValueReference vr) {
    double v = std::nan("");
    EXPECT_EQ(fmi2GetReal(c_, &vr, 1, &v), fmi2OK);
    return v;
  }
  fmi2Status set(fmi2ValueReference vr, double v) { return fmi2SetReal(c_, &vr, 1, &v); }

  fmi2CallbackFunctions callbacks_ = {test_logger, nullptr, nullptr, nullptr, nullptr};
  fmi2Component c_ = nullptr;
};

TEST_F(Fmi2Api, VersionAndPlatform) {
  EXPECT_STREQ(fmi2GetVersion(), "2.0");
  EXPECT_STREQ(fmi2GetTypesPlatform(), "default");
}

TEST_F(Fmi2Api, InstantiationRefusesWrongGuidTypeAndResources) {
  EXPECT_EQ(fmi2Instantiate("x", fmi2CoSimulation, "{other}", "file:///tmp", &callbacks_, 0, 0),
            nullptr);
  EXPECT_TRUE(logged("{other}"));
  EXPECT_EQ(fmi2Instantiate("x", fmi2ModelExchange, "{fake-model-guid}", "file:///tmp",
                            &callbacks_, 0, 0), nullptr);
  EXPECT_TRUE(logged("co-simulation only"));
  EXPECT_EQ(fmi2Instantiate("x", fmi2CoSimulation, "{fake-model-guid}", "file:///no/such/dir",
                            &callbacks_, 0, 0), nullptr);
  EXPECT_TRUE(logged("does not exist"));
  EXPECT_EQ(fmi2Instantiate("x", fmi2CoSimulation, "{fake-model-guid}", "http://x/",
                            &callbacks_, 0, 0), nullptr);
  EXPECT_EQ(fmi2Instantiate("", fmi2CoSimulation, "{fake-model-guid}", "file:///tmp",
                            &callbacks_, 0, 0), nullptr);
  EXPECT_EQ(fmi2Instantiate("x", fmi2CoSimulation, "{fake-model-guid}", "file:///tmp",
                            nullptr, 0, 0), nullptr);
}

TEST_F(Fmi2Api, StepsTheModelWithInputsAndParameters) {
  ASSERT_EQ(set(kGain, 3.0), fmi2OK);
  ASSERT_EQ(fmi2SetupExperiment(c_, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
  ASSERT_EQ(fmi2EnterInitializationMode(c_), fmi2OK);
  EXPECT_EQ(get(kY2), 3.0);  // count's start value
  const fmi2ValueReference count = kCount;
  const fmi2Integer five = 5;
  ASSERT_EQ(fmi2SetInteger(c_, &count, 1, &five), fmi2OK);
  EXPECT_EQ(get(kY2), 5.0);  // outputs follow values set during initialisation
  ASSERT_EQ(fmi2ExitInitializationMode(c_), fmi2OK);
  ASSERT_EQ(set(kX, 2.0), fmi2OK);
  ASSERT_EQ(fmi2DoStep(c_, 0.0, 0.5, fmi2True), fmi2OK);
  EXPECT_DOUBLE_EQ(get(kY1), 3.0 * 2.0 * 0.5);
  ASSERT_EQ(set(kOffset, 1.0), fmi2OK);  // tunable parameter after initialisation
  ASSERT_EQ(fmi2DoStep(c_, 0.5, 0.25, fmi2True), fmi2OK);  // variable step size
  EXPECT_DOUBLE_EQ(get(kY1), 1.0 + 3.0 + 3.0 * 2.0 * 0.25);
  const fmi2ValueReference enabled = kEnabled;
  const fmi2Boolean off = fmi2False;
  ASSERT_EQ(fmi2SetBoolean(c_, &enabled, 1, &off), fmi2OK);
  fmi2Boolean read_back = fmi2True;
  ASSERT_EQ(fmi2GetBoolean(c_, &enabled, 1, &read_back), fmi2OK);
  EXPECT_EQ(read_back, fmi2False);
  ASSERT_EQ(fmi2DoStep(c_, 0.75, 0.25, fmi2True), fmi2OK);
  EXPECT_DOUBLE_EQ(get(kY1), 5.5);
  fmi2Real t = 0;
  EXPECT_EQ(fmi2GetRealStatus(c_, fmi2LastSuccessfulTime, &t), fmi2OK);
  EXPECT_DOUBLE_EQ(t, 1.0);
  EXPECT_DOUBLE_EQ(get(kTime), 1.0);
  fmi2Status s = fmi2Error;
  EXPECT_EQ(fmi2GetStatus(c_, fmi2DoStepStatus, &s), fmi2OK);
  EXPECT_EQ(s, fmi2OK);
  EXPECT_EQ(fmi2GetStatus(c_, fmi2PendingStatus, &s), fmi2Discard);
  fmi2Boolean terminated = fmi2True;
  EXPECT_EQ(fmi2GetBooleanStatus(c_, fmi2Terminated, &terminated), fmi2OK);
  EXPECT_EQ(terminated, fmi2False);
  EXPECT_EQ(fmi2Terminate(c_), fmi2OK);
  EXPECT_DOUBLE_EQ(get(kY1), 5.5);  // readable after terminate
}

TEST_F(Fmi2Api, StringsAndTypeChecks) {
  const fmi2ValueReference label = kLabel;
  fmi2String value = nullptr;
  const fmi2String next = "renamed";
  ASSERT_EQ(fmi2SetString(c_, &label, 1, &next), fmi2OK);
  initialise();
  ASSERT_EQ(fmi2GetString(c_, &label, 1, &value), fmi2OK);
  EXPECT_STREQ(value, "renamed");
  const fmi2ValueReference y = kY1;
  fmi2Integer wrong = 0;
  EXPECT_EQ(fmi2GetInteger(c_, &y, 1, &wrong), fmi2Error);
  EXPECT_TRUE(logged("'y[1]' (vr 7) is a Real, not a Integer"));
}

TEST_F(Fmi2Api, IllegalCallsAndValuesReturnErrorAndLog) {
  EXPECT_EQ(fmi2DoStep(c_, 0.0, 0.1, fmi2True), fmi2Error);
  EXPECT_TRUE(logged("fmi2DoStep is not allowed in state instantiated"));
  EXPECT_EQ(fmi2DoStep(c_, 0.0, 0.1, fmi2True), fmi2Error);
  EXPECT_TRUE(logged("not allowed in state error"));
  EXPECT_EQ(fmi2Reset(c_), fmi2OK);
  initialise();
  EXPECT_EQ(set(kGain, 1.0), fmi2Error);  // fixed parameter after initialisation
  EXPECT_TRUE(logged("'gain' (vr 1) (causality parameter) cannot be set in state stepComplete"));
  EXPECT_EQ(fmi2Reset(c_), fmi2OK);
  initialise();
  EXPECT_EQ(set(kX, std::numeric_limits<double>::quiet_NaN()), fmi2Error);
  EXPECT_TRUE(logged("'x' (vr 0) = nan is not finite"));
  EXPECT_EQ(fmi2Reset(c_), fmi2OK);
  initialise();
  EXPECT_EQ(fmi2DoStep(c_, 0.0, -0.1, fmi2True), fmi2Error);
  EXPECT_EQ(fmi2Reset(c_), fmi2OK);
  initialise();
  EXPECT_EQ(fmi2DoStep(c_, 0.2, 0.1, fmi2True), fmi2Error);
  EXPECT_TRUE(logged("differs from the FMU's time 0"));
  EXPECT_EQ(fmi2Reset(c_), fmi2OK);
  ASSERT_EQ(set(kGain, -1.0), fmi2OK);
  EXPECT_EQ(fmi2EnterInitializationMode(c_), fmi2Error);
  EXPECT_TRUE(logged("gain must be >= 0"));
  EXPECT_EQ(fmi2Reset(c_), fmi2OK);
  const fmi2String unknown[] = {"logNothing"};
  EXPECT_EQ(fmi2SetDebugLogging(c_, fmi2True, 1, unknown), fmi2Warning);
  EXPECT_EQ(fmi2GetDirectionalDerivative(c_, nullptr, 0, nullptr, 0, nullptr, nullptr), fmi2Error);
  EXPECT_EQ(fmi2DoStep(nullptr, 0.0, 0.1, fmi2True), fmi2Error);
}

TEST_F(Fmi2Api, FmuStateRoundTripAndSerialisation) {
  initialise();
  ASSERT_EQ(set(kX, 1.0), fmi2OK);
  ASSERT_EQ(fmi2DoStep(c_, 0.0, 0.1, fmi2True), fmi2OK);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(c_, &state), fmi2OK);
  const double saved_y = get(kY1);
  ASSERT_EQ(set(kX, 5.0), fmi2OK);
  ASSERT_EQ(fmi2DoStep(c_, 0.1, 0.1, fmi2True), fmi2OK);
  ASSERT_EQ(fmi2SetFMUstate(c_, state), fmi2OK);
  EXPECT_EQ(get(kY1), saved_y);
  EXPECT_EQ(get(kX), 1.0);
  ASSERT_EQ(fmi2DoStep(c_, 0.1, 0.1, fmi2True), fmi2OK);  // time restored to 0.1 too
  EXPECT_DOUBLE_EQ(get(kY1), 2.0 * 1.0 * 0.2);

  size_t size = 0;
  ASSERT_EQ(fmi2SerializedFMUstateSize(c_, state, &size), fmi2OK);
  std::vector<fmi2Byte> bytes(size);
  ASSERT_EQ(fmi2SerializeFMUstate(c_, state, bytes.data(), size), fmi2OK);
  fmi2FMUstate copy = nullptr;
  ASSERT_EQ(fmi2DeSerializeFMUstate(c_, bytes.data(), size, &copy), fmi2OK);
  ASSERT_EQ(fmi2SetFMUstate(c_, copy), fmi2OK);
  EXPECT_EQ(get(kY1), saved_y);
  EXPECT_EQ(fmi2SerializeFMUstate(c_, state, bytes.data(), size - 1), fmi2Error);
  EXPECT_EQ(fmi2Reset(c_), fmi2OK);
  bytes[3] ^= 0x55;
  fmi2FMUstate garbage = nullptr;
  EXPECT_EQ(fmi2DeSerializeFMUstate(c_, bytes.data(), size, &garbage), fmi2Error);
  EXPECT_EQ(garbage, nullptr);
  EXPECT_EQ(fmi2FreeFMUstate(c_, &state), fmi2OK);
  EXPECT_EQ(fmi2FreeFMUstate(c_, &copy), fmi2OK);
  EXPECT_EQ(state, nullptr);
}

}  // namespace
}  // namespace aerowrench::fmu
