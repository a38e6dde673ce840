#include "aerowrench/optimise/config.hpp"

#include "aerowrench/design/json_text.hpp"

#include <cmath>
#include <sstream>

namespace aerowrench::optimise {

namespace {

class Reader {
 public:
  Reader(const nlohmann::json& j, std::string source) : j_(j), source_(std::move(source)) {
    if (!j_.is_object()) fail("", "the config must be a JSON object");
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(source_ + ": key '" + key + "': " + what);
  }
  const nlohmann::json& at(const std::string& key) const {
    if (!j_.contains(key)) fail(key, "missing");
    return j_.at(key);
  }
  double number(const std::string& key, double min, double max) const {
    const nlohmann::json& v = at(key);
    if (!v.is_number()) fail(key, "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < min || x > max) {
      std::ostringstream why;
      why << "value " << x << " outside [" << min << ", " << max << "]";
      fail(key, why.str());
    }
    return x;
  }
  double positive(const std::string& key) const {
    const double x = number(key, 0.0, 1e12);
    if (!(x > 0.0)) fail(key, "must be positive");
    return x;
  }
  int integer(const std::string& key, int min, int max) const {
    const nlohmann::json& v = at(key);
    if (!v.is_number_integer()) fail(key, "must be an integer");
    const long long x = v.get<long long>();
    if (x < min || x > max)
      fail(key, "value " + std::to_string(x) + " outside [" + std::to_string(min) + ", " +
                    std::to_string(max) + "]");
    return static_cast<int>(x);
  }
  std::vector<double> numbers(const std::string& key, std::size_t size) const {
    const nlohmann::json& v = at(key);
    if (!v.is_array() || v.size() != size)
      fail(key, "must be an array of " + std::to_string(size) + " numbers");
    std::vector<double> out;
    for (const auto& x : v) {
      if (!x.is_number() || !std::isfinite(x.get<double>())) fail(key, "must hold finite numbers");
      out.push_back(x.get<double>());
    }
    return out;
  }
  Reader object(const std::string& key) const {
    const nlohmann::json& v = at(key);
    if (!v.is_object()) fail(key, "must be an object");
    return Reader(v, source_ + ": " + key);
  }

