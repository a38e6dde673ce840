// Tognon & Franchi optimiser: derivative check, Newton-Raphson projection, acceptance numbers;
// the fault-tolerant objective.
#include "aerowrench/optimise/tognon.hpp"
#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/optimise/config.hpp"
#include "aerowrench/optimise/failure_null_margin.hpp"
#include "aerowrench/optimise/fault_tolerant_nlp.hpp"
#include "aerowrench/optimise/rotor_failures.hpp"
#include "aerowrench/optimise/tognon_eigen_nlp.hpp"
#include "aerowrench/optimise/tognon_nlp.hpp"
#include "reference_designs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

using namespace aerowrench;
using namespace aerowrench::optimise;

namespace {

TognonConfig config(const std::string& name) {
  const std::string path = source_path("design/configs/" + name);
  return parse_tognon_config(read_config_file(path), path);
}

// The message of the ConfigError that parse_tognon_config gives for j, read as `source`.
std::string config_error(const nlohmann::json& j, const std::string& source = "ft.json") {
  try {
    parse_tognon_config(j, source);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

// The journal of one Ipopt iteration with the derivative checker on ("first-order", or
// "second-order" with the exact Hessian).
std::string derivative_check_journal(const Ipopt::SmartPtr<Ipopt::TNLP>& nlp,
                                     const std::string& test = "first-order") {
  const std::string journal =
      testing::TempDir() + "tognon_derivative_check_" + std::to_string(getpid()) + ".txt";
  IpoptSettings s;
  s.derivative_test = test;
  if (test == "second-order") s.hessian = "exact";
  s.max_iter = 1;
  s.output_file = journal;
  run_ipopt(nlp, s);
  std::ifstream in(journal);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(journal.c_str());
  return text.str();
}

}  // namespace

TEST(Tognon, IpoptDerivativeCheckerFindsNoErrors) {
  const TognonConfig c = config("tognon_n7.json");
  std::mt19937_64 rng(4);
  const std::string text =
      derivative_check_journal(new TognonNlp(rotor_geometry(c.base), random_directions(7, rng)));
  EXPECT_NE(text.find("No errors detected by derivative checker"), std::string::npos);
}

TEST(TognonEigenNlp, IpoptDerivativeCheckerFindsNoErrors) {
  const TognonConfig c = config("tognon_n7.json");
  std::mt19937_64 rng(5);
  const std::string text = derivative_check_journal(
      new TognonEigenNlp(rotor_geometry(c.base), random_directions(7, rng)));
  EXPECT_NE(text.find("Starting derivative checker"), std::string::npos);
  EXPECT_NE(text.find("No errors detected by derivative checker"), std::string::npos)
      << text.substr(0, 4000);
}

TEST(TognonEigenNlp, IpoptSecondOrderDerivativeCheckerFindsNoErrors) {
  const TognonConfig c = config("tognon_n8.json");
  std::mt19937_64 rng(6);
  const std::string text = derivative_check_journal(
      new TognonEigenNlp(rotor_geometry(c.base), random_directions(8, rng)), "second-order");
  EXPECT_NE(text.find("Starting derivative checker for second derivatives"), std::string::npos);
  EXPECT_NE(text.find("No errors detected by derivative checker"), std::string::npos)
      << text.substr(0, 4000);
}

// The exact Hessian of the Lagrangian against central differences of its gradient, built from
// eval_grad_f and eval_jac_g, with random multipliers at a random point.
TEST(TognonEigenNlp, HessianMatchesFiniteDifferencesOfTheLagrangianGradient) {
  const TognonConfig c = config("tognon_n7.json");
  std::mt19937_64 rng(9);
  const Eigen::VectorXd v = random_directions(7, rng);
  Ipopt::SmartPtr<TognonEigenNlp> nlp = new TognonEigenNlp(rotor_geometry(c.base), v);
  Ipopt::Index n = 0, m = 0, nnz_jac = 0, nnz_h = 0;
  Ipopt::TNLP::IndexStyleEnum style;
  nlp->get_nlp_info(n, m, nnz_jac, nnz_h, style);
  Eigen::VectorXd x(n);
  nlp->get_starting_point(n, true, x.data(), false, nullptr, nullptr, m, false, nullptr);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::VectorXd lambda = Eigen::VectorXd::NullaryExpr(m, [&] { return normal(rng); });
  const double sigma = 0.7;
  std::vector<Ipopt::Index> jr(static_cast<std::size_t>(nnz_jac)),
      jc(static_cast<std::size_t>(nnz_jac));
  nlp->eval_jac_g(n, x.data(), true, m, nnz_jac, jr.data(), jc.data(), nullptr);
  auto lagrangian_gradient = [&](const Eigen::VectorXd& y) {
    Eigen::VectorXd g(n), values(nnz_jac);
    nlp->eval_grad_f(n, y.data(), true, g.data());
    g *= sigma;
    nlp->eval_jac_g(n, y.data(), true, m, nnz_jac, nullptr, nullptr, values.data());
    for (int e = 0; e < nnz_jac; ++e) g(jc[e]) += lambda(jr[e]) * values(e);
    return g;
  };
  Eigen::MatrixXd fd(n, n);
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(x(j)));
    Eigen::VectorXd up = x, down = x;
    up(j) += h;
    down(j) -= h;
    fd.col(j) = (lagrangian_gradient(up) - lagrangian_gradient(down)) / (2.0 * h);
  }
  std::vector<Ipopt::Index> hr(static_cast<std::size_t>(nnz_h)),
      hc(static_cast<std::size_t>(nnz_h));
  Eigen::VectorXd hv(nnz_h);
  nlp->eval_h(n, x.data(), true, sigma, m, lambda.data(), true, nnz_h, hr.data(), hc.data(),
              nullptr);
  nlp->eval_h(n, x.data(), true, sigma, m, lambda.data(), true, nnz_h, nullptr, nullptr, hv.data());
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (int e = 0; e < nnz_h; ++e) {
    EXPECT_GE(hr[e], hc[e]);  // lower triangle
    H(hr[e], hc[e]) = H(hc[e], hr[e]) = hv(e);
  }
  EXPECT_LT((H - fd).cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, fd.cwiseAbs().maxCoeff()))
      << "max |H - FD| = " << (H - fd).cwiseAbs().maxCoeff();
}

