// Park & Kim optimiser, LP verification and the tool, checked against Clp, the n = 6 inverse,
// Ipopt's derivative checker and the paper's numbers.
#include "aerowrench/design/allocation_matrix.hpp"
#include "aerowrench/design/box_lp.hpp"
#include "aerowrench/design/force_efficiency.hpp"
#include "aerowrench/design/wrench_set.hpp"
#include "aerowrench/optimise/clp_lp.hpp"
#include "aerowrench/optimise/config.hpp"
#include "aerowrench/optimise/park_kim.hpp"
#include "aerowrench/optimise/park_kim_nlp.hpp"
#include "containment_by_hand.hpp"
#include "park_kim_test_config.hpp"
#include "reference_designs.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <coin/IpReturnCodes.hpp>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <utility>

using namespace aerowrench;
using namespace aerowrench::optimise;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(ClpVerification, ThrustMarginOfSquareSystemIsDistanceToBounds) {
  const Design d = read_design(source_path("design/designs/park_kim_table1.json"));
  const Eigen::MatrixXd F = allocation_matrix(d);
  const Wrench w = d.hover_wrench_B();
  const Eigen::VectorXd u = F.inverse() * w;
  const double expected = std::min(u.minCoeff(), (25.3095 - u.array()).minCoeff());
  EXPECT_NEAR(thrust_margin(F, d.thrust_min_N(), d.thrust_max_N(), w), expected, 1e-7);
}

TEST(ClpVerification, BoxLpAgreesWithClpForRedundantRotors) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  for (int n : {7, 8}) {
    const Eigen::MatrixXd F = Eigen::MatrixXd::NullaryExpr(6, n, [&]() { return g(rng); });
    const Eigen::VectorXd lo = Eigen::VectorXd::Zero(n), hi = Eigen::VectorXd::Constant(n, 10.0);
    const Eigen::VectorXd w = F * Eigen::VectorXd::Constant(n, 4.0);
    const Eigen::VectorXd cost = Eigen::VectorXd::Ones(n);
    const BoxLpResult mine = solve_box_lp(F, w, cost, lo, hi);
    const LpResult clp = clp_minimise(F, w, w, cost, lo, hi);
    ASSERT_TRUE(mine.feasible);
    ASSERT_TRUE(clp.optimal);
    EXPECT_NEAR(mine.cost, clp.objective, 1e-7) << "n = " << n;
  }
}

TEST(ClpVerification, ZeroTorqueReachAgreesWithClp) {
  const Design d = read_design(source_path("design/designs/park_kim_table1.json"));
  const Eigen::MatrixXd F = allocation_matrix(d);
  for (const Eigen::Vector3d& e :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.6, 0, 0.8)}) {
    for (const bool zero_torque : {true, false}) {
      // max s s.t. M u = s [e; 0], box: variables [u; s].
      const int rows = zero_torque ? 6 : 3;
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, 7);
      A.leftCols(6) = F.topRows(rows);
      A.block(0, 6, 3, 1) = -e;
      Eigen::VectorXd cost = Eigen::VectorXd::Zero(7);
      cost(6) = -1.0;
      Eigen::VectorXd lo = Eigen::VectorXd::Zero(7), hi = Eigen::VectorXd::Constant(7, 25.3095);
      lo(6) = -1e3;
      hi(6) = 1e3;
      const LpResult lp =
          clp_minimise(A, Eigen::VectorXd::Zero(rows), Eigen::VectorXd::Zero(rows), cost, lo, hi);
      ASSERT_TRUE(lp.optimal);
      const auto reach = max_force_along(d, e, zero_torque);
      ASSERT_TRUE(reach.has_value());
      EXPECT_NEAR(*reach, -lp.objective, 1e-6) << e.transpose() << " zero torque " << zero_torque;
    }
  }
}

TEST(ClpVerification, WarmResolveAgreesWithColdSolves) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  const Eigen::MatrixXd F = Eigen::MatrixXd::NullaryExpr(6, 8, [&]() { return g(rng); });
  const Eigen::VectorXd lo = Eigen::VectorXd::Zero(8), hi = Eigen::VectorXd::Constant(8, 10.0);
  const Eigen::VectorXd cost = Eigen::VectorXd::NullaryExpr(8, [&]() { return g(rng); });
  ClpLp warm(F, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6), cost, lo, hi);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd w =
        F * Eigen::VectorXd::NullaryExpr(8, [&]() { return 5.0 + 4.0 * std::tanh(g(rng)); });
    for (int r = 0; r < 6; ++r) warm.set_row_bounds(r, w(r), w(r));
    const LpResult a = warm.solve(), b = clp_minimise(F, w, w, cost, lo, hi);
    ASSERT_TRUE(a.optimal && b.optimal) << k;
    EXPECT_NEAR(a.objective, b.objective, 1e-9) << k;
  }
  EXPECT_THROW(warm.set_row_bounds(6, 0.0, 0.0), std::out_of_range);
}

