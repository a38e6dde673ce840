// Unit tests of the generic FMU glue (fmu/glue), the exported fmi2 functions driven through
// a fake model (fake_model.cpp, FakeModel.xml).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "FakeModel_variables.hpp"
#include "aerowrench/fmu/binding.hpp"
#include "aerowrench/fmu/call_state.hpp"
#include "aerowrench/fmu/logger.hpp"
#include "aerowrench/fmu/resource_uri.hpp"
#include "aerowrench/fmu/state_buffer.hpp"
#include "aerowrench/fmu/status.hpp"
#include "fmi2Functions.h"

namespace aerowrench::fmu {

extern int g_fake_model_builds;  // fake_model.cpp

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
  const std::vector<std::pair<const char*, const char*>> bad = {{"", "empty"},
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
  for (const fmi2Status s : {fmi2OK, fmi2Warning, fmi2Discard, fmi2Pending})
    EXPECT_FALSE(failed(s)) << s;
  EXPECT_TRUE(failed(fmi2Error));
  EXPECT_TRUE(failed(fmi2Fatal));
  EXPECT_STREQ(status_name(fmi2Discard), "fmi2Discard");
}

TEST(CallState, FollowsTheTableOfSection4_2_4) {
  using S = CallState;
  const S all[] = {S::Instantiated, S::InitializationMode, S::StepComplete,
                   S::StepFailed,   S::Terminated,         S::Error,
                   S::Fatal};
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

// A library struct as a binding sees it (FakeModel's value references): a scalar, a quaternion
// stored as Eigen stores one, channels of which only `live` exist, a flag and a converted value.
struct Fields {
  double gain = 0.0;
  std::array<double, 4> xyzw{};  // (x, y, z, w)
  std::array<double, 2> channels{};
  int live = 2;
  bool enabled = false;
  int count = 0;
};

using FieldBinding = Binding<Fields>;
constexpr fmi2ValueReference kWxyzRefs[4] = {8, 0, 7,
                                             2};  // w -> y[2], x -> x, y -> y[1], z -> offset

const FieldBinding& fields_binding() {
  static const FieldBinding binding(
      FakeModel::kModelInfo,
      {
          FieldBinding::real(FakeModel::vr::gain, [](Fields& f) { return &f.gain; }),
          FieldBinding::wxyz(kWxyzRefs, [](Fields& f) { return f.xyzw.data(); }),
          FieldBinding::boolean(FakeModel::vr::enabled, [](Fields& f) { return &f.enabled; }),
          FieldBinding::converted(
              FakeModel::vr::count,
              [](const ValueStore& v, fmi2ValueReference r, Fields& f) {
                f.count = v.integer(r) * 10;
              },
              [](const Fields& f, fmi2ValueReference r, ValueStore& v) {
                v.set_integer(r, f.count / 10);
              }),
      });
  return binding;
}

TEST(Binding, ReadsAndWritesEveryKindOfField) {
  ValueStore values(FakeModel::kModelInfo);
  values.set_real(1, 2.5);    // gain
  values.set_real(8, -2.25);  // w
  values.set_real(0, -0.5);   // x
  values.set_real(7, 1.5);    // y
  values.set_real(2, 0.75);   // z
  values.set_boolean(5, true);
  values.set_integer(4, 7);
  Fields f;
  fields_binding().read(values, f);
  EXPECT_EQ(f.gain, 2.5);
  EXPECT_EQ(f.xyzw, (std::array<double, 4>{-0.5, 1.5, 0.75, -2.25}));
  EXPECT_TRUE(f.enabled);
  EXPECT_EQ(f.count, 70);

  ValueStore written(FakeModel::kModelInfo);
  fields_binding().write(f, written);
  for (const fmi2ValueReference vr : {0u, 1u, 2u, 4u, 5u, 7u, 8u}) {
    EXPECT_EQ(written.real(vr), values.real(vr)) << "vr " << vr;
  }
}

TEST(Binding, ChannelsBeyondTheLiveCountAreIgnoredAndWrittenAsZero) {
  const FieldBinding binding(FakeModel::kModelInfo,
                             {FieldBinding::channels(
                                 FakeModel::vr::y, [](Fields& f) { return f.channels.data(); },
                                 [](const Fields& f) { return f.live; })});
  ValueStore values(FakeModel::kModelInfo);
  values.set_real(7, 3.0);
  values.set_real(8, 4.0);
  Fields f;
  f.live = 1;
  f.channels = {0.0, -9.0};
  binding.read(values, f);
  EXPECT_EQ(f.channels, (std::array<double, 2>{3.0, -9.0}));  // y[2] is not a live channel
  binding.write(f, values);
  EXPECT_EQ(values.real(7), 3.0);
  EXPECT_EQ(values.real(8), 0.0);
}

TEST(Binding, NamesTheValueAFieldPointerMeans) {
  const FieldBinding& binding = fields_binding();
  Fields f;
  EXPECT_EQ(binding.name(f, &f.gain), "gain");
  EXPECT_EQ(binding.name(f, &f.xyzw[3]), "y[2]");  // Eigen's w is the first (w, x, y, z) entry
  EXPECT_EQ(binding.name(f, &f.xyzw[0]), "x");
  EXPECT_EQ(binding.name(f, &f.xyzw[1], 1), "y[1]");
  EXPECT_EQ(binding.name(f, &f.xyzw[3], 4), "y");  // the group as a whole: its base name
  EXPECT_EQ(binding.name(f, &f.channels[0]), "");  // not bound
  Fields copy = f;                                 // any instance: no addresses are kept
  EXPECT_EQ(binding.name(copy, &copy.gain), "gain");
  EXPECT_EQ(binding.name(copy, &f.gain), "");
}

// A library error pointing at a field, as PlantError and ControllerError do.
struct FieldError : std::runtime_error {
  FieldError(const double* f, const std::string& why)
      : std::runtime_error("gain_field" + why), at(f), text(why) {}
  const double* field() const { return at; }
  int field_count() const { return 1; }
  const double* see_also() const { return nullptr; }
  const std::string& reason() const { return text; }
  const double* at;
  std::string text;
};

TEST(Binding, RethrowNamedUsesTheFmuNameAndKeepsOtherErrors) {
  Fields f;
  try {
    rethrow_named<FieldError>(fields_binding(), f,
                              [&] { throw FieldError(&f.gain, " = -1 must be >= 0"); });
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "gain = -1 must be >= 0");
  }
  double unbound = 0.0;
  EXPECT_THROW(
      rethrow_named<FieldError>(fields_binding(), f, [&] { throw FieldError(&unbound, "!"); }),
      FieldError);
  EXPECT_THROW(
      rethrow_named<FieldError>(fields_binding(), f, [] { throw std::out_of_range("other"); }),
      std::out_of_range);
}

TEST(ValueStore, ParameterRangesAreCheckedNamingTheParameter) {
  ValueStore values(FakeModel::kModelInfo);
  EXPECT_NO_THROW(check_parameter_ranges(values));
  values.set_integer(FakeModel::vr::count, 11);
  try {
    check_parameter_ranges(values);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "initialisation: 'count' (vr 4) = 11 is outside its declared range [0, 10]");
  }
  values.set_integer(FakeModel::vr::count, 10);
  values.set_real(FakeModel::vr::x, 1e300);  // an input: checked by fmi2Set, not here
  EXPECT_NO_THROW(check_parameter_ranges(values));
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

constexpr fmi2ValueReference kX = 0, kGain = 1, kOffset = 2, kLabel = 3, kCount = 4, kEnabled = 5,
                             kY1 = 7, kY2 = 8, kTime = 9;

class Fmi2Api : public ::testing::Test {
 protected:
  void SetUp() override {
    g_log.clear();
    c_ = fmi2Instantiate("fake", fmi2CoSimulation, "{fake-model-guid}", "file:///tmp/", &callbacks_,
                         fmi2False, fmi2False);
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
  EXPECT_EQ(fmi2Instantiate("x", fmi2ModelExchange, "{fake-model-guid}", "file:///tmp", &callbacks_,
                            0, 0),
            nullptr);
  EXPECT_TRUE(logged("co-simulation only"));
  EXPECT_EQ(fmi2Instantiate("x", fmi2CoSimulation, "{fake-model-guid}", "file:///no/such/dir",
                            &callbacks_, 0, 0),
            nullptr);
  EXPECT_TRUE(logged("does not exist"));
  EXPECT_EQ(
      fmi2Instantiate("x", fmi2CoSimulation, "{fake-model-guid}", "http://x/", &callbacks_, 0, 0),
      nullptr);
  EXPECT_EQ(
      fmi2Instantiate("", fmi2CoSimulation, "{fake-model-guid}", "file:///tmp", &callbacks_, 0, 0),
      nullptr);
  EXPECT_EQ(
      fmi2Instantiate("x", fmi2CoSimulation, "{fake-model-guid}", "file:///tmp", nullptr, 0, 0),
      nullptr);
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
  ASSERT_EQ(set(kOffset, 1.0), fmi2OK);                    // tunable parameter after initialisation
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

TEST_F(Fmi2Api, BuildsTheModelOnceWhenItsOutputsAreFirstNeeded) {
  g_fake_model_builds = 0;
  ASSERT_EQ(set(kGain, 3.0), fmi2OK);
  ASSERT_EQ(fmi2SetupExperiment(c_, fmi2False, 0, 0.0, fmi2False, 0), fmi2OK);
  ASSERT_EQ(fmi2EnterInitializationMode(c_), fmi2OK);
  ASSERT_EQ(set(kOffset, 0.5), fmi2OK);
  EXPECT_EQ(g_fake_model_builds, 0);  // nothing read yet
  EXPECT_EQ(get(kY1), 0.5);
  EXPECT_EQ(get(kY2), 3.0);
  EXPECT_EQ(g_fake_model_builds, 1);
  ASSERT_EQ(set(kX, 1.0), fmi2OK);  // a value set after the build: built again when read
  EXPECT_EQ(g_fake_model_builds, 1);
  ASSERT_EQ(fmi2ExitInitializationMode(c_), fmi2OK);
  EXPECT_EQ(g_fake_model_builds, 2);
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(set(kX, 2.0), fmi2OK);
    ASSERT_EQ(fmi2DoStep(c_, 0.1 * k, 0.1, fmi2True), fmi2OK);
  }
  EXPECT_DOUBLE_EQ(get(kY1), 0.5 + 3.0 * 2.0 * 0.3);
  EXPECT_EQ(g_fake_model_builds, 2);  // inputs set while stepping do not build it again
  ASSERT_EQ(fmi2Reset(c_), fmi2OK);
  initialise();
  EXPECT_EQ(g_fake_model_builds, 3);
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
  ASSERT_EQ(fmi2EnterInitializationMode(c_), fmi2OK);  // built when first needed
  EXPECT_EQ(fmi2ExitInitializationMode(c_), fmi2Error);
  EXPECT_TRUE(logged("gain must be >= 0"));
  EXPECT_EQ(fmi2Reset(c_), fmi2OK);
  const fmi2ValueReference count = kCount;
  const fmi2Integer eleven = 11;
  ASSERT_EQ(fmi2SetInteger(c_, &count, 1, &eleven), fmi2OK);  // a parameter: checked when built
  ASSERT_EQ(fmi2EnterInitializationMode(c_), fmi2OK);
  double y = 0.0;
  const fmi2ValueReference y1 = kY1;
  EXPECT_EQ(fmi2GetReal(c_, &y1, 1, &y), fmi2Error);
  EXPECT_TRUE(logged("'count' (vr 4) = 11 is outside its declared range [0, 10]"));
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

// FNV-1a 64 against the test vectors of its authors' reference (draft-eastlake-fnv).
TEST(StateChecksum, IsFnv1a64) {
  EXPECT_EQ(state_checksum("", 0), 0xcbf29ce484222325ull);
  EXPECT_EQ(state_checksum("a", 1), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(state_checksum("foobar", 6), 0x85944171f73967e8ull);
}

std::vector<fmi2Byte> serialised(fmi2Component c, fmi2FMUstate state) {
  size_t size = 0;
  EXPECT_EQ(fmi2SerializedFMUstateSize(c, state, &size), fmi2OK);
  std::vector<fmi2Byte> bytes(size);
  EXPECT_EQ(fmi2SerializeFMUstate(c, state, bytes.data(), size), fmi2OK);
  return bytes;
}

// A crafted state with a valid checksum: the one over every byte but the last 8.
void reseal(std::vector<fmi2Byte>& bytes) {
  const size_t body = bytes.size() - kStateChecksumSize;
  const std::uint64_t sum = state_checksum(bytes.data(), body);
  std::memcpy(bytes.data() + body, &sum, sizeof sum);
}

// Every single flipped byte, the checksum's own included, is refused at deserialisation as
// corrupted; the intact bytes still restore.
TEST_F(Fmi2Api, SerialisedStateWithAnyByteChangedIsRefusedAsCorrupted) {
  initialise();
  ASSERT_EQ(set(kX, 1.5), fmi2OK);
  ASSERT_EQ(fmi2DoStep(c_, 0.0, 0.1, fmi2True), fmi2OK);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(c_, &state), fmi2OK);
  const std::vector<fmi2Byte> good = serialised(c_, state);
  for (size_t at = 0; at < good.size(); ++at) {
    for (const unsigned char flip : {0x01, 0x80, 0xFF}) {
      std::vector<fmi2Byte> bytes = good;
      bytes[at] = static_cast<fmi2Byte>(bytes[at] ^ flip);
      fmi2FMUstate crafted = nullptr;
      g_log.clear();
      EXPECT_EQ(fmi2DeSerializeFMUstate(c_, bytes.data(), bytes.size(), &crafted), fmi2Error)
          << "byte " << at;
      EXPECT_EQ(crafted, nullptr);
      EXPECT_TRUE(logged("FMU state is corrupted: its checksum does not match")) << "byte " << at;
    }
  }
  fmi2FMUstate intact = nullptr;
  ASSERT_EQ(fmi2DeSerializeFMUstate(c_, good.data(), good.size(), &intact), fmi2OK);
  EXPECT_EQ(fmi2SetFMUstate(c_, intact), fmi2OK);
  EXPECT_DOUBLE_EQ(get(kY1), 2.0 * 1.5 * 0.1);
  EXPECT_EQ(fmi2DoStep(c_, 0.1, 0.1, fmi2True), fmi2OK);
  EXPECT_EQ(fmi2FreeFMUstate(c_, &intact), fmi2OK);
  EXPECT_EQ(fmi2FreeFMUstate(c_, &state), fmi2OK);
}

// Serialised state: three strings (magic, model identifier, GUID) each as a size_t length and
// its bytes, then the call state (int), start time, time (doubles), the built flag (one byte)
// and the last step status (int), ..., and the checksum. A patched field (resealed) is refused
// at fmi2SetFMUstate, naming it, and the instance keeps working.
TEST_F(Fmi2Api, CraftedStateFieldsAreRefusedNamingThem) {
  initialise();
  ASSERT_EQ(fmi2DoStep(c_, 0.0, 0.1, fmi2True), fmi2OK);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(c_, &state), fmi2OK);
  size_t size = 0;
  ASSERT_EQ(fmi2SerializedFMUstateSize(c_, state, &size), fmi2OK);
  std::vector<fmi2Byte> good(size);
  ASSERT_EQ(fmi2SerializeFMUstate(c_, state, good.data(), size), fmi2OK);
  size_t at = 0;
  for (int i = 0; i < 3; ++i) {
    size_t length = 0;
    std::memcpy(&length, good.data() + at, sizeof length);
    at += sizeof length + length;
  }
  const size_t call_state_at = at, start_at = at + sizeof(int), time_at = start_at + sizeof(double);
  const size_t built_at = time_at + sizeof(double), status_at = built_at + 1;
  const auto refused = [&](size_t offset, const void* value, size_t n, const std::string& cause) {
    std::vector<fmi2Byte> bytes = good;
    std::memcpy(bytes.data() + offset, value, n);
    reseal(bytes);
    fmi2FMUstate crafted = nullptr;
    ASSERT_EQ(fmi2DeSerializeFMUstate(c_, bytes.data(), size, &crafted), fmi2OK);
    g_log.clear();
    EXPECT_EQ(fmi2SetFMUstate(c_, crafted), fmi2Error) << cause;
    EXPECT_TRUE(logged(cause)) << cause;
    EXPECT_EQ(fmi2FreeFMUstate(c_, &crafted), fmi2OK);
    ASSERT_EQ(fmi2Reset(c_), fmi2OK);
    initialise();
  };
  for (const int s : {-1, 6, 99}) {
    refused(call_state_at, &s, sizeof s, "call state " + std::to_string(s) + " is not one to save");
  }
  const unsigned char not_built = 0, two = 2;
  refused(built_at, &not_built, 1, "a stepping state without a built model");
  refused(built_at, &two, 1, "the model-built flag is not a boolean");
  const double nan = std::nan("");
  refused(time_at, &nan, sizeof nan, "a start time or time that is not finite");
  refused(start_at, &nan, sizeof nan, "a start time or time that is not finite");
  const int status = 77;
  refused(status_at, &status, sizeof status, "step status 77 is not an fmi2Status");
  // The variable values follow as a size_t count and one double per value reference.
  const auto value_at = [&](fmi2ValueReference vr) {
    return status_at + sizeof(int) + sizeof(size_t) + vr * sizeof(double);
  };
  const double two_d = 2.0, half = 3.5, eleven = 11.0;
  refused(value_at(kEnabled), &two_d, sizeof two_d,
          "'enabled' (vr 5) = 2 is not a Boolean (0 or 1)");
  refused(value_at(kCount), &half, sizeof half, "'count' (vr 4) = 3.5 is not an Integer");
  refused(value_at(kCount), &eleven, sizeof eleven,
          "'count' (vr 4) = 11 is outside its declared range [0, 10]");
  refused(value_at(kX), &nan, sizeof nan, "'x' (vr 0) = nan is not finite");
  fmi2FMUstate intact = nullptr;
  ASSERT_EQ(fmi2DeSerializeFMUstate(c_, good.data(), size, &intact), fmi2OK);
  EXPECT_EQ(fmi2SetFMUstate(c_, intact), fmi2OK);
  EXPECT_EQ(fmi2DoStep(c_, 0.1, 0.1, fmi2True), fmi2OK);
  EXPECT_EQ(fmi2FreeFMUstate(c_, &intact), fmi2OK);
  EXPECT_EQ(fmi2FreeFMUstate(c_, &state), fmi2OK);
}

}  // namespace
}  // namespace aerowrench::fmu