TEST(Tognon, TheStarWithAlternatingSpinsIsSymmetricUnderAShiftOfTwoForEvenN) {
  EXPECT_EQ(symmetry_shift(config("tognon_n8.json").base), 2);
  EXPECT_EQ(symmetry_shift(config("tognon_n7.json").base), 0);  // c_7 = c_1 breaks it
  const Design base = config("tognon_n8.json").base;
  const Eigen::Matrix3d R = symmetry_rotation(base, 2);
  EXPECT_NEAR((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  Design moved = base;
  moved.rotors[3].spin = -moved.rotors[3].spin;
  EXPECT_EQ(symmetry_shift(moved), 0);
}

// Odd restarts start symmetric: v_{i+2} = e R_z(pi/2) v_i, e = +1 for k = 1, -1 for k = 3; even
// restarts are plain random vectoring. Checked before the Newton-Raphson steps.
TEST(Tognon, OddRestartsStartSymmetric) {
  TognonConfig c = config("tognon_n8.json");
  c.settings.newton_iterations = 0;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  auto error = [&](const Eigen::VectorXd& v, double e) {
    double worst = 0.0;
    for (int i = 0; i + 2 < 8; ++i)
      worst = std::max(worst, (v.segment<3>(3 * (i + 2)) - e * R * v.segment<3>(3 * i)).norm());
    return worst;
  };
  EXPECT_LT(error(tognon_start(c.base, c.settings, 1), 1.0), 1e-12);
  EXPECT_LT(error(tognon_start(c.base, c.settings, 3), -1.0), 1e-12);
  EXPECT_GT(error(tognon_start(c.base, c.settings, 2), 1.0), 0.1);
  c.settings.symmetric_starts = false;
  EXPECT_GT(error(tognon_start(c.base, c.settings, 1), 1.0), 0.1);
}

// best() is a near-feasible point of lower cond(F) than the start (recomputed here by SVD).
TEST(TognonEigenNlp, BestPointIsNearFeasibleAndBetterThanTheStart) {
  const TognonConfig c = config("tognon_n7.json");
  const RotorGeometry geometry = rotor_geometry(c.base);
  const Eigen::VectorXd v0 = tognon_start(c.base, c.settings, 0);
  Ipopt::SmartPtr<TognonEigenNlp> nlp = new TognonEigenNlp(geometry, v0);
  run_ipopt(nlp, c.settings.polish_ipopt);
  const Eigen::VectorXd v = nlp->best();
  ASSERT_EQ(v.size(), 21);
  const Eigen::MatrixXd F = allocation_from(geometry, v);
  EXPECT_LT(F.rowwise().sum().cwiseAbs().maxCoeff(), TognonEigenNlp::kNearFeasible);
  for (int i = 0; i < 7; ++i)
    EXPECT_NEAR(v.segment<3>(3 * i).squaredNorm(), 1.0, TognonEigenNlp::kNearFeasible);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(F);
  EXPECT_LT(svd.singularValues()(0) / svd.singularValues()(5),
            0.9 * condition_number(allocation_from(geometry, v0)));
}

TEST(Tognon, NewtonRaphsonReachesTheBalanceConstraint) {
  const TognonConfig c = config("tognon_n7.json");
  std::mt19937_64 rng(8);
  const Eigen::VectorXd v0 = random_directions(7, rng);
  const Eigen::VectorXd v = newton_raphson_projection(c.base, v0, 40);
  const Eigen::MatrixXd F0 = allocation_from(rotor_geometry(c.base), v0),
                        F = allocation_from(rotor_geometry(c.base), v);
  EXPECT_LT(F.rowwise().sum().norm(), 1e-3 * F0.rowwise().sum().norm());
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(v.segment<3>(3 * i).norm(), 1.0, 1e-12);
}

// 3.42171 is the best known optimum for this etero part (SLSQP from many starts agrees).
TEST(Tognon, SevenRotorsReachTheBestKnownConditionNumber) {
  const TognonConfig c = config("tognon_n7.json");
  const TognonResult r = optimise_tognon(c.base, c.settings);
  ASSERT_TRUE(r.optimised.found) << r.optimised.message;
  const Eigen::MatrixXd F = allocation_matrix(r.optimised.design);
  EXPECT_LE(condition_number(F), 3.4218);
  EXPECT_GE(condition_number(F), 3.4217);
  EXPECT_NEAR(condition_number(F), r.optimised.objective, 1e-12);
  EXPECT_LE((F * Eigen::VectorXd::Ones(7)).norm(), 1e-9);
  EXPECT_TRUE(check_omniplus(F).omniplus);
  EXPECT_GT(r.nonoptimised_cond, condition_number(F));
  EXPECT_TRUE(check_omniplus(allocation_matrix(r.nonoptimised)).omniplus);
  for (const Rotor& rotor : r.optimised.design.rotors)
    EXPECT_NEAR(rotor.direction_B.norm(), 1.0, 1e-12);
}

// 3.310790 is the best known optimum for n = 8 (arm 0.4 m); every seed 1-5 reaches it.
TEST(Tognon, EightRotorsReachTheBestKnownConditionNumberForSeeds1To5) {
  TognonConfig c = config("tognon_n8.json");
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    c.settings.seed = seed;
    const TognonResult r = optimise_tognon(c.base, c.settings);
    ASSERT_TRUE(r.optimised.found) << "seed " << seed;
    const Eigen::MatrixXd F = allocation_matrix(r.optimised.design);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(F * F.transpose());
    EXPECT_LE(std::sqrt(eig.eigenvalues()(5) / eig.eigenvalues()(0)), 3.3108) << "seed " << seed;
    EXPECT_LE((F * Eigen::VectorXd::Ones(8)).norm(), 1e-9);
    EXPECT_TRUE(check_omniplus(F).omniplus);
  }
}

TEST(Tognon, AConfigWithFewerThanSevenRotorsIsABadConfig) {
  const std::string path = source_path("design/configs/tognon_n7.json");
  nlohmann::json j = read_config_file(path);
  j["rotor_count"] = 3;
  j["spin"] = {-1, 1, -1};
  try {
    parse_tognon_config(j, "n3.json");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "n3.json: key 'rotor_count': Tognon & Franchi's omniplus design needs n >= 7"),
              std::string::npos)
        << e.what();
  }
}

