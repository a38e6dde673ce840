// Command line of aerowrench-cosim.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace aerowrench::cosim {

enum class Algorithm { Jacobi, GaussSeidel };

struct Assignment {
  std::string component, variable, value;  // from `component.variable=value`
};

struct MasterOptions {
  std::filesystem::path system_file;             // .ssp or .ssd
  std::filesystem::path csv_file = "results.csv";
  std::optional<double> start_time, stop_time, step_size;
  std::optional<Algorithm> algorithm;            // default: the SSD's, else Gauss-Seidel
  std::vector<std::string> order;                // Gauss-Seidel order (component names)
  std::vector<Assignment> overrides;             // --set comp.var=value
  std::vector<Assignment> delays;                // --delay comp.input=seconds
  std::vector<std::string> outputs;              // --output comp.var | comp.* ; empty: all outputs
  std::optional<std::string> lcm_url;
  double lcm_rate_hz = 50.0;
  std::string lcm_prefix = "AEROWRENCH_";
  std::vector<std::string> lcm_drone;            // {plant, controller} component names
  bool verbose = false;
  bool progress = true;
};

// Parses argv; throws std::invalid_argument with a message naming the bad option.
// Returns std::nullopt after printing the usage for --help.
std::optional<MasterOptions> parse_command_line(int argc, const char* const* argv);
Algorithm parse_algorithm(const std::string& text);
const char* usage();

}  // namespace aerowrench::cosim
