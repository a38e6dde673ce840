// `aerowrench-design analyze`: hover feasibility of a rank-deficient design, --task on a design
// whose provenance has a task and with a task the design cannot contain, and the rotor failure
// block, against hand-derived numbers and a direct SVD.
#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/optimise/config.hpp"
#include "containment_by_hand.hpp"
#include "reference_designs.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <Eigen/SVD>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

using namespace aerowrench;

namespace {

// The analysis the tool prints on stdout for `arguments` (the report on stderr is dropped).
nlohmann::json analyze(const std::string& arguments) {
  const std::string out = testing::TempDir() + "analyze_" + std::to_string(getpid()) + ".json";
  const std::string cmd =
      std::string(AEROWRENCH_DESIGN_TOOL) + " analyze " + arguments + " > " + out + " 2> /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(out);
  return nlohmann::json::parse(in);
}

}  // namespace

// Every v_i = e_3: rank F = 4, yet u_i = m g / 6 hovers (sum of r_i x e_3 over the symmetric star
// and of sigma_i k_i over alternating spins both vanish). Since sum u_i = m g for every hover
// allocation, min_i u_i <= m g / 6, so the LP thrust margin is exactly m g / 6 (< u_max - m g / 6).
TEST(Analyze, FlatHexarotorHoversWithUEqualMgOverSix) {
  Design d = test::reference_design("park_kim_table1");
  for (Rotor& r : d.rotors) r.direction_B = Eigen::Vector3d::UnitZ();
  const double mg = d.mass_kg * d.gravity_mps2;
  d.hover_thrust_N = Eigen::VectorXd::Constant(6, mg / 6.0);
  const std::string path = testing::TempDir() + "flat_hexarotor.json";
  write_design(d, path);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(6, mg / 6.0);
  ASSERT_LT((allocation_matrix(d) * u - d.hover_wrench_B()).norm(), 1e-12);  // hand-derived u
  const nlohmann::json a = analyze(path);
  EXPECT_EQ(a.at("rank_F"), 4);
  EXPECT_EQ(a.at("cond_F"), "inf");
  EXPECT_TRUE(a.at("hover_feasible").get<bool>());
  EXPECT_NEAR(a.at("hover_thrust_margin_N").get<double>(), mg / 6.0, 1e-7);
  EXPECT_TRUE(a.at("hover").at("feasible").get<bool>());
  EXPECT_NEAR(a.at("hover").at("efficiency").get<double>(), 1.0, 1e-12);
  // u_max = m g / 6 - 0.5 N: the same u is the best, 0.5 N beyond u_max; hover is infeasible.
  for (Rotor& r : d.rotors) r.thrust_max_N = mg / 6.0 - 0.5;
  d.hover_thrust_N.resize(0);
  write_design(d, path);
  const nlohmann::json weak = analyze(path);
  EXPECT_FALSE(weak.at("hover_feasible").get<bool>());
  EXPECT_NEAR(weak.at("hover_thrust_margin_N").get<double>(), -0.5, 1e-7);
  EXPECT_FALSE(weak.at("hover").at("feasible").get<bool>());
}

// --task with the config that made a design gives the analysis its provenance task gives.
TEST(Analyze, TaskOptionAgreesWithTheProvenanceTask) {
  const std::string design = test::reference_design_path("park_kim_optimised");
  const nlohmann::json from_provenance = analyze(design);
  const nlohmann::json from_config =
      analyze(design + " --task " + source_path("design/configs/park_kim_table1.json"));
  ASSERT_TRUE(from_provenance.contains("containment_margin_N"));
  EXPECT_EQ(from_provenance.dump(), from_config.dump());
}

// A task the design cannot contain: park_kim_infeasible_200N.json's contact force of 200 N exceeds
// the six rotors' total thrust (151.9 N). The margin is the parallelepiped's, computed by hand.
TEST(Analyze, TaskOptionReportsATaskTheDesignCannotContain) {
  const std::string config = source_path("design/configs/park_kim_infeasible_200N.json");
  const optimise::ParkKimConfig c =
      optimise::parse_park_kim_config(optimise::read_config_file(config), config);
  const Design d = test::reference_design("park_kim_optimised");
  const nlohmann::json a =
      analyze(test::reference_design_path("park_kim_optimised") + " --task " + config);
  const double margin = a.at("containment_margin_N").get<double>();
  EXPECT_LT(margin, 0.0);
  EXPECT_NEAR(margin, parallelepiped_containment_margin(d, c.task), 1e-9);
  EXPECT_FALSE(a.at("verification").at("passed").get<bool>());
  EXPECT_EQ(a.at("task").at("contact_wrenches").at(0).at(0).get<double>(), 200.0);
  EXPECT_TRUE(a.at("hover_feasible").get<bool>());  // the design still hovers
}

// The rotor failure block of the shipped n = 8 design: one entry per failed set, cond(F) of the
// remaining columns as a direct SVD gives it.
TEST(Analyze, RotorFailuresOfTheEightRotorDesign) {
  const Design d = test::reference_design("tognon_n8_optimised");
  const Eigen::MatrixXd F = allocation_matrix(d);
  const nlohmann::json a = analyze(test::reference_design_path("tognon_n8_optimised"));
  const nlohmann::json& single = a.at("rotor_failures").at("single");
  ASSERT_EQ(single.at("failures").size(), 8u);
  EXPECT_EQ(a.at("rotor_failures").at("double").at("failures").size(), 28u);
  EXPECT_EQ(a.at("rotor_failures").at("double").at("keeping_omniplus"), 0);
  EXPECT_FALSE(single.contains("keeping_containment"));  // no task
  int omniplus = 0;
  for (int i = 0; i < 8; ++i) {
    const nlohmann::json& f = single.at("failures").at(static_cast<std::size_t>(i));
    EXPECT_EQ(f.at("failed_rotors"), nlohmann::json::array({i}));
    Eigen::MatrixXd kept(6, 7);
    kept << F.leftCols(i), F.rightCols(7 - i);
    const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(kept).singularValues();
    EXPECT_NEAR(f.at("cond_F").get<double>(), s(0) / s(5), 1e-9 * s(0) / s(5));
    omniplus += f.at("omniplus").get<bool>() ? 1 : 0;
  }
  EXPECT_EQ(single.at("keeping_omniplus"), omniplus);
}
