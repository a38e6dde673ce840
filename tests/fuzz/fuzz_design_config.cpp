// The aerowrench-design config readers (read_config_file, parse_park_kim_config,
// parse_tognon_config) on a file holding arbitrary bytes: only ConfigError may come out,
// and an accepted config holds finite numbers only.
#include "aerowrench/optimise/config.hpp"
#include "fuzz_input_file.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace {

using namespace aerowrench;

void require_finite(bool finite, const char* what) {
  if (!finite) {
    std::fprintf(stderr, "an accepted config yields a non-finite %s\n", what);
    std::abort();
  }
}

void check_base(const Design& base) {
  require_finite(std::isfinite(base.mass_kg) && std::isfinite(base.gravity_mps2),
                 "mass or gravity");
  require_finite(base.inertia_B_kgm2.allFinite(), "inertia");
  for (const Rotor& r : base.rotors) {
    require_finite(r.position_B_m.allFinite() && std::isfinite(r.drag_ratio_m) &&
                       std::isfinite(r.thrust_min_N) && std::isfinite(r.thrust_max_N) &&
                       std::isfinite(r.thrust_coefficient),
                   "rotor parameter");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fuzz::InputFile file("config", "config.json");
  nlohmann::json j;
  try {
    j = optimise::read_config_file(file.write(data, size).string());
  } catch (const optimise::ConfigError&) {
    return 0;
  }
  try {
    const optimise::ParkKimConfig c = optimise::parse_park_kim_config(j, "fuzz.json");
    check_base(c.base);
    require_finite(c.task.hover.allFinite() && std::isfinite(c.task.ball_radius_N),
                   "required wrench set");
    for (const auto& w : c.task.contacts) require_finite(w.allFinite(), "contact wrench");
  } catch (const optimise::ConfigError&) {
  }
  try {
    check_base(optimise::parse_tognon_config(j, "fuzz.json").base);
  } catch (const optimise::ConfigError&) {
  }
  return 0;
}
