// aerowrench-margins: the stability margins at hover of a design flown by the pose controller
// (aerowrench/controller/stability_margins.hpp).
//   aerowrench-margins --design DESIGN.json [--gains SET.ssv]... [--set NAME=VALUE]...
//                      [--motor-time-constant S] [--delay S] [--format json|csv]
// Parameters take the DroneController FMU's names (pose_kp_attitude[1], allocator, ...): an SSP
// parameter set first, then --set, in the order given. --motor-time-constant is the lag kept in
// the loop while the delay margin is found, --delay the delay kept while the lag margin is found.
// JSON (default) or CSV on stdout; a margin no value destabilises is null in JSON, inf in CSV.
// Exit 0 (also when the loop is unstable: "stable": false), 2 on bad usage or input, with a
// message naming the cause.
#include "aerowrench/controller/stability_margins.hpp"
#include "controller_parameters.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <stdexcept>
#include <string>

using namespace aerowrench;

namespace {

constexpr const char* kUsage =
    "usage: aerowrench-margins --design DESIGN.json [--gains SET.ssv]... [--set NAME=VALUE]...\n"
    "                          [--motor-time-constant S] [--delay S] [--format json|csv]\n";

struct Args {
  std::string design;
  std::string format = "json";
  controller::FlightControllerParams params;
  controller::MarginOptions options;
};

double seconds(const std::string& option, const std::string& text) {
  size_t used = 0;
  double v = -1.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v) || v < 0.0)
    throw std::invalid_argument(option + " '" + text + "' must be a finite number >= 0 (s)");
  return v;
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "-h" || key == "--help") {
      std::cout << kUsage;
      std::exit(0);
    }
    if (i + 1 >= argc) throw std::invalid_argument(key + " needs a value");
    const std::string value = argv[++i];
    if (key == "--design") {
      a.design = value;
    } else if (key == "--gains") {
      margins::read_parameter_set(a.params, value);
    } else if (key == "--set") {
      const auto eq = value.find('=');
      if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument("--set '" + value + "': expected NAME=VALUE");
      margins::set_parameter(a.params, value.substr(0, eq), value.substr(eq + 1));
    } else if (key == "--motor-time-constant") {
      a.options.motor_time_constant_s = seconds(key, value);
    } else if (key == "--delay") {
      a.options.delay_s = seconds(key, value);
    } else if (key == "--format") {
      if (value != "json" && value != "csv")
        throw std::invalid_argument("--format must be json or csv, not '" + value + "'");
      a.format = value;
    } else {
      throw std::invalid_argument("unknown option " + key);
    }
  }
  if (a.design.empty()) throw std::invalid_argument("--design is required");
  return a;
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json gains_json(const controller::PoseGains& g) {
  auto v = [](const Eigen::Vector3d& x) { return nlohmann::json{x.x(), x.y(), x.z()}; };
  return {{"kp_position", v(g.kp_position)}, {"kd_position", v(g.kd_position)},
          {"ki_position", v(g.ki_position)}, {"kp_attitude", v(g.kp_attitude)},
          {"kd_attitude", v(g.kd_attitude)}, {"ki_attitude", v(g.ki_attitude)}};
}

void write_json(const Args& a, const controller::StabilityMargins& m) {
  nlohmann::json loops = nlohmann::json::array();
  for (const auto& l : m.loops) {
    loops.push_back({{"channel", l.channel},
                     {"loop", l.loop},
                     {"crossover_radps", number(l.crossover_radps)},
                     {"phase_margin_deg", number(l.phase_margin_rad * 180.0 / M_PI)},
                     {"delay_margin_s", number(l.delay_margin_s)},
                     {"gain_margin_upper", number(l.gain_margin_upper)},
                     {"gain_margin_lower", number(l.gain_margin_lower)}});
  }
  const nlohmann::json out = {{"design", a.design},
                              {"controller", controller::to_string(a.params.controller)},
                              {"allocator", controller::to_string(a.params.allocator)},
                              {"pose_gains", gains_json(a.params.pose_gains)},
                              {"motor_time_constant_s", a.options.motor_time_constant_s},
                              {"delay_s", a.options.delay_s},
                              {"stable", m.stable},
                              {"delay_margin_s", number(m.delay_margin_s)},
                              {"delay_crossover_radps", m.delay_crossover_radps},
                              {"delay_limiting_channel", m.delay_limiting_channel},
                              {"lag_margin_s", number(m.lag_margin_s)},
                              {"lag_crossover_radps", m.lag_crossover_radps},
                              {"lag_limiting_channel", m.lag_limiting_channel},
                              {"loops", loops}};
  std::cout << out.dump(2) << "\n";
}

void write_csv(const controller::StabilityMargins& m) {
  std::cout << std::setprecision(10)
            << "scope,channel,loop,stable,delay_margin_s,lag_margin_s,crossover_radps,"
               "phase_margin_deg,gain_margin_upper,gain_margin_lower\n";
  std::cout << "interface,all,all," << (m.stable ? "true" : "false") << "," << m.delay_margin_s
            << "," << m.lag_margin_s << "," << m.delay_crossover_radps << ",,,\n";
  for (const auto& l : m.loops) {
    std::cout << "loop," << l.channel << "," << l.loop << ",," << l.delay_margin_s << ",,"
              << l.crossover_radps << "," << l.phase_margin_rad * 180.0 / M_PI << ","
              << l.gain_margin_upper << "," << l.gain_margin_lower << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse(argc, argv);
    const Design design = read_design(a.design);
    const controller::StabilityMargins m =
        controller::stability_margins(design, a.params, a.options);
    if (a.format == "json")
      write_json(a, m);
    else
      write_csv(m);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "aerowrench-margins: " << e.what() << "\n" << kUsage;
    return 2;
  }
}
