// Command line of aerowrench-cosim.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "file_parameter.hpp"
#include "telemetry_plugin.hpp"

namespace aerowrench::cosim {

enum class Algorithm { Jacobi, GaussSeidel };

struct Assignment {
  std::string component, variable, value;  // from `component.variable=value`
};

struct MasterOptions {
  std::filesystem::path system_file;  // .ssp or .ssd
  std::filesystem::path csv_file = "results.csv";
  std::optional<double> start_time, stop_time, step_size;
  std::optional<Algorithm> algorithm;      // default: the SSD's, else Gauss-Seidel
  std::vector<std::string> order;          // Gauss-Seidel order (component names)
  std::vector<FileSetting> file_settings;  // from the file-parameter plug-ins' options
  std::vector<Assignment> overrides;       // --set comp.var=value, after file_settings
  std::vector<Assignment> delays;          // --delay comp.input=seconds
  std::vector<std::string> outputs;        // --output comp.var | comp.* ; empty: all outputs
  std::optional<std::filesystem::path> input_file;  // --input-file CSV (table_inputs.hpp)
  std::optional<std::string> lcm_url;
  double lcm_rate_hz = 50.0;
  std::string lcm_prefix = "AEROWRENCH_";
  std::vector<TelemetryOption> telemetry;  // from the plug-ins' options
  std::optional<double> realtime_factor;   // --realtime: sim time <= factor x wall time
  bool list = false;                       // --list: print the variables instead of running
  bool verbose = false;
  bool progress = true;
  // --initial-inputs zero: no initial output propagation, every connected input 0 over the
  // first step (FMPy's simulate_ssp), to compare a run with that master's.
  bool zero_initial_inputs = false;
};

// Parses argv, with the options of `plugins` and `files` besides the master's own; throws
// std::invalid_argument with a message naming the bad option (an unknown one with the nearest
// known one: "unknown option --sett (did you mean --set?)"). Returns std::nullopt after
// printing the usage for --help or the version for --version. Array ranges `var[A..B]` in
// --set, --delay and --output are expanded to one entry per element (array_range.hpp). The paths of `files` options and of `--set` on their
// variables are made absolute by user_path() (file_parameter.hpp).
std::optional<MasterOptions> parse_command_line(int argc, const char* const* argv,
                                                const std::vector<TelemetryPlugin>& plugins = {},
                                                const std::vector<FileParameterPlugin>& files = {});
Algorithm parse_algorithm(const std::string& text);
std::string usage(const std::vector<TelemetryPlugin>& plugins = {},
                  const std::vector<FileParameterPlugin>& files = {});

}  // namespace aerowrench::cosim
