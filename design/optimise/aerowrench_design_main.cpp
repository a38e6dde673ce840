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
#include "aerowrench/design/output_file.hpp"
#include "aerowrench/optimise/analysis.hpp"
#include "aerowrench/optimise/config.hpp"
#include "aerowrench/optimise/failure_null_margin.hpp"
#include "aerowrench/optimise/forked_workers.hpp"
#include "aerowrench/optimise/progress_line.hpp"
#include "tool_help.hpp"

#include <unistd.h>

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

struct Args {
  std::string command, input;
  std::map<std::string, std::string> options;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "aerowrench-design: " << why << "\n" << usage_lines();
  std::exit(2);
}

bool is_help(const std::string& arg) { return arg == "--help" || arg == "-h"; }

// --help, --version and COMMAND --help print to stdout and exit 0.
Args parse_args(int argc, char** argv) {
  if (argc == 2 && is_help(argv[1])) {
    std::cout << tool_help(AEROWRENCH_VERSION);
    std::exit(0);
  }
  if (argc == 2 && std::string(argv[1]) == "--version") {
    std::cout << "aerowrench-design " << AEROWRENCH_VERSION << "\n";
    std::exit(0);
  }
  if (argc >= 3 && std::any_of(argv + 2, argv + argc, is_help)) {
    const CommandHelp* command = find_command(argv[1]);
    if (!command) usage(std::string("unknown command ") + argv[1]);
    std::cout << command_help(*command);
    std::exit(0);
  }
  if (argc < 3) usage("missing command or input file (aerowrench-design --help)");
  Args args{argv[1], argv[2], {}};
  for (int i = 3; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "--no-progress") {  // the one option without a value
      args.options[key] = "";
      continue;
    }
    if (key != "--seed" && key != "--restarts" && key != "--workers" && key != "--out" &&
        key != "--nonoptimised-out" && key != "--restart-log" && key != "--task")
      usage("unknown option " + key);
    if (i + 1 >= argc) usage(key + " needs a value");
    args.options[key] = argv[++i];
  }
  return args;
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

// Only the options `allowed` for this command; every output path checked before any work.
void check_options(const Args& args, const std::vector<std::string>& allowed,
                   const std::vector<std::string>& outputs) {
  for (const auto& [key, value] : args.options)
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      usage(args.command + " takes no " + key);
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
  if (isotropic)
    check_options(args, {"--out"}, {"--out"});
  else
    check_options(args,
                  {"--seed", "--restarts", "--workers", "--out", "--restart-log", "--no-progress"},
                  {"--out", "--restart-log"});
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
  check_options(args,
                {"--seed", "--restarts", "--workers", "--out", "--nonoptimised-out",
                 "--restart-log", "--no-progress"},
                {"--out", "--nonoptimised-out", "--restart-log"});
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
  check_options(args, {"--task"}, {});
  const Design design = read_design(args.input);
  const nlohmann::json analysis = analyse_design(design, task_option(args, design));
  std::cout << analysis.dump(2) << "\n";
  std::cerr << design.name << " (" << args.input << ")\n" << analysis_table(analysis);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse_args(argc, argv);
  try {
    if (args.command == "park-kim") return run_park_kim(args, false);
    if (args.command == "park-kim-isotropic") return run_park_kim(args, true);
    if (args.command == "tognon") return run_tognon(args);
    if (args.command == "analyze") return run_analyze(args);
    usage("unknown command " + args.command);
  } catch (const OutputError& e) {
    std::cerr << "aerowrench-design: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "aerowrench-design: " << e.what() << "\n";
    return 2;
  }
}
