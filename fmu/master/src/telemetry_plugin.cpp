#include "telemetry_plugin.hpp"

#include "plugin_registry.hpp"

namespace aerowrench::cosim {

bool register_telemetry_plugin(TelemetryPlugin plugin) {
  plugin_registry<TelemetryPlugin>().push_back(std::move(plugin));
  return true;
}

const std::vector<TelemetryPlugin>& registered_telemetry_plugins() {
  return plugin_registry<TelemetryPlugin>();
}

}  // namespace aerowrench::cosim