 private:
  const nlohmann::json& j_;
  std::string source_;
};

Design common_base(const Reader& r, double thrust_min, double thrust_max, double drag_ratio,
                   double c_f) {
  Design base;
  base.name = r.at("name").is_string() ? r.at("name").get<std::string>()
                                       : (r.fail("name", "must be a string"), "");
  base.mass_kg = r.positive("mass_kg");
  base.gravity_mps2 = r.positive("gravity_mps2");
  const nlohmann::json& inertia = r.at("inertia_kgm2");
  if (!inertia.is_array() || inertia.size() != 3) r.fail("inertia_kgm2", "must be a 3 x 3 array");
  for (int i = 0; i < 3; ++i) {
    if (!inertia[i].is_array() || inertia[i].size() != 3)
      r.fail("inertia_kgm2", "must be a 3 x 3 array");
    for (int k = 0; k < 3; ++k) {
      if (!inertia[i][k].is_number()) r.fail("inertia_kgm2", "must hold numbers");
      base.inertia_B_kgm2(i, k) = inertia[i][k].get<double>();
    }
  }
  const int n = r.integer("rotor_count", 1, kMaxRotors);
  const double radius = r.positive("arm_radius_m");
  const double phase = r.number("arm_phase_rad", -10.0, 10.0);
  const std::vector<double> spin = r.numbers("spin", static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (spin[static_cast<std::size_t>(i)] != 1.0 && spin[static_cast<std::size_t>(i)] != -1.0)
      r.fail("spin", "entries must be +1 or -1");
    Rotor rotor;
    const double psi = phase + 2.0 * M_PI * i / n;
    rotor.position_B_m = radius * Eigen::Vector3d(std::cos(psi), std::sin(psi), 0.0);
    rotor.spin = static_cast<int>(spin[static_cast<std::size_t>(i)]);
    rotor.drag_ratio_m = drag_ratio;
    rotor.thrust_min_N = thrust_min;
    rotor.thrust_max_N = thrust_max;
    rotor.thrust_coefficient = c_f;
    base.rotors.push_back(rotor);
  }
  if (!(thrust_min >= 0.0 && thrust_min < thrust_max))
    r.fail("thrust limits", "need 0 <= thrust_min < thrust_max");
  try {
    validate_design(base, "the design this config describes");
  } catch (const DesignError& e) {
    r.fail("(derived design)", e.what());
  }
  return base;
}

IpoptSettings ipopt_settings(const Reader& r, IpoptSettings s) {
  s.tol = r.positive("tol");
  s.max_iter = r.integer("max_iter", 1, 100000);
  s.lbfgs_history = r.integer("lbfgs_history", 1, 100);
  return s;
}

// An epigraph run's settings: those of ipopt_settings and "hessian", "exact" or "limited-memory".
IpoptSettings epigraph_settings(const Reader& r, IpoptSettings s) {
  s = ipopt_settings(r, s);
  const nlohmann::json& h = r.at("hessian");
  if (!h.is_string() || (h != "exact" && h != "limited-memory"))
    r.fail("hessian", "must be \"exact\" or \"limited-memory\"");
  s.hessian = h.get<std::string>();
  return s;
}

std::uint64_t seed_of(const Reader& r) {
  return static_cast<std::uint64_t>(r.integer("seed", 0, 2147483647));
}

// Optional "tolerated_failures": distinct 1-based rotor numbers whose failure must leave the
// others omniplus, with "tolerated_null_margin" in (0, 1] (failure_null_margin.hpp). For n = 8
// at most two single failures can keep omniplus (design/README.md), so more are refused.
void tolerated_failures(const Reader& r, const nlohmann::json& j, TognonConfig& c) {
  if (!j.contains("tolerated_failures")) return;
  const int n = c.base.rotor_count();
  const nlohmann::json& list = j.at("tolerated_failures");
  if (!list.is_array() || list.empty())
    r.fail("tolerated_failures",
           "must be a non-empty array of rotor numbers 1.." + std::to_string(n));
  for (const auto& k : list) {
    if (!k.is_number_integer() || k.get<long long>() < 1 || k.get<long long>() > n)
      r.fail("tolerated_failures", "must hold rotor numbers 1.." + std::to_string(n));
    const int rotor = static_cast<int>(k.get<long long>()) - 1;
    for (const int seen : c.settings.tolerated_failures)
      if (seen == rotor)
        r.fail("tolerated_failures", "rotor " + std::to_string(rotor + 1) + " is listed twice");
    c.settings.tolerated_failures.push_back(rotor);
  }
  if (n == 8 && c.settings.tolerated_failures.size() > 2)
    r.fail("tolerated_failures",
           "an 8-rotor design keeps omniplus after at most two single failures (null(F) has "
           "dimension 2), so at most two can be tolerated");
  c.settings.tolerated_null_margin = r.number("tolerated_null_margin", 0.0, 1.0);
  if (!(c.settings.tolerated_null_margin > 0.0)) r.fail("tolerated_null_margin", "must be > 0");
}

}  // namespace

nlohmann::json read_config_file(const std::string& path) {
  return parse_json_text<ConfigError>(read_json_file_text<ConfigError>(path, "config"), path);
}

ParkKimConfig parse_park_kim_config(const nlohmann::json& j, const std::string& source) {
  const Reader r(j, source);
  ParkKimConfig c;
  c.json = j;
  const double c_f = r.positive("thrust_coefficient");
  const double c_d = r.positive("drag_coefficient");
  c.base = common_base(r, r.number("thrust_min_N", 0.0, 1e6), r.positive("thrust_max_N"), c_d / c_f,
                       c_f);
  if (c.base.rotor_count() < 6)
    r.fail("rotor_count", "Park & Kim's hyperplane shifting needs n >= 6");
  const std::vector<double> e = r.numbers("contact_direction", 3);
  const Eigen::Vector3d dir(e[0], e[1], e[2]);
  if (!(dir.norm() > 0.0)) r.fail("contact_direction", "must be non-zero");
  c.task = park_kim_required_set(c.base.mass_kg, c.base.gravity_mps2,
                                 r.number("hover_force_radius_N", 0.0, 1e6),
                                 r.number("contact_force_N", 0.0, 1e6), dir);
  c.settings.epsilon = r.positive("smoothing_epsilon");
  c.settings.final_epsilon = r.positive("final_smoothing_epsilon");
  if (c.settings.final_epsilon > c.settings.epsilon)
    r.fail("final_smoothing_epsilon", "must not exceed smoothing_epsilon");
  c.settings.restarts = r.integer("restarts", 1, kMaxRestarts);
  c.settings.seed = seed_of(r);
  const double half_span = 0.5 * (c.base.rotors[0].thrust_max_N - c.base.rotors[0].thrust_min_N);
  c.settings.thrust_margin_N = r.number("thrust_margin_N", 0.0, 1e6);
  if (!(c.settings.thrust_margin_N < half_span)) {
    std::ostringstream why;
    why << "must be below half the thrust range, " << half_span << " N";
    r.fail("thrust_margin_N", why.str());
  }
  c.settings.ipopt = ipopt_settings(r.object("ipopt"), c.settings.ipopt);
  const Reader v = r.object("verification");
  c.settings.verification.thrust_margin_N = c.settings.thrust_margin_N;
  c.settings.verification.ball_samples = v.integer("ball_samples", 1, 1000000);
  c.settings.verification.thrust_tolerance_N = v.positive("thrust_tolerance_N");
  return c;
}

TognonConfig parse_tognon_config(const nlohmann::json& j, const std::string& source) {
  const Reader r(j, source);
  TognonConfig c;
  c.json = j;
  const double lift = r.positive("lift_factor_N_per_Hz2");
  const double f_min = r.number("rotor_speed_min_Hz", 0.0, 1e5),
               f_max = r.positive("rotor_speed_max_Hz");
  if (!(f_min < f_max)) r.fail("rotor_speed_max_Hz", "must exceed rotor_speed_min_Hz");
  c.base = common_base(r, lift * f_min * f_min, lift * f_max * f_max,
                       r.number("drag_ratio_m", 0.0, 1.0), lift / (4.0 * M_PI * M_PI));
  const std::string refusal = tognon_refusal(c.base);
  if (!refusal.empty()) r.fail("rotor_count", refusal);
  c.settings.restarts = r.integer("restarts", 1, kMaxRestarts);
  c.settings.newton_iterations = r.integer("newton_iterations", 0, 100000);
  c.settings.seed = seed_of(r);
  c.settings.balance_tolerance = r.positive("balance_tolerance");
  c.settings.stall_iterations = r.integer("stall_iterations", 1, 1000000);
  const nlohmann::json& symmetric = r.at("symmetric_starts");
  if (!symmetric.is_boolean()) r.fail("symmetric_starts", "must be true or false");
  c.settings.symmetric_starts = symmetric.get<bool>();
  c.settings.ipopt = ipopt_settings(r.object("ipopt"), c.settings.ipopt);
  c.settings.epigraph_ipopt =
      epigraph_settings(r.object("epigraph_ipopt"), c.settings.epigraph_ipopt);
  const Reader polish = r.object("polish");
  c.settings.polish_count = polish.integer("restarts", 0, kMaxRestarts);
  c.settings.polish_ipopt = epigraph_settings(polish.object("ipopt"), c.settings.polish_ipopt);
  // Optional: "objective" "cond" (the default) or "worst_single_failure_cond", which needs
  // "failure_ipopt" (always L-BFGS; the polish repeats it with polish.ipopt's tol and max_iter).
  if (j.contains("objective")) {
    const nlohmann::json& objective = j.at("objective");
    if (!objective.is_string() || (objective != "cond" && objective != "worst_single_failure_cond"))
      r.fail("objective", "must be \"cond\" or \"worst_single_failure_cond\"");
    if (objective == "worst_single_failure_cond") {
      const std::string why = fault_tolerant_refusal(c.base);
      if (!why.empty()) r.fail("objective", why);
      c.settings.objective = TognonObjective::kWorstSingleFailureCond;
      c.settings.failure_ipopt =
          ipopt_settings(r.object("failure_ipopt"), c.settings.failure_ipopt);
      tolerated_failures(r, j, c);
    }
  }
  if (j.contains("tolerated_failures") &&
      c.settings.objective != TognonObjective::kWorstSingleFailureCond)
    r.fail("tolerated_failures", "needs \"objective\": \"worst_single_failure_cond\"");
  return c;
}

}  // namespace aerowrench::optimise
