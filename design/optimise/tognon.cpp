#include "aerowrench/optimise/tognon.hpp"

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/optimise/failure_null_margin.hpp"
#include "aerowrench/optimise/fault_tolerant_nlp.hpp"
#include "aerowrench/optimise/parallel_restarts.hpp"
#include "aerowrench/optimise/rotor_geometry.hpp"
#include "aerowrench/optimise/tognon_eigen_nlp.hpp"
#include "aerowrench/optimise/tognon_nlp.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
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

Eigen::Matrix3d symmetry_rotation(const Design& base, int shift) {
  const Eigen::Vector3d& r0 = base.rotors[0].position_B_m;
  const Eigen::Vector3d& rs = base.rotors[static_cast<std::size_t>(shift)].position_B_m;
  const double angle = std::atan2(rs.y(), rs.x()) - std::atan2(r0.y(), r0.x());
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

int symmetry_shift(const Design& base) {
  const int n = base.rotor_count();
  for (int s = 1; s < n; ++s) {
    const Eigen::Matrix3d R = symmetry_rotation(base, s);
    bool symmetric = true;
    for (int i = 0; i < n && symmetric; ++i) {
      const Rotor& a = base.rotors[static_cast<std::size_t>(i)];
      const Rotor& b = base.rotors[static_cast<std::size_t>((i + s) % n)];
      symmetric =
          (b.position_B_m - R * a.position_B_m).norm() <= 1e-9 * (1.0 + a.position_B_m.norm()) &&
          a.spin == b.spin && a.drag_ratio_m == b.drag_ratio_m;
    }
    if (symmetric) return s;
  }
  return 0;
}

namespace {

double cond_of(const RotorGeometry& geometry, const Eigen::VectorXd& v) {
  return condition_number(allocation_from(geometry, v));
}

// Runs `nlp` (a TognonEigenNlp or FaultTolerantNlp started at `run`'s solution). Its final point
// and its best near-feasible point, each landed exactly on the constraints by Gauss-Newton,
// replace the solution when `objective` rates them lower (the iterates need not descend
// monotonically).
template <class Nlp, class Objective>
void keep_improvements(const Design& base, const TognonSettings& settings,
                       const Ipopt::SmartPtr<Nlp>& nlp, const IpoptSettings& ipopt,
                       Objective objective, RestartRun& run) {
  const int n = base.rotor_count();
  const IpoptOutcome outcome = run_ipopt(nlp, ipopt);
  for (const Eigen::VectorXd& w : {Eigen::VectorXd(nlp->solution().head(
                                       std::min<Eigen::Index>(3 * n, nlp->solution().size()))),
                                   nlp->best()}) {
    if (w.size() != 3 * n || !w.allFinite()) continue;
    const Eigen::VectorXd landed = polish(base, w, settings.balance_tolerance);
    const double value = objective(landed);
    if (!(value < run.objective)) continue;
    run.solution = landed;
    run.objective = value;
    run.status = outcome.status;
    run.converged = true;
  }
}

// The epigraph problem (TognonEigenNlp) from `run`'s solution, on cond(F).
void improve_by_epigraph(const Design& base, const RotorGeometry& geometry,
                         const TognonSettings& settings, const IpoptSettings& ipopt,
                         RestartRun& run) {
  keep_improvements(
      base, settings, Ipopt::SmartPtr<TognonEigenNlp>(new TognonEigenNlp(geometry, run.solution)),
      ipopt, [&](const Eigen::VectorXd& v) { return cond_of(geometry, v); }, run);
}

// The worst single-failure cond(F), +inf when a tolerated failure's margin is too small.
double fault_tolerant_objective(const RotorGeometry& geometry, const TognonSettings& settings,
                                const Eigen::VectorXd& v) {
  if (!keeps_tolerated_failures(geometry, v, settings.tolerated_failures,
                                settings.tolerated_null_margin, FaultTolerantNlp::kNearFeasible))
    return INFINITY;
  return worst_single_failure_cond(geometry, v);
}

// The fault-tolerant problem (FaultTolerantNlp, L-BFGS) from `run`'s solution, on
// fault_tolerant_objective.
void improve_by_failure_epigraph(const Design& base, const RotorGeometry& geometry,
                                 const TognonSettings& settings, IpoptSettings ipopt,
                                 RestartRun& run) {
  ipopt.hessian = "limited-memory";
  keep_improvements(
      base, settings,
      Ipopt::SmartPtr<FaultTolerantNlp>(new FaultTolerantNlp(
          geometry, run.solution, settings.tolerated_failures, settings.tolerated_null_margin)),
      ipopt,
      [&](const Eigen::VectorXd& v) { return fault_tolerant_objective(geometry, settings, v); },
      run);
}

// Restart k: a short Ipopt run on cond(F) itself (TognonNlp) from tognon_start, its best point
// landed on the constraints, then a short epigraph run from there.
RestartRun run_restart(const Design& base, const RotorGeometry& geometry,
                       const TognonSettings& settings, int k,
                       std::chrono::steady_clock::time_point start) {
  const int n = base.rotor_count();
  const Eigen::VectorXd v0 = tognon_start(base, settings, k);
  Ipopt::SmartPtr<TognonNlp> nlp = new TognonNlp(geometry, v0, settings.stall_iterations);
  const IpoptOutcome rough = run_ipopt(nlp, settings.ipopt);
  RestartRun run;
  run.status = rough.status;
  run.converged = nlp->best().size() == 3 * n;
  run.solution = polish(base, run.converged ? nlp->best() : v0, settings.balance_tolerance);
  run.objective = cond_of(geometry, run.solution);
  improve_by_epigraph(base, geometry, settings, settings.epigraph_ipopt, run);
  if (settings.objective == TognonObjective::kWorstSingleFailureCond) {
    run.objective = fault_tolerant_objective(geometry, settings, run.solution);
    improve_by_failure_epigraph(base, geometry, settings, settings.failure_ipopt, run);
  }
  run.finished_s = seconds_since(start);
  return run;
}

}  // namespace

std::string tognon_refusal(const Design& base) {
  if (base.rotor_count() < 7) {
    std::ostringstream why;
    why << "Tognon & Franchi's omniplus design needs n >= 7 rotors (Corollary 2: rank(F) = 6 and a "
        << "positive null vector b > 0 need n >= 7); this etero-vectoring part has n = "
        << base.rotor_count();
    return why.str();
  }
  return {};
}

std::string fault_tolerant_refusal(const Design& base) {
  if (base.rotor_count() < 8) {
    std::ostringstream why;
    why << "the fault-tolerant omniplus design needs n >= 8 rotors (after any single failure the "
        << "other rotors must still number 7, Corollary 2); this etero-vectoring part has n = "
        << base.rotor_count();
    return why.str();
  }
  return {};
}

double tognon_objective(const Design& base, const TognonSettings& settings,
                        const Eigen::VectorXd& v) {
  const RotorGeometry geometry = rotor_geometry(base);
  return settings.objective == TognonObjective::kCond
             ? cond_of(geometry, v)
             : fault_tolerant_objective(geometry, settings, v);
}

Eigen::VectorXd newton_raphson_projection(const Design& base, const Eigen::VectorXd& v,
                                          int iterations) {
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
  const Eigen::VectorXd u_star =
      F.completeOrthogonalDecomposition().pseudoInverse() * design.hover_wrench_B();
  const Eigen::VectorXd lo = design.thrust_min_N(), hi = design.thrust_max_N();
  const double lambda = (lo - u_star).maxCoeff();
  const Eigen::VectorXd u = u_star + Eigen::VectorXd::Constant(u_star.size(), lambda);
  feasible = (u.array() <= hi.array() + 1e-12).all();
  return u;
}

Eigen::VectorXd tognon_start(const Design& base, const TognonSettings& settings, int restart) {
  std::mt19937_64 rng(settings.seed * 1000003ULL + static_cast<std::uint64_t>(restart));
  Eigen::VectorXd v = random_directions(base.rotor_count(), rng);
  const int shift = symmetry_shift(base);
  if (settings.symmetric_starts && shift > 0 && restart % 2 == 1) {
    const int n = base.rotor_count();
    const double sign = (n / std::gcd(n, shift)) % 2 == 0 && restart % 4 == 3 ? -1.0 : 1.0;
    const Eigen::Matrix3d R = symmetry_rotation(base, shift);
    for (int i = shift; i < n; ++i) v.segment<3>(3 * i) = sign * R * v.segment<3>(3 * (i - shift));
  }
  return newton_raphson_projection(base, v, settings.newton_iterations);
}

TognonResult optimise_tognon(const Design& base, const TognonSettings& settings,
                             ProgressLine* progress) {
  const auto start = std::chrono::steady_clock::now();
  TognonResult result;
  OptimisationResult& best = result.optimised;
  best.message = tognon_refusal(base);
  if (best.message.empty() && settings.objective == TognonObjective::kWorstSingleFailureCond)
    best.message = fault_tolerant_refusal(base);
  if (!best.message.empty()) return result;
  const RotorGeometry geometry = rotor_geometry(base);
  const int n = base.rotor_count();
  std::vector<RestartRun> runs = map_restarts(
      settings.restarts, settings.workers,
      [&](int k, auto clock) { return run_restart(base, geometry, settings, k, clock); }, progress);
  // The polish: the best `polish_count` restarts (ties: lower index) run the epigraph problem again, longer.
  std::vector<int> order(static_cast<std::size_t>(settings.restarts));
  for (int k = 0; k < settings.restarts; ++k) order[static_cast<std::size_t>(k)] = k;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return runs[static_cast<std::size_t>(a)].objective <
           runs[static_cast<std::size_t>(b)].objective;
  });
  order.resize(static_cast<std::size_t>(std::min(settings.polish_count, settings.restarts)));
  const std::vector<RestartRun> polished =
      map_restarts(static_cast<int>(order.size()), settings.workers, [&](int j, auto) {
        RestartRun run = runs[static_cast<std::size_t>(order[static_cast<std::size_t>(j)])];
        if (run.converged && settings.objective == TognonObjective::kCond)
          improve_by_epigraph(base, geometry, settings, settings.polish_ipopt, run);
        if (run.converged && settings.objective == TognonObjective::kWorstSingleFailureCond)
          improve_by_failure_epigraph(base, geometry, settings, settings.polish_ipopt, run);
        run.finished_s = seconds_since(start);
        return run;
      });
  for (std::size_t j = 0; j < order.size(); ++j)
    runs[static_cast<std::size_t>(order[j])] = polished[j];
  for (int k = 0; k < settings.restarts; ++k) {
    const RestartRun& run = runs[static_cast<std::size_t>(k)];
    RestartRecord record = restart_record(k, run);
    if (run.converged) {
      const Design candidate = with_directions(base, run.solution);
      const Eigen::MatrixXd F = allocation_matrix(candidate);
      const OmniplusReport omni = check_omniplus(F);
      const double balance = (F * Eigen::VectorXd::Ones(n)).norm();
      record.objective = tognon_objective(base, settings, run.solution);
      record.verified = omni.omniplus && balance <= settings.balance_tolerance &&
                        matrix_rank(F) == 6 && std::isfinite(record.objective);
      if (!record.verified) {
        std::ostringstream why;
        why << "rejected: rank " << matrix_rank(F) << ", |F 1| = " << balance << ", omniplus "
            << (omni.omniplus ? "yes" : "no (" + omni.reason + ")");
        for (const int k : settings.tolerated_failures)
          why << ", null margin without rotor " << k + 1 << " "
              << failure_null_margin(geometry, run.solution, k).margin;
        record.reason = why.str();
      }
      if (record.verified && (!best.found || record.objective < best.objective)) {
        best.found = true;
        best.objective = record.objective;
        best.best_restart = k;
        best.solver_status = record.status;
        best.design = candidate;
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
    result.nonoptimised = with_directions(base, tognon_start(base, settings, best.best_restart));
    const Eigen::MatrixXd F0 = allocation_matrix(result.nonoptimised);
    result.nonoptimised_cond = condition_number(F0);
    result.nonoptimised_balance = (F0 * Eigen::VectorXd::Ones(n)).norm();
    result.nonoptimised.hover_thrust_N = tognon_hover_thrust(result.nonoptimised, hover_ok);
    if (!hover_ok) result.nonoptimised.hover_thrust_N.resize(0);
  }
  best.seconds = seconds_since(start);
  return result;
}

}  // namespace aerowrench::optimise
