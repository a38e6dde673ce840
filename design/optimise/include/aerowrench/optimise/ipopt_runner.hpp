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
  int lbfgs_history = 6;                 // limited_memory_max_history (each pair costs KKT back-solves)
  std::string derivative_test = "none";  // "first-order" runs Ipopt's derivative checker
  std::string output_file;               // empty: no journal file
};

struct IpoptOutcome {
  bool converged = false;  // Solve_Succeeded or Solved_To_Acceptable_Level
  int status = 0;          // Ipopt::ApplicationReturnStatus
  std::string status_text;
};

IpoptOutcome run_ipopt(const Ipopt::SmartPtr<Ipopt::TNLP>& problem, const IpoptSettings& settings);

}  // namespace aerowrench::optimise
