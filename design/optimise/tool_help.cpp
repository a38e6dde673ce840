#include "tool_help.hpp"

#include "aerowrench/optimise/config.hpp"

#include <algorithm>

namespace aerowrench::optimise {

namespace {

const std::string kRestartRange = "1.." + std::to_string(kMaxRestarts);
const std::string kRotorLimit = std::to_string(kMaxRotors);

const std::vector<HelpEntry> kCommonKeys{
    {"name", "the design's label (string); required"},
    {"mass_kg", "m, kg; required"},
    {"gravity_mps2", "g, m/s^2; required"},
    {"inertia_kgm2", "3 x 3 inertia about the centre of mass, body frame, kg m^2; required"},
    {"arm_radius_m", "arm length of the star, m; required"},
    {"arm_phase_rad",
     "rotor i (1-based) sits at R_z(arm_phase_rad + 2 pi (i - 1) / n) [arm_radius_m, 0, 0]; "
     "required"},
    {"spin", "n entries sigma_i, each +1 or -1 (-1: propeller spin along v_i); required"},
};

// The Ipopt settings of one run, the keys of `object`.
std::vector<HelpEntry> ipopt_keys(const std::string& object, const std::string& what,
                                  const std::string& need = "required") {
  return {{object + ".tol", "Ipopt's tol of " + what + "; " + need},
          {object + ".max_iter", "Ipopt's iteration limit of " + what + " (1..100000); " + need},
          {object + ".lbfgs_history",
           "L-BFGS pairs kept (limited_memory_max_history, 1..100); " + need}};
}

const std::vector<HelpEntry> kIgnoredKeys{
    {"_comment, problem", "and any other key not listed: ignored (kept in the provenance)"}};

std::vector<HelpEntry> join(std::initializer_list<std::vector<HelpEntry>> parts) {
  std::vector<HelpEntry> all;
  for (const auto& part : parts) all.insert(all.end(), part.begin(), part.end());
  return all;
}

std::vector<HelpEntry> park_kim_keys() {
  return join(
      {kCommonKeys,
       {{"rotor_count", "n, 6.." + kRotorLimit + " (hyperplane shifting needs n >= 6); required"},
        {"thrust_min_N", "u_min of every rotor, N (>= 0); required"},
        {"thrust_max_N", "u_max of every rotor, N (> thrust_min_N); required"},
        {"thrust_coefficient", "c_f in T = c_f omega^2 (omega in rad/s); required"},
        {"drag_coefficient", "c_d; the drag ratio is k_i = c_d / c_f (eqs. 2-4); required"},
        {"hover_force_radius_N",
         "F_h, radius of the force ball around the hover wrench (eq. 16), N; required"},
        {"contact_force_N",
         "F_c of the contact wrench [F_c e_c + m g e_3, 0] (eq. 20), N; required"},
        {"contact_direction", "e_c, 3 numbers, normalised; required"},
        {"smoothing_epsilon", "eq. 23's epsilon of every restart's first solve, N^2; required"},
        {"final_smoothing_epsilon",
         "epsilon of the second solve (<= smoothing_epsilon); the containment margin it costs is "
         "(n - 5) sqrt(epsilon) / 2; required"},
        {"thrust_margin_N",
         "design margin m: RW_total inside AW of [u_min + m, u_max - m] (0 <= m < half the "
         "thrust range), N; required"},
        {"restarts",
         "multi-start restarts (" + kRestartRange + "; --restarts overrides); required"},
        {"seed", "seed of the random starts (0..2147483647; --seed overrides); required"}},
       ipopt_keys("ipopt", "every restart"),
       {{"verification.ball_samples",
         "points of the F_h sphere the Clp cross-check solves (1..1000000); required"},
        {"verification.thrust_tolerance_N",
         "allowed LP thrust-margin deficit of the cross-check and of hover, N; required"}},
       kIgnoredKeys});
}

std::vector<HelpEntry> tognon_keys() {
  return join(
      {kCommonKeys,
       {{"rotor_count", "n, 7.." + kRotorLimit + " (omniplus needs n >= 7, Corollary 2); required"},
        {"drag_ratio_m", "k = c_d / c_f of every rotor, m (0..1); required"},
        {"lift_factor_N_per_Hz2", "v in thrust = v f^2 (f in Hz); required"},
        {"rotor_speed_min_Hz", "least rotor speed, Hz (thrust_min = v f_min^2); required"},
        {"rotor_speed_max_Hz", "largest rotor speed, Hz (> rotor_speed_min_Hz); required"},
        {"restarts", "N of Algorithm 1 (" + kRestartRange + "; --restarts overrides); required"},
        {"newton_iterations", "N_N, Newton-Raphson projection steps (0..100000); required"},
        {"seed", "seed of the random vectoring (0..2147483647; --seed overrides); required"},
        {"balance_tolerance", "largest |F 1| of an accepted design; required"},
        {"stall_iterations",
         "a cond(F) run stops once its best cond(F) has not improved for this many iterations; "
         "required"},
        {"symmetric_starts",
         "true: every odd restart starts symmetric under the rotors' shift (see design/README.md); "
         "required"}},
       ipopt_keys("ipopt", "the short run on cond(F)"),
       ipopt_keys("epigraph_ipopt", "the epigraph run min log a - log b after it"),
       {{"epigraph_ipopt.hessian", "\"exact\" or \"limited-memory\"; required"},
        {"polish.restarts", "how many best restarts are polished (0.." +
                                std::to_string(kMaxRestarts) + "); required"}},
       ipopt_keys("polish.ipopt", "the polishing epigraph runs"),
       {{"polish.ipopt.hessian", "\"exact\" or \"limited-memory\"; required"},
        {"objective",
         "\"cond\" (Problem 3) or \"worst_single_failure_cond\" (n >= 8: the worst cond(F) after "
         "one rotor failure); default \"cond\""}},
       ipopt_keys("failure_ipopt", "each restart's fault-tolerant run (L-BFGS)",
                  "required with \"worst_single_failure_cond\""),
       {{"tolerated_failures",
         "1-based rotors whose failure must leave the others omniplus (only with "
         "worst_single_failure_cond; at most two for n = 8); default none"},
        {"tolerated_null_margin",
         "delta in (0, 1]: the least entry of the mean-1 null vector without a tolerated rotor; "
         "required with tolerated_failures"}},
       kIgnoredKeys});
}

std::vector<CommandHelp> make_commands() {
  const HelpEntry seed{"--seed N", "seed of the random starts; default: the config's seed"};
  const HelpEntry restarts{"--restarts N", "number of restarts; default: the config's restarts"};
  const HelpEntry workers{"--workers N",
                          "processes sharing the restarts (the design does not depend on it); "
                          "default 0: one per core"};
  const HelpEntry log{"--restart-log CSV",
                      "one row per restart: when it ended, Ipopt status, objective, accepted; "
                      "default: none"};
  const HelpEntry progress{"--no-progress",
                           "no progress line (restart k/N, the best objective so far, elapsed); "
                           "it is drawn only when stderr is a terminal"};
  return {
      {"park-kim",
       "CONFIG",
       "Park & Kim eqs. 21a-e: least hover cost sum u_h^1.5 with RW_total inside AW",
       "Every restart runs Ipopt to its end; the converged ones are verified exactly (each facet "
       "of AW against RW_total, cross-checked by Clp) from the least cost up until one passes.",
       {seed,
        restarts,
        workers,
        {"--out FILE", "the design file; default park_kim_optimised.json"},
        log,
        progress},
       park_kim_keys()},
      {"park-kim-isotropic",
       "CONFIG",
       "Park & Kim's isotropic baseline: the smallest common tilt whose AW holds RW_total",
       "Takes a park-kim config; its restarts, seed, smoothing and ipopt keys are checked but not "
       "used.",
       {{"--out FILE", "the design file; default park_kim_isotropic.json"}},
       park_kim_keys()},
      {"tognon",
       "CONFIG",
       "Tognon & Franchi Algorithm 1 (Problem 3): least cond(F) of a balanced omniplus design",
       "Random vectoring and Newton-Raphson projection, then Ipopt on cond(F) and its epigraph "
       "form per restart; the best restarts are polished.",
       {seed,
        restarts,
        workers,
        {"--out FILE", "the design file; default tognon_optimised.json"},
        {"--nonoptimised-out FILE",
         "also write the Newton-Raphson start of the kept optimum; default: none"},
        log,
        progress},
       tognon_keys()},
      {"analyze",
       "DESIGN.json",
       "the analysis block of a design file: cond F, balance, omniplus, hover feasibility (an LP, "
       "any rank of F), efficiencies, force reach, rotor failures",
       "The analysis goes to stdout as JSON, a readable table to stderr; the design file is not "
       "changed. With a task, the containment margin of RW_total in AW and its LP verification.",
       {{"--task CONFIG",
         "RW_total from a park-kim config (its m g must be the design's; the whole config must be "
         "valid); default: the design's provenance.task, if any"}},
       {}},
  };
}

void append_entries(std::string& text, const std::string& title,
                    const std::vector<HelpEntry>& entries) {
  if (entries.empty()) return;
  text += "\n" + title + ":\n";
  std::size_t width = 0;
  for (const HelpEntry& e : entries) width = std::max(width, e.name.size());
  for (const HelpEntry& e : entries)
    text += "  " + e.name + std::string(width - e.name.size() + 2, ' ') + e.text + "\n";
}

}  // namespace

const std::vector<CommandHelp>& tool_commands() {
  static const std::vector<CommandHelp> commands = make_commands();
  return commands;
}

const CommandHelp* find_command(const std::string& name) {
  for (const CommandHelp& c : tool_commands())
    if (c.name == name) return &c;
  return nullptr;
}

std::string usage_lines() {
  std::string text;
  for (const CommandHelp& c : tool_commands()) {
    text += (text.empty() ? "usage: " : "       ") + std::string("aerowrench-design ") + c.name +
            " " + c.input;
    for (const HelpEntry& o : c.options) text += " [" + o.name + "]";
    text += "\n";
  }
  return text + "       aerowrench-design [COMMAND] --help | --version\n";
}

std::string tool_help(const std::string& version) {
  std::string text = "aerowrench-design " + version +
                     ": multirotor design by the optimisers of Park & Kim and Tognon & Franchi, "
                     "and design analysis (SI units).\n\n" +
                     usage_lines() + "\ncommands:\n";
  for (const CommandHelp& c : tool_commands())
    text += "  " + c.name + std::string(20 - c.name.size(), ' ') + c.summary + "\n";
  return text +
         "\n`aerowrench-design COMMAND --help` lists a command's options and config keys.\n"
         "Exit 0 on success, 1 when no design is found or an output cannot be written, 2 on bad "
         "usage, config or design.\n";
}

std::string command_help(const CommandHelp& c) {
  std::string text = "aerowrench-design " + c.name + " " + c.input + ": " + c.summary + ".\n" +
                     c.description + "\n";
  append_entries(text, "options", c.options);
  append_entries(text, "config keys (a JSON object; a missing or invalid key exits 2 naming it)",
                 c.config_keys);
  return text;
}

}  // namespace aerowrench::optimise
