// fmi2Reset on the built FMUs coupled in hover (plant sensors -> controller by name,
// controller thrust_cmd -> plant, 2 s at 1 ms): after a reset from stepComplete, terminated
// or error, a rerun reproduces the first run's outputs bit for bit, and the parameters set
// before the reset are back at their start values.
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <stdexcept>

#include "state_machine.hpp"

namespace aerowrench::conformance {
namespace {

using Parameters = std::map<std::string, double>;
using Trajectory = std::vector<double>;

// Noise, motor lag and delay: the random generator and the delay line must restart too.
const Parameters kPlantParameters = {{"noise_position_sigma", 0.01},
                                     {"noise_velocity_sigma", 0.02},
                                     {"noise_attitude_sigma", 0.05},
                                     {"noise_angular_velocity_sigma", 0.1},
                                     {"motor_time_constant", 0.03},
                                     {"motor_delay", 0.005},
                                     {"seed", 7}};
constexpr int kSteps = 2000;

void check(Component& c, fmi2Status status, const char* call) {
  if (status != fmi2OK) throw std::runtime_error(std::string(call) + " failed\n" + c.log_text());
}

std::vector<fmi2ValueReference> refs(const BuiltFmu& fmu, const std::vector<std::string>& names) {
  std::vector<fmi2ValueReference> r;
  for (const std::string& n : names) r.push_back(fmu.variable(n).value_reference);
  return r;
}

std::vector<fmi2ValueReference> real_outputs(const BuiltFmu& fmu) {
  std::vector<fmi2ValueReference> r;
  for (const cosim::ScalarVariable& v : fmu.model().variables) {
    if (v.causality == cosim::Causality::Output && v.type == cosim::VarType::Real) {
      r.push_back(v.value_reference);
    }
  }
  return r;
}

class Loop {
 public:
  Loop()
      : plant_fmu_(BuiltFmu::get("DronePlant")),
        controller_fmu_(BuiltFmu::get("DroneController")),
        plant_(plant_fmu_, "plant"),
        controller_(controller_fmu_, "controller") {
    std::vector<std::string> sensors, commands;  // the Real sensors (not the design fingerprint)
    for (const cosim::ScalarVariable& v : controller_fmu_.model().variables) {
      const cosim::ScalarVariable* source = plant_fmu_.model().find(v.name);
      if (v.causality == cosim::Causality::Input && v.type == cosim::VarType::Real &&
          source != nullptr && source->causality == cosim::Causality::Output) {
        sensors.push_back(v.name);
      }
    }
    for (int i = 1; i <= 12; ++i) commands.push_back("thrust_cmd[" + std::to_string(i) + "]");
    sensors_out_ = refs(plant_fmu_, sensors);
    sensors_in_ = refs(controller_fmu_, sensors);
    commands_out_ = refs(controller_fmu_, commands);
    commands_in_ = refs(plant_fmu_, commands);
    plant_y_ = real_outputs(plant_fmu_);
    controller_y_ = real_outputs(controller_fmu_);
  }

  size_t connected() const { return sensors_in_.size(); }

  // From instantiated: initialise (plant parameters set first), run, return every real output
  // of both FMUs after every step.
  Trajectory run(const Parameters& plant_parameters) {
    for (Component* c : {&plant_, &controller_}) {
      check(*c, c->fmi2().fmi2SetupExperiment(c->get(), fmi2False, 0.0, 0.0, fmi2False, 0.0),
            "fmi2SetupExperiment");
    }
    for (const auto& [name, value] : plant_parameters) set(plant_fmu_.variable(name), value);
    for (Component* c : {&plant_, &controller_}) {
      check(*c, c->fmi2().fmi2EnterInitializationMode(c->get()), "fmi2EnterInitializationMode");
      check(*c, c->fmi2().fmi2ExitInitializationMode(c->get()), "fmi2ExitInitializationMode");
    }
    Trajectory y;
    std::vector<double> sensors(sensors_out_.size()), commands(commands_out_.size());
    for (int k = 0; k < kSteps; ++k) {
      const double t = k * kStep;
      get(plant_, sensors_out_, sensors);
      set(controller_, sensors_in_, sensors);
      get(controller_, commands_out_, commands);
      set(plant_, commands_in_, commands);
      for (Component* c : {&plant_, &controller_}) {
        check(*c, c->fmi2().fmi2DoStep(c->get(), t, kStep, fmi2True), "fmi2DoStep");
      }
      append(plant_, plant_y_, y);
      append(controller_, controller_y_, y);
    }
    return y;
  }

