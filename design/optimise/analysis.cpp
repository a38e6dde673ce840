#include "aerowrench/optimise/analysis.hpp"

#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/force_efficiency.hpp"
#include "aerowrench/design/wrench_set.hpp"
#include "aerowrench/optimise/rotor_failures.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace aerowrench::optimise {

namespace {

nlohmann::json vec(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// A number, or "inf" / "-inf" (JSON has no infinities).
nlohmann::json number(double x) {
  if (std::isfinite(x)) return x;
  return x > 0.0 ? "inf" : "-inf";
}

nlohmann::json efficiency_json(const Design& design, const Eigen::Vector3d& f) {
  const ForceEfficiency eff = force_efficiency(design, f);
  nlohmann::json j{{"force_N", vec(f)}, {"feasible", eff.feasible}};
  if (eff.feasible) {
    j["efficiency"] = eff.efficiency;
    j["thrust_N"] = vec(eff.thrust_N);
  }
  return j;
}

// The failures of `failed_count` rotors, one entry each, and how many keep omniplus and (with a
// task) RW_total inside AW.
nlohmann::json failures_json(const Design& design, int failed_count,
                             const std::optional<RequiredWrenchSet>& task, double thrust_margin_N) {
  nlohmann::json list = nlohmann::json::array();
  int omniplus = 0, contained = 0;
  for (const RotorFailure& f : rotor_failures(design, failed_count, task, thrust_margin_N)) {
    nlohmann::json j{{"failed_rotors", f.failed_rotors},
                     {"rank_F", f.rank_F},
                     {"cond_F", number(f.cond_F)},
                     {"omniplus", f.omniplus},
                     {"null_vector_min_entry", f.null_vector_min_entry}};
    omniplus += f.omniplus ? 1 : 0;
    if (f.containment_margin_N) {
      j["containment_margin_N"] = number(*f.containment_margin_N);
      contained += *f.containment_margin_N >= 0.0 ? 1 : 0;
    }
    list.push_back(j);
  }
  nlohmann::json summary{{"failures", list}, {"keeping_omniplus", omniplus}};
  if (task) summary["keeping_containment"] = contained;
  return summary;
}

}  // namespace

nlohmann::json task_to_json(const RequiredWrenchSet& rw) {
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& w : rw.contacts) contacts.push_back(vec(w));
  return {{"hover_wrench", vec(rw.hover)},
          {"hover_force_radius_N", rw.ball_radius_N},
          {"contact_wrenches", contacts}};
}

std::optional<RequiredWrenchSet> task_from_provenance(const Design& design) {
  const nlohmann::json provenance = nlohmann::json::parse(design.provenance_json);
  if (!provenance.contains("task")) return std::nullopt;
  const nlohmann::json& task = provenance.at("task");
  RequiredWrenchSet rw;
  const std::vector<double> hover = task.at("hover_wrench").get<std::vector<double>>();
  if (hover.size() != 6) throw DesignError("provenance.task.hover_wrench must hold 6 numbers");
  rw.hover = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(hover.data());
  rw.ball_radius_N = task.at("hover_force_radius_N").get<double>();
  for (const auto& c : task.at("contact_wrenches")) {
    const std::vector<double> w = c.get<std::vector<double>>();
    if (w.size() != 6)
      throw DesignError("provenance.task.contact_wrenches entries must hold 6 numbers");
    rw.contacts.emplace_back(Eigen::Map<const Eigen::Matrix<double, 6, 1>>(w.data()));
  }
  return rw;
}

