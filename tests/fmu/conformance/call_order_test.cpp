// Foreign call order: every function of the FMI 2.0 co-simulation API in every reachable
// state, each case on a fresh instance of the built FMU brought there by a legal path. The
// rows below are the table of FMI 2.0 Sec. 4.2.4 as the standard prints it. A forbidden call
// returns fmi2Error, logs a message naming the function and the state, and leaves an instance
// that fmi2Reset brings back to a full run and fmi2FreeInstance frees (valgrind checks leaks);
// an allowed call succeeds, or fails as the modelDescription declares.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "state_machine.hpp"

namespace aerowrench::conformance {
namespace {

using S = State;
using cosim::VarType;

// What an allowed call returns: fmi2OK; fmi2Discard (a status kind these synchronous FMUs do
// not have); fmi2Error naming the function and "not supported" (providesDirectionalDerivative,
// canInterpolateInputs and maxOutputDerivativeOrder are false/0 in the modelDescriptions).
enum class Allowed { Ok, Discard, Unsupported };

bool contains(const std::vector<State>& states, State s) {
  return std::find(states.begin(), states.end(), s) != states.end();
}

const std::vector<State> kExceptInProgressAndFatal = {
    S::Instantiated, S::InitializationMode, S::StepComplete, S::StepFailed,
    S::StepCanceled, S::Terminated,         S::Error};
const std::vector<State> kGet = {S::InitializationMode, S::StepComplete, S::StepFailed,
                                 S::StepCanceled,       S::Terminated,   S::Error};
const std::vector<State> kSet = {S::Instantiated, S::InitializationMode, S::StepComplete};
const std::vector<State> kStatus = {S::StepComplete, S::StepInProgress, S::StepFailed,
                                    S::Terminated};

struct Case {
  const BuiltFmu& fmu;
  Component& c;
  State state;

