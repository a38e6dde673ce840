#include "aerowrench/optimise/started_nlp.hpp"

namespace aerowrench::optimise {

bool StartedNlp::get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*,
                                    Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) {
  if (n != start_.size()) return false;
  for (int i = 0; i < n; ++i) x[i] = start_(i);
  return true;
}

void StartedNlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                                   const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                                   const Ipopt::Number*, const Ipopt::Number*,
                                   Ipopt::Number obj_value, const Ipopt::IpoptData*,
                                   Ipopt::IpoptCalculatedQuantities*) {
  solution_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  solution_objective_ = obj_value;
}

}  // namespace aerowrench::optimise
