// Park & Kim eqs. 21a-e as an Ipopt TNLP with analytic first derivatives.
// x = [v_1..v_n, u_h]; min sum u_h^{3/2} s.t. for every facet c_j of AW (smoothed eq. 23):
//   d_j - (n-5) sqrt(eps)/2 - max_{w in RW_total} c_j^T w >= 0  (21b; ball via eq. 37, contacts eq. 20),
//   v_i^T v_i = 1 (21c), F u_h = w_hover (21d), lo <= u_h <= hi (21e).
// d_j sums eq. 23 over the n-5 columns outside the facet's subset I (for i in I, c_j^T a_i = 0
// exactly); the (n-5) sqrt(eps)/2 term makes the smoothed constraint imply the exact one.
// Facet normal derivative: dc = -A_I^+ dA_I c (A_I c = 0, |c| = 1), oriented by det[A_I; c^T] > 0.
#pragma once

#include "aerowrench/design/required_wrench.hpp"
#include "aerowrench/optimise/rotor_geometry.hpp"
#include "aerowrench/optimise/started_nlp.hpp"

#include <array>
#include <vector>

namespace aerowrench::optimise {

class ParkKimNlp : public StartedNlp {
 public:
  ParkKimNlp(RotorGeometry geometry, RequiredWrenchSet rw, double epsilon, Eigen::VectorXd start);

  int constraint_count() const;
  // Constraint values g(x) in the order of the TNLP (facet rows, norms, hover).
  Eigen::VectorXd constraints(const Eigen::VectorXd& x);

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

 private:
  using RotorValues = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRotors, 1>;
  struct Subset {
    std::vector<int> index;         // 5 rotor indices
    Eigen::Matrix<double, 6, 1> c;  // oriented unit normal
    Eigen::Matrix<double, 6, 5> pinv;
    // Per facet side (+c, -c): D_i = d d_j / d p_i of eq. 23 (0 inside the subset), sum_i D_i a_i.
    std::array<RotorValues, 2> D;
    std::array<Eigen::Matrix<double, 6, 1>, 2> gvec;
  };
  // Facet rows g_ (and what their Jacobian reuses) at x, unless x is the last point.
  void evaluate(const Ipopt::Number* x);
  // jac_ at the last evaluated point; line-search trial points need only g_.
  void evaluate_jacobian();
  int rows_per_facet() const { return 1 + static_cast<int>(rw_.contacts.size()); }
  int n_;
  RotorGeometry geometry_;
  RequiredWrenchSet rw_;
  double epsilon_;
  Eigen::VectorXd x_;
  bool jacobian_current_ = false;
  std::vector<Subset> subsets_;
  Eigen::MatrixXd F_;
  Eigen::VectorXd g_;    // facet rows
  Eigen::MatrixXd jac_;  // facet rows x 3n
};

}  // namespace aerowrench::optimise
