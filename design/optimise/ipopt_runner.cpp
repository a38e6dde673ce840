#include "aerowrench/optimise/ipopt_runner.hpp"

#include <coin/IpIpoptApplication.hpp>

namespace aerowrench::optimise {

std::string ipopt_status_name(int status) {
  switch (static_cast<Ipopt::ApplicationReturnStatus>(status)) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return "Ipopt_Error_" + std::to_string(status);
  }
}

IpoptOutcome run_ipopt(const Ipopt::SmartPtr<Ipopt::TNLP>& problem, const IpoptSettings& settings) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", settings.print_level);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", settings.tol);
  app->Options()->SetNumericValue("acceptable_tol", settings.acceptable_tol);
  app->Options()->SetIntegerValue("max_iter", settings.max_iter);
  app->Options()->SetStringValue("hessian_approximation", settings.hessian);
  app->Options()->SetIntegerValue("limited_memory_max_history", settings.lbfgs_history);
  app->Options()->SetStringValue("limited_memory_aug_solver", settings.lbfgs_aug_solver);
  app->Options()->SetIntegerValue("min_refinement_steps", settings.min_refinement_steps);
  app->Options()->SetStringValue("derivative_test", settings.derivative_test);
  if (settings.derivative_test != "none") {
    app->Options()->SetNumericValue("derivative_test_tol", 1e-4);
    app->Options()->SetNumericValue("derivative_test_perturbation", 1e-7);
  }
  if (!settings.output_file.empty()) {
    app->Options()->SetStringValue("output_file", settings.output_file);
    app->Options()->SetIntegerValue("file_print_level", 5);
  }
  IpoptOutcome outcome;
  Ipopt::ApplicationReturnStatus status = app->Initialize();
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(problem);
  outcome.status = static_cast<int>(status);
  outcome.status_text = ipopt_status_name(outcome.status);
  outcome.converged =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  return outcome;
}

}  // namespace aerowrench::optimise