  void for_both(fmi2ResetTYPE* Fmi2::*call, const char* name) {
    for (Component* c : {&plant_, &controller_}) check(*c, (c->fmi2().*call)(c->get()), name);
  }

  // A call that fails: fmi2DoStep at a communication point the FMUs have not reached.
  void fail_both() {
    for (Component* c : {&plant_, &controller_}) {
      if (c->fmi2().fmi2DoStep(c->get(), 100.0, kStep, fmi2True) != fmi2Error) {
        throw std::runtime_error("fmi2DoStep at a wrong time did not fail\n" + c->log_text());
      }
    }
  }

 private:
  void set(const cosim::ScalarVariable& v, double value) {
    const fmi2ValueReference vr = v.value_reference;
    if (v.type == cosim::VarType::Integer) {
      const fmi2Integer i = static_cast<fmi2Integer>(value);
      check(plant_, plant_.fmi2().fmi2SetInteger(plant_.get(), &vr, 1, &i), "fmi2SetInteger");
    } else {
      check(plant_, plant_.fmi2().fmi2SetReal(plant_.get(), &vr, 1, &value), "fmi2SetReal");
    }
  }
  static void get(Component& c, const std::vector<fmi2ValueReference>& r, std::vector<double>& x) {
    check(c, c.fmi2().fmi2GetReal(c.get(), r.data(), r.size(), x.data()), "fmi2GetReal");
  }
  static void set(Component& c, const std::vector<fmi2ValueReference>& r,
                  const std::vector<double>& x) {
    check(c, c.fmi2().fmi2SetReal(c.get(), r.data(), r.size(), x.data()), "fmi2SetReal");
  }
  static void append(Component& c, const std::vector<fmi2ValueReference>& r, Trajectory& y) {
    std::vector<double> x(r.size());
    get(c, r, x);
    y.insert(y.end(), x.begin(), x.end());
  }

  const BuiltFmu& plant_fmu_;
  const BuiltFmu& controller_fmu_;
  Component plant_, controller_;
  std::vector<fmi2ValueReference> sensors_out_, sensors_in_, commands_out_, commands_in_;
  std::vector<fmi2ValueReference> plant_y_, controller_y_;
};

bool bitwise_equal(const Trajectory& a, const Trajectory& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(ResetRerun, ReproducesTheFirstRunBitForBit) {
  Loop loop;
  ASSERT_EQ(loop.connected(),
            31u);  // p_W, v_W, q_WB, omega_B, ft_force_B, ft_torque_B, rotor_health
  const Trajectory first = loop.run(kPlantParameters);

  loop.for_both(&Fmi2::fmi2Reset, "fmi2Reset from stepComplete");
  EXPECT_TRUE(bitwise_equal(loop.run(kPlantParameters), first));

  loop.for_both(&Fmi2::fmi2Terminate, "fmi2Terminate");
  loop.for_both(&Fmi2::fmi2Reset, "fmi2Reset from terminated");
  EXPECT_TRUE(bitwise_equal(loop.run(kPlantParameters), first));

  loop.fail_both();
  loop.for_both(&Fmi2::fmi2Reset, "fmi2Reset from error");
  const Trajectory with_start_values = loop.run({});
  Loop fresh;
  EXPECT_TRUE(bitwise_equal(with_start_values, fresh.run({})));
  EXPECT_FALSE(bitwise_equal(with_start_values, first)) << "the plant parameters do not act";
}

}  // namespace
}  // namespace aerowrench::conformance
