// `aerowrench-design --help`, `COMMAND --help` and `--version`: the texts name every command, every
// option and every key of the shipped configs, with the defaults of the optional ones.
#include "reference_designs.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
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
