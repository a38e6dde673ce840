// aerowrench-design: the design optimisers of Park & Kim and Tognon & Franchi, and design analysis.
//   aerowrench-design park-kim CONFIG [--seed N] [--restarts N] [--workers N] [--out FILE] [--restart-log CSV]
//                              [--no-progress]
//   aerowrench-design park-kim-isotropic CONFIG [--out FILE]
//   aerowrench-design tognon CONFIG [--seed N] [--restarts N] [--workers N] [--out FILE] [--nonoptimised-out FILE]
//                            [--restart-log CSV] [--no-progress]
//   aerowrench-design analyze DESIGN.json [--task CONFIG]
//   aerowrench-design [COMMAND] --help | --version  (tool_help.hpp: the commands, options, keys)
// The analysis goes to stdout as JSON, a readable table to stderr. Exit 0 on success, 1 when no
// design is found or an output cannot be written (a message names the file; no temporary file
// remains), 2 on bad usage, config or design. --workers sets how many processes share the
// restarts (default 0: one per core); the design does not depend on it. --restart-log writes one
// CSV row per restart: when it ended, its Ipopt status, objective and whether it was accepted.
// Outputs that are an input, a device, a FIFO or a folder are refused before anything is computed.
// When stderr is a terminal, park-kim and tognon draw one progress line there while the restarts
// run (progress_line.hpp); --no-progress turns it off.
// The command line is parsed by CLI11, one subcommand per command of tool_help.cpp's table (which
// also gives the help texts, printed instead of CLI11's): `--seed 3` and `--seed=3` alike; an
// unknown command or option is refused naming the nearest known one (did_you_mean.hpp), an
// option of another command naming the command.
#include "aerowrench/cli/did_you_mean.hpp"
#include "aerowrench/design/output_file.hpp"
#include "aerowrench/optimise/analysis.hpp"
#include "aerowrench/optimise/config.hpp"
#include "aerowrench/optimise/failure_null_margin.hpp"
#include "aerowrench/optimise/forked_workers.hpp"
#include "aerowrench/optimise/progress_line.hpp"
#include "tool_help.hpp"

#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace aerowrench;
using namespace aerowrench::optimise;

namespace {

constexpr const char* kSolver =
    "Ipopt 3.11.9 (MUMPS; limited-memory or exact Hessian as configured), Clp LP verification";

constexpr const char* kMissingInput = "missing command or input file (aerowrench-design --help)";

struct Args {
  std::string command, input;
  std::map<std::string, std::string> options;  // every option given: "--seed" -> "3"
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "aerowrench-design: " << why << "\n" << usage_lines();
  std::exit(2);
}

// "--seed" of the help entry "--seed N"; a flag's entry ("--no-progress") is its name alone.
std::string option_name(const HelpEntry& entry) {
  return entry.name.substr(0, entry.name.find(' '));
}

// An option with a value ("--out FILE"), not a flag.
bool takes_value(const HelpEntry& entry) { return entry.name.find(' ') != std::string::npos; }

// One subcommand per command of the help table: its input, then its options, a repeated one
// keeping its last value. The values stay text so that integer_option() names the range.
void add_commands(CLI::App& app) {
  for (const CommandHelp& command : tool_commands()) {
    CLI::App* sub = app.add_subcommand(command.name, command.summary);
    sub->add_option("input", command.input);
    for (const HelpEntry& entry : command.options) {
      if (takes_value(entry))
        sub->add_option(option_name(entry), entry.text)
            ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
      else
        sub->add_flag(option_name(entry), entry.text)->disable_flag_override();
    }
  }
  app.add_flag("--version", "print the version");
  app.require_subcommand(0, 1);
}

// The commands, in the order of the help table.
std::vector<std::string> command_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  return names;
}

// The command is the first argument: an unknown one is refused naming the nearest, before its
// options (`optimise --help` is an unknown command, not a call for help).
void check_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || cli::is_option(argv[1])) return;
  const std::vector<std::string> names = command_names(app);
  if (std::find(names.begin(), names.end(), argv[1]) == names.end())
    throw std::invalid_argument(cli::unknown("unknown command", argv[1], names));
}

