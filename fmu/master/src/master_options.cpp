#include "master_options.hpp"

#include "aerowrench_version.hpp"
#include "array_range.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace aerowrench::cosim {
namespace {

double number(const std::string& text, const std::string& option) {
  try {
    size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(option + ": '" + text + "' is not a number");
}

// `component.variable=value`, one per element of an array range in the variable; the
// component is the text before the first '.'.
std::vector<Assignment> assignments(const std::string& text, const std::string& option) {
  const size_t eq = text.find('=');
  const size_t dot = text.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 >= eq) {
    throw std::invalid_argument(option + ": '" + text + "' is not component.variable=value");
  }
  std::vector<Assignment> out;
  for (std::string& variable :
       expand_array_range(text.substr(dot + 1, eq - dot - 1), option + " " + text)) {
    out.push_back({text.substr(0, dot), std::move(variable), text.substr(eq + 1)});
  }
  return out;
}

// The value of an option whose value may be left out: the next argument when it is a number.
std::optional<double> optional_number(int argc, const char* const* argv, int& i,
                                      const std::string& option) {
  if (i + 1 >= argc) return std::nullopt;
  try {
    const double value = number(argv[i + 1], option);
    ++i;
    return value;
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, separator)) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// "  OPTION VALUE" padded to the help column, then the help with its lines indented.
std::string plugin_usage(const std::string& option, const std::string& value_name,
                         std::string help) {
  std::string head = "  " + option + " " + value_name;
  head.resize(std::max<size_t>(head.size() + 1, 27), ' ');
  for (size_t at = help.find('\n'); at != std::string::npos; at = help.find('\n', at + 28)) {
    help.insert(at + 1, 27, ' ');
  }
  return head + help + "\n";
}

}  // namespace

std::string usage(const std::vector<TelemetryPlugin>& plugins,
                  const std::vector<FileParameterPlugin>& files) {
  std::string text =
      "usage: aerowrench-cosim SYSTEM.ssp|SYSTEM.ssd|MODEL.fmu [options]\n"
      "  (an .fmu runs alone: component = its modelIdentifier, times from its DefaultExperiment)\n"
      "  -o, --output-file FILE   CSV results (default results.csv), with their CSVW metadata\n"
      "                           (units, descriptions) in FILE-metadata.json\n"
      "  --start T, --stop T      start/stop time [s] (default: the SSD's DefaultExperiment)\n"
      "  --step H                 communication step [s] (default: the SSD's aerowrench "
      "annotation)\n"
      "  --algorithm A            jacobi | gauss-seidel (default: the SSD's, else gauss-seidel)\n"
      "  --order A,B,...          Gauss-Seidel order of the components (default: SSD order)\n"
      "  --set comp.var=value     set a parameter/start value before initialisation (repeatable)\n"
      "  --delay comp.input=D     delay [s] of the connection into comp.input (repeatable;\n"
      "                           rounded to the nearest multiple of the step)\n"
      "  --output comp.var|comp.* CSV column(s) (repeatable, comma lists allowed;\n"
      "                           default: every output of every component)\n"
      "                           --set, --delay, --output take array ranges: var[1..4] is\n"
      "                           var[1], var[2], var[3], var[4] (--set: one value for each)\n"
      "  --input-file CSV         inputs over time: `time` then input columns (var or comp.var);\n"
      "                           Real linear between rows, Integer/Boolean held (default:\n"
      "                           the inputs keep their start values)\n"
      "  --realtime [FACTOR]      pace the run: sim time advances at most FACTOR x wall time\n"
      "                           (default 1; e.g. to watch LCM telemetry live over udpm://)\n"
      "  --lcm URL                publish telemetry to an LCM URL (udpm://..., "
      "file:///x.lcmlog?mode=w)\n"
      "  --lcm-rate HZ            telemetry rate (default 50; period rounded to a multiple of the "
      "step,\n"
      "                           at least one step, at most the run: only t = start)\n"
      "  --lcm-prefix P           channel prefix (default AEROWRENCH_), channel = P<component>\n"
      "  --initial-inputs zero    every connected input starts at 0 and no initial output is\n"
      "                           propagated, as FMPy's simulate_ssp does (default: the\n"
      "                           sources' initial outputs)\n"
      "  --no-progress            no progress bar (it is drawn only on a terminal anyway)\n"
      "  -v, --verbose            print every FMU log message (warnings and errors always print)\n"
      "  --list                   print every variable of every component (name, causality,\n"
      "                           type, unit, start, description) and exit\n"
      "  --version                print the version and exit\n";
  for (const FileParameterPlugin& f : files) text += plugin_usage(f.option, f.value_name, f.help);
  for (const TelemetryPlugin& p : plugins) text += plugin_usage(p.option, p.value_name, p.help);
  return text;
}