TEST(Tognon, FewerThanSevenRotorsAreRefusedCitingCorollary2) {
  TognonConfig c = config("tognon_n7.json");
  c.base.rotors.pop_back();
  const TognonResult r = optimise_tognon(c.base, c.settings);
  EXPECT_FALSE(r.optimised.found);
  EXPECT_NE(r.optimised.message.find("Corollary 2"), std::string::npos);
}

TEST(Tognon, HoverThrustFollowsEquation13) {
  const Design d = read_design(source_path("design/designs/tognon_n7_optimised.json"));
  bool ok = false;
  const Eigen::VectorXd u = tognon_hover_thrust(d, ok);
  ASSERT_TRUE(ok);
  EXPECT_LT((allocation_matrix(d) * u - d.hover_wrench_B()).norm(), 1e-9);
  EXPECT_NEAR(u.minCoeff(), d.rotors[0].thrust_min_N, 1e-12);
}

// --- The fault-tolerant objective ----------------------------------------------------------

namespace {

// max over single failures of cond(F) of the remaining rotors, by the failure analysis (SVD of
// the design without each rotor).
double worst_failure_cond_by_analysis(const Design& d) {
  double worst = 0.0;
  for (const RotorFailure& f : rotor_failures(d, 1, std::nullopt))
    worst = std::max(worst, f.cond_F);
  return worst;
}

// optimise_tognon with the first `restarts` restarts of a shipped config; the kept design is
// checked balanced and omniplus with every rotor.
OptimisationResult balanced_omniplus_optimum(const std::string& config_name, int restarts) {
  TognonConfig c = config(config_name);
  c.settings.restarts = restarts;
  const OptimisationResult r = optimise_tognon(c.base, c.settings).optimised;
  if (!r.found) return r;
  const Eigen::MatrixXd F = allocation_matrix(r.design);
  EXPECT_LE((F * Eigen::VectorXd::Ones(F.cols())).norm(), 1e-9);
  EXPECT_TRUE(check_omniplus(F).omniplus);
  return r;
}

}  // namespace