TEST(ClpVerification, WarmMarginsOfTheVerificationPointsMatchTheSquareInverse) {
  const ParkKimConfig c = table1_config();
  const Design d = read_design(source_path("design/designs/park_kim_optimised.json"));
  const Eigen::MatrixXd F = allocation_matrix(d);
  const Eigen::MatrixXd F_inv = F.inverse();
  ThrustMarginLp lp(F, d.thrust_min_N(), d.thrust_max_N());
  for (const auto& w : sample_required_set(c.task, 200)) {
    const Eigen::VectorXd u = F_inv * w;  // n = 6: the only u with F u = w
    const double expected =
        std::min((u - d.thrust_min_N()).minCoeff(), (d.thrust_max_N() - u).minCoeff());
    EXPECT_NEAR(lp.margin(w), expected, 1e-9);
  }
}

TEST(ClpVerification, RankLossIsCaught) {
  Design d = read_design(source_path("design/designs/park_kim_table1.json"));
  for (auto& r : d.rotors) r.direction_B = Eigen::Vector3d::UnitZ();
  const VerificationReport report =
      verify_design(d, park_kim_required_set(3.5, 9.81, 0.0, 0.0), {});
  EXPECT_FALSE(report.passed);
  EXPECT_EQ(report.rank, 4);
  EXPECT_NE(report.reason.find("rank"), std::string::npos);
}

TEST(ParkKimNlp, IpoptDerivativeCheckerFindsNoErrors) {
  const ParkKimConfig c = table1_config();
  const std::string journal = testing::TempDir() + "park_kim_derivative_check.txt";
  Ipopt::SmartPtr<ParkKimNlp> nlp =
      new ParkKimNlp(rotor_geometry(c.base), c.task, 1e-2, park_kim_start(c.base, c.task, 3, 0));
  IpoptSettings s;
  s.derivative_test = "first-order";
  s.max_iter = 1;
  s.output_file = journal;
  run_ipopt(nlp, s);
  const std::string text = slurp(journal);
  EXPECT_NE(text.find("Starting derivative checker"), std::string::npos);
  EXPECT_NE(text.find("No errors detected by derivative checker"), std::string::npos)
      << text.substr(0, 4000);
  std::remove(journal.c_str());
}

TEST(IpoptRunner, StatusNamesAreIpoptsEnumerators) {
  EXPECT_EQ(ipopt_status_name(Ipopt::Solve_Succeeded), "Solve_Succeeded");
  EXPECT_EQ(ipopt_status_name(Ipopt::User_Requested_Stop), "User_Requested_Stop");
  EXPECT_EQ(ipopt_status_name(Ipopt::Maximum_Iterations_Exceeded), "Maximum_Iterations_Exceeded");
  EXPECT_EQ(ipopt_status_name(-12345), "Ipopt_Error_-12345");
}

TEST(ParkKimNlp, FacetRowsMatchTheExactContainmentMargin) {
  const ParkKimConfig c = table1_config();
  const Eigen::VectorXd x = park_kim_start(c.base, c.task, 9, 2);
  const double epsilon = 1e-10;
  ParkKimNlp nlp(rotor_geometry(c.base), c.task, epsilon, x);
  const Eigen::VectorXd g = nlp.constraints(x);
  const int facet_rows = nlp.constraint_count() - 6 - 6;
  const Design d = with_directions(c.base, x.head(18));
  const double exact = containment_margin(
      hyperplane_shifting(allocation_matrix(d), d.thrust_min_N(), d.thrust_max_N()), c.task);
  EXPECT_NEAR(g.head(facet_rows).minCoeff(), exact, 1e-4);
}

