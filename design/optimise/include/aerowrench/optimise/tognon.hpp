// Tognon & Franchi Problem 3 / Algorithm 1: random vectoring, Newton-Raphson projection onto
// A(c,k,d,1) v = 0 with renormalisation, then Ipopt on min cond(F) s.t. |v_i| = 1, F 1 = 0
// (rank 6 through a finite cond(F)) and on its epigraph form (tognon_eigen_nlp.hpp); N seeded
// restarts over forked workers (parallel_restarts.hpp), then the best few polished by a longer
// epigraph run; the least cond(F) of a balanced omniplus design is kept (ties: lower restart).
#pragma once

#include "aerowrench/design/design.hpp"
#include "aerowrench/optimise/ipopt_runner.hpp"
#include "aerowrench/optimise/park_kim.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace aerowrench::optimise {

// What the restarts minimise: cond(F) (Problem 3), or the worst cond(F) of the rotors left after
// any single failure (fault_tolerant_nlp.hpp; n >= 8), both over balanced omniplus designs.
enum class TognonObjective { kCond, kWorstSingleFailureCond };

struct TognonSettings {
  TognonObjective objective = TognonObjective::kCond;
  int restarts = 40;           // N
  int newton_iterations = 40;  // N_N
  std::uint64_t seed = 1;
  double balance_tolerance = 1e-9;  // |F 1| of an accepted design
  int stall_iterations = 1000000;   // stop a run once its best cond(F) has not improved this long
  bool symmetric_starts = false;    // odd restarts start symmetric (tognon_start)
  int workers =
      0;  // processes sharing the restarts (0: one per core); the result does not depend on it
  IpoptSettings ipopt;           // the run on cond(F)
  IpoptSettings epigraph_ipopt;  // the short epigraph run after it
  int polish_count = 2;          // restarts of least cond(F) whose epigraph run is repeated ...
  IpoptSettings polish_ipopt;    // ... with these settings
  // kWorstSingleFailureCond: each restart's fault-tolerant run from its cond(F) optimum (L-BFGS);
  // the polish repeats it with polish_ipopt's tolerance and iterations.
  IpoptSettings failure_ipopt;
  // kWorstSingleFailureCond: rotors (0-based) whose failure must leave the others omniplus with
  // failure_null_margin >= tolerated_null_margin (failure_null_margin.hpp).
  std::vector<int> tolerated_failures;
  double tolerated_null_margin = 0.0;
};

// Empty when Problem 3 may be posed for this etero part, else the reason (n < 7: Corollary 2).
std::string tognon_refusal(const Design& base);
// The same for the fault-tolerant objective: n >= 8, so that 7 rotors remain after a failure.
std::string fault_tolerant_refusal(const Design& base);

// What `settings.objective` measures for the directions v (stacked, 3n); +inf when a tolerated
// failure's margin is below settings.tolerated_null_margin (less 1e-7, the landing's tolerance).
double tognon_objective(const Design& base, const TognonSettings& settings,
                        const Eigen::VectorXd& v);

// Lines 3-6 of Algorithm 1: v <- v - A^+ A v, then every v_i renormalised, `iterations` times.
Eigen::VectorXd newton_raphson_projection(const Design& base, const Eigen::VectorXd& v,
                                          int iterations);

// The least s in 1..n-1 such that rotor i + s (mod n) is rotor i turned about z by one angle
// (symmetry_rotation) with the same spin and drag, for every i; 0 when there is none. For the
// star of Sec. VII with c_i = (-1)^i: s = 2 for even n, none for odd n.
int symmetry_shift(const Design& base);
// R_z of the angle from rotor 0's arm to rotor `shift`'s.
Eigen::Matrix3d symmetry_rotation(const Design& base, int shift);

// Algorithm 1 lines 2-6 for restart k: seeded random directions, then Newton-Raphson. With
// symmetric_starts and a symmetry shift s, an odd restart draws only the first s directions and
// sets v_{i+s} = e R v_i (R = symmetry_rotation); e = -1 for k = 3 mod 4 when the orbit length
// n / gcd(n, s) is even (cond(F) does not change with a column's sign), else +1. Such starts reach
// the basins of symmetric optima (the n = 8 optimum is one) that random vectoring rarely finds.
Eigen::VectorXd tognon_start(const Design& base, const TognonSettings& settings, int restart);

struct TognonResult {
  OptimisationResult optimised;  // objective = cond(F) or the worst single-failure cond(F)
  Design nonoptimised;           // the Newton-Raphson output the kept optimum started from
  double nonoptimised_cond = 0.0;
  double nonoptimised_balance = 0.0;  // |F 1|
};

// `progress` is kept drawn while the restarts (not the polish) run; the caller finishes it.
TognonResult optimise_tognon(const Design& base, const TognonSettings& settings,
                             ProgressLine* progress = nullptr);

// Hover thrust by Tognon's allocation (eqs. 12-13) with b = 1: u = F^+ w + lambda 1, the least
// lambda with u >= u_min. `feasible` is false when it exceeds u_max.
Eigen::VectorXd tognon_hover_thrust(const Design& design, bool& feasible);

}  // namespace aerowrench::optimise