TEST(FaultTolerantNlp, WorstSingleFailureCondAgreesWithTheFailureAnalysis) {
  const Design d = test::reference_design("tognon_n8_optimised");
  Eigen::VectorXd v(3 * d.rotor_count());
  for (int i = 0; i < d.rotor_count(); ++i)
    v.segment<3>(3 * i) = d.rotors[static_cast<std::size_t>(i)].direction_B;
  const double worst = worst_single_failure_cond(rotor_geometry(d), v);
  EXPECT_NEAR(worst, worst_failure_cond_by_analysis(d), 1e-9);
  EXPECT_NEAR(worst, 4.88052, 1e-5);
}

TEST(FaultTolerantNlp, IpoptDerivativeCheckerFindsNoErrors) {
  const TognonConfig c = config("tognon_n8_fault_tolerant.json");
  std::mt19937_64 rng(11);
  const std::string text = derivative_check_journal(
      new FaultTolerantNlp(rotor_geometry(c.base), random_directions(8, rng)));
  EXPECT_NE(text.find("Starting derivative checker"), std::string::npos);
  EXPECT_NE(text.find("No errors detected by derivative checker"), std::string::npos)
      << text.substr(0, 4000);
}

TEST(FaultTolerantNlp, SevenRotorsAreRefused) {
  const TognonConfig c = config("tognon_n7.json");
  EXPECT_THROW(FaultTolerantNlp(rotor_geometry(c.base), Eigen::VectorXd::Zero(21)),
               std::invalid_argument);
  nlohmann::json j = read_config_file(source_path("design/configs/tognon_n7.json"));
  j["objective"] = "worst_single_failure_cond";
  j["failure_ipopt"] = {{"tol", 1e-9}, {"max_iter", 10}, {"lbfgs_history", 6}};
  EXPECT_NE(config_error(j, "n7.json")
                .find("n7.json: key 'objective': the fault-tolerant omniplus design needs n >= 8 "
                      "rotors"),
            std::string::npos)
      << config_error(j, "n7.json");
  j["objective"] = "least_cond";
  EXPECT_NE(config_error(j, "n7.json")
                .find("n7.json: key 'objective': must be \"cond\" or "
                      "\"worst_single_failure_cond\""),
            std::string::npos)
      << config_error(j, "n7.json");
}

