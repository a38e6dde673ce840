#include "box_qp.hpp"

#include <algorithm>
#include <cmath>

namespace aerowrench::controller {

BoxQp::BoxQp(int n) : n_(n) {
  bound_.resize(n_);
  free_.resize(n_);
  Hff_.resize(n_, n_);
  gradient_.resize(n_);
  rhs_.resize(n_);
  step_.resize(n_);
}

bool BoxQp::solve(const Matrix& H, const RotorVector& g, const RotorVector& lo,
                  const RotorVector& hi, RotorVector& x) {
  for (int i = 0; i < n_; ++i) {
    bound_[i] = 0;
    if (x[i] <= lo[i]) {
      x[i] = lo[i];
      bound_[i] = -1;
    }
    if (x[i] >= hi[i]) {
      x[i] = hi[i];
      bound_[i] = 1;
    }
  }
  const double scale = 1.0 + H.diagonal().cwiseAbs().maxCoeff();
  const int max_iterations = 6 * n_ + 20;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    // Newton step on the free set.
    gradient_.noalias() = H * x;
    gradient_ += g;
    int nf = 0;
    for (int i = 0; i < n_; ++i)
      if (bound_[i] == 0) free_[nf++] = i;
    step_.setZero();
    if (nf > 0) {
      Hff_.resize(nf, nf);
      rhs_.resize(nf);
      for (int a = 0; a < nf; ++a) {
        rhs_[a] = -gradient_[free_[a]];
        for (int b = 0; b < nf; ++b) Hff_(a, b) = H(free_[a], free_[b]);
      }
      llt_.compute(Hff_);
      rhs_ = llt_.solve(rhs_);
      for (int a = 0; a < nf; ++a) step_[free_[a]] = rhs_[a];
    }
    double alpha = 1.0;
    int blocking = -1;
    for (int i = 0; i < n_; ++i) {
      if (bound_[i] != 0) continue;
      if (step_[i] < 0.0 && lo[i] - x[i] > alpha * step_[i]) {
        alpha = (lo[i] - x[i]) / step_[i];
        blocking = i;
      }
      if (step_[i] > 0.0 && hi[i] - x[i] < alpha * step_[i]) {
        alpha = (hi[i] - x[i]) / step_[i];
        blocking = i;
      }
    }
    x += alpha * step_;
    for (int i = 0; i < n_; ++i) x[i] = std::min(std::max(x[i], lo[i]), hi[i]);
    if (blocking >= 0) {
      const bool at_lower = step_[blocking] < 0.0;
      x[blocking] = at_lower ? lo[blocking] : hi[blocking];
      bound_[blocking] = at_lower ? -1 : 1;
      continue;
    }
    // Full step: x minimises over the free set. Release the held bound with the most negative
    // multiplier, or stop when there is none.
    gradient_.noalias() = H * x;
    gradient_ += g;
    int release = -1;
    double most_negative = -1e-12 * scale * (1.0 + x.cwiseAbs().maxCoeff());
    for (int i = 0; i < n_; ++i) {
      const double multiplier = bound_[i] == -1 ? gradient_[i] : -gradient_[i];
      if (bound_[i] != 0 && multiplier < most_negative) {
        most_negative = multiplier;
        release = i;
      }
    }
    if (release < 0) return true;
    bound_[release] = 0;
  }
  return false;
}

}  // namespace aerowrench::controller
