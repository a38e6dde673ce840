// interface_margins (stability_margins.hpp): crossings of the loop's eigenvalues on a logarithmic
// frequency grid, refined by bisection on the count that changes at a crossing.
#include "aerowrench/controller/stability_margins.hpp"

#include "aerowrench/controller/error.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>

namespace aerowrench::controller {
namespace {

using Complex = std::complex<double>;
using CMatrix = Eigen::MatrixXcd;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2.0 * M_PI;
constexpr int kBisections = 60;

void check_loop(const InterfaceLoop& loop) {
  const auto n = loop.A.rows();
  const auto m = loop.B.cols();
  if (n == 0 || loop.A.cols() != n || loop.B.rows() != n || loop.C.rows() != m ||
      loop.C.cols() != n || m == 0) {
    throw ControllerError("interface loop: A must be n x n, B n x m and C m x n with n, m > 0");
  }
  if (!loop.A.allFinite() || !loop.B.allFinite() || !loop.C.allFinite())
    throw ControllerError("interface loop: A, B and C must be finite");
  if (static_cast<Eigen::Index>(loop.channels.size()) != m ||
      static_cast<Eigen::Index>(loop.loops.size()) != m) {
    throw ControllerError("interface loop: one channel name and one loop name per channel");
  }
}

// The loop's frequency response with the nominal lag and delay: L(jw) g(jw).
class Response {
 public:
  Response(const InterfaceLoop& loop, double tau_s, double delay_s)
      : loop_(loop), tau_s_(tau_s), delay_s_(delay_s) {}
  CMatrix operator()(double w) const {
    CMatrix sI_A = -loop_.A.cast<Complex>();
    sI_A.diagonal().array() += Complex(0.0, w);
    const CMatrix L = loop_.C.cast<Complex>() * sI_A.partialPivLu().solve(loop_.B.cast<Complex>());
    const Complex g = std::exp(Complex(0.0, -w * delay_s_)) / Complex(1.0, w * tau_s_);
    return L * g;
  }