// The min-worst-failure-cond n = 8 design: balanced and omniplus with all rotors, and its worst
// single-failure cond(F) (recomputed by the failure analysis) 4.83243, below the nominal
// optimum's 4.88052, which it pays for with a higher nominal cond(F) than 3.310790. Restart 11 of
// the shipped config's 40 reaches it, so 12 restarts suffice here.
TEST(Tognon, FaultTolerantEightRotorDesignLowersTheWorstSingleFailureCond) {
  const OptimisationResult r =
      balanced_omniplus_optimum("tognon_n8_min_worst_failure_cond.json", 12);
  ASSERT_TRUE(r.found) << r.message;
  const Eigen::MatrixXd F = allocation_matrix(r.design);
  const double worst = worst_failure_cond_by_analysis(r.design);
  EXPECT_NEAR(worst, r.objective, 1e-9);
  EXPECT_LE(worst, 4.8325);
  EXPECT_LT(worst, 4.88052 - 0.04);
  EXPECT_GT(condition_number(F), 3.310790);
}

// --- Tolerated failures ------------------------------------------------------------------------

namespace {

// For n = 8 the rotors left after rotor k fails have a one-dimensional null space: its vector
// (SVD), scaled to mean 1 over those rotors, and that vector's least entry.
double null_margin_by_svd(const Design& d, int k) {
  const Eigen::MatrixXd F = allocation_matrix(without_rotors(d, {k}));
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(F, Eigen::ComputeFullV);
  Eigen::VectorXd y = svd.matrixV().col(F.cols() - 1);
  y *= static_cast<double>(F.cols()) / y.sum();
  return y.minCoeff();
}

}  // namespace

TEST(FailureNullMargin, EqualsTheLeastEntryOfTheOneNullVectorLeftInAnEightRotorDesign) {
  const Design d = test::reference_design("tognon_n8_optimised");
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 4; ++trial) {
    Design shaken = with_directions(d, stacked_directions(d) + 0.2 * random_directions(8, rng));
    for (int k = 0; k < 8; ++k) {
      const FailureNullMargin m =
          failure_null_margin(rotor_geometry(shaken), stacked_directions(shaken), k);
      EXPECT_NEAR(m.margin, null_margin_by_svd(shaken, k), 1e-7)
          << "trial " << trial << " rotor " << k;
      ASSERT_EQ(m.y.size(), 8);
      EXPECT_EQ(m.y(k), 0.0);
      EXPECT_NEAR(m.y.sum(), 7.0, 1e-9);
      EXPECT_LT((allocation_matrix(shaken) * m.y).norm(), 1e-8);
      const bool omniplus = check_omniplus(allocation_matrix(without_rotors(shaken, {k}))).omniplus;
      if (std::abs(m.margin) > 1e-6) {
        EXPECT_EQ(m.margin > 0.0, omniplus) << "rotor " << k;
      }
    }
  }
}

