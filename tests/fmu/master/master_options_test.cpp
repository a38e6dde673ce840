#include "master_options.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

using namespace aerowrench::cosim;

namespace {
std::optional<MasterOptions> parse(std::vector<const char*> args) {
  args.insert(args.begin(), "aerowrench-cosim");
  return parse_command_line(static_cast<int>(args.size()), args.data());
}
}  // namespace

TEST(MasterOptions, ParsesEveryOption) {
  const auto o =
      parse({"sys.ssp",      "-o",          "r.csv",         "--start",    "1",
             "--stop",       "2.5",         "--step",        "1e-3",       "--algorithm",
             "jacobi",       "--order",     "b,a",           "--set",      "plant.motor.tau=0.05",
             "--delay",      "ctrl.x=0.01", "--output",      "a.*,b.y",    "--output",
             "c.z",          "--lcm",       "memq://",       "--lcm-rate", "100",
             "--lcm-prefix", "P_",          "--no-progress", "-v"});
  ASSERT_TRUE(o);
  EXPECT_EQ(o->system_file, "sys.ssp");
  EXPECT_EQ(o->csv_file, "r.csv");
  EXPECT_DOUBLE_EQ(*o->start_time, 1.0);
  EXPECT_DOUBLE_EQ(*o->stop_time, 2.5);
  EXPECT_DOUBLE_EQ(*o->step_size, 1e-3);
  EXPECT_EQ(*o->algorithm, Algorithm::Jacobi);
  EXPECT_EQ(o->order, (std::vector<std::string>{"b", "a"}));
  ASSERT_EQ(o->overrides.size(), 1u);
  EXPECT_EQ(o->overrides[0].component, "plant");
  EXPECT_EQ(o->overrides[0].variable, "motor.tau");
  EXPECT_EQ(o->overrides[0].value, "0.05");
  EXPECT_EQ(o->delays[0].variable, "x");
  EXPECT_EQ(o->outputs, (std::vector<std::string>{"a.*", "b.y", "c.z"}));
  EXPECT_EQ(*o->lcm_url, "memq://");
  EXPECT_DOUBLE_EQ(o->lcm_rate_hz, 100.0);
  EXPECT_EQ(o->lcm_prefix, "P_");
  EXPECT_FALSE(o->progress);
  EXPECT_TRUE(o->verbose);
}

TEST(MasterOptions, DefaultsAndErrors) {
  const auto o = parse({"sys.ssd"});
  ASSERT_TRUE(o);
  EXPECT_EQ(o->csv_file, "results.csv");
  EXPECT_FALSE(o->algorithm.has_value());
  EXPECT_DOUBLE_EQ(o->lcm_rate_hz, 50.0);
  EXPECT_EQ(parse_algorithm("gauss-seidel"), Algorithm::GaussSeidel);
  EXPECT_THROW(parse_algorithm("newton"), std::invalid_argument);
  EXPECT_THROW(parse({}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "b.ssp"}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "--step"}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "--step", "fast"}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "--set", "novalue"}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "--set", "nodot=1"}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "--lcm-rate", "0"}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "--lcm-rate", "inf"}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "--bogus"}), std::invalid_argument);
}

TEST(MasterOptions, InputFileOnce) {
  const auto o = parse({"m.fmu", "--input-file", "in.csv"});
  ASSERT_TRUE(o);
  EXPECT_EQ(o->system_file, "m.fmu");
  EXPECT_EQ(o->input_file, std::filesystem::path("in.csv"));
  EXPECT_FALSE(parse({"m.fmu"})->input_file.has_value());
  EXPECT_THROW(parse({"m.fmu", "--input-file"}), std::invalid_argument);
  EXPECT_THROW(parse({"m.fmu", "--input-file", "a.csv", "--input-file", "b.csv"}),
               std::invalid_argument);
}

TEST(MasterOptions, InitialInputsZeroIsTheOneMode) {
  EXPECT_FALSE(parse({"a.ssp"})->zero_initial_inputs);
  EXPECT_TRUE(parse({"a.ssp", "--initial-inputs", "zero"})->zero_initial_inputs);
  for (const char* mode : {"outputs", "0", ""}) {
    try {
      parse({"a.ssp", "--initial-inputs", mode});
      ADD_FAILURE() << mode;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string("--initial-inputs '") + mode + "': the one mode is 'zero'");
    }
  }
  EXPECT_THROW(parse({"a.ssp", "--initial-inputs"}), std::invalid_argument);
}

