// Stress of each built FMU through its real .so (loaded by the bundled master's loader): many
// full instantiate/setup/step/free cycles, and 20 instances alive at once stepped in a shuffled
// interleaved order, each of which must follow its solo run bit for bit (no cross-talk).
// Run under valgrind by CTest (any leak or error fails).
// usage: fmu_stress_test FMU_FILE CYCLES INSTANCES STEPS
#include "fmu.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace cosim = aerowrench::cosim;

namespace {

struct Channels {
  std::vector<fmi2ValueReference> inputs;   // driven by the test
  std::vector<fmi2ValueReference> outputs;  // compared
  std::vector<double> base;                 // operating point of the inputs
};

fmi2ValueReference ref(const cosim::ModelDescription& md, const std::string& name) {
  const cosim::ScalarVariable* v = md.find(name);
  if (v == nullptr) {
    std::fprintf(stderr, "no variable %s\n", name.c_str());
    std::exit(2);
  }
  return v->value_reference;
}

// Plant: rotor commands around 9 N; controller: a pose near hover. Both: every real output.
Channels channels(const cosim::ModelDescription& md) {
  Channels c;
  if (md.find("thrust_cmd[1]") != nullptr && md.find("thrust[1]") != nullptr) {
    for (int i = 1; i <= 12; ++i) {
      c.inputs.push_back(ref(md, "thrust_cmd[" + std::to_string(i) + "]"));
      c.base.push_back(9.0);
    }
  } else {
    const char* names[] = {"p_W[1]",  "p_W[2]",  "p_W[3]", "q_WB[1]",
                           "q_WB[2]", "q_WB[3]", "q_WB[4]"};
    const double values[] = {0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0};
    for (int i = 0; i < 7; ++i) {
      c.inputs.push_back(ref(md, names[i]));
      c.base.push_back(values[i]);
    }
  }
  for (const cosim::ScalarVariable& v : md.variables)
    if (v.causality == cosim::Causality::Output && v.type == cosim::VarType::Real)
      c.outputs.push_back(v.value_reference);
  return c;
}

// Instance k's input at step s: its own small, deterministic perturbation of the operating point.
std::vector<double> inputs_at(const Channels& c, int k, int s) {
  std::vector<double> u = c.base;
  for (size_t i = 0; i < u.size(); ++i)
    u[i] += 0.01 * std::sin(0.1 * s + 0.7 * k + 0.3 * static_cast<double>(i));
  return u;
}

struct Run {
  std::unique_ptr<cosim::FmuInstance> instance;
  std::vector<double> trajectory;
};

std::unique_ptr<cosim::FmuInstance> start(const std::shared_ptr<cosim::Fmu>& fmu,
                                          const std::string& name) {
  auto instance = std::make_unique<cosim::FmuInstance>(fmu, name, cosim::LogOptions{});
  instance->setup_experiment(0.0, 1e9);
  instance->enter_initialization_mode();
  instance->exit_initialization_mode();
  return instance;
}

void step(Run& run, const Channels& c, int k, int s, double h) {
  const std::vector<double> u = inputs_at(c, k, s);
  run.instance->set_real(c.inputs.data(), c.inputs.size(), u.data());
  run.instance->do_step(s * h, h);
  std::vector<double> y(c.outputs.size());
  run.instance->get_real(c.outputs.data(), c.outputs.size(), y.data());
  run.trajectory.insert(run.trajectory.end(), y.begin(), y.end());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s FMU_FILE CYCLES INSTANCES STEPS\n", argv[0]);
    return 2;
  }
  const int cycles = std::atoi(argv[2]), count = std::atoi(argv[3]), steps = std::atoi(argv[4]);
  if (cycles < 1 || count < 1 || steps < 1) {
    std::fprintf(stderr, "%s: CYCLES, INSTANCES and STEPS must be positive integers\n", argv[0]);
    return 2;
  }
  const double h = 0.001;
  try {
    auto fmu = std::make_shared<cosim::Fmu>(argv[1]);
    const Channels c = channels(fmu->model());
    for (int i = 0; i < cycles; ++i) {  // full cycles: instantiate, setup, initialise, step, free
      Run run{start(fmu, "cycle"), {}};
      step(run, c, i % count, 0, h);
      run.instance->terminate();
    }
    std::vector<std::vector<double>> solo(count);
    for (int k = 0; k < count; ++k) {
      Run run{start(fmu, "solo" + std::to_string(k)), {}};
      for (int s = 0; s < steps; ++s) step(run, c, k, s, h);
      solo[k] = run.trajectory;
    }
    std::vector<Run> runs(count);
    for (int k = 0; k < count; ++k) runs[k].instance = start(fmu, "together" + std::to_string(k));
    std::mt19937 rng(5);
    std::vector<int> order(count);
    for (int k = 0; k < count; ++k) order[k] = k;
    for (int s = 0; s < steps; ++s) {
      std::shuffle(order.begin(), order.end(), rng);
      for (int k : order) step(runs[k], c, k, s, h);
    }
    for (int k = 0; k < count; ++k) {
      if (runs[k].trajectory != solo[k]) {
        std::fprintf(stderr, "instance %d differs from its solo run: cross-talk\n", k);
        return 1;
      }
    }
    // Distinct inputs must give distinct trajectories, or the comparison above proves nothing.
    if (count > 1 && solo[0] == solo[1]) {
      std::fprintf(stderr,
                   "instances 0 and 1 have identical trajectories: the inputs do not act\n");
      return 1;
    }
    std::printf(
        "%s: %d cycles, %d instances x %d interleaved steps, %zu outputs each: no cross-talk\n",
        argv[1], cycles, count, steps, c.outputs.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
