#include "master_options.hpp"

#include "aerowrench_version.hpp"
#include "array_range.hpp"
#include "command_line.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

namespace aerowrench::cosim {
namespace {

std::optional<double> to_number(const std::string& text) {
  try {
    size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

double number(const std::string& text, const std::string& option) {
  if (const std::optional<double> value = to_number(text)) return *value;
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

// argv without argv[0], with a number after a bare --realtime joined to it ("--realtime=2"):
// CLI11 would take any next argument, the system file too, as an optional value.
std::vector<std::string> joined_realtime_factor(int argc, const char* const* argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    args.emplace_back(argv[i]);
    if (args.back() == "--realtime" && i + 1 < argc && to_number(argv[i + 1])) {
      args.back() += std::string("=") + argv[++i];
    }
  }
  return args;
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
      "  --version                print the version and exit\n"
      "  -h, --help               print this help and exit\n";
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

namespace {

// The master's options and the plug-ins' on a CLI11 app, every value taken as text. The
// arguments are applied one by one in the order given (App::parse_order), so repeated
// options keep their order and the first bad argument is the one reported.
class CommandLine {
 public:
  CommandLine(const std::vector<TelemetryPlugin>& plugins,
              const std::vector<FileParameterPlugin>& files);
  // std::nullopt after --help or --version.
  std::optional<MasterOptions> parse(int argc, const char* const* argv);

 private:
  using Action = std::function<void(const std::string& value)>;
  void option(const std::string& names, Action action);
  void flag(const std::string& names, std::function<void()> action);
  void add_run_options();
  void add_output_options();
  void add_lcm_options();
  void add_plugin_options();
  void add_other_options();
  void set(const std::string& text);
  void output(const std::string& text);
  void realtime(const std::string& value);
  void system_file(const std::string& path);
  void telemetry(const TelemetryPlugin& plugin, const std::string& value);
  void file_setting(const FileParameterPlugin& file, const std::string& path);
  void apply();
  void check() const;

  const std::vector<TelemetryPlugin>& plugins_;
  const std::vector<FileParameterPlugin>& files_;
  CLI::App app_;
  std::map<const CLI::Option*, Action> actions_;
  MasterOptions o_;
  bool have_system_ = false;
  bool done_ = false;  // --help or --version printed
};

CommandLine::CommandLine(const std::vector<TelemetryPlugin>& plugins,
                         const std::vector<FileParameterPlugin>& files)
    : plugins_(plugins), files_(files), app_("aerowrench-cosim") {
  app_.set_help_flag();  // -h/--help is applied in order like the others (usage() is the text)
  add_run_options();
  add_output_options();
  add_lcm_options();
  add_plugin_options();
  add_other_options();
  actions_[app_.add_option("system")->take_all()->allow_extra_args()] =
      [this](const std::string& path) { system_file(path); };
}

// An option that takes one value each time it is given.
void CommandLine::option(const std::string& names, Action action) {
  actions_[app_.add_option(names)->take_all()] = std::move(action);
}

// A flag; given a value ("--list=x") it is an error.
void CommandLine::flag(const std::string& names, std::function<void()> action) {
  const CLI::Option* added = app_.add_flag(names)->take_all();
  actions_[added] = [name = added->get_name(), action = std::move(action)](const std::string& v) {
    if (v != "true") throw std::invalid_argument(name + " takes no value");
    action();
  };
}

void CommandLine::add_run_options() {
  option("--start", [this](const std::string& v) { o_.start_time = number(v, "--start"); });
  option("--stop", [this](const std::string& v) { o_.stop_time = number(v, "--stop"); });
  option("--step", [this](const std::string& v) { o_.step_size = number(v, "--step"); });
  option("--algorithm", [this](const std::string& v) { o_.algorithm = parse_algorithm(v); });
  option("--order", [this](const std::string& v) { o_.order = split(v, ','); });
  option("--set", [this](const std::string& v) { set(v); });
  option("--delay", [this](const std::string& v) {
    for (Assignment& a : assignments(v, "--delay")) o_.delays.push_back(std::move(a));
  });
  option("--input-file", [this](const std::string& v) {
    if (o_.input_file) throw std::invalid_argument("--input-file is given twice");
    o_.input_file = v;
  });
  option("--initial-inputs", [this](const std::string& v) {
    if (v != "zero") {
      throw std::invalid_argument("--initial-inputs '" + v + "': the one mode is 'zero'");
    }
    o_.zero_initial_inputs = true;
  });
  // A flag that takes an optional value: joined_realtime_factor() joins a given factor.
  actions_[app_.add_flag("--realtime")->take_all()] = [this](const std::string& v) { realtime(v); };
}

void CommandLine::add_output_options() {
  option("-o,--output-file", [this](const std::string& v) { o_.csv_file = v; });
  option("--output", [this](const std::string& v) { output(v); });
  flag("--no-progress", [this] { o_.progress = false; });
  flag("-v,--verbose", [this] { o_.verbose = true; });
}

void CommandLine::add_lcm_options() {
  option("--lcm", [this](const std::string& v) { o_.lcm_url = v; });
  option("--lcm-rate", [this](const std::string& v) {
    o_.lcm_rate_hz = number(v, "--lcm-rate");
    if (!(o_.lcm_rate_hz > 0.0) || !std::isfinite(o_.lcm_rate_hz)) {
      throw std::invalid_argument("--lcm-rate must be positive and finite");
    }
  });
  option("--lcm-prefix", [this](const std::string& v) { o_.lcm_prefix = v; });
}

void CommandLine::add_plugin_options() {
  for (const FileParameterPlugin& f : files_) {
    option(f.option, [this, &f](const std::string& v) { file_setting(f, v); });
  }
  for (const TelemetryPlugin& p : plugins_) {
    option(p.option, [this, &p](const std::string& v) { telemetry(p, v); });
  }
}

void CommandLine::add_other_options() {
  flag("--list", [this] { o_.list = true; });
  flag("-h,--help", [this] {
    std::fputs(usage(plugins_, files_).c_str(), stdout);
    done_ = true;
  });
  flag("--version", [this] {
    std::printf("aerowrench-cosim %s\n", kAerowrenchVersion);
    done_ = true;
  });
}

void CommandLine::set(const std::string& text) {
  for (Assignment& a : assignments(text, "--set")) {
    const bool names_file = std::any_of(files_.begin(), files_.end(),
                                        [&](const auto& f) { return f.variable == a.variable; });
    if (names_file) a.value = user_path(a.value);
    o_.overrides.push_back(std::move(a));
  }
}

void CommandLine::output(const std::string& text) {
  for (const std::string& item : split(text, ',')) {
    for (std::string& column : expand_array_range(item, "--output " + item)) {
      o_.outputs.push_back(std::move(column));
    }
  }
}

// "true" for a bare --realtime (CLI11's value of a flag), else the joined factor.
void CommandLine::realtime(const std::string& value) {
  o_.realtime_factor = value == "true" ? 1.0 : number(value, "--realtime");
  if (!(*o_.realtime_factor > 0.0) || !std::isfinite(*o_.realtime_factor)) {
    throw std::invalid_argument("--realtime: FACTOR must be positive and finite");
  }
}

void CommandLine::system_file(const std::string& path) {
  if (have_system_) {
    throw std::invalid_argument("more than one system file: " + o_.system_file.string() + ", " +
                                path);
  }
  o_.system_file = path;
  have_system_ = true;
}

void CommandLine::telemetry(const TelemetryPlugin& plugin, const std::string& value) {
  for (const TelemetryOption& given : o_.telemetry) {
    if (plugin.at_most_once && given.option == plugin.option) {
      throw std::invalid_argument(plugin.option + " is given twice");
    }
  }
  o_.telemetry.push_back({plugin.option, plugin.make(value)});
}

void CommandLine::file_setting(const FileParameterPlugin& file, const std::string& path) {
  for (const FileSetting& given : o_.file_settings) {
    if (given.option == file.option) throw std::invalid_argument(file.option + " is given twice");
  }
  o_.file_settings.push_back({file.option, file.variable, user_path(path)});
}

void CommandLine::apply() {
  std::map<const CLI::Option*, size_t> used;  // the results of each option applied so far
  for (const CLI::Option* given : app_.parse_order()) {
    actions_.at(given)(given->results().at(used[given]++));
    if (done_) return;
  }
}

void CommandLine::check() const {
  if (!have_system_) throw std::invalid_argument("no system file (.ssp, .ssd or .fmu) given");
  if (!o_.telemetry.empty() && !o_.lcm_url) {
    throw std::invalid_argument(o_.telemetry.front().option + " needs --lcm");
  }
}

std::optional<MasterOptions> CommandLine::parse(int argc, const char* const* argv) {
  parse_arguments(app_, joined_realtime_factor(argc, argv));
  apply();
  if (done_) return std::nullopt;
  check();
  return std::move(o_);
}

}  // namespace

std::optional<MasterOptions> parse_command_line(int argc, const char* const* argv,
                                                const std::vector<TelemetryPlugin>& plugins,
                                                const std::vector<FileParameterPlugin>& files) {
  return CommandLine(plugins, files).parse(argc, argv);
}

}  // namespace aerowrench::cosim
