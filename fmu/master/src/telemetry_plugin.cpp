#include "telemetry_plugin.hpp"

namespace aerowrench::cosim {
namespace {

// A function-local static: plug-ins register during static initialisation, in any order.
std::vector<TelemetryPlugin>& plugins() {
  static std::vector<TelemetryPlugin> list;
  return list;
}

}  // namespace

bool register_telemetry_plugin(TelemetryPlugin plugin) {
  plugins().push_back(std::move(plugin));
  return true;
}

const std::vector<TelemetryPlugin>& registered_telemetry_plugins() { return plugins(); }

}  // namespace aerowrench::cosim