 private:
  const InterfaceLoop& loop_;
  double tau_s_;
  double delay_s_;
};

Eigen::VectorXcd eigenvalues(const CMatrix& L) {
  return Eigen::ComplexEigenSolver<CMatrix>(L, false).eigenvalues();
}

// Continuous-time stability of z' = (A + B C) z with the lag tau (state-space, exact).
bool stable_with_lag(const InterfaceLoop& loop, double tau_s) {
  const auto n = loop.A.rows();
  const auto m = loop.B.cols();
  Eigen::MatrixXd Acl;
  if (tau_s > 0.0) {
    Acl = Eigen::MatrixXd::Zero(n + m, n + m);
    Acl.topLeftCorner(n, n) = loop.A;
    Acl.topRightCorner(n, m) = loop.B;
    Acl.bottomLeftCorner(m, n) = loop.C / tau_s;
    Acl.bottomRightCorner(m, m) = -Eigen::MatrixXd::Identity(m, m) / tau_s;
  } else {
    Acl = loop.A + loop.B * loop.C;
  }
  return Eigen::EigenSolver<Eigen::MatrixXd>(Acl, false).eigenvalues().real().maxCoeff() < 0.0;
}

std::vector<double> grid(const MarginOptions& o) {
  std::vector<double> w(o.grid_points);
  const double a = std::log(o.omega_min_radps), b = std::log(o.omega_max_radps);
  for (int i = 0; i < o.grid_points; ++i) w[i] = std::exp(a + (b - a) * i / (o.grid_points - 1));
  return w;
}

// Frequencies where count changes between grid points (count_at_grid[i] = count(w[i])), each
// located to machine precision by bisection on count.
std::vector<double> crossings(const std::vector<double>& w, const std::vector<int>& count_at_grid,
                              const std::function<int(double)>& count) {
  std::vector<double> out;
  for (size_t i = 1; i < w.size(); ++i) {
    const int previous = count_at_grid[i - 1];
    if (count_at_grid[i] == previous) continue;
    double lo = w[i - 1], hi = w[i];
    for (int k = 0; k < kBisections; ++k) {
      const double mid = std::sqrt(lo * hi);
      (count(mid) == previous ? lo : hi) = mid;
    }
    out.push_back(std::sqrt(lo * hi));
  }
  return out;
}

// The response on the grid, computed once.
std::vector<CMatrix> on_grid(const Response& L, const std::vector<double>& w) {
  std::vector<CMatrix> out;
  out.reserve(w.size());
  for (double omega : w) out.push_back(L(omega));
  return out;
}

template <class F>
std::vector<int> counts(const std::vector<CMatrix>& L, F&& count) {
  std::vector<int> out;
  out.reserve(L.size());
  for (const CMatrix& l : L) out.push_back(count(l));
  return out;
}

struct Critical {
  double value = kInf;  // the margin
  double omega = 0.0;
  std::string channel;
};

// The channel with the largest participation |v_i u_i| in the critical eigenvalue (v its right,
// u^T its left eigenvector, u^T v = 1): unlike v alone it is not swayed by the units of the
// channels, and a mode of one loop that drives another (attitude -> force) stays in its own loop.
std::string limiting_channel(const InterfaceLoop& loop, const CMatrix& L, Complex lambda) {
  Eigen::ComplexEigenSolver<CMatrix> es(L);
  Eigen::Index best = 0;
  (es.eigenvalues().array() - lambda).abs().minCoeff(&best);
  const CMatrix V = es.eigenvectors();
  const CMatrix U = V.partialPivLu().inverse();  // rows: left eigenvectors
  Eigen::Index channel = 0;
  (V.col(best).array() * U.row(best).transpose().array()).abs().maxCoeff(&channel);
  return loop.channels[channel];
}

// The smallest margin over the frequencies where an eigenvalue of L(jw) crosses a boundary:
// `side(lambda)` is true on the unstable side of it, `distance(lambda)` is how far lambda is from
// it and `margin(lambda, w)` the margin a crossing at w gives (not positive: none).
template <class Side, class Distance, class Margin>
Critical smallest_margin(const InterfaceLoop& loop, const Response& L, const std::vector<double>& w,
                         Side side, Distance distance, Margin margin) {
  auto count = [&](const CMatrix& l) {
    const Eigen::VectorXcd lambda = eigenvalues(l);
    return static_cast<int>(std::count_if(lambda.data(), lambda.data() + lambda.size(), side));
  };
  Critical c;
  const std::vector<int> at_grid = counts(on_grid(L, w), count);
  for (double omega : crossings(w, at_grid, [&](double o) { return count(L(o)); })) {
    const CMatrix Lw = L(omega);
    const Eigen::VectorXcd lambda = eigenvalues(Lw);
    Eigen::Index i = 0;
    for (Eigen::Index k = 1; k < lambda.size(); ++k)
      if (distance(lambda(k)) < distance(lambda(i))) i = k;
    const double value = margin(lambda(i), omega);
    if (value > 0.0 && value < c.value) c = {value, omega, limiting_channel(loop, Lw, lambda(i))};
  }
  return c;
}

// Smallest T with an eigenvalue of L(jw) g(jw) at e^{jwT}.
Critical delay_margin(const InterfaceLoop& loop, const Response& L, const std::vector<double>& w) {
  return smallest_margin(
      loop, L, w, [](Complex l) { return std::abs(l) > 1.0; },
      [](Complex l) { return std::abs(std::abs(l) - 1.0); },
      [](Complex l, double omega) {
        const double phase = std::arg(l);
        return (phase < 0.0 ? phase + kTwoPi : phase) / omega;
      });
}

// Smallest tau > 0 with an eigenvalue of L(jw) e^{-jwT0} at 1 + j w tau.
Critical lag_margin(const InterfaceLoop& loop, const Response& L, const std::vector<double>& w) {
  return smallest_margin(
      loop, L, w, [](Complex l) { return l.real() > 1.0; },
      [](Complex l) { return std::abs(l.real() - 1.0); },
      [](Complex l, double omega) { return l.imag() / omega; });
}

// L_j = L_jj + L_jo (I - L_oo)^-1 L_oj: channel j cut, the others closed.
Complex cut_loop(const CMatrix& L, int j) {
  const auto m = L.rows();
  if (m == 1) return L(0, 0);
  std::vector<int> others;
  for (int k = 0; k < m; ++k)
    if (k != j) others.push_back(k);
  const auto o = static_cast<Eigen::Index>(others.size());
  CMatrix Loo(o, o), Ljo(1, o), Loj(o, 1);
  for (Eigen::Index a = 0; a < o; ++a) {
    Ljo(0, a) = L(j, others[a]);
    Loj(a, 0) = L(others[a], j);
    for (Eigen::Index b = 0; b < o; ++b) Loo(a, b) = L(others[a], others[b]);
  }
  const CMatrix I_Loo = CMatrix::Identity(o, o) - Loo;
  return L(j, j) + (Ljo * I_Loo.partialPivLu().solve(Loj))(0, 0);
}

// Roots of a scalar function f(L_j(jw)) between grid points where it changes sign (bisection).
template <class F>
std::vector<double> roots(const std::vector<double>& w, const std::vector<Complex>& Lj_grid,
                          const std::function<Complex(double)>& Lj, F&& f) {
  std::vector<int> positive;
  positive.reserve(Lj_grid.size());
  for (Complex l : Lj_grid) positive.push_back(f(l) > 0.0 ? 1 : 0);
  return crossings(w, positive, [&](double o) { return f(Lj(o)) > 0.0 ? 1 : 0; });
}

LoopMargins loop_margins(const InterfaceLoop& loop, const Response& L, const std::vector<double>& w,
                         const std::vector<CMatrix>& L_grid, int j) {
  LoopMargins out;
  out.channel = loop.channels[j];
  out.loop = loop.loops[j];
  out.crossover_radps = std::numeric_limits<double>::quiet_NaN();
  out.phase_margin_rad = kInf;
  out.delay_margin_s = kInf;
  out.gain_margin_upper = kInf;
  out.gain_margin_lower = 0.0;
  const std::function<Complex(double)> Lj = [&](double omega) { return cut_loop(L(omega), j); };
  std::vector<Complex> Lj_grid;
  Lj_grid.reserve(L_grid.size());
  for (const CMatrix& l : L_grid) Lj_grid.push_back(cut_loop(l, j));
  for (double omega : roots(w, Lj_grid, Lj, [](Complex l) { return std::abs(l) - 1.0; })) {
    const double pm = std::arg(Lj(omega));  // = pi + arg(-L_j): the usual phase margin
    if (pm < out.phase_margin_rad) {
      out.phase_margin_rad = pm;
      out.crossover_radps = omega;
    }
    double phase = pm < 0.0 ? pm + kTwoPi : pm;
    out.delay_margin_s = std::min(out.delay_margin_s, phase / omega);
  }
  for (double omega : roots(w, Lj_grid, Lj, [](Complex l) { return l.imag(); })) {
    const Complex l = Lj(omega);
    if (l.real() <= 0.0) continue;
    const double k = 1.0 / std::abs(l);
    if (k > 1.0) out.gain_margin_upper = std::min(out.gain_margin_upper, k);
    if (k < 1.0) out.gain_margin_lower = std::max(out.gain_margin_lower, k);
  }
  return out;
}

}  // namespace

void validate(const MarginOptions& o) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw ControllerError("margin options: " + what);
  };
  require(std::isfinite(o.motor_time_constant_s) && o.motor_time_constant_s >= 0.0,
          "motor_time_constant_s must be finite and >= 0");
  require(std::isfinite(o.delay_s) && o.delay_s >= 0.0, "delay_s must be finite and >= 0");
  require(std::isfinite(o.omega_min_radps) && std::isfinite(o.omega_max_radps) &&
              o.omega_min_radps > 0.0 && o.omega_max_radps > o.omega_min_radps,
          "the frequency grid needs 0 < omega_min_radps < omega_max_radps, both finite");
  require(o.grid_points >= 2, "grid_points must be at least 2");
}