// What CLI11 left over of `app` (not its subcommands), but a "--".
std::vector<std::string> leftover(const CLI::App& app) {
  std::vector<std::string> args = app.remaining();
  args.erase(std::remove(args.begin(), args.end(), "--"), args.end());
  return args;
}

// Why CLI11 left arguments over: an option before the command, an unknown command after "--",
// an option of another command or a second input.
std::string extras_message(const CLI::App& app) {
  const std::vector<CLI::App*> commands = app.get_subcommands();
  std::vector<std::string> extras = leftover(app);
  if (!extras.empty() && cli::is_option(extras[0]))
    return extras[0].substr(0, extras[0].find('=')) +
           " goes after the command (aerowrench-design --help)";
  if (commands.empty())
    return extras.empty() ? kMissingInput
                          : cli::unknown("unknown command", extras[0], command_names(app));
  if (extras.empty()) extras = leftover(*commands[0]);
  if (extras.empty()) return kMissingInput;
  const std::string command = commands[0]->get_name();
  if (cli::is_option(extras[0]))
    return command + " takes no " + extras[0].substr(0, extras[0].find('='));
  return "unexpected argument " + extras[0] + " (" + command + " takes one " +
         find_command(command)->input + ")";
}

// The help entry of the option `name` of any command, or nullptr.
const HelpEntry* find_option(const std::string& name) {
  for (const CommandHelp& command : tool_commands())
    for (const HelpEntry& entry : command.options)
      if (option_name(entry) == name) return &entry;
  return nullptr;
}

// CLI11 misses a value only at the end of the command line (`... --seed`), and refuses a value
// joined to a flag (`--no-progress=yes`).
std::string mismatch_message(const CLI::ArgumentMismatch& e, int argc, char** argv) {
  const HelpEntry* last = find_option(argv[argc - 1]);
  if (last && takes_value(*last)) return option_name(*last) + " needs a value";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const std::size_t equals = arg.find('=');
    const HelpEntry* flag = find_option(arg.substr(0, equals));
    if (flag && !takes_value(*flag) && equals != std::string::npos)
      return option_name(*flag) + " takes no value";
  }
  return e.what();
}

// The command, its input and the options given.
Args command_args(const CLI::App& sub) {
  Args args{sub.get_name(), "", {}};
  for (const CLI::Option* option : sub.get_options()) {
    if (option->count() == 0 || option == sub.get_help_ptr()) continue;
    if (option->get_positional())
      args.input = option->as<std::string>();
    else
      args.options[option->get_name()] = option->as<std::string>();
  }
  return args;
}

