// Configs of the two design problems (JSON files under design/configs/). Every parameter of the
// papers is a key; a missing or invalid key throws ConfigError naming the file and the key.
#pragma once

#include "aerowrench/design/design.hpp"
#include "aerowrench/design/required_wrench.hpp"
#include "aerowrench/optimise/park_kim.hpp"
#include "aerowrench/optimise/tognon.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace aerowrench::optimise {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ParkKimConfig {
  Design base;  // etero part, mass, inertia; directions unset
  RequiredWrenchSet task;
  ParkKimSettings settings;
  nlohmann::json json;
};

struct TognonConfig {
  Design base;
  TognonSettings settings;
  nlohmann::json json;
};

// The number of restarts, in configs and on the command line.
constexpr int kMaxRestarts = 100000;

nlohmann::json read_config_file(const std::string& path);
// Rotors on a star: r_i = R_z(phase + 2 pi (i-1) / n) [arm_radius, 0, 0] (Park & Kim eq. 22 with
// phase = pi / n; Tognon Sec. VII with phase = 0).
ParkKimConfig parse_park_kim_config(const nlohmann::json& j, const std::string& source);
TognonConfig parse_tognon_config(const nlohmann::json& j, const std::string& source);

}  // namespace aerowrench::optimise