namespace {

// A telemetry plug-in that records the value its option was given.
class RecordingExtension : public TelemetryExtension {
 public:
  explicit RecordingExtension(std::string value) : value(std::move(value)) {}
  void check(const CausalityLookup&) override {}
  void bind(const VariableLookup&) override {}
  void publish(lcm_t*, const std::string&, double) override {}
  std::string value;
};

const std::vector<TelemetryPlugin> kPlugins = {
    {"--lcm-extra", "COMPONENT", "publish an extra message\nfrom COMPONENT",
     [](const std::string& value) -> std::shared_ptr<TelemetryExtension> {
       if (value.empty()) throw std::invalid_argument("--lcm-extra needs a component");
       return std::make_shared<RecordingExtension>(value);
     }},
    {"--lcm-once", "COMPONENT", "publish a message once per run",
     [](const std::string& value) -> std::shared_ptr<TelemetryExtension> {
       return std::make_shared<RecordingExtension>(value);
     },
     true}};

std::optional<MasterOptions> parse_with_plugins(std::vector<const char*> args) {
  args.insert(args.begin(), "aerowrench-cosim");
  return parse_command_line(static_cast<int>(args.size()), args.data(), kPlugins);
}

}  // namespace

TEST(MasterOptions, PluginOptionsMakeTheirExtensionsAndNeedLcm) {
  const auto o =
      parse_with_plugins({"sys.ssp", "--lcm", "memq://", "--lcm-extra", "a", "--lcm-extra", "b"});
  ASSERT_TRUE(o);
  ASSERT_EQ(o->telemetry.size(), 2u);
  EXPECT_EQ(o->telemetry[0].option, "--lcm-extra");
  EXPECT_EQ(dynamic_cast<RecordingExtension&>(*o->telemetry[1].extension).value, "b");
  try {
    parse_with_plugins({"sys.ssp", "--lcm-extra", "a"});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "--lcm-extra needs --lcm");
  }
  EXPECT_THROW(parse_with_plugins({"sys.ssp", "--lcm", "memq://", "--lcm-extra", ""}),
               std::invalid_argument);
  EXPECT_THROW(parse({"sys.ssp", "--lcm-extra", "a"}), std::invalid_argument);  // not offered
  const std::string text = usage(kPlugins);
  EXPECT_NE(text.find("  --lcm-extra COMPONENT    publish an extra message\n"
                      "                           from COMPONENT\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(usage().find("--lcm-extra"), std::string::npos);
}

TEST(MasterOptions, APluginOptionAllowedOnceIsRefusedTwice) {
  const auto once =
      parse_with_plugins({"sys.ssp", "--lcm", "memq://", "--lcm-once", "a", "--lcm-extra", "b"});
  ASSERT_TRUE(once);
  EXPECT_EQ(once->telemetry.size(), 2u);
  try {
    parse_with_plugins({"sys.ssp", "--lcm", "memq://", "--lcm-once", "a", "--lcm-once", "a"});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "--lcm-once is given twice");
  }
}

namespace {
const std::vector<FileParameterPlugin> kFiles = {
    {"--model-file", "model_file", "FILE", "the model file of every component\nwith one"}};

std::optional<MasterOptions> parse_with_files(std::vector<const char*> args) {
  args.insert(args.begin(), "aerowrench-cosim");
  return parse_command_line(static_cast<int>(args.size()), args.data(), {}, kFiles);
}
}  // namespace

