// Park & Kim design optimisation (eqs. 21a-e): seeded multi-start Ipopt, each result verified
// (verification.hpp), best verified design kept; and the isotropic baseline of Sec. IV.
#pragma once

#include "aerowrench/design/design.hpp"
#include "aerowrench/design/required_wrench.hpp"
#include "aerowrench/optimise/ipopt_runner.hpp"
#include "aerowrench/optimise/progress_line.hpp"
#include "aerowrench/optimise/restart_table.hpp"
#include "aerowrench/optimise/verification.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace aerowrench::optimise {

struct ParkKimSettings {
  double epsilon = 1e-6;        // eq. 23, N^2, of every restart's first solve ...
  double final_epsilon = 1e-8;  // ... and of the second solve from a converged one: the containment
      // margin the smoothing costs is (n - 5) sqrt(eps) / 2 (5e-5 N for n = 6)
  int restarts = 20;
  std::uint64_t seed = 1;
  // Design margin m, N: RW_total inside AW of [lo + m, hi - m], so every rotor's thrust at every
  // required wrench stays m inside its limits; u_h too. Verified with verification.thrust_margin_N.
  double thrust_margin_N = 0.0;
  int workers =
      0;  // processes sharing the restarts (0: one per core); the result does not depend on it
  IpoptSettings ipopt;
  VerificationOptions verification;
};

struct RestartRecord {
  int index = 0;
  std::string status;
  bool verified = false;
  double objective = 0.0;
  std::string reason;       // why a converged restart was rejected
  double finished_s = 0.0;  // when its run ended, seconds from the start of the multi-start
};

// The record of restart k from its run (index, status name, end time; objective when converged).
RestartRecord restart_record(int k, const RestartRun& run);

struct OptimisationResult {
  bool found = false;
  Design design;  // directions and hover_thrust filled; provenance/analysis left to the caller
  double objective = 0.0;  // sum u_h^{3/2} (Park & Kim) or cond(F) (Tognon)
  int best_restart = -1;
  std::string solver_status;  // Ipopt status of the kept restart
  VerificationReport verification;
  std::vector<RestartRecord> restarts;
  double seconds = 0.0;
  std::string message;  // why nothing was found
};

// A necessary condition checked before optimising: every required force fits the total thrust
// |f| <= sum_i u_max,i. Empty when it holds, else the reason.
std::string park_kim_task_infeasibility(const Design& base, const RequiredWrenchSet& rw);

// `base` carries mass, inertia and the etero part (positions, spin, drag, limits); its directions are ignored.
// Restart k starts from park_kim_start(seed, k) and runs to Ipopt's end (parallel_restarts.hpp),
// at epsilon and then, once converged, again at final_epsilon.
// Then the converged restarts are verified (verify_design) in order of objective (ties: lower
// index) until one passes; that one is kept. Forks: call it from a single-threaded process.
// `progress` is kept drawn while the restarts run (map_restarts); the caller finishes it.
OptimisationResult optimise_park_kim(const Design& base, const RequiredWrenchSet& rw,
                                     const ParkKimSettings& settings,
                                     ProgressLine* progress = nullptr);

// Start point for one restart: directions from the seeded generator, u_h = clamp(F^+ w_hover).
Eigen::VectorXd park_kim_start(const Design& base, const RequiredWrenchSet& rw, std::uint64_t seed,
                               int restart);

// Isotropic baseline: v_i = R_z(psi_i) R_x(s sigma_i alpha) e_3 (common tilt alpha about each arm,
// alternating with the spin; s = tilt_sign in {+1, -1}), psi_i the arm angle of rotor i.
Eigen::VectorXd isotropic_directions(const Design& base, double alpha_rad, int tilt_sign);

struct IsotropicResult {
  bool found = false;
  Design design;
  double alpha_rad = 0.0;
  int tilt_sign = 0;
  double objective = 0.0;  // sum u_h^{3/2}
  VerificationReport verification;
  std::vector<std::string> notes;  // per tilt sign: feasible range or why not
  double seconds = 0.0;
  std::string message;
};

// Smallest common tilt (0..89.9 deg, 0.05 deg scan, then bisection to 1e-9 rad) whose AW contains
// RW_total (exact hyperplanes); the hover cost sum (m g / (n cos alpha))^{3/2} grows with alpha, so
// the smallest feasible tilt is the optimum. Both tilt signs are tried; the cheaper feasible one is kept.
IsotropicResult optimise_isotropic(const Design& base, const RequiredWrenchSet& rw,
                                   const VerificationOptions& options);

}  // namespace aerowrench::optimise
