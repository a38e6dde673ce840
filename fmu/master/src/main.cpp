// aerowrench-cosim: runs an SSP system of FMI 2.0 co-simulation FMUs (see cosim_master.hpp)
// or a single .fmu (single_fmu_system.hpp), or with --list prints the variables of its
// components (variable_list.hpp).
// Exit status: 0 done, 1 an FMU call or an output failed (the complete rows so far kept),
// 2 bad input, 130 interrupted by SIGINT, SIGTERM, SIGHUP or SIGPIPE (rows so far kept, FMUs
// terminated, temporary files removed). The options of the telemetry and file-parameter
// plug-ins linked into the executable (telemetry_plugin.hpp, file_parameter.hpp) are offered
// besides the master's own.
#include "cosim_master.hpp"
#include "file_parameter.hpp"
#include "interrupt_signals.hpp"
#include "telemetry_plugin.hpp"
#include "variable_list.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <string>

int main(int argc, char** argv) {
  using namespace aerowrench::cosim;
  std::optional<MasterOptions> options;
  try {
    options = parse_command_line(argc, argv, registered_telemetry_plugins(),
                                 registered_file_parameters());
    if (!options) return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aerowrench-cosim: %s\n%s", e.what(),
                 usage(registered_telemetry_plugins(), registered_file_parameters()).c_str());
    return 2;
  }
  if (options->list) {
    try {
      std::fputs(variable_listing(options->system_file).c_str(), stdout);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "aerowrench-cosim: error: %s\n", e.what());
      return 2;
    }
    return std::fflush(stdout) == 0 ? 0 : 1;
  }
  const auto warn = [](const std::string& w) {
    std::fprintf(stderr, "aerowrench-cosim: warning: %s\n", w.c_str());
  };
  const volatile std::sig_atomic_t* interrupt = install_interrupt_handlers();
  double last_time = 0.0;
  bool started = false;
  try {
    CoSimulation simulation(*options, warn);
    started = true;
    try {
      simulation.run(interrupt);
    } catch (...) {
      last_time = simulation.summary().last_time;
      throw;
    }
    if (simulation.summary().interrupted) {
      std::fprintf(
          stderr, "aerowrench-cosim: interrupted (SIG%s); rows up to t = %.9g s are in %s\n",
          sigabbrev_np(*interrupt), simulation.summary().last_time, options->csv_file.c_str());
      return 130;
    }
    std::fprintf(stderr, "aerowrench-cosim: %ld steps of %g s (%s), %zu columns -> %s\n",
                 simulation.step_count(), simulation.step_size(),
                 simulation.algorithm() == Algorithm::Jacobi ? "jacobi" : "gauss-seidel",
                 simulation.columns().size(), options->csv_file.c_str());
  } catch (const FmuCallError& e) {
    std::fprintf(stderr, "aerowrench-cosim: error: %s\n", e.what());
    if (started) {
      std::fprintf(stderr, "aerowrench-cosim: stopped; rows up to t = %.9g s are in %s\n",
                   last_time, options->csv_file.c_str());
    }
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aerowrench-cosim: error: %s\n", e.what());
    return started ? 1 : 2;
  }
  return 0;
}
