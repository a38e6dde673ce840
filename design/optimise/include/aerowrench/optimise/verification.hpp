// Verification of a returned design: rank check; RW_total inside AW exactly, facet by facet
// (hyperplane shifting: d_j >= max_{w in RW_total} c_j^T w, the F_h ball's maximum in closed form
// c_j^T w_hover + F_h |c_j,force|, required_wrench.hpp); and, as an independent cross-check, a
// linear program at hover, every contact and a sample of the F_h sphere.
#pragma once

#include "aerowrench/design/design.hpp"
#include "aerowrench/design/required_wrench.hpp"
#include "aerowrench/optimise/clp_lp.hpp"

#include <string>

namespace aerowrench::optimise {

struct VerificationOptions {
  int ball_samples = 2000;           // points on the F_h sphere (plus hover and contacts)
  double thrust_tolerance_N = 1e-6;  // allowed LP thrust-margin deficit
  double max_condition = 1e6;        // rank check: cond(F) above this counts as rank loss
  double margin_tolerance_N = 1e-9;  // allowed exact containment-margin deficit
  // Design margin m: every rotor's thrust at every required wrench must stay m inside its limits,
  // i.e. RW_total inside AW of the shrunk box [lo + m, hi - m].
  double thrust_margin_N = 0.0;
};

struct VerificationReport {
  bool passed = false;
  int rank = 0;
  double cond_F = 0.0;
  int points = 0;
  int failed_points = 0;
  double min_thrust_margin_N = 0.0;  // min over points of max_t {F u = w, lo + t <= u <= hi - t}
  // Exact, for AW of the box shrunk by thrust_margin_N: min_j d_j - max_{w in RW_total} c_j^T w
  // (-inf: rank < 6).
  double containment_margin_N = 0.0;
  int facets = 0;             // facets of that AW (hyperplane shifting) ...
  int dependent_subsets = 0;  // ... and its linearly dependent column subsets
  std::string reason;         // empty when passed
};

// LP thrust margin of a wrench: max t s.t. F u = w, lo + t <= u <= hi - t (negative: outside AW;
// -inf when Clp proves no optimum). The LP is built once per F; each wrench re-solves it warm.
class ThrustMarginLp {
 public:
  ThrustMarginLp(const Eigen::MatrixXd& F, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi);
  double margin(const Eigen::Matrix<double, 6, 1>& w);

 private:
  ClpLp lp_;
  Eigen::Index rotors_;
};

// One wrench's margin from a fresh LP.
double thrust_margin(const Eigen::MatrixXd& F, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                     const Eigen::Matrix<double, 6, 1>& w);

// The containment margin and facet counts are always computed; the LP points only when the rank
// check passes.
VerificationReport verify_design(const Design& design, const RequiredWrenchSet& rw,
                                 const VerificationOptions& options);

}  // namespace aerowrench::optimise
