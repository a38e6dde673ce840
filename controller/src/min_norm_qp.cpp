#include "min_norm_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aerowrench::controller {

MinNormQp::MinNormQp(const NullBasis& N)
    : m_(static_cast<int>(N.rows())), k_(static_cast<int>(N.cols())) {
  for (int i = 0; i < m_; ++i)
    for (int c = 0; c < k_; ++c) N_[i][c] = N(i, c);
}

void MinNormQp::load_normal(int constraint, double* out) const {
  const double sign = (constraint % 2 == 0) ? 1.0 : -1.0;
  const double* row = N_[constraint / 2];
  for (int c = 0; c < k_; ++c) out[c] = sign * row[c];
}

double MinNormQp::project(const double* n, double* d, double* t) const {
  for (int c = 0; c < k_; ++c) d[c] = n[c];
  for (int a = 0; a < q_; ++a) t[a] = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    for (int a = 0; a < q_; ++a) {
      double s = 0.0;
      for (int c = 0; c < k_; ++c) s += Q_[a][c] * d[c];
      for (int c = 0; c < k_; ++c) d[c] -= s * Q_[a][c];
      t[a] += s;
    }
  }
  double dd = 0.0;
  for (int c = 0; c < k_; ++c) dd += d[c] * d[c];
  return dd;
}

void MinNormQp::append(int constraint, double lambda, const double* d, const double* t,
                       double d_norm) {
  for (int c = 0; c < k_; ++c) Q_[q_][c] = d[c] / d_norm;
  for (int a = 0; a < q_; ++a) R_[a][q_] = t[a];
  R_[q_][q_] = d_norm;
  active_[q_] = constraint;
  lambda_[q_] = lambda;
  ++q_;
}

void MinNormQp::drop(int position) {
  int ids[kMaxDim];
  double lambdas[kMaxDim];
  int count = 0;
  for (int a = 0; a < q_; ++a) {
    if (a == position) continue;
    ids[count] = active_[a];
    lambdas[count++] = lambda_[a];
  }
  q_ = 0;
  double n[kMaxDim], d[kMaxDim], t[kMaxDim];
  for (int a = 0; a < count; ++a) {
    load_normal(ids[a], n);
    const double dd = project(n, d, t);
    append(ids[a], lambdas[a], d, t, std::sqrt(dd));
  }
}

bool MinNormQp::solve_1d(const RotorVector& lo, const RotorVector& hi, double tol,
                         Vector& z_out) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kTiny =
      1e-14;  // |N_i| below this (N is orthonormal) bounds nothing, as in solve()
  double z_lo = -kInf, z_hi = kInf;  // the bounds as given
  double r_lo = -kInf, r_hi = kInf;  // relaxed by tol
  for (int i = 0; i < m_; ++i) {
    const double n = N_[i][0];
    if (std::abs(n) <= kTiny) continue;
    const double a = (n > 0.0 ? lo[i] : hi[i]) / n, b = (n > 0.0 ? hi[i] : lo[i]) / n;
    const double ra = (n > 0.0 ? lo[i] - tol : hi[i] + tol) / n;
    const double rb = (n > 0.0 ? hi[i] + tol : lo[i] - tol) / n;
    z_lo = std::max(z_lo, a);
    z_hi = std::min(z_hi, b);
    r_lo = std::max(r_lo, ra);
    r_hi = std::min(r_hi, rb);
  }
  double z = 0.0;
  if (z_lo <= z_hi) {
    z = std::clamp(0.0, z_lo, z_hi);
  } else if (r_lo <= r_hi) {
    z = std::clamp(0.0, r_lo, r_hi);
  } else {
    return false;
  }
  for (int i = 0; i < m_; ++i) {  // also the rows skipped above, and NaN bounds
    const double Nz = N_[i][0] * z;
    if (!(Nz - lo[i] >= -tol && hi[i] - Nz >= -tol)) return false;
  }
  z_out.resize(1);
  z_out[0] = z;
  return true;
}

bool MinNormQp::solve(const RotorVector& lo, const RotorVector& hi, double tol, Vector& z_out) {
  if (k_ == 1) return solve_1d(lo, hi, tol, z_out);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double z[kMaxDim] = {};
  q_ = 0;
  int iterations = 0;
  const int max_iterations = 4 * (2 * m_ + k_) + 10;
  bool solved = false;
  double np[kMaxDim], d[kMaxDim], t[kMaxDim], r[kMaxDim];
  while (!solved && iterations < max_iterations) {
    // Step 1: the most violated bound.
    int p = -1;
    double worst = -tol;
    for (int i = 0; i < m_; ++i) {
      double Nz = 0.0;
      for (int c = 0; c < k_; ++c) Nz += N_[i][c] * z[c];
      if (Nz - lo[i] < worst) {
        worst = Nz - lo[i];
        p = 2 * i;
      }
      if (hi[i] - Nz < worst) {
        worst = hi[i] - Nz;
        p = 2 * i + 1;
      }
    }
    if (p < 0) {
      solved = true;
      break;
    }
    load_normal(p, np);
    double np_sq = 0.0;
    for (int c = 0; c < k_; ++c) np_sq += np[c] * np[c];
    double lambda_p = 0.0;
    // Step 2: move along the direction that keeps the active bounds, until p becomes active.
    for (;;) {
      if (++iterations > max_iterations) break;
      const double dd = project(np, d, t);
      for (int a = q_ - 1; a >= 0; --a) {  // r = R^-1 t: the dual step direction
        double s = t[a];
        for (int b = a + 1; b < q_; ++b) s -= R_[a][b] * r[b];
        r[a] = s / R_[a][a];
      }
      double t1 = kInf;
      int l = -1;
      for (int a = 0; a < q_; ++a)
        if (r[a] > 0.0 && lambda_[a] / r[a] < t1) {
          t1 = lambda_[a] / r[a];
          l = a;
        }
      const int i = p / 2;
      double Nz = 0.0;
      for (int c = 0; c < k_; ++c) Nz += N_[i][c] * z[c];
      const double slack = (p % 2 == 0) ? Nz - lo[i] : hi[i] - Nz;
      const double t2 = (dd > 1e-14 * np_sq) ? -slack / dd : kInf;
      if (t1 == kInf && t2 == kInf) return false;  // the bounds cannot all hold
      const double step = std::min(t1, t2);
      if (t2 != kInf)
        for (int c = 0; c < k_; ++c) z[c] += step * d[c];
      for (int a = 0; a < q_; ++a) lambda_[a] -= step * r[a];
      lambda_p += step;
      if (t2 <= t1) {
        append(p, lambda_p, d, t, std::sqrt(dd));
        break;
      }
      drop(l);
    }
  }
  z_out.resize(k_);
  for (int c = 0; c < k_; ++c) z_out[c] = z[c];
  return solved;
}

}  // namespace aerowrench::controller