Algorithm parse_algorithm(const std::string& text) {
  if (text == "jacobi") return Algorithm::Jacobi;
  if (text == "gauss-seidel" || text == "gauss_seidel" || text == "gaussseidel") {
    return Algorithm::GaussSeidel;
  }
  throw std::invalid_argument("algorithm '" + text + "' is neither jacobi nor gauss-seidel");
}

std::optional<MasterOptions> parse_command_line(int argc, const char* const* argv,
                                                const std::vector<TelemetryPlugin>& plugins,
                                                const std::vector<FileParameterPlugin>& files) {
  MasterOptions o;
  const auto file_option = [&](const std::string& arg) -> const FileParameterPlugin* {
    for (const FileParameterPlugin& f : files) {
      if (f.option == arg) return &f;
    }
    return nullptr;
  };
  const auto names_file = [&](const Assignment& a) {
    for (const FileParameterPlugin& f : files) {
      if (f.variable == a.variable) return true;
    }
    return false;
  };
  const auto plugin_of = [&](const std::string& arg) -> const TelemetryPlugin* {
    for (const TelemetryPlugin& p : plugins) {
      if (p.option == arg) return &p;
    }
    return nullptr;
  };
  bool have_system = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "-h" || arg == "--help") {
      std::fputs(usage(plugins, files).c_str(), stdout);
      return std::nullopt;
    } else if (arg == "--version") {
      std::printf("aerowrench-cosim %s\n", kAerowrenchVersion);
      return std::nullopt;
    } else if (arg == "--list") {
      o.list = true;
    } else if (arg == "--realtime") {
      o.realtime_factor = optional_number(argc, argv, i, arg).value_or(1.0);
      if (!(*o.realtime_factor > 0.0) || !std::isfinite(*o.realtime_factor)) {
        throw std::invalid_argument("--realtime: FACTOR must be positive and finite");
      }
    } else if (arg == "-o" || arg == "--output-file") {
      o.csv_file = value();
    } else if (arg == "--start") {
      o.start_time = number(value(), arg);
    } else if (arg == "--stop") {
      o.stop_time = number(value(), arg);
    } else if (arg == "--step") {
      o.step_size = number(value(), arg);
    } else if (arg == "--algorithm") {
      o.algorithm = parse_algorithm(value());
    } else if (arg == "--order") {
      o.order = split(value(), ',');
    } else if (arg == "--set") {
      for (Assignment& a : assignments(value(), arg)) {
        if (names_file(a)) a.value = user_path(a.value);
        o.overrides.push_back(std::move(a));
      }
    } else if (const FileParameterPlugin* file = file_option(arg)) {
      for (const FileSetting& given : o.file_settings) {
        if (given.option == arg) throw std::invalid_argument(arg + " is given twice");
      }
      o.file_settings.push_back({arg, file->variable, user_path(value())});
    } else if (arg == "--delay") {
      for (Assignment& a : assignments(value(), arg)) o.delays.push_back(std::move(a));
    } else if (arg == "--output") {
      for (const std::string& item : split(value(), ',')) {
        for (std::string& column : expand_array_range(item, arg + " " + item)) {
          o.outputs.push_back(std::move(column));
        }
      }
    } else if (arg == "--input-file") {
      if (o.input_file) throw std::invalid_argument("--input-file is given twice");
      o.input_file = value();
    } else if (arg == "--lcm") {
      o.lcm_url = value();
    } else if (arg == "--lcm-rate") {
      o.lcm_rate_hz = number(value(), arg);
      if (!(o.lcm_rate_hz > 0.0) || !std::isfinite(o.lcm_rate_hz)) {
        throw std::invalid_argument("--lcm-rate must be positive and finite");
      }
    } else if (arg == "--lcm-prefix") {
      o.lcm_prefix = value();
    } else if (const TelemetryPlugin* plugin = plugin_of(arg)) {
      for (const TelemetryOption& given : o.telemetry) {
        if (plugin->at_most_once && given.option == arg) {
          throw std::invalid_argument(arg + " is given twice");
        }
      }
      o.telemetry.push_back({arg, plugin->make(value())});
    } else if (arg == "--initial-inputs") {
      const std::string mode = value();
      if (mode != "zero") {
        throw std::invalid_argument("--initial-inputs '" + mode + "': the one mode is 'zero'");
      }
      o.zero_initial_inputs = true;
    } else if (arg == "--no-progress") {
      o.progress = false;
    } else if (arg == "-v" || arg == "--verbose") {
      o.verbose = true;
    } else if (!arg.empty() && arg[0] == '-') {
      throw std::invalid_argument("unknown option " + arg);
    } else if (have_system) {
      throw std::invalid_argument("more than one system file: " + o.system_file.string() + ", " +
                                  arg);
    } else {
      o.system_file = arg;
      have_system = true;
    }
  }
  if (!have_system) throw std::invalid_argument("no system file (.ssp, .ssd or .fmu) given");
  if (!o.telemetry.empty() && !o.lcm_url) {
    throw std::invalid_argument(o.telemetry.front().option + " needs --lcm");
  }
  return o;
}

}  // namespace aerowrench::cosim
