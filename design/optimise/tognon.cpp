#include "aerowrench/optimise/tognon.hpp"

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/optimise/rotor_geometry.hpp"
#include "aerowrench/optimise/tognon_nlp.hpp"

#include <Eigen/QR>
#include <chrono>
#include <random>
#include <sstream>

namespace aerowrench::optimise {

namespace {

// A(c, k, d, 1) of Tognon eq. 10: A v = F 1.
Eigen::MatrixXd balance_matrix(const RotorGeometry& geometry) {
  const int n = geometry.rotor_count();
  Eigen::MatrixXd A(6, 3 * n);
  for (int i = 0; i < n; ++i) A.middleCols<3>(3 * i) = geometry.M[static_cast<std::size_t>(i)];
  return A;
}

// Gauss-Newton on h(v) = [A v; |v_i|^2 - 1] = 0, v <- v - J^+ h (at most 30 steps): lands the
// best Ipopt iterate exactly on the constraints of Problem 3 (|F 1| <= tolerance / 10).
Eigen::VectorXd polish(const Design& base, Eigen::VectorXd v, double tolerance) {
  const RotorGeometry geometry = rotor_geometry(base);
  const Eigen::MatrixXd A = balance_matrix(geometry);
  const int n = geometry.rotor_count();
  for (int k = 0; k < 30; ++k) {
    Eigen::VectorXd h(6 + n);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6 + n, 3 * n);
    h.head(6) = A * v;
    J.topRows(6) = A;
    for (int i = 0; i < n; ++i) {
      h(6 + i) = v.segment<3>(3 * i).squaredNorm() - 1.0;
      J.block<1, 3>(6 + i, 3 * i) = 2.0 * v.segment<3>(3 * i).transpose();
    }
    if (h.head(6).norm() <= tolerance / 10.0 && h.tail(n).cwiseAbs().maxCoeff() <= 1e-14) break;
    v -= J.completeOrthogonalDecomposition().solve(h);
  }
  for (int i = 0; i < n; ++i) v.segment<3>(3 * i).normalize();
  return v;
}

}  // namespace

std::string tognon_refusal(const Design& base) {
  if (base.rotor_count() < 7) {
    std::ostringstream why;
    why << "Tognon & Franchi's omniplus design needs n >= 7 rotors (Corollary 2: rank(F) = 6 and a "
        << "positive null vector b > 0 need n >= 7); this etero-vectoring part has n = " << base.rotor_count();
    return why.str();
  }
  return {};
}

Eigen::VectorXd newton_raphson_projection(const Design& base, const Eigen::VectorXd& v, int iterations) {
  const RotorGeometry geometry = rotor_geometry(base);
  const Eigen::MatrixXd A = balance_matrix(geometry);
  const Eigen::MatrixXd pinv = A.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::MatrixXd step = pinv * A;
  Eigen::VectorXd x = v;
  for (int j = 0; j < iterations; ++j) {
    x -= step * x;
    for (int i = 0; i < geometry.rotor_count(); ++i) x.segment<3>(3 * i).normalize();
  }
  return x;
}

Eigen::VectorXd tognon_hover_thrust(const Design& design, bool& feasible) {
  const Eigen::MatrixXd F = allocation_matrix(design);
  const Eigen::VectorXd u_star = F.completeOrthogonalDecomposition().pseudoInverse() * design.hover_wrench_B();
  const Eigen::VectorXd lo = design.thrust_min_N(), hi = design.thrust_max_N();
  const double lambda = (lo - u_star).maxCoeff();
  const Eigen::VectorXd u = u_star + Eigen::VectorXd::Constant(u_star.size(), lambda);
  feasible = (u.array() <= hi.array() + 1e-12).all();
  return u;
}

TognonResult optimise_tognon(const Design& base, const TognonSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  TognonResult result;
  OptimisationResult& best = result.optimised;
  best.message = tognon_refusal(base);
  if (!best.message.empty()) return result;
  const RotorGeometry geometry = rotor_geometry(base);
  const int n = base.rotor_count();
  Eigen::VectorXd best_start;
  for (int k = 0; k < settings.restarts; ++k) {
    std::mt19937_64 rng(settings.seed * 1000003ULL + static_cast<std::uint64_t>(k));
    const Eigen::VectorXd v0 = newton_raphson_projection(base, random_directions(n, rng), settings.newton_iterations);
    Ipopt::SmartPtr<TognonNlp> nlp = new TognonNlp(geometry, v0, settings.stall_iterations);
    const IpoptOutcome outcome = run_ipopt(nlp, settings.ipopt);
    RestartRecord record;
    record.index = k;
    record.status = outcome.status_text;
    const bool usable = outcome.converged || outcome.status_text == "Maximum_Iterations_Exceeded" ||
                        outcome.status_text == "User_Requested_Stop";
    if (usable && nlp->best().size() == 3 * n) {
      const Design candidate = with_directions(base, polish(base, nlp->best(), settings.balance_tolerance));
      const Eigen::MatrixXd F = allocation_matrix(candidate);
      const OmniplusReport omni = check_omniplus(F);
      const double balance = (F * Eigen::VectorXd::Ones(n)).norm();
      record.objective = condition_number(F);
      record.verified = omni.omniplus && balance <= settings.balance_tolerance && matrix_rank(F) == 6;
      if (!record.verified) {
        std::ostringstream why;
        why << "rejected: rank " << matrix_rank(F) << ", |F 1| = " << balance << ", omniplus "
            << (omni.omniplus ? "yes" : "no (" + omni.reason + ")");
        record.reason = why.str();
      }
      if (record.verified && (!best.found || record.objective < best.objective)) {
        best.found = true;
        best.objective = record.objective;
        best.best_restart = k;
        best.solver_status = outcome.status_text;
        best.design = candidate;
        best_start = v0;
      }
    }
    best.restarts.push_back(record);
  }
  if (!best.found) {
    best.message = "no restart produced a balanced omniplus design";
  } else {
    bool hover_ok = false;
    best.design.hover_thrust_N = tognon_hover_thrust(best.design, hover_ok);
    if (!hover_ok) best.design.hover_thrust_N.resize(0);
    result.nonoptimised = with_directions(base, best_start);
    const Eigen::MatrixXd F0 = allocation_matrix(result.nonoptimised);
    result.nonoptimised_cond = condition_number(F0);
    result.nonoptimised_balance = (F0 * Eigen::VectorXd::Ones(n)).norm();
    result.nonoptimised.hover_thrust_N = tognon_hover_thrust(result.nonoptimised, hover_ok);
    if (!hover_ok) result.nonoptimised.hover_thrust_N.resize(0);
  }
  best.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace aerowrench::optimise
