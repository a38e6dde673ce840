#include "aerowrench/optimise/park_kim.hpp"

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/box_lp.hpp"
#include "aerowrench/design/wrench_set.hpp"
#include "aerowrench/optimise/parallel_restarts.hpp"
#include "aerowrench/optimise/park_kim_nlp.hpp"
#include "aerowrench/optimise/rotor_geometry.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

namespace aerowrench::optimise {

namespace {

double hover_cost(const Eigen::VectorXd& u) { return u.array().max(0.0).pow(1.5).sum(); }

// Hover thrust of least total thrust (exact LP, box_lp.hpp); for n = 6 the unique F^-1 w.
Eigen::VectorXd hover_allocation(const Design& design, const RequiredWrenchSet& rw,
                                 bool& feasible) {
  const Eigen::MatrixXd F = allocation_matrix(design);
  const BoxLpResult lp = solve_box_lp(F, rw.hover, Eigen::VectorXd::Ones(F.cols()),
                                      design.thrust_min_N(), design.thrust_max_N(), 1e-9);
  feasible = lp.feasible;
  return lp.u;
}

// Restart k from park_kim_start(seed, k), to Ipopt's end; a converged run is solved again from
// its solution with the final (smaller) smoothing epsilon, which replaces it when that converges.
RestartRun run_restart(const Design& base, const RotorGeometry& geometry,
                       const RequiredWrenchSet& rw, const ParkKimSettings& settings, int k,
                       std::chrono::steady_clock::time_point start) {
  Ipopt::SmartPtr<ParkKimNlp> nlp =
      new ParkKimNlp(geometry, rw, settings.epsilon, park_kim_start(base, rw, settings.seed, k));
  const IpoptOutcome outcome = run_ipopt(nlp, settings.ipopt);
  RestartRun run;
  run.status = outcome.status;
  run.converged = outcome.converged && nlp->solution().size() == 4 * base.rotor_count();
  run.objective = nlp->solution_objective();
  run.solution = nlp->solution();
  if (run.converged && settings.final_epsilon < settings.epsilon) {
    Ipopt::SmartPtr<ParkKimNlp> fine =
        new ParkKimNlp(geometry, rw, settings.final_epsilon, run.solution);
    const IpoptOutcome refined = run_ipopt(fine, settings.ipopt);
    if (refined.converged && fine->solution().size() == run.solution.size()) {
      run.status = refined.status;
      run.objective = fine->solution_objective();
      run.solution = fine->solution();
    }
  }
  run.finished_s = seconds_since(start);
  return run;
}

}  // namespace

RestartRecord restart_record(int k, const RestartRun& run) {
  RestartRecord record;
  record.index = k;
  record.status = ipopt_status_name(run.status);
  record.finished_s = run.finished_s;
  if (run.converged) record.objective = run.objective;
  return record;
}

std::string park_kim_task_infeasibility(const Design& base, const RequiredWrenchSet& rw) {
  const double total = base.thrust_max_N().sum();
  const Eigen::Vector3d f_hover = rw.hover.head<3>();
  std::vector<std::pair<std::string, Eigen::Vector3d>> forces{
      {"hover force + F_h",
       f_hover + rw.ball_radius_N *
                     (f_hover.norm() > 0.0 ? f_hover.normalized() : Eigen::Vector3d::UnitZ())}};
  for (const auto& w : rw.contacts) forces.emplace_back("contact force", w.head<3>());
  for (const auto& [what, f] : forces) {
    if (f.norm() > total) {
      std::ostringstream why;
      why << "infeasible task: the " << what << " |f| = " << f.norm()
          << " N exceeds the total thrust "
          << "sum u_max = " << total << " N of " << base.rotor_count() << " rotors";
      return why.str();
    }
  }
  return {};
}

Eigen::VectorXd park_kim_start(const Design& base, const RequiredWrenchSet& rw, std::uint64_t seed,
                               int restart) {
  std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(restart));
  const int n = base.rotor_count();
  const RotorGeometry geometry = rotor_geometry(base);
  const Eigen::VectorXd v = random_directions(n, rng);
  const Eigen::MatrixXd F = allocation_from(geometry, v);
  Eigen::VectorXd u =
      F.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(Eigen::VectorXd(rw.hover));
  u = u.cwiseMax(geometry.lo).cwiseMin(geometry.hi);
  Eigen::VectorXd x(4 * n);
  x << v, u;
  return x;
}