TEST(ParkKim, OptimisedDesignMeetsTheAcceptanceNumbers) {
  const ParkKimConfig c = table1_config();
  const OptimisationResult r = optimise_park_kim(c.base, c.task, c.settings);
  ASSERT_TRUE(r.found) << r.message;
  EXPECT_TRUE(r.verification.passed);
  const double mg = c.base.mass_kg * c.base.gravity_mps2;
  const double hover = force_efficiency(r.design, {0, 0, mg}).efficiency;
  const double contact = force_efficiency(r.design, {45, 0, mg}).efficiency;
  EXPECT_GE(hover, 0.7605);
  EXPECT_GE(contact, 0.8240);
  EXPECT_NEAR(force_extent(r.design, Eigen::Vector3d::UnitZ()), 107.8, 0.5);
  EXPECT_GE(
      containment_margin(hyperplane_shifting(allocation_matrix(r.design), r.design.thrust_min_N(),
                                             r.design.thrust_max_N()),
                         c.task),
      0.0);
  EXPECT_LT(
      (allocation_matrix(r.design) * r.design.hover_thrust_N - r.design.hover_wrench_B()).norm(),
      1e-6);
}

// With a thrust margin m every rotor's thrust over all of RW_total stays m inside its limits,
// checked by hand for n = 6 (u = F^-1 w; a linear function's extremes over the hull of the F_h
// ball and the contact point: r_i w_hover +- F_h |r_i,force| and r_i w_contact), and the hover
// cost rises with m.
TEST(ParkKim, ThrustMarginKeepsEveryRotorInsideItsLimitsAndTheCostRisesWithIt) {
  ParkKimConfig c = table1_config();
  double previous = -INFINITY;
  for (const double m : {0.0, 0.5, 1.5}) {
    c.settings.thrust_margin_N = m;
    c.settings.verification.thrust_margin_N = m;
    const OptimisationResult r = optimise_park_kim(c.base, c.task, c.settings);
    ASSERT_TRUE(r.found) << "m = " << m << ": " << r.message;
    EXPECT_TRUE(r.verification.passed) << r.verification.reason;
    const Eigen::MatrixXd R = allocation_matrix(r.design).inverse();
    double least_slack = INFINITY;
    for (int i = 0; i < 6; ++i) {
      const Eigen::Matrix<double, 1, 6> row = R.row(i);
      const double ball = c.task.ball_radius_N * row.head<3>().norm();
      const double contact = row.dot(c.task.contacts[0]);
      const double top = std::max(row.dot(c.task.hover) + ball, contact);
      const double bottom = std::min(row.dot(c.task.hover) - ball, contact);
      const double lo = r.design.rotors[i].thrust_min_N, hi = r.design.rotors[i].thrust_max_N;
      least_slack = std::min({least_slack, hi - top, bottom - lo});
      EXPECT_GE(r.design.hover_thrust_N(i), lo + m - 1e-6) << "m = " << m << ", rotor " << i;
      EXPECT_LE(r.design.hover_thrust_N(i), hi - m + 1e-6) << "m = " << m << ", rotor " << i;
    }
    EXPECT_GE(least_slack, m - 1e-6) << "m = " << m;
    EXPECT_LE(least_slack, m + 0.05) << "m = " << m;  // the margin is what limits the design
    EXPECT_GT(r.objective, previous) << "m = " << m;
    previous = r.objective;
  }
}

// The best known Table I optimum is 125.992-125.994; every seed 1-5 reaches it, verified.
TEST(ParkKim, Seeds1To5ReachTheBestKnownCost) {
  ParkKimConfig c = table1_config();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    c.settings.seed = seed;
    const OptimisationResult r = optimise_park_kim(c.base, c.task, c.settings);
    ASSERT_TRUE(r.found) << "seed " << seed << ": " << r.message;
    EXPECT_TRUE(r.verification.passed) << r.verification.reason;
    const Eigen::VectorXd u = r.design.hover_thrust_N;
    EXPECT_LE(u.array().pow(1.5).sum(), 125.995) << "seed " << seed;
    EXPECT_GE(parallelepiped_containment_margin(r.design, c.task), 0.0) << "seed " << seed;
  }
}

TEST(Config, AThrustMarginOfHalfTheThrustRangeIsRefused) {
  nlohmann::json j = table1_config().json;
  j["thrust_margin_N"] = 0.5 * 25.3095;
  try {
    parse_park_kim_config(j, "margin.json");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("margin.json: key 'thrust_margin_N': must be below half"),
              std::string::npos)
        << e.what();
  }
  j["thrust_margin_N"] = -0.1;
  EXPECT_THROW(parse_park_kim_config(j, "margin.json"), ConfigError);
}

