// `aerowrench-design --help`, `COMMAND --help` and `--version`: the texts name every command, every
// option and every key of the shipped configs, with the defaults of the optional ones. The
// command line: a mistyped command or option is refused naming the nearest, an option of another
// command naming the command, a missing value naming the option; `--option=value` is accepted.
#include "reference_designs.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct ToolText {
  int exit_code = -1;
  std::string out, err;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

ToolText tool_text(const std::string& arguments) {
  const std::string stem = testing::TempDir() + "help_" + std::to_string(getpid());
  const int status = std::system((std::string(AEROWRENCH_DESIGN_TOOL) + " " + arguments + " > " +
                                  stem + ".out 2> " + stem + ".err")
                                     .c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(stem + ".out"),
          read_text(stem + ".err")};
}

// Every key of a config, nested ones as "outer.inner".
void collect_keys(const nlohmann::json& j, const std::string& prefix,
                  std::vector<std::string>& keys) {
  for (const auto& [key, value] : j.items()) {
    keys.push_back(prefix + key);
    if (value.is_object()) collect_keys(value, prefix + key + ".", keys);
  }
}

void expect_names(const std::string& text, const std::vector<std::string>& names) {
  for (const std::string& name : names)
    EXPECT_NE(text.find(name), std::string::npos) << "'" << name << "' missing from:\n" << text;
}

// `arguments` exit 2 with `message` and the usage lines on stderr, nothing on stdout.
void expect_refused(const std::string& arguments, const std::string& message) {
  const ToolText r = tool_text(arguments);
  EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.err;
  EXPECT_EQ(r.out, "") << arguments;
  expect_names(r.err, {"aerowrench-design: " + message + "\n",
                       "\nusage: aerowrench-design park-kim CONFIG [--seed N]"});
}

void expect_config_keys(const std::string& command, const std::vector<std::string>& configs) {
  const ToolText r = tool_text(command + " --help");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string& config : configs) {
    std::vector<std::string> keys;
    collect_keys(nlohmann::json::parse(read_text(source_path("design/configs/" + config))), "",
                 keys);
    expect_names(r.out, keys);
  }
}

}  // namespace

TEST(ToolHelp, HelpNamesEveryCommandAndExits0) {
  for (const char* flag : {"--help", "-h"}) {
    const ToolText r = tool_text(flag);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    expect_names(r.out, {"park-kim CONFIG", "park-kim-isotropic CONFIG", "tognon CONFIG",
                         "analyze DESIGN.json", "COMMAND --help", "--version"});
  }
}

TEST(ToolHelp, CommandHelpNamesItsOptionsAndTheirDefaults) {
  const ToolText park_kim = tool_text("park-kim --help");
  EXPECT_EQ(park_kim.exit_code, 0);
  expect_names(park_kim.out, {"--seed N", "--restarts N", "--workers N", "default 0: one per core",
                              "--out FILE", "default park_kim_optimised.json", "--restart-log CSV",
                              "default: the config's seed", "default: the config's restarts"});
  expect_names(tool_text("park-kim-isotropic --help").out,
               {"--out FILE", "default park_kim_isotropic.json"});
  expect_names(tool_text("tognon CONFIG --help").out,
               {"--seed N", "--restarts N", "--workers N", "--out FILE",
                "default tognon_optimised.json", "--nonoptimised-out FILE", "--restart-log CSV"});
  expect_names(tool_text("analyze --help").out,
               {"--task CONFIG", "default: the design's provenance.task"});
}

// Every key of every shipped config is explained, and the optional keys say their default.
TEST(ToolHelp, CommandHelpNamesEveryKeyOfTheShippedConfigs) {
  expect_config_keys("park-kim", {"park_kim_table1.json", "park_kim_infeasible_200N.json"});
  expect_config_keys("park-kim-isotropic", {"park_kim_table1.json"});
  expect_config_keys("tognon",
                     {"tognon_n7.json", "tognon_n7_unsaturated.json", "tognon_n8.json",
                      "tognon_n8_min_worst_failure_cond.json", "tognon_n8_fault_tolerant.json"});
  const std::string tognon = tool_text("tognon --help").out;
  expect_names(tognon, {"default \"cond\"", "\"worst_single_failure_cond\"", "default none",
                        "required with tolerated_failures"});
}

TEST(ToolHelp, VersionIsTheProjectVersion) {
  std::smatch match;
  const std::string cmake = read_text(source_path("CMakeLists.txt"));
  ASSERT_TRUE(
      std::regex_search(cmake, match, std::regex(R"(project\(aerowrench VERSION ([0-9.]+))")));
  const ToolText r = tool_text("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "aerowrench-design " + match[1].str() + "\n");
  EXPECT_NE(tool_text("--help").out.find("aerowrench-design " + match[1].str() + ":"),
            std::string::npos);
}

TEST(ToolHelp, MissingOrUnknownCommandsExit2WithTheUsage) {
  const ToolText none = tool_text("");
  EXPECT_EQ(none.exit_code, 2);
  expect_names(none.err, {"missing command or input file (aerowrench-design --help)",
                          "usage: aerowrench-design park-kim CONFIG [--seed N]"});
  const ToolText unknown = tool_text("optimise --help");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.out, "");
  expect_names(unknown.err, {"aerowrench-design: unknown command optimise", "analyze DESIGN.json"});
}

