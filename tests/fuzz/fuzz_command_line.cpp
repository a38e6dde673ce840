// aerowrench-cosim's command line (parse_command_line) on arbitrary arguments: the input split
// at NUL bytes, with one file-parameter and one telemetry plug-in option as the executable has
// them. Only std::invalid_argument may come out; a parsed result keeps the invariants the master
// relies on.
#include "master_options.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace aerowrench::cosim;

const std::vector<FileParameterPlugin> kFiles{{"--design", "design", "FILE", "a design file"}};

const std::vector<TelemetryPlugin> kPlugins{
    {"--lcm-drone", "PLANT", "drone telemetry",
     [](const std::string& value) -> std::shared_ptr<TelemetryExtension> {
       if (value.empty()) throw std::invalid_argument("--lcm-drone: no component given");
       return nullptr;
     },
     true}};

std::vector<std::string> arguments(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"aerowrench-cosim"};
  std::string current;
  for (std::size_t i = 0; i < size && args.size() < 64; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(data[i]));
    }
  }
  if (!current.empty() && args.size() < 64) args.push_back(current);
  return args;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // --help and --version print to stdout: away from the fuzzer's output.
  if (!std::freopen("/dev/null", "w", stdout)) std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> args = arguments(data, size);
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  try {
    const auto options =
        parse_command_line(static_cast<int>(argv.size()), argv.data(), kPlugins, kFiles);
    if (options) {
      if (!(options->lcm_rate_hz > 0.0)) std::abort();
      if (!options->telemetry.empty() && !options->lcm_url) std::abort();
      if (options->realtime_factor && !(*options->realtime_factor > 0.0)) std::abort();
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