TEST(ParkKim, IsotropicBaselineNeedsTiltNear69DegreesWithTheRightSign) {
  const ParkKimConfig c = table1_config();
  const IsotropicResult r = optimise_isotropic(c.base, c.task, c.settings.verification);
  ASSERT_TRUE(r.found) << r.message;
  EXPECT_EQ(r.tilt_sign, -1);
  EXPECT_NEAR(r.alpha_rad * 180.0 / M_PI, 69.1, 0.2);
  EXPECT_NE(r.notes[0].find("not inside"), std::string::npos);  // the other sign never works
  const double mg = c.base.mass_kg * c.base.gravity_mps2;
  EXPECT_NEAR(force_efficiency(r.design, {0, 0, mg}).efficiency, std::cos(r.alpha_rad),
              1e-9);  // balanced: eta = cos alpha
  EXPECT_NEAR(force_extent(r.design, Eigen::Vector3d::UnitZ()), 54.3, 0.3);
}

TEST(ParkKim, InfeasibleTaskIsReported) {
  ParkKimConfig c = table1_config();
  c.task = park_kim_required_set(3.5, 9.81, 10.0, 200.0);
  const OptimisationResult r = optimise_park_kim(c.base, c.task, c.settings);
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.message.find("infeasible"), std::string::npos);
}

TEST(Config, BadKeyIsNamed) {
  nlohmann::json j = table1_config().json;
  j["thrust_max_N"] = "lots";
  try {
    parse_park_kim_config(j, "bad.json");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("thrust_max_N"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos);
  }
  j = table1_config().json;
  j.erase("hover_force_radius_N");
  EXPECT_THROW(parse_park_kim_config(j, "bad.json"), ConfigError);
}

TEST(Tool, InfeasibleTaskExitsNonZeroAndWritesNothing) {
  const std::string out = testing::TempDir() + "never_written.json";
  std::remove(out.c_str());
  const std::string cmd = std::string(AEROWRENCH_DESIGN_TOOL) + " park-kim " +
                          source_path("design/configs/park_kim_infeasible_200N.json") + " --out " +
                          out + " > /dev/null 2>&1";
  EXPECT_NE(std::system(cmd.c_str()), 0);
  EXPECT_FALSE(std::ifstream(out).good());
}

TEST(Tool, ConfigOrDesignThatIsNotAFileIsRefusedNamingIt) {
  // A FIFO with no writer: the old reader blocked in open() (`timeout` turns that into a
  // failure); /dev/zero took the same path and read until memory ran out.
  const std::string fifo = testing::TempDir() + "aerowrench_config_fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const std::string err = testing::TempDir() + "special.err";
  for (const auto& [command, path] : {std::pair<std::string, std::string>{"park-kim", fifo},
                                      {"park-kim-isotropic", fifo},
                                      {"tognon", fifo},
                                      {"tognon", "/tmp"},
                                      {"analyze", fifo}}) {
    const std::string cmd = "timeout 60 " + std::string(AEROWRENCH_DESIGN_TOOL) + " " + command +
                            " " + path + " > /dev/null 2> " + err;
    const int status = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2)
        << command << " " << path << ": " << status;
    EXPECT_EQ(slurp(err), "aerowrench-design: " + path + ": not a regular file\n") << command;
  }
  std::remove(fifo.c_str());
}

TEST(Tool, AnalyzeReadsACheckedInDesign) {
  const std::string out = testing::TempDir() + "analysis.json";
  const std::string cmd = std::string(AEROWRENCH_DESIGN_TOOL) + " analyze " +
                          source_path("design/designs/park_kim_optimised.json") + " > " + out +
                          " 2> /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const nlohmann::json a = nlohmann::json::parse(slurp(out));
  EXPECT_GE(a.at("hover").at("efficiency").get<double>(), 0.7605);
  EXPECT_GE(a.at("contact").at(0).at("efficiency").get<double>(), 0.8240);
  EXPECT_TRUE(a.at("verification").at("passed").get<bool>());
}