TEST(ToolCommandLine, AMistypedCommandIsRefusedNamingTheNearest) {
  expect_refused("anaylze d.json", "unknown command anaylze (did you mean analyze?)");
  expect_refused("tognn c.json --help", "unknown command tognn (did you mean tognon?)");
  expect_refused("park-kim-isotropc c.json",
                 "unknown command park-kim-isotropc (did you mean park-kim-isotropic?)");
  expect_refused("optimise c.json", "unknown command optimise");
}

TEST(ToolCommandLine, AMistypedOptionIsRefusedNamingTheNearest) {
  const std::string config = source_path("design/configs/park_kim_table1.json");
  expect_refused("park-kim " + config + " --sedd 3",
                 "unknown option --sedd (did you mean --seed?)");
  expect_refused("tognon " + config + " --restart-lgo=x.csv",
                 "unknown option --restart-lgo (did you mean --restart-log?)");
  expect_refused("analyze d.json --tsak " + config, "unknown option --tsak (did you mean --task?)");
  expect_refused("park-kim " + config + " --no-progres",
                 "unknown option --no-progres (did you mean --no-progress?)");
  expect_refused("park-kim " + config + " --quiet", "unknown option --quiet");
}

TEST(ToolCommandLine, AnOptionOfAnotherCommandIsRefusedNamingTheCommand) {
  const std::string config = source_path("design/configs/park_kim_table1.json");
  const std::string design = source_path("design/designs/park_kim_table1.json");
  expect_refused("analyze " + design + " --seed 3", "analyze takes no --seed");
  expect_refused("analyze " + design + " --seed=3", "analyze takes no --seed");
  expect_refused("park-kim-isotropic " + config + " --restarts 2",
                 "park-kim-isotropic takes no --restarts");
  expect_refused("park-kim " + config + " --nonoptimised-out x.json",
                 "park-kim takes no --nonoptimised-out");
  expect_refused("tognon " + config + " --task " + config, "tognon takes no --task");
  expect_refused("park-kim " + config + " --version", "park-kim takes no --version");
  expect_refused("--seed 3 park-kim " + config,
                 "--seed goes after the command (aerowrench-design --help)");
}

TEST(ToolCommandLine, AMissingValueOrInputOrASecondInputIsRefused) {
  const std::string config = source_path("design/configs/park_kim_table1.json");
  expect_refused("park-kim " + config + " --seed", "--seed needs a value");
  expect_refused("analyze d.json --task", "--task needs a value");
  expect_refused("park-kim", "missing command or input file (aerowrench-design --help)");
  expect_refused("tognon --restarts 2", "missing command or input file (aerowrench-design --help)");
  expect_refused("park-kim " + config + " extra.json",
                 "unexpected argument extra.json (park-kim takes one CONFIG)");
  expect_refused("analyze d.json e.json",
                 "unexpected argument e.json (analyze takes one DESIGN.json)");
  expect_refused("park-kim " + config + " -2",
                 "unexpected argument -2 (park-kim takes one CONFIG)");
}

TEST(ToolCommandLine, JoinedValuesReachTheRangeChecksAndTheLastValueCounts) {
  const std::string config = source_path("design/configs/park_kim_table1.json");
  expect_refused("park-kim " + config + " --restarts=0",
                 "--restarts needs an integer in [1, 100000], got '0'");
  expect_refused("park-kim " + config + " --workers 2 --workers=-2",
                 "--workers needs an integer in [0, 256], got '-2'");
  expect_refused("tognon " + source_path("design/configs/tognon_n7.json") + " --seed=x",
                 "--seed needs an integer in [0, 2147483647], got 'x'");
}

TEST(ToolCommandLine, CommandHelpAndVersionStillExit0) {
  const ToolText help = tool_text("park-kim -h");
  EXPECT_EQ(help.exit_code, 0) << help.err;
  expect_names(help.out, {"aerowrench-design park-kim CONFIG:", "--seed N", "--no-progress"});
  const ToolText late = tool_text("analyze d.json --task c.json --help");
  EXPECT_EQ(late.exit_code, 0) << late.err;
  expect_names(late.out, {"aerowrench-design analyze DESIGN.json:", "--task CONFIG"});
  EXPECT_EQ(tool_text("--version").exit_code, 0);
}

// A short real run with every option joined to its value: the design is written where --out says,
// with the seed and restarts given.
TEST(ToolCommandLine, AShortTognonRunTakesJoinedValues) {
  const std::string out = testing::TempDir() + "joined_" + std::to_string(getpid()) + ".json";
  const std::string log = testing::TempDir() + "joined_" + std::to_string(getpid()) + ".csv";
  const ToolText r = tool_text("tognon " + source_path("design/configs/tognon_n7.json") +
                               " --seed=3 --restarts=1 --workers=1 --no-progress --out=" + out +
                               " --restart-log=" + log);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json design = nlohmann::json::parse(read_text(out));
  EXPECT_EQ(design.at("provenance").at("seed"), 3);
  EXPECT_EQ(design.at("provenance").at("restarts"), 1);
  EXPECT_NE(read_text(log).find("restart,finished_s,status,objective,accepted\n0,"),
            std::string::npos);
  std::remove(out.c_str());
  std::remove(log.c_str());
}
