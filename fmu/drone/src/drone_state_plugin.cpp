// The --lcm-drone option of aerowrench-cosim: publishes aerowrench.drone_state_t on
// <prefix>DRONE_STATE from a plant and (optionally) a controller component. Linked into the
// master's executable as a telemetry plug-in (fmu/master/src/telemetry_plugin.hpp).
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "aerowrench/drone/drone_state_telemetry.hpp"
#include "telemetry_plugin.hpp"

namespace aerowrench::drone {
namespace {

class DroneStateExtension : public cosim::TelemetryExtension {
 public:
  explicit DroneStateExtension(std::vector<std::string> components)
      : components_(std::move(components)) {}

  // Every variable drone_state_sources reads must be an output of the component in that role,
  // but of the rotor channels (kMaxRotors of them, a design may have fewer) only the first.
  void check(const cosim::CausalityLookup& causality) override {
    std::vector<std::pair<size_t, std::string>> wanted;      // role index, variable name
    std::map<std::pair<size_t, std::string>, int> elements;  // role index, array name -> count
    drone_state_sources([&](const std::string& role, const std::string& name) -> const double* {
      const size_t which = role == "plant" ? 0 : 1;
      const size_t bracket = name.find('[');
      if (which < components_.size() && bracket != std::string::npos) {
        wanted.emplace_back(which, name);
        ++elements[{which, name.substr(0, bracket)}];
      }
      return nullptr;
    });
    for (const auto& [which, name] : wanted) {
      const std::string array = name.substr(0, name.find('['));
      if (elements[{which, array}] == kMaxRotors && name != array + "[1]") continue;
      const std::string found = causality(components_[which], name);
      if (found != "output") {
        throw std::invalid_argument(
            "--lcm-drone: component '" + components_[which] + "' (the " +
            (which == 0 ? "plant" : "controller") + ") has no output '" + name + "'" +
            (found.empty() ? std::string() : " ('" + name + "' is its " + found + ")"));
      }
    }
  }

  void bind(const cosim::VariableLookup& find) override {
    sources_ = drone_state_sources([&](const std::string& role, const std::string& name) {
      const size_t which = role == "plant" ? 0 : 1;
      return which < components_.size() ? find(components_[which], name) : nullptr;
    });
  }

  void publish(lcm_t* lcm, const std::string& channel_prefix, double sim_time_s) override {
    if (!telemetry_) telemetry_.emplace(lcm, channel_prefix + "DRONE_STATE", sources_);
    telemetry_->publish(sim_time_s);
  }

 private:
  std::vector<std::string> components_;  // {plant, controller}
  DroneStateSources sources_;
  std::optional<DroneStateTelemetry> telemetry_;
};

std::shared_ptr<cosim::TelemetryExtension> make_extension(const std::string& value) {
  std::vector<std::string> components;
  std::stringstream stream(value);
  for (std::string item; std::getline(stream, item, ',');) {
    if (!item.empty()) components.push_back(item);
  }
  if (components.empty() || components.size() > 2) {
    throw std::invalid_argument("--lcm-drone takes PLANT or PLANT,CONTROLLER");
  }
  return std::make_shared<DroneStateExtension>(std::move(components));
}

const bool registered = cosim::register_telemetry_plugin(
    {"--lcm-drone", "PLANT[,CTRL]",
     "also publish aerowrench.drone_state_t on P DRONE_STATE from\n"
     "these components (plant and controller variable names)",
     make_extension, true});

}  // namespace
}  // namespace aerowrench::drone