TEST(Tool, OutOfRangeMultiStartOptionsAreRefusedNamingTheRange) {
  const std::string err = testing::TempDir() + "options.err";
  for (const auto& [option, range] :
       {std::pair<std::string, std::string>{"--restarts 0",
                                            "--restarts needs an integer in [1, 100000], got '0'"},
        {"--restarts 2000000000", "--restarts needs an integer in [1, 100000], got '2000000000'"},
        {"--workers 100000", "--workers needs an integer in [0, 256], got '100000'"},
        {"--workers -2", "--workers needs an integer in [0, 256], got '-2'"}}) {
    const std::string cmd = std::string(AEROWRENCH_DESIGN_TOOL) + " park-kim " +
                            source_path("design/configs/park_kim_table1.json") + " " + option +
                            " --out /nonexistent/never.json > /dev/null 2> " + err;
    const int status = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << option;
    EXPECT_NE(slurp(err).find(range), std::string::npos) << slurp(err);
  }
}

TEST(Tool, ParkKimDesignIsTheSameForEveryWorkerCount) {
  std::vector<nlohmann::json> designs;
  for (const int workers : {1, 2, 3}) {
    const std::string out =
        testing::TempDir() + "park_kim_workers_" + std::to_string(workers) + ".json";
    const std::string cmd = std::string(AEROWRENCH_DESIGN_TOOL) + " park-kim " +
                            source_path("design/configs/park_kim_table1.json") +
                            " --restarts 10 --workers " + std::to_string(workers) + " --out " +
                            out + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    nlohmann::json design = nlohmann::json::parse(slurp(out));
    design.at("provenance").erase("time_s");
    designs.push_back(design);
    std::remove(out.c_str());
  }
  EXPECT_EQ(designs[0].dump(), designs[1].dump());
  EXPECT_EQ(designs[0].dump(), designs[2].dump());
}

