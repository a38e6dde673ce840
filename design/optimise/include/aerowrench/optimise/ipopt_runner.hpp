// Runs Ipopt (3.11, coin/IpTNLP.hpp) on a TNLP with the settings the optimisers share.
#pragma once

#include <coin/IpTNLP.hpp>
#include <string>

namespace aerowrench::optimise {

struct IpoptSettings {
  double tol = 1e-9;
  double acceptable_tol = 1e-6;
  int max_iter = 300;
  int print_level = 0;
  // hessian_approximation: "limited-memory" (L-BFGS), or "exact" for a TNLP with eval_h.
  std::string hessian = "limited-memory";
  int lbfgs_history = 6;  // limited_memory_max_history (each pair costs KKT back-solves)
  // limited_memory_aug_solver: "sherman-morrison" back-solves the KKT matrix once per L-BFGS update
  // column at every factorisation; "extended" puts the update into the KKT matrix (same step, one
  // back-solve per right-hand side; MUMPS 5.5 spends as long on each call as on the solve itself).
  std::string lbfgs_aug_solver = "extended";
  // Iterative refinement steps every KKT solve makes; 0 refines only when the residual ratio
  // exceeds Ipopt's residual_ratio_max (1e-10).
  int min_refinement_steps = 0;
  // "first-order" runs Ipopt's derivative checker; "second-order" checks the Hessian too.
  std::string derivative_test = "none";
  std::string output_file;  // empty: no journal file
};

struct IpoptOutcome {
  bool converged = false;  // Solve_Succeeded or Solved_To_Acceptable_Level
  int status = 0;          // Ipopt::ApplicationReturnStatus
  std::string status_text;
};

// Ipopt's name of an ApplicationReturnStatus ("Solve_Succeeded", ...).
std::string ipopt_status_name(int status);

IpoptOutcome run_ipopt(const Ipopt::SmartPtr<Ipopt::TNLP>& problem, const IpoptSettings& settings);

}  // namespace aerowrench::optimise
