// Problem 3 as an Ipopt TNLP over x = v (3n): f = sigma_max(F) / sigma_min(F) with
// d sigma_k / d v_i = V_ik M_i^T U_k (SVD F = U S V^T); g = [|v_i|^2 = 1 (eq. 15); F 1 = 0 (eq. 17)].
// cond(F) is not smooth where sigma_max or sigma_min is repeated, so the iterates can oscillate
// near the optimum: the problem records the best near-feasible point it evaluated (|g| < 1e-5)
// and returns that as best(); the run is stopped (User_Requested_Stop) once best() has not
// improved for `stall_iterations` iterations.
#pragma once

#include "aerowrench/optimise/rotor_geometry.hpp"
#include "aerowrench/optimise/started_nlp.hpp"

namespace aerowrench::optimise {

class TognonNlp : public StartedNlp {
 public:
  TognonNlp(RotorGeometry geometry, Eigen::VectorXd start, int stall_iterations = 1000000);
  // The evaluated point of least cond(F) with constraint violation below 1e-5 (empty if none).
  const Eigen::VectorXd& best() const { return best_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  int n_;
  RotorGeometry geometry_;
  Eigen::VectorXd best_;
  double best_objective_ = 0.0;
  int stall_iterations_;
  int iteration_ = 0, best_iteration_ = 0;
};

}  // namespace aerowrench::optimise