nlohmann::json analyse_design(const Design& design, const std::optional<RequiredWrenchSet>& task,
                              const VerificationOptions& options) {
  const Eigen::MatrixXd F = allocation_matrix(design);
  const OmniplusReport omni = check_omniplus(F);
  nlohmann::json a;
  a["rotor_count"] = design.rotor_count();
  a["rank_F"] = matrix_rank(F);
  const double cond = condition_number(F);
  a["cond_F"] = number(cond);
  a["balance_norm_F1"] = (F * Eigen::VectorXd::Ones(F.cols())).norm();
  a["omniplus"] = omni.omniplus;
  const Eigen::Vector3d hover = design.hover_wrench_B().head<3>();
  // Hover is feasible iff some lo <= u <= hi has F u = [0, 0, m g, 0, 0, 0] (Park & Kim eq. 15):
  // the LP margin max t {F u = w_hover, lo + t <= u <= hi - t} is >= 0, whatever the rank of F.
  const double hover_margin =
      thrust_margin(F, design.thrust_min_N(), design.thrust_max_N(), design.hover_wrench_B());
  a["hover_thrust_margin_N"] = number(hover_margin);
  a["hover_feasible"] = hover_margin >= -options.thrust_tolerance_N;
  a["hover"] = efficiency_json(design, hover);
  nlohmann::json extent, reach;
  const std::pair<const char*, Eigen::Vector3d> axes[] = {
      {"+x", Eigen::Vector3d::UnitX()}, {"-x", -Eigen::Vector3d::UnitX()},
      {"+y", Eigen::Vector3d::UnitY()}, {"-y", -Eigen::Vector3d::UnitY()},
      {"+z", Eigen::Vector3d::UnitZ()}, {"-z", -Eigen::Vector3d::UnitZ()}};
  for (const auto& [name, e] : axes) {
    extent[name] = force_extent(design, e);
    const std::optional<double> s = max_force_along(design, e, true);
    reach[name] = s ? nlohmann::json(*s) : nlohmann::json(nullptr);
  }
  a["force_extent_AW_f_N"] = extent;
  a["max_force_zero_torque_N"] = reach;
  if (task) {
    const VerificationReport v = verify_design(design, *task, options);
    a["containment_margin_N"] = number(v.containment_margin_N);
    a["facets"] = v.facets;
    a["dependent_subsets"] = v.dependent_subsets;
    nlohmann::json contacts = nlohmann::json::array();
    for (const auto& w : task->contacts) contacts.push_back(efficiency_json(design, w.head<3>()));
    a["contact"] = contacts;
    a["verification"] = {{"passed", v.passed},
                         {"rank", v.rank},
                         {"points", v.points},
                         {"failed_points", v.failed_points},
                         {"min_lp_thrust_margin_N", v.min_thrust_margin_N},
                         {"reason", v.reason}};
    a["task"] = task_to_json(*task);
  }
  nlohmann::json failures;
  if (design.rotor_count() > 1)
    failures["single"] = failures_json(design, 1, task, options.thrust_margin_N);
  if (design.rotor_count() > 2)
    failures["double"] = failures_json(design, 2, task, options.thrust_margin_N);
  if (!failures.is_null()) a["rotor_failures"] = failures;
  return a;
}

std::string analysis_table(const nlohmann::json& a) {
  std::ostringstream out;
  out << std::setprecision(6);
  auto row = [&](const std::string& name, const nlohmann::json& value) {
    out << "  " << std::left << std::setw(44) << name << value.dump() << "\n";
  };
  row("rotors", a.at("rotor_count"));
  row("rank F", a.at("rank_F"));
  row("cond F", a.at("cond_F"));
  row("|F 1|", a.at("balance_norm_F1"));
  row("omniplus", a.at("omniplus"));
  row("hover feasible (LP)", a.at("hover_feasible"));
  row("hover LP thrust margin [N]", a.at("hover_thrust_margin_N"));
  if (a.at("hover").value("feasible", false))
    row("hover efficiency (eq. 24)", a.at("hover").at("efficiency"));
  else
    row("hover efficiency (eq. 24)", "infeasible");
  if (a.contains("contact"))
    for (const auto& c : a.at("contact"))
      row("contact efficiency at " + c.at("force_N").dump(),
          c.value("feasible", false) ? c.at("efficiency") : nlohmann::json("infeasible"));
  for (const auto& [k, v] : a.at("force_extent_AW_f_N").items())
    row("AW_f extent " + k + " [N]", v);
  for (const auto& [k, v] : a.at("max_force_zero_torque_N").items())
    row("zero-torque reach " + k + " [N]", v);
  if (a.contains("containment_margin_N")) {
    row("containment margin [N]", a.at("containment_margin_N"));
    row("LP verification", a.at("verification").at("passed"));
    row("LP thrust margin [N]", a.at("verification").at("min_lp_thrust_margin_N"));
  }
  if (!a.contains("rotor_failures")) return out.str();
  const nlohmann::json& failures = a.at("rotor_failures");
  for (const auto& f : failures.at("single").at("failures")) {
    nlohmann::json value{f.at("cond_F"), f.at("omniplus")};
    if (f.contains("containment_margin_N")) value.push_back(f.at("containment_margin_N"));
    const int rotor = f.at("failed_rotors").at(0).get<int>() + 1;  // 1-based, as configs and FMUs
    row("rotor " + std::to_string(rotor) + " failed: cond F, omniplus" +
            (f.contains("containment_margin_N") ? ", margin N" : ""),
        value);
  }
  auto counts = [&](const std::string& k) {
    if (!failures.contains(k)) return;
    const nlohmann::json& v = failures.at(k);
    const std::string of = " (of " + std::to_string(v.at("failures").size()) + ")";
    row(k + " failures keeping omniplus" + of, v.at("keeping_omniplus"));
    if (v.contains("keeping_containment"))
      row(k + " failures keeping RW in AW" + of, v.at("keeping_containment"));
  };
  counts("single");
  counts("double");
  return out.str();
}

}  // namespace aerowrench::optimise
