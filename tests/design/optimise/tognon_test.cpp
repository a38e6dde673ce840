// Tognon & Franchi optimiser: derivative check, Newton-Raphson projection, acceptance numbers.
#include "aerowrench/optimise/tognon.hpp"
#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/optimise/config.hpp"
#include "aerowrench/optimise/tognon_eigen_nlp.hpp"
#include "aerowrench/optimise/tognon_nlp.hpp"
#include "reference_designs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

using namespace aerowrench;
using namespace aerowrench::optimise;

namespace {

TognonConfig config(const std::string& name) {
  const std::string path = source_path("design/configs/" + name);
  return parse_tognon_config(read_config_file(path), path);
}

// The journal of one Ipopt iteration with the first-order derivative checker on.
std::string derivative_check_journal(const Ipopt::SmartPtr<Ipopt::TNLP>& nlp) {
  const std::string journal =
      testing::TempDir() + "tognon_derivative_check_" + std::to_string(getpid()) + ".txt";
  IpoptSettings s;
  s.derivative_test = "first-order";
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

TEST(Tognon, EightRotorsReachNearTheBestKnownConditionNumber) {
  const TognonConfig c = config("tognon_n8.json");
  const TognonResult r = optimise_tognon(c.base, c.settings);
  ASSERT_TRUE(r.optimised.found);
  const Eigen::MatrixXd F = allocation_matrix(r.optimised.design);
  EXPECT_LE(condition_number(F), 3.3109);
  EXPECT_TRUE(check_omniplus(F).omniplus);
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