StabilityMargins interface_margins(const InterfaceLoop& loop, const MarginOptions& options) {
  check_loop(loop);
  validate(options);
  const std::vector<double> w = grid(options);
  StabilityMargins out;
  const Response no_delay(loop, options.motor_time_constant_s, 0.0);
  const Response no_lag(loop, 0.0, options.delay_s);
  // Stable with the nominal lag and delay: stable with the lag alone and below its delay margin.
  if (!stable_with_lag(loop, options.motor_time_constant_s)) return out;
  const Critical delay = delay_margin(loop, no_delay, w);
  if (options.delay_s >= delay.value) return out;
  out.stable = true;
  out.delay_margin_s = delay.value;
  out.delay_crossover_radps = delay.omega;
  out.delay_limiting_channel = delay.channel;
  // The lag margin at the nominal delay: the lag-free loop must be stable at that delay too.
  if (stable_with_lag(loop, 0.0) &&
      options.delay_s < delay_margin(loop, Response(loop, 0.0, 0.0), w).value) {
    const Critical lag = lag_margin(loop, no_lag, w);
    out.lag_margin_s = lag.value;
    out.lag_crossover_radps = lag.omega;
    out.lag_limiting_channel = lag.channel;
  }
  const Response nominal(loop, options.motor_time_constant_s, options.delay_s);
  const std::vector<CMatrix> nominal_grid = on_grid(nominal, w);
  for (int j = 0; j < loop.B.cols(); ++j)
    out.loops.push_back(loop_margins(loop, nominal, w, nominal_grid, j));
  return out;
}

StabilityMargins stability_margins(const Design& design, const FlightControllerParams& params,
                                   const MarginOptions& options) {
  validate(options);
  return interface_margins(linearise_hover(design, params), options);
}

}  // namespace aerowrench::controller