TEST(MasterOptions, FileParametersFromTheCommandLineAreAbsoluteAgainstTheWorkingFolder) {
  const std::string cwd = std::filesystem::current_path().string();
  const auto o = parse_with_files({"sys.ssp", "--model-file", "a/../m.json", "--set",
                                   "c.model_file=/abs/x.json", "--set", "d.model_file=rel.json",
                                   "--set", "e.model_file=", "--set", "c.other=rel.json"});
  ASSERT_TRUE(o);
  ASSERT_EQ(o->file_settings.size(), 1u);
  EXPECT_EQ(o->file_settings[0].option, "--model-file");
  EXPECT_EQ(o->file_settings[0].variable, "model_file");
  EXPECT_EQ(o->file_settings[0].path, cwd + "/m.json");
  ASSERT_EQ(o->overrides.size(), 4u);
  EXPECT_EQ(o->overrides[0].value, "/abs/x.json");
  EXPECT_EQ(o->overrides[1].value, cwd + "/rel.json");
  EXPECT_EQ(o->overrides[2].value, "");          // the FMU's default
  EXPECT_EQ(o->overrides[3].value, "rel.json");  // not a file parameter
  EXPECT_EQ(parse({"sys.ssp", "--set", "d.model_file=rel.json"})->overrides[0].value, "rel.json");
  EXPECT_THROW(parse_with_files({"sys.ssp", "--model-file", "a", "--model-file", "b"}),
               std::invalid_argument);
  EXPECT_THROW(parse({"sys.ssp", "--model-file", "a"}), std::invalid_argument);  // not offered
  const std::string text = usage({}, kFiles);
  EXPECT_NE(text.find("  --model-file FILE        the model file of every component\n"
                      "                           with one\n"),
            std::string::npos)
      << text;
}

TEST(MasterOptions, ArrayRangesExpandToOneEntryPerElement) {
  const auto o = parse({"sys.ssp", "--set", "c.gain[1..3]=0.5", "--delay", "c.w[2..3]=0.01",
                        "--output", "c.w[1..2],c.y", "--set", "c.k=2"});
  ASSERT_TRUE(o);
  ASSERT_EQ(o->overrides.size(), 4u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(o->overrides[i].component, "c");
    EXPECT_EQ(o->overrides[i].variable, "gain[" + std::to_string(i + 1) + "]");
    EXPECT_EQ(o->overrides[i].value, "0.5");
  }
  EXPECT_EQ(o->overrides[3].variable, "k");
  ASSERT_EQ(o->delays.size(), 2u);
  EXPECT_EQ(o->delays[0].variable, "w[2]");
  EXPECT_EQ(o->delays[1].variable, "w[3]");
  EXPECT_EQ(o->outputs, (std::vector<std::string>{"c.w[1]", "c.w[2]", "c.y"}));
  const auto error = [](std::vector<const char*> args) {
    try {
      parse(std::move(args));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error({"s.ssp", "--set", "c.w[3..1]=1"}), "--set c.w[3..1]=1: reversed range (3 > 1)");
  EXPECT_EQ(error({"s.ssp", "--delay", "c.w[a..2]=1"}),
            "--delay c.w[a..2]=1: the range [a..2] is not two unsigned integers");
  EXPECT_EQ(error({"s.ssp", "--output", "c.w[2..1]"}),
            "--output c.w[2..1]: reversed range (2 > 1)");
}

TEST(MasterOptions, RealtimeTakesAnOptionalPositiveFiniteFactor) {
  EXPECT_FALSE(parse({"sys.ssp"})->realtime_factor);
  EXPECT_EQ(*parse({"sys.ssp", "--realtime"})->realtime_factor, 1.0);
  EXPECT_EQ(*parse({"--realtime", "sys.ssp"})->realtime_factor, 1.0);
  const auto o = parse({"--realtime", "--stop", "2", "sys.ssp"});
  EXPECT_EQ(*o->realtime_factor, 1.0);
  EXPECT_EQ(*o->stop_time, 2.0);
  const auto fast = parse({"sys.ssp", "--realtime", "2.5"});
  EXPECT_EQ(*fast->realtime_factor, 2.5);
  EXPECT_EQ(fast->system_file, "sys.ssp");
  for (const char* bad : {"0", "-1", "inf", "nan"}) {
    try {
      parse({"sys.ssp", "--realtime", bad});
      ADD_FAILURE() << bad << ": no error";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "--realtime: FACTOR must be positive and finite");
    }
  }
}

TEST(MasterOptions, ListAndVersion) {
  EXPECT_TRUE(parse({"sys.ssp", "--list"})->list);
  EXPECT_FALSE(parse({"sys.ssp"})->list);
  EXPECT_FALSE(parse({"--version"}));  // printed; nothing to run
  EXPECT_NE(usage().find("  --list "), std::string::npos);
  EXPECT_NE(usage().find("  --realtime [FACTOR] "), std::string::npos);
  EXPECT_NE(usage().find("  --version "), std::string::npos);
}