namespace {

struct ToolRun {
  int exit_code = -1;
  std::string err;
};

ToolRun run_tool(const std::string& arguments) {
  const std::string err = testing::TempDir() + "tool_" + std::to_string(getpid()) + ".err";
  const int status = std::system(
      (std::string(AEROWRENCH_DESIGN_TOOL) + " " + arguments + " > /dev/null 2> " + err).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
}

bool leftover_temporary(const std::string& folder, const std::string& stem) {
  const std::string cmd = "ls -a " + folder + " | grep -q '^" + stem + "\\.'";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

// /dev/full, a symlink to a device, a FIFO, a folder and the input itself are refused before
// anything is computed: exit 1, the message names the file, nothing is replaced.
TEST(Tool, OutputsThatAreNotRegularFilesOrAreTheInputAreRefused) {
  const std::string dir = testing::TempDir() + "aerowrench_outputs/";
  std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str());
  const std::string fifo = dir + "fifo", link = dir + "link_to_null", config = dir + "config.json";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  ASSERT_EQ(symlink("/dev/null", link.c_str()), 0);
  std::system(("cp " + source_path("design/configs/tognon_n7.json") + " " + config).c_str());
  const std::string config_text = slurp(config);
  for (const auto& [path, why] : {std::pair<std::string, std::string>{"/dev/full", "is a device"},
                                  {link, "is a device"},
                                  {fifo, "is a FIFO"},
                                  {dir, "is a folder"},
                                  {config, "is the input " + config}}) {
    for (const char* option : {"--out", "--nonoptimised-out", "--restart-log"}) {
      const ToolRun r =
          run_tool("tognon " + config + " --restarts 1 " + std::string(option) + " " + path);
      EXPECT_EQ(r.exit_code, 1) << option << " " << path;
      EXPECT_NE(r.err.find("aerowrench-design: " + path + ": " + why), std::string::npos) << r.err;
    }
  }
  struct stat st {};
  ASSERT_EQ(lstat(link.c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  ASSERT_EQ(stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(slurp(config), config_text);
  std::system(("rm -rf " + dir).c_str());
}

// A full file system: exit 1 naming the file, no temporary file left, an existing file unchanged.
// Needs root for the small tmpfs; otherwise skipped.
TEST(Tool, AFullFileSystemGivesExit1AndLeavesNoTemporaryFile) {
  const std::string mount = testing::TempDir() + "aerowrench_full_fs";
  std::system(("mkdir -p " + mount).c_str());
  if (geteuid() != 0 ||
      std::system(("mount -t tmpfs -o size=8k tmpfs " + mount + " 2> /dev/null").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs (needs root)";
  std::system(("head -c 4096 /dev/zero > " + mount + "/filler 2> /dev/null").c_str());
  std::system(("echo old > " + mount + "/design.json").c_str());
  const ToolRun r = run_tool("tognon " + source_path("design/configs/tognon_n7.json") +
                             " --restarts 1 --out " + mount + "/design.json");
  const std::string kept = slurp(mount + "/design.json");
  const bool temporary = leftover_temporary(mount, "design.json");
  std::system(("umount " + mount).c_str());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(mount + "/design.json: write failed"), std::string::npos) << r.err;
  EXPECT_EQ(kept, "old\n");
  EXPECT_FALSE(temporary);
}

TEST(Tool, RestartLogHasOneRowPerRestart) {
  const std::string csv = testing::TempDir() + "restarts.csv",
                    out = testing::TempDir() + "restarts_design.json";
  const ToolRun r = run_tool("tognon " + source_path("design/configs/tognon_n7.json") +
                             " --restarts 3 --out " + out + " --restart-log " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json design = nlohmann::json::parse(slurp(out));
  std::istringstream lines(slurp(csv));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "restart,finished_s,status,objective,accepted");
  int rows = 0;
  double best = INFINITY;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string restart, finished, status, objective, accepted;
    std::getline(fields, restart, ',');
    std::getline(fields, finished, ',');
    std::getline(fields, status, ',');
    std::getline(fields, objective, ',');
    std::getline(fields, accepted, ',');
    EXPECT_EQ(std::stoi(restart), rows);
    EXPECT_GT(std::stod(finished), 0.0);
    if (accepted == "1") best = std::min(best, std::stod(objective));
    ++rows;
  }
  EXPECT_EQ(rows, 3);
  EXPECT_EQ(best, design.at("provenance").at("objective_cond_F").get<double>());
}

TEST(Tool, AnalyzeTaskChecksContainmentOfADesignWithoutATask) {
  const std::string out = testing::TempDir() + "analysis_task.json";
  const std::string cmd = std::string(AEROWRENCH_DESIGN_TOOL) + " analyze " +
                          source_path("design/designs/park_kim_table1.json") + " --task " +
                          source_path("design/configs/park_kim_table1.json") + " > " + out +
                          " 2> /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const nlohmann::json a = nlohmann::json::parse(slurp(out));
  const Design d = read_design(source_path("design/designs/park_kim_table1.json"));
  const ParkKimConfig c = table1_config();
  EXPECT_NEAR(a.at("containment_margin_N").get<double>(),
              parallelepiped_containment_margin(d, c.task), 1e-9);
  EXPECT_FALSE(a.at("verification").contains("exact_containment_margin_N"));  // one key
  EXPECT_EQ(a.at("task").at("hover_force_radius_N").get<double>(), 10.0);
  const ToolRun wrong =
      run_tool("analyze " + source_path("design/designs/tognon_n7_optimised.json") + " --task " +
               source_path("design/configs/park_kim_table1.json"));
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_NE(wrong.err.find("the task's weight m g = 34.335 N differs from the design's 12.753 N"),
            std::string::npos)
      << wrong.err;
}

TEST(Tool, ATognonConfigWithThreeRotorsExits2) {
  const std::string config = testing::TempDir() + "tognon_n3.json";
  nlohmann::json j = nlohmann::json::parse(slurp(source_path("design/configs/tognon_n7.json")));
  j["rotor_count"] = 3;
  j["spin"] = {-1, 1, -1};
  std::ofstream(config) << j.dump();
  const ToolRun r = run_tool("tognon " + config + " --out " + testing::TempDir() + "never.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("key 'rotor_count': Tognon & Franchi's omniplus design needs n >= 7"),
            std::string::npos)
      << r.err;
}

// The exact facet test is the pass criterion; its margin is the smoothing's (n - 5) sqrt(eps) / 2.
TEST(ParkKim, VerificationIsExactAndTheMarginIsBelow1e4N) {
  const ParkKimConfig c = table1_config();
  const Design d = read_design(source_path("design/designs/park_kim_optimised.json"));
  const VerificationReport v = verify_design(d, c.task, c.settings.verification);
  EXPECT_TRUE(v.passed) << v.reason;
  const double exact = parallelepiped_containment_margin(d, c.task);
  EXPECT_NEAR(v.containment_margin_N, exact, 1e-9);
  EXPECT_GE(exact, 0.0);
  EXPECT_LE(exact, 1e-4);
  RequiredWrenchSet tighter = c.task;
  tighter.ball_radius_N += 0.01;  // the ball-facing facets are active: now short of the ball
  const VerificationReport failed = verify_design(d, tighter, c.settings.verification);
  EXPECT_FALSE(failed.passed);
  EXPECT_NE(failed.reason.find("RW_total is not inside AW: exact containment margin"),
            std::string::npos)
      << failed.reason;
}
