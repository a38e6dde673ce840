// The Ipopt TNLP plumbing both optimisation problems share: Ipopt starts at the given point, and
// the point it finalises (with its objective) is kept as the solution.
#pragma once

#include <Eigen/Core>
#include <coin/IpTNLP.hpp>

namespace aerowrench::optimise {

class StartedNlp : public Ipopt::TNLP {
 public:
  const Eigen::VectorXd& solution() const { return solution_; }  // empty until Ipopt finalises
  double solution_objective() const { return solution_objective_; }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) final;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) final;

 protected:
  explicit StartedNlp(Eigen::VectorXd start) : start_(std::move(start)) {}
  const Eigen::VectorXd& start_point() const { return start_; }

 private:
  Eigen::VectorXd start_, solution_;
  double solution_objective_ = 0.0;
};

}  // namespace aerowrench::optimise