  const Fmi2& f() const { return fmu.fmi2(); }
  // The first variable of `type` the footnotes let a master read (write) in this state, so
  // that only the state decides; in a state where the call is forbidden, one it may read
  // (write) in stepComplete (instantiated).
  const cosim::ScalarVariable* pick(VarType type, bool write) const {
    const State rule = write ? (contains(kSet, state) ? state : S::Instantiated)
                             : (contains(kGet, state) ? state : S::StepComplete);
    for (const cosim::ScalarVariable& v : fmu.model().variables) {
      if (v.type == type && (write ? settable_in(v, rule) : gettable_in(v, rule))) return &v;
    }
    return nullptr;
  }
  fmi2ValueReference first(cosim::Causality causality) const {
    for (const cosim::ScalarVariable& v : fmu.model().variables) {
      if (v.type == VarType::Real && v.causality == causality) return v.value_reference;
    }
    return 0;
  }
};

template <class Setter>
fmi2Status set_one(Case& k, VarType type, Setter* setter) {
  const cosim::ScalarVariable* v = k.pick(type, true);
  return v ? set_to_start(k.c, *v) : setter(k.c.get(), nullptr, 0, nullptr);
}

template <class T, class Getter>
fmi2Status get_one(Case& k, VarType type, Getter* getter) {
  const cosim::ScalarVariable* v = k.pick(type, false);
  T out{};
  return getter(k.c.get(), v ? &v->value_reference : nullptr, v ? 1 : 0, &out);
}

// fmi2Get<T>Status(kind).
template <class T, class Getter>
std::function<fmi2Status(Case&)> status_of(Getter* Fmi2::*getter, fmi2StatusKind kind) {
  return [getter, kind](Case& k) {
    T value{};
    return (k.f().*getter)(k.c.get(), kind, &value);
  };
}

// An FMU state of the instance for the FMU-state calls that need one.
struct Snapshot {
  Case& k;
  fmi2FMUstate state = nullptr;
  explicit Snapshot(Case& k_) : k(k_) {
    EXPECT_EQ(k.f().fmi2GetFMUstate(k.c.get(), &state), fmi2OK) << k.c.log_text();
  }
  ~Snapshot() {
    if (state != nullptr) {
      EXPECT_EQ(k.f().fmi2FreeFMUstate(k.c.get(), &state), fmi2OK);
    }
  }
  std::vector<fmi2Byte> bytes() const {
    size_t n = 0;
    EXPECT_EQ(k.f().fmi2SerializedFMUstateSize(k.c.get(), state, &n), fmi2OK);
    std::vector<fmi2Byte> b(n);
    EXPECT_EQ(k.f().fmi2SerializeFMUstate(k.c.get(), state, b.data(), n), fmi2OK);
    return b;
  }
};

struct Row {
  const char* function;
  std::vector<State> allowed;  // the columns with an x or a footnote
  Allowed outcome;
  std::function<fmi2Status(Case&)> call;
};

const std::vector<Row>& table() {
  static const std::vector<Row> rows = {
      {"fmi2SetDebugLogging",
       {S::Instantiated, S::InitializationMode, S::StepComplete, S::StepInProgress, S::StepFailed,
        S::StepCanceled, S::Terminated, S::Error},
       Allowed::Ok,
       [](Case& k) { return k.f().fmi2SetDebugLogging(k.c.get(), fmi2True, 0, nullptr); }},
      {"fmi2SetupExperiment",
       {S::Instantiated},
       Allowed::Ok,
       [](Case& k) {
         return k.f().fmi2SetupExperiment(k.c.get(), fmi2False, 0.0, 0.0, fmi2False, 0.0);
       }},
      {"fmi2EnterInitializationMode",
       {S::Instantiated},
       Allowed::Ok,
       [](Case& k) { return k.f().fmi2EnterInitializationMode(k.c.get()); }},
      {"fmi2ExitInitializationMode",
       {S::InitializationMode},
       Allowed::Ok,
       [](Case& k) { return k.f().fmi2ExitInitializationMode(k.c.get()); }},
      {"fmi2Terminate",
       {S::StepComplete, S::StepFailed},
       Allowed::Ok,
       [](Case& k) { return k.f().fmi2Terminate(k.c.get()); }},
      {"fmi2Reset", kExceptInProgressAndFatal, Allowed::Ok,
       [](Case& k) { return k.f().fmi2Reset(k.c.get()); }},
      {"fmi2GetReal", kGet, Allowed::Ok,
       [](Case& k) { return get_one<fmi2Real>(k, VarType::Real, k.f().fmi2GetReal); }},
      {"fmi2GetInteger", kGet, Allowed::Ok,
       [](Case& k) { return get_one<fmi2Integer>(k, VarType::Integer, k.f().fmi2GetInteger); }},
      {"fmi2GetBoolean", kGet, Allowed::Ok,
       [](Case& k) { return get_one<fmi2Boolean>(k, VarType::Boolean, k.f().fmi2GetBoolean); }},
      {"fmi2GetString", kGet, Allowed::Ok,
       [](Case& k) { return get_one<fmi2String>(k, VarType::String, k.f().fmi2GetString); }},
      {"fmi2SetReal", kSet, Allowed::Ok,
       [](Case& k) { return set_one(k, VarType::Real, k.f().fmi2SetReal); }},
      {"fmi2SetInteger", kSet, Allowed::Ok,
       [](Case& k) { return set_one(k, VarType::Integer, k.f().fmi2SetInteger); }},
      {"fmi2SetBoolean", kSet, Allowed::Ok,
       [](Case& k) { return set_one(k, VarType::Boolean, k.f().fmi2SetBoolean); }},
      {"fmi2SetString", kSet, Allowed::Ok,
       [](Case& k) { return set_one(k, VarType::String, k.f().fmi2SetString); }},
      {"fmi2GetFMUstate", kExceptInProgressAndFatal, Allowed::Ok,
       [](Case& k) {
         fmi2FMUstate s = nullptr;
         const fmi2Status status = k.f().fmi2GetFMUstate(k.c.get(), &s);
         if (s != nullptr) k.f().fmi2FreeFMUstate(k.c.get(), &s);
         return status;
       }},
      {"fmi2SetFMUstate", kExceptInProgressAndFatal, Allowed::Ok,
       [](Case& k) { return k.f().fmi2SetFMUstate(k.c.get(), Snapshot(k).state); }},
      {"fmi2FreeFMUstate", kExceptInProgressAndFatal, Allowed::Ok,
       [](Case& k) {
         Snapshot s(k);
         return k.f().fmi2FreeFMUstate(k.c.get(), &s.state);
       }},
      {"fmi2SerializedFMUstateSize", kExceptInProgressAndFatal, Allowed::Ok,
       [](Case& k) {
         size_t n = 0;
         return k.f().fmi2SerializedFMUstateSize(k.c.get(), Snapshot(k).state, &n);
       }},
      {"fmi2SerializeFMUstate", kExceptInProgressAndFatal, Allowed::Ok,
       [](Case& k) {
         Snapshot s(k);
         std::vector<fmi2Byte> b = s.bytes();
         return k.f().fmi2SerializeFMUstate(k.c.get(), s.state, b.data(), b.size());
       }},
      {"fmi2DeSerializeFMUstate", kExceptInProgressAndFatal, Allowed::Ok,
       [](Case& k) {
         const std::vector<fmi2Byte> b = Snapshot(k).bytes();
         fmi2FMUstate s = nullptr;
         const fmi2Status status = k.f().fmi2DeSerializeFMUstate(k.c.get(), b.data(), b.size(), &s);
         if (s != nullptr) k.f().fmi2FreeFMUstate(k.c.get(), &s);
         return status;
       }},
      {"fmi2GetDirectionalDerivative", kGet, Allowed::Unsupported,
       [](Case& k) {
         const fmi2ValueReference unknown = k.first(cosim::Causality::Output);
         const fmi2ValueReference known = k.first(cosim::Causality::Input);
         const fmi2Real seed = 1.0;
         fmi2Real sensitivity = 0.0;
         return k.f().fmi2GetDirectionalDerivative(k.c.get(), &unknown, 1, &known, 1, &seed,
                                                   &sensitivity);
       }},
      {"fmi2SetRealInputDerivatives", kSet, Allowed::Unsupported,
       [](Case& k) {
         const fmi2ValueReference input = k.first(cosim::Causality::Input);
         const fmi2Integer order = 1;
         const fmi2Real value = 0.0;
         return k.f().fmi2SetRealInputDerivatives(k.c.get(), &input, 1, &order, &value);
       }},
      {"fmi2GetRealOutputDerivatives",
       {S::StepComplete, S::StepFailed, S::StepCanceled, S::Terminated, S::Error},
       Allowed::Unsupported,
       [](Case& k) {
         const fmi2ValueReference output = k.first(cosim::Causality::Output);
         const fmi2Integer order = 1;
         fmi2Real value = 0.0;
         return k.f().fmi2GetRealOutputDerivatives(k.c.get(), &output, 1, &order, &value);
       }},
      {"fmi2DoStep",
       {S::StepComplete},
       Allowed::Ok,
       [](Case& k) { return k.f().fmi2DoStep(k.c.get(), kStep, kStep, fmi2True); }},
      {"fmi2CancelStep",
       {S::StepInProgress},
       Allowed::Ok,
       [](Case& k) { return k.f().fmi2CancelStep(k.c.get()); }},
      {"fmi2GetStatus", kStatus, Allowed::Ok,
       status_of<fmi2Status>(&Fmi2::fmi2GetStatus, fmi2DoStepStatus)},
      {"fmi2GetRealStatus", kStatus, Allowed::Ok,
       status_of<fmi2Real>(&Fmi2::fmi2GetRealStatus, fmi2LastSuccessfulTime)},
      {"fmi2GetIntegerStatus", kStatus, Allowed::Discard,
       status_of<fmi2Integer>(&Fmi2::fmi2GetIntegerStatus, fmi2PendingStatus)},
      {"fmi2GetBooleanStatus", kStatus, Allowed::Ok,
       status_of<fmi2Boolean>(&Fmi2::fmi2GetBooleanStatus, fmi2Terminated)},
      {"fmi2GetStringStatus", kStatus, Allowed::Discard,
       status_of<fmi2String>(&Fmi2::fmi2GetStringStatus, fmi2PendingStatus)},
  };
  return rows;
}

void expect_allowed(const Row& row, Component& c, fmi2Status status) {
  switch (row.outcome) {
    case Allowed::Ok: EXPECT_EQ(status, fmi2OK) << c.log_text(); break;
    case Allowed::Discard: EXPECT_EQ(status, fmi2Discard) << c.log_text(); break;
    case Allowed::Unsupported:
      EXPECT_EQ(status, fmi2Error);
      EXPECT_TRUE(c.logged(fmi2Error, {row.function, "not supported"})) << c.log_text();
      break;
  }
}

void expect_refused(const Row& row, State state, Component& c, fmi2Status status) {
  EXPECT_EQ(status, fmi2Error);
  EXPECT_TRUE(c.logged(fmi2Error, {row.function, std::string("state ") + state_name(state)}))
      << c.log_text();
  // Still usable: reset, a full initialisation and a step.
  EXPECT_EQ(c.fmi2().fmi2Reset(c.get()), fmi2OK) << c.log_text();
  EXPECT_EQ(bring_to(c, State::StepComplete), "");
}

class CallOrder : public ::testing::TestWithParam<std::string> {};

TEST_P(CallOrder, EveryFunctionInEveryReachableState) {
  const BuiltFmu& fmu = BuiltFmu::get(GetParam());
  for (const Row& row : table()) {
    for (const State state : reachable_states()) {
      SCOPED_TRACE(std::string(row.function) + " in state " + state_name(state));
      Component c(fmu, "order");
      ASSERT_EQ(bring_to(c, state), "");
      Case k{fmu, c, state};
      const fmi2Status status = row.call(k);
      if (contains(row.allowed, state)) {
        expect_allowed(row, c, status);
      } else {
        expect_refused(row, state, c, status);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltFmus, CallOrder, ::testing::Values("DronePlant", "DroneController"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace aerowrench::conformance