// --help, --version and COMMAND --help print to stdout and exit 0; bad usage exits 2.
Args parse_args(CLI::App& app, int argc, char** argv) {
  try {
    check_command(app, argc, argv);
    cli::refuse_unknown_options(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    const std::vector<CLI::App*> commands = app.get_subcommands();
    std::cout << (commands.empty() ? tool_help(AEROWRENCH_VERSION)
                                   : command_help(*find_command(commands[0]->get_name())));
    std::exit(0);
  } catch (const CLI::ExtrasError&) {
    usage(extras_message(app));
  } catch (const CLI::ArgumentMismatch& e) {
    usage(mismatch_message(e, argc, argv));
  } catch (const CLI::ParseError& e) {
    usage(e.what());
  } catch (const std::invalid_argument& e) {
    usage(e.what());
  }
  if (app.get_option("--version")->count() > 0) {
    std::cout << "aerowrench-design " << AEROWRENCH_VERSION << "\n";
    std::exit(0);
  }
  const std::vector<CLI::App*> commands = app.get_subcommands();
  if (commands.empty() || commands[0]->get_option("input")->count() == 0) usage(kMissingInput);
  return command_args(*commands[0]);
}

int integer_option(const Args& args, const std::string& key, int fallback, int lo, int hi) {
  const auto it = args.options.find(key);
  if (it == args.options.end()) return fallback;
  try {
    std::size_t used = 0;
    const int value = std::stoi(it->second, &used);
    if (used != it->second.size() || value < lo || value > hi) throw std::invalid_argument("range");
    return value;
  } catch (const std::exception&) {
    usage(key + " needs an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
          "], got '" + it->second + "'");
  }
}

nlohmann::json restart_log(const std::vector<RestartRecord>& records) {
  nlohmann::json log = nlohmann::json::array();
  for (const auto& r : records)
    log.push_back({{"restart", r.index},
                   {"status", r.status},
                   {"verified", r.verified},
                   {"objective", r.objective},
                   {"reason", r.reason}});
  return log;
}

std::string option(const Args& args, const std::string& key) {
  const auto it = args.options.find(key);
  return it == args.options.end() ? std::string() : it->second;
}

// Every output path checked before any work: not an input, a device, a FIFO or a folder.
void check_outputs(const Args& args, const std::vector<std::string>& outputs) {
  std::vector<std::string> taken{args.input};
  for (const std::string& key : outputs) {
    const std::string path = option(args, key);
    if (path.empty()) continue;
    check_output_path(path, taken);
    taken.push_back(path);
  }
}

std::string restart_csv(const std::vector<RestartRecord>& records) {
  std::ostringstream csv;
  csv << std::setprecision(17) << "restart,finished_s,status,objective,accepted\n";
  for (const auto& r : records)
    csv << r.index << "," << r.finished_s << "," << r.status << "," << r.objective << ","
        << (r.verified ? 1 : 0) << "\n";
  return csv.str();
}

// The progress line of a multi-start minimising `objective`: only when stderr is a terminal and
// --no-progress is not given.
std::unique_ptr<ProgressLine> progress_line(const Args& args, const std::string& objective) {
  if (args.options.count("--no-progress") || isatty(STDERR_FILENO) != 1) return nullptr;
  return std::make_unique<ProgressLine>(objective, STDERR_FILENO);
}

// Ends the line with the kept design: every restart done, its objective and restart.
void finish_progress(ProgressLine* line, int restarts, const OptimisationResult& r) {
  if (line) line->finish({restarts, restarts, r.objective, r.found ? r.best_restart : -1});
}

void finish(Design design, nlohmann::json provenance, const std::optional<RequiredWrenchSet>& task,
            const VerificationOptions& options, const std::string& out,
            const std::string& default_out, const std::vector<std::string>& inputs) {
  if (task) provenance["task"] = task_to_json(*task);
  design.provenance_json = provenance.dump();
  const nlohmann::json analysis = analyse_design(design, task, options);
  design.analysis_json = analysis.dump();
  const std::string path = out.empty() ? default_out : out;
  std::cout << analysis.dump(2) << "\n" << std::flush;
  write_design(design, path, inputs);
  std::cerr << "design written to " << path << "\n" << analysis_table(analysis);
}

int run_park_kim(const Args& args, bool isotropic) {
  check_outputs(args, {"--out", "--restart-log"});
  ParkKimConfig config = parse_park_kim_config(read_config_file(args.input), args.input);
  config.settings.seed = static_cast<std::uint64_t>(integer_option(
      args, "--seed", static_cast<int>(config.settings.seed), 0, std::numeric_limits<int>::max()));
  config.settings.restarts =
      integer_option(args, "--restarts", config.settings.restarts, 1, kMaxRestarts);
  config.settings.workers =
      integer_option(args, "--workers", config.settings.workers, 0, kMaxWorkers);
  const std::string out = option(args, "--out");
  const std::vector<std::string> inputs{args.input};
  nlohmann::json provenance{
      {"config", config.json}, {"config_file", args.input}, {"solver", kSolver}};
  if (isotropic) {
    const IsotropicResult r =
        optimise_isotropic(config.base, config.task, config.settings.verification);
    for (const auto& note : r.notes) std::cerr << note << "\n";
    if (!r.found) {
      std::cerr << "aerowrench-design: " << r.message << "; no design written\n";
      return 1;
    }
    Design design = r.design;
    design.name = "park-kim-isotropic-baseline";
    provenance.update(
        {{"problem", "park-kim-isotropic-baseline"},
         {"method",
          "common tilt alpha about every arm, alternating with the spin: v_i = R_z(psi_i) R_x(s "
          "sigma_i alpha) e_3; smallest alpha with RW_total inside AW (scan + bisection)"},
         {"tilt_deg", r.alpha_rad * 180.0 / M_PI},
         {"tilt_sign", r.tilt_sign},
         {"notes", r.notes},
         {"objective_sum_u_1_5", r.objective},
         {"time_s", r.seconds},
         {"status", "verified"}});
    finish(design, provenance, config.task, config.settings.verification, out,
           "park_kim_isotropic.json", inputs);
    return 0;
  }
  const std::unique_ptr<ProgressLine> line = progress_line(args, "hover power sum u^1.5");
  const OptimisationResult r =
      optimise_park_kim(config.base, config.task, config.settings, line.get());
  finish_progress(line.get(), config.settings.restarts, r);
  if (!r.found) {
    std::cerr << "aerowrench-design: " << r.message << "; no design written\n";
    return 1;
  }
  provenance.update({{"problem", "park-kim-nonisotropic"},
                     {"method", "Park & Kim eqs. 21a-e, multi-start interior point"},
                     {"seed", config.settings.seed},
                     {"restarts", config.settings.restarts},
                     {"best_restart", r.best_restart},
                     {"status", r.solver_status},
                     {"objective_sum_u_1_5", r.objective},
                     {"time_s", r.seconds},
                     {"restart_log", restart_log(r.restarts)}});
  if (!option(args, "--restart-log").empty())
    write_output_file(option(args, "--restart-log"), restart_csv(r.restarts), inputs);
  Design design = r.design;
  finish(design, provenance, config.task, config.settings.verification, out,
         "park_kim_optimised.json", inputs);
  return 0;
}

int run_tognon(const Args& args) {
  check_outputs(args, {"--out", "--nonoptimised-out", "--restart-log"});
  TognonConfig config = parse_tognon_config(read_config_file(args.input), args.input);
  config.settings.seed = static_cast<std::uint64_t>(integer_option(
      args, "--seed", static_cast<int>(config.settings.seed), 0, std::numeric_limits<int>::max()));
  config.settings.restarts =
      integer_option(args, "--restarts", config.settings.restarts, 1, kMaxRestarts);
  config.settings.workers =
      integer_option(args, "--workers", config.settings.workers, 0, kMaxWorkers);
  const std::vector<std::string> inputs{args.input};
  const bool fault_tolerant = config.settings.objective == TognonObjective::kWorstSingleFailureCond;
  const std::unique_ptr<ProgressLine> line =
      progress_line(args, fault_tolerant ? "worst failure cond(F)" : "cond(F)");
  const TognonResult r = optimise_tognon(config.base, config.settings, line.get());
  finish_progress(line.get(), config.settings.restarts, r.optimised);
  if (!r.optimised.found) {
    std::cerr << "aerowrench-design: " << r.optimised.message << "; no design written\n";
    return 1;
  }
  nlohmann::json provenance{{"config", config.json},
                            {"config_file", args.input},
                            {"solver", kSolver},
                            {"seed", config.settings.seed},
                            {"restarts", config.settings.restarts},
                            {"newton_iterations", config.settings.newton_iterations},
                            {"time_s", r.optimised.seconds},
                            {"hover_allocation", "Tognon eqs. 12-13 with b = 1"}};
  nlohmann::json optimised = provenance;
  optimised.update(
      {{"problem", fault_tolerant ? "tognon-omniplus-min-worst-single-failure-cond"
                                  : "tognon-omniplus-min-cond"},
       {"method", fault_tolerant ? "Tognon & Franchi Algorithm 1 (Problem 3), then min over the "
                                   "directions of max_r cond(F without rotor r) s.t. |v_i| = 1, "
                                   "F 1 = 0 (epigraph form, one eigenvalue block per failure)"
                                 : "Tognon & Franchi Algorithm 1 (Problem 3)"},
       {"best_restart", r.optimised.best_restart},
       {"status", r.optimised.solver_status},
       {"kept_point",
        "per restart: the least-cond(F) near-feasible iterate of a short Ipopt run on cond(F), "
        "then "
        "the epigraph problem min log a - log b s.t. b <= lambda_k(F F^T) <= a from it; the better "
        "point, projected onto F 1 = 0, |v_i| = 1 by Gauss-Newton"},
       {fault_tolerant ? "objective_worst_single_failure_cond_F" : "objective_cond_F",
        r.optimised.objective},
       {"restart_log", restart_log(r.optimised.restarts)}});
  if (!config.settings.tolerated_failures.empty()) {
    const RotorGeometry geometry = rotor_geometry(config.base);
    nlohmann::json tolerated = nlohmann::json::array();
    for (const int k : config.settings.tolerated_failures)
      tolerated.push_back(
          {{"rotor", k + 1},
           {"null_margin",
            failure_null_margin(geometry, stacked_directions(r.optimised.design), k).margin}});
    optimised["tolerated_failures"] = tolerated;
    optimised["method"] = optimised["method"].get<std::string>() +
                          ", and for each tolerated rotor k a null vector of F without k with mean "
                          "1 and every entry >= tolerated_null_margin";
  }
  if (!option(args, "--restart-log").empty())
    write_output_file(option(args, "--restart-log"), restart_csv(r.optimised.restarts), inputs);
  Design design = r.optimised.design;
  finish(design, optimised, std::nullopt, {}, option(args, "--out"), "tognon_optimised.json",
         inputs);
  if (args.options.count("--nonoptimised-out")) {
    nlohmann::json plain = provenance;
    plain.update({{"problem", "tognon-omniplus-nonoptimised"},
                  {"method",
                   "Algorithm 1 lines 3-6 only (random vectoring + Newton-Raphson projection), the "
                   "start of the kept optimum"},
                  {"restart", r.optimised.best_restart},
                  {"status", "not optimised"}});
    Design nonopt = r.nonoptimised;
    const std::size_t at = config.base.name.rfind("-optimised");
    nonopt.name = at == std::string::npos ? config.base.name + "-nonoptimised"
                                          : config.base.name.substr(0, at) + "-nonoptimised";
    std::cerr << "non-optimised (Newton-Raphson) design: cond(F) = " << r.nonoptimised_cond
              << ", |F 1| = " << r.nonoptimised_balance << "\n";
    finish(nonopt, plain, std::nullopt, {}, args.options.at("--nonoptimised-out"), "", inputs);
  }
  return 0;
}

// The task of `--task CONFIG` (a park-kim config) for `design`; its hover wrench must be the design's.
std::optional<RequiredWrenchSet> task_option(const Args& args, const Design& design) {
  const std::string path = option(args, "--task");
  if (path.empty()) return task_from_provenance(design);
  const ParkKimConfig config = parse_park_kim_config(read_config_file(path), path);
  const double config_weight = config.base.mass_kg * config.base.gravity_mps2;
  const double design_weight = design.mass_kg * design.gravity_mps2;
  if (std::abs(config_weight - design_weight) > 1e-9 * design_weight) {
    std::ostringstream why;
    why << path << ": the task's weight m g = " << config_weight << " N differs from the design's "
        << design_weight << " N (" << args.input << ")";
    throw ConfigError(why.str());
  }
  return config.task;
}

int run_analyze(const Args& args) {
  const Design design = read_design(args.input);
  const nlohmann::json analysis = analyse_design(design, task_option(args, design));
  std::cout << analysis.dump(2) << "\n";
  std::cerr << design.name << " (" << args.input << ")\n" << analysis_table(analysis);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("aerowrench-design: multirotor design and design analysis", "aerowrench-design");
  add_commands(app);
  const Args args = parse_args(app, argc, argv);
  try {
    if (args.command == "park-kim") return run_park_kim(args, false);
    if (args.command == "park-kim-isotropic") return run_park_kim(args, true);
    if (args.command == "tognon") return run_tognon(args);
    return run_analyze(args);
  } catch (const OutputError& e) {
    std::cerr << "aerowrench-design: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "aerowrench-design: " << e.what() << "\n";
    return 2;
  }
}