OptimisationResult optimise_park_kim(const Design& base, const RequiredWrenchSet& rw,
                                     const ParkKimSettings& settings, ProgressLine* progress) {
  const auto start = std::chrono::steady_clock::now();
  OptimisationResult result;
  result.message = park_kim_task_infeasibility(base, rw);
  if (!result.message.empty()) return result;
  RotorGeometry geometry = rotor_geometry(base);
  geometry.lo.array() += settings.thrust_margin_N;
  geometry.hi.array() -= settings.thrust_margin_N;
  const int n = base.rotor_count();
  const std::vector<RestartRun> runs = map_restarts(
      settings.restarts, settings.workers,
      [&](int k, auto clock) { return run_restart(base, geometry, rw, settings, k, clock); },
      progress);
  std::vector<int> order;
  for (int k = 0; k < settings.restarts; ++k) {
    result.restarts.push_back(restart_record(k, runs[static_cast<std::size_t>(k)]));
    if (runs[static_cast<std::size_t>(k)].converged) order.push_back(k);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return runs[static_cast<std::size_t>(a)].objective <
           runs[static_cast<std::size_t>(b)].objective;
  });
  for (const int k : order) {
    RestartRecord& record = result.restarts[static_cast<std::size_t>(k)];
    if (result.found) {
      record.reason = "not verified: worse than the kept design";
      continue;
    }
    const RestartRun& run = runs[static_cast<std::size_t>(k)];
    const VerificationReport report =
        verify_design(with_directions(base, run.solution.head(3 * n)), rw, settings.verification);
    record.verified = report.passed;
    record.reason = report.reason;
    if (!report.passed) continue;
    result.found = true;
    result.objective = run.objective;
    result.best_restart = k;
    result.solver_status = record.status;
    result.verification = report;
    result.design = with_directions(base, run.solution.head(3 * n));
    result.design.hover_thrust_N = run.solution.tail(n);
  }
  if (!result.found) {
    std::ostringstream why;
    why << "no verified design in " << settings.restarts
        << " restarts: RW_total could not be placed inside AW "
        << "(the task is probably infeasible for these rotors)";
    result.message = why.str();
  }
  result.seconds = seconds_since(start);
  return result;
}

Eigen::VectorXd isotropic_directions(const Design& base, double alpha_rad, int tilt_sign) {
  const int n = base.rotor_count();
  Eigen::VectorXd v(3 * n);
  for (int i = 0; i < n; ++i) {
    const Rotor& rotor = base.rotors[static_cast<std::size_t>(i)];
    const double psi = std::atan2(rotor.position_B_m.y(), rotor.position_B_m.x());
    const Eigen::Matrix3d R =
        (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(tilt_sign * rotor.spin * alpha_rad, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    v.segment<3>(3 * i) = R * Eigen::Vector3d::UnitZ();
  }
  return v;
}

IsotropicResult optimise_isotropic(const Design& base, const RequiredWrenchSet& rw,
                                   const VerificationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  IsotropicResult result;
  result.message = park_kim_task_infeasibility(base, rw);
  if (!result.message.empty()) return result;
  auto margin = [&](double alpha, int sign) {
    const Design d = with_directions(base, isotropic_directions(base, alpha, sign));
    const Eigen::VectorXd m = Eigen::VectorXd::Constant(d.rotor_count(), options.thrust_margin_N);
    const HyperplaneSet aw =
        hyperplane_shifting(allocation_matrix(d), d.thrust_min_N() + m, d.thrust_max_N() - m);
    return containment_margin(aw, rw);
  };
  const double step = 0.05 * M_PI / 180.0, top = 89.9 * M_PI / 180.0;
  for (const int sign : {+1, -1}) {
    double previous = 0.0, found = -1.0;
    for (double alpha = 0.0; alpha <= top; alpha += step) {
      if (margin(alpha, sign) >= 0.0) {
        found = alpha;
        break;
      }
      previous = alpha;
    }
    std::ostringstream note;
    note << "tilt sign " << (sign > 0 ? "+1" : "-1") << " (R_x(" << (sign > 0 ? "+" : "-")
         << "sigma_i alpha)): ";
    if (found < 0.0) {
      note << "RW_total is not inside AW for any common tilt in [0, 89.9] deg";
      result.notes.push_back(note.str());
      continue;
    }
    double lo = previous, hi = found;
    if (found > 0.0) {
      while (hi - lo > 1e-9) {
        const double mid = 0.5 * (lo + hi);
        (margin(mid, sign) >= 0.0 ? hi : lo) = mid;
      }
    }
    Design design = with_directions(base, isotropic_directions(base, hi, sign));
    bool hover_ok = false;
    design.hover_thrust_N = hover_allocation(design, rw, hover_ok);
    const VerificationReport report = verify_design(design, rw, options);
    const double cost = hover_ok ? hover_cost(design.hover_thrust_N) : INFINITY;
    note << "smallest feasible tilt " << hi * 180.0 / M_PI << " deg, hover cost " << cost
         << (report.passed ? ", verified" : ", verification failed: " + report.reason);
    result.notes.push_back(note.str());
    if (report.passed && hover_ok && (!result.found || cost < result.objective)) {
      result.found = true;
      result.design = design;
      result.alpha_rad = hi;
      result.tilt_sign = sign;
      result.objective = cost;
      result.verification = report;
    }
  }
  if (!result.found)
    result.message = "no common tilt makes the isotropic hexarotor contain RW_total";
  result.seconds = seconds_since(start);
  return result;
}

}  // namespace aerowrench::optimise