TEST(FailureNullMargin, IsMinusInfinityWhenSixRotorsRemain) {
  const Design d = test::reference_design("tognon_n7_optimised");
  const FailureNullMargin m = failure_null_margin(rotor_geometry(d), stacked_directions(d), 0);
  EXPECT_EQ(m.margin, -INFINITY);
  EXPECT_EQ(m.y.size(), 0);
  EXPECT_THROW(failure_null_margin(rotor_geometry(d), stacked_directions(d), 7), std::out_of_range);
}

TEST(FaultTolerantNlp, IpoptDerivativeCheckerFindsNoErrorsWithToleratedFailures) {
  const TognonConfig c = config("tognon_n8_fault_tolerant.json");
  std::mt19937_64 rng(12);
  const std::string text = derivative_check_journal(
      new FaultTolerantNlp(rotor_geometry(c.base), random_directions(8, rng), {1, 2}, 0.3));
  EXPECT_NE(text.find("Starting derivative checker"), std::string::npos);
  EXPECT_NE(text.find("No errors detected by derivative checker"), std::string::npos)
      << text.substr(0, 4000);
}

TEST(FaultTolerantNlp, BadToleratedFailuresAreRefused) {
  const Design base = config("tognon_n8_fault_tolerant.json").base;
  const Eigen::VectorXd v = stacked_directions(test::reference_design("tognon_n8_optimised"));
  auto refusal = [&](std::vector<int> tolerated, double margin) -> std::string {
    try {
      FaultTolerantNlp(rotor_geometry(base), v, std::move(tolerated), margin);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(accepted)";
  };
  const std::string distinct = "tolerated failures must be distinct rotors";
  const std::string margin = "the null margin must be in (0, 1]";
  EXPECT_NE(refusal({1, 1}, 0.3).find(distinct), std::string::npos) << refusal({1, 1}, 0.3);
  EXPECT_NE(refusal({8}, 0.3).find(distinct), std::string::npos) << refusal({8}, 0.3);
  EXPECT_NE(refusal({-1}, 0.3).find(distinct), std::string::npos) << refusal({-1}, 0.3);
  EXPECT_NE(refusal({1}, 0.0).find(margin), std::string::npos) << refusal({1}, 0.0);
  EXPECT_NE(refusal({1}, 1.5).find(margin), std::string::npos) << refusal({1}, 1.5);
  EXPECT_NE(refusal({1}, NAN).find(margin), std::string::npos) << refusal({1}, NAN);
  EXPECT_EQ(refusal({}, 0.0), "(accepted)");
}

// keeps_tolerated_failures on the shipped fault-tolerant design against the SVD null vectors:
// rotor 3 keeps a margin of 0.3, rotor 2 one near 0, rotor 1 none.
TEST(FailureNullMargin, ToleratedFailuresAreKeptExactlyWhenEachMarginReachesTheBound) {
  const Design d = test::reference_design("tognon_n8_fault_tolerant");
  const RotorGeometry g = rotor_geometry(d);
  const Eigen::VectorXd v = stacked_directions(d);
  for (const int k : {0, 1, 2}) {
    const double svd = null_margin_by_svd(d, k);
    for (const double margin : {0.001, 0.1, 0.3, 0.35})
      EXPECT_EQ(keeps_tolerated_failures(g, v, {k}, margin, 1e-7), svd >= margin - 1e-7)
          << "rotor " << k + 1 << ", margin " << margin << ", SVD " << svd;
  }
  EXPECT_GE(null_margin_by_svd(d, 2), 0.3 - 1e-7);
  EXPECT_LT(null_margin_by_svd(d, 0), 0.0);
  EXPECT_TRUE(keeps_tolerated_failures(g, v, {2}, 0.3, 1e-7));
  EXPECT_FALSE(keeps_tolerated_failures(g, v, {1, 2}, 0.3, 1e-7));
  EXPECT_TRUE(keeps_tolerated_failures(g, v, {}, 0.3, 1e-7));
}

TEST(Tognon, ToleratedFailuresConfigErrorsNameTheKey) {
  const nlohmann::json ok =
      read_config_file(source_path("design/configs/tognon_n8_fault_tolerant.json"));
  EXPECT_EQ(parse_tognon_config(ok, "ft.json").settings.tolerated_failures, (std::vector<int>{2}));
  EXPECT_EQ(parse_tognon_config(ok, "ft.json").settings.tolerated_null_margin, 0.3);
  nlohmann::json j = ok;
  j["tolerated_failures"] = {2, 2};
  EXPECT_NE(config_error(j).find("ft.json: key 'tolerated_failures': rotor 2 is listed twice"),
            std::string::npos)
      << config_error(j);
  j["tolerated_failures"] = {0};
  EXPECT_NE(config_error(j).find("key 'tolerated_failures': must hold rotor numbers 1..8"),
            std::string::npos)
      << config_error(j);
  j["tolerated_failures"] = {1, 2, 3};
  EXPECT_NE(config_error(j).find("at most two single failures"), std::string::npos)
      << config_error(j);
  j["tolerated_failures"] = nlohmann::json::array();
  EXPECT_NE(config_error(j).find("must be a non-empty array"), std::string::npos)
      << config_error(j);
  j = ok;
  j["tolerated_null_margin"] = 0.0;
  EXPECT_NE(config_error(j).find("key 'tolerated_null_margin': must be > 0"), std::string::npos)
      << config_error(j);
  j.erase("tolerated_null_margin");
  EXPECT_NE(config_error(j).find("key 'tolerated_null_margin': missing"), std::string::npos)
      << config_error(j);
  j = ok;
  j["objective"] = "cond";
  EXPECT_NE(config_error(j).find(
                "key 'tolerated_failures': needs \"objective\": \"worst_single_failure_cond\""),
            std::string::npos)
      << config_error(j);
}

// The shipped fault-tolerant n = 8 design: rotor 3's failure leaves the other seven omniplus with
// a null margin of 0.3 (recomputed by SVD and by check_omniplus), at a worst single-failure
// cond(F) of 5.218262 and cond(F) 3.542359; rotor 2's failure keeps omniplus too (z_2 is the
// largest entry of z, z_3 the smallest), at a margin near 0. Restart 15 of the config's 40
// reaches it, so 16 restarts suffice here.
TEST(Tognon, FaultTolerantEightRotorDesignKeepsOmniplusAfterTheToleratedFailure) {
  const OptimisationResult r = balanced_omniplus_optimum("tognon_n8_fault_tolerant.json", 16);
  ASSERT_TRUE(r.found) << r.message;
  const Design& d = r.design;
  EXPECT_GE(null_margin_by_svd(d, 2), 0.3 - 1e-6);
  EXPECT_TRUE(check_omniplus(allocation_matrix(without_rotors(d, {2}))).omniplus);
  int keeping = 0;
  for (const RotorFailure& f : rotor_failures(d, 1, std::nullopt)) keeping += f.omniplus;
  EXPECT_EQ(keeping, 2);
  EXPECT_NEAR(worst_failure_cond_by_analysis(d), r.objective, 1e-9);
  EXPECT_NEAR(r.objective, 5.218262, 1e-5);
  EXPECT_NEAR(condition_number(allocation_matrix(d)), 3.542359, 1e-5);
}
