#include "aerowrench/cli/did_you_mean.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace {

using aerowrench::cli::closest;
using aerowrench::cli::edit_distance;

std::string refusal(const CLI::App& app, std::vector<const char*> argv) {
  argv.insert(argv.begin(), "tool");
  try {
    aerowrench::cli::refuse_unknown_options(app, static_cast<int>(argv.size()), argv.data());
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndAdjacentSwaps) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // k->s, e->i, +g
  EXPECT_EQ(edit_distance("--stpo", "--stop"), 1u);   // one swap
  EXPECT_EQ(edit_distance("ca", "ac"), 1u);
  // Optimal string alignment edits no substring twice: "ca" -> "abc" takes 3, not 2.
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);
  EXPECT_EQ(edit_distance("--set", "--set"), 0u);
}

TEST(Closest, IsTheNearestCandidateWithinAThirdOfTheLength) {
  const std::vector<std::string> options{"--set", "--stop", "--step", "--start"};
  EXPECT_EQ(closest("--sett", options), "--set");
  EXPECT_EQ(closest("--stpo", options), "--stop");
  EXPECT_EQ(closest("--stat", options), "--start");
  // "--stap" is one edit from --stop, --step and --start: the first of them.
  EXPECT_EQ(closest("--stap", options), "--stop");
  // Six characters allow two edits; "--xyz" is three from every candidate.
  EXPECT_EQ(closest("--xyz", options), "");
  EXPECT_EQ(closest("--set", {}), "");
  // Three to five characters allow one edit, two characters none ("-p" is no typo of "-o").
  EXPECT_EQ(closest("--s", {"--set"}), "");
  EXPECT_EQ(closest("--sey", {"--set"}), "--set");
  EXPECT_EQ(closest("-p", {"-o"}), "");
}

TEST(Unknown, NamesTheGivenTextAndTheSuggestion) {
  EXPECT_EQ(aerowrench::cli::unknown("unknown command", "anaylze", {"analyze", "tognon"}),
            "unknown command anaylze (did you mean analyze?)");
  EXPECT_EQ(aerowrench::cli::unknown("unknown command", "qqqqqq", {"analyze", "tognon"}),
            "unknown command qqqqqq");
}

TEST(IsOption, IsADashThenNeitherADigitNorAPoint) {
  using aerowrench::cli::is_option;
  for (const char* arg : {"-h", "-o", "--seed", "--seed=3", "-ox.csv", "--", "-x-1"}) {
    EXPECT_TRUE(is_option(arg)) << arg;
  }
  for (const char* arg : {"", "-", "-1", "-1.5e3", "-.5", "x", "a.b=-1", "5"}) {
    EXPECT_FALSE(is_option(arg)) << arg;
  }
}

TEST(RefuseUnknownOptions, RefusesTheFirstUnknownOptionWithTheNearestKnownOne) {
  CLI::App app;
  std::vector<std::string> sets;
  std::string out;
  double start = 0.0;
  app.add_option("--set", sets);
  app.add_option("-o,--output-file", out);
  app.add_option("--start", start);
  CLI::App* command = app.add_subcommand("analyze");
  std::string task;
  command->add_option("--task", task);

  EXPECT_EQ(refusal(app, {"s.ssp", "--sett", "a.b=1"}),
            "unknown option --sett (did you mean --set?)");
  EXPECT_EQ(refusal(app, {"--output-fil=x.csv"}),
            "unknown option --output-fil (did you mean --output-file?)");
  EXPECT_EQ(refusal(app, {"analyze", "--tsak", "c.json"}),
            "unknown option --tsak (did you mean --task?)");
  EXPECT_EQ(refusal(app, {"--nothing-like-it"}), "unknown option --nothing-like-it");
  EXPECT_EQ(refusal(app, {"-p"}), "unknown option -p");
  // Known forms, negative numbers, a lone dash and everything after "--" pass.
  EXPECT_EQ(refusal(app, {"--set", "a.b=1", "--output-file=x.csv", "-ox.csv", "--start", "-1.5",
                          "--start", "-.5", "-", "--", "--sett"}),
            "");
  EXPECT_EQ(refusal(app, {"--help", "-h"}), "");
}

TEST(OptionNames, ListsLongAndShortNamesOfTheAppAndItsCommands) {
  CLI::App app;
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose);
  app.add_subcommand("tognon")->add_flag("--no-progress");
  const std::vector<std::string> names = aerowrench::cli::option_names(app);
  const std::vector<std::string> expected{"--help", "-h", "--verbose",    "-v",
                                          "--help", "-h", "--no-progress"};
  EXPECT_EQ(names, expected);
}

}  // namespace
