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

// The message of the std::invalid_argument that `parse_it` throws.
template <typename Parse>
std::string error_of(Parse parse_it) {
  try {
    parse_it();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

std::string error(std::vector<const char*> args) {
  return error_of([&] { parse(args); });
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
  EXPECT_NE(usage().find("  -h, --help "), std::string::npos);
  EXPECT_FALSE(parse({"sys.ssp", "--help"}));
  EXPECT_FALSE(parse({"-h"}));
}

TEST(MasterOptions, AMistypedOptionIsRefusedWithTheNearestOne) {
  EXPECT_EQ(error({"--sett", "a.b=1", "sys.ssp"}), "unknown option --sett (did you mean --set?)");
  EXPECT_EQ(error({"sys.ssp", "--stpo", "2"}), "unknown option --stpo (did you mean --stop?)");
  EXPECT_EQ(error({"sys.ssp", "--output-fil=r.csv"}),
            "unknown option --output-fil (did you mean --output-file?)");
  EXPECT_EQ(error({"sys.ssp", "--bogus"}), "unknown option --bogus");
  EXPECT_EQ(error({"sys.ssp", "-p"}), "unknown option -p");
  EXPECT_EQ(error({"sys.ssp", "-vx"}), "unknown option -x");  // after a known short flag
  // Refused before anything is applied: also before --help.
  EXPECT_EQ(error({"--help", "--sett", "a.b=1"}), "unknown option --sett (did you mean --set?)");
}

TEST(MasterOptions, AMistypedPluginOptionIsRefusedWithTheNearestOne) {
  EXPECT_EQ(error_of([] {
              parse_with_plugins({"sys.ssp", "--lcm", "memq://", "--lcm-extar", "a"});
            }),
            "unknown option --lcm-extar (did you mean --lcm-extra?)");
  EXPECT_EQ(error_of([] {
              parse_with_files({"sys.ssp", "--model-fiel", "m.json"});
            }),
            "unknown option --model-fiel (did you mean --model-file?)");
  // Not offered without the plug-in: the master's nearest option, if any.
  EXPECT_EQ(error({"sys.ssp", "--model-file", "m.json"}), "unknown option --model-file");
}

TEST(MasterOptions, ErrorsNameTheOption) {
  EXPECT_EQ(error({"a.ssp", "--step"}), "--step needs a value");
  EXPECT_EQ(error({"a.ssp", "-o"}), "-o needs a value");
  EXPECT_EQ(error({"a.ssp", "--set"}), "--set needs a value");
  EXPECT_EQ(error({"a.ssp", "--step", "fast"}), "--step: 'fast' is not a number");
  EXPECT_EQ(error({"a.ssp", "--start", "1s"}), "--start: '1s' is not a number");
  EXPECT_EQ(error({"a.ssp", "--stop=", "2"}), "--stop: '' is not a number");
  EXPECT_EQ(error({"a.ssp", "--lcm-rate", "0"}), "--lcm-rate must be positive and finite");
  EXPECT_EQ(error({"a.ssp", "--set", "novalue"}),
            "--set: 'novalue' is not component.variable=value");
  EXPECT_EQ(error({"a.ssp", "--list=yes"}), "--list takes no value");
  EXPECT_EQ(error({"a.ssp", "--realtime=fast"}), "--realtime: 'fast' is not a number");
  EXPECT_EQ(error({}), "no system file (.ssp, .ssd or .fmu) given");
  EXPECT_EQ(error({"a.ssp", "b.ssp", "c.ssp"}), "more than one system file: a.ssp, b.ssp");
  EXPECT_EQ(error({"--step", "x", "--stop", "y", "a.ssp"}), "--step: 'x' is not a number");
  EXPECT_EQ(error({"a.ssp", "--input-file", "a.csv", "--input-file=b.csv"}),
            "--input-file is given twice");
  EXPECT_EQ(error_of([] {
              parse_with_files({"s.ssp", "--model-file", "a", "--model-file=b"});
            }),
            "--model-file is given twice");
}

TEST(MasterOptions, ABareRealtimeLeavesTheNextArgumentToTheSystemFile) {
  const auto bare = parse({"--realtime", "sys.ssp", "--stop", "3"});
  ASSERT_TRUE(bare);
  EXPECT_EQ(bare->system_file, "sys.ssp");
  EXPECT_EQ(*bare->realtime_factor, 1.0);
  EXPECT_EQ(*bare->stop_time, 3.0);
  const auto factor = parse({"--realtime", "2", "sys.ssp"});
  EXPECT_EQ(factor->system_file, "sys.ssp");
  EXPECT_EQ(*factor->realtime_factor, 2.0);
  EXPECT_EQ(*parse({"--realtime=0.5", "sys.ssp"})->realtime_factor, 0.5);
  EXPECT_EQ(*parse({"--realtime", "-v", "sys.ssp"})->realtime_factor, 1.0);
  EXPECT_EQ(*parse({"--realtime", "3", "--realtime", "sys.ssp"})->realtime_factor, 1.0);  // last
  EXPECT_EQ(error({"--realtime", "sys.ssp", "2"}), "more than one system file: sys.ssp, 2");
  EXPECT_EQ(error({"sys.ssp", "--realtime", "-1"}),
            "--realtime: FACTOR must be positive and finite");
}

TEST(MasterOptions, OptionEqualsValueAndAttachedShortValuesAreAccepted) {
  const auto o = parse({"--set=c.k=2", "--output-file=r.csv", "--start=-1", "--stop=2.5",
                        "--step=1e-3", "--algorithm=jacobi", "--order=b,a", "--delay=c.x=0.01",
                        "--output=c.y", "--input-file=in.csv", "--lcm=memq://", "--lcm-rate=10",
                        "--lcm-prefix=P_", "--initial-inputs=zero", "sys.ssp"});
  ASSERT_TRUE(o);
  EXPECT_EQ(o->system_file, "sys.ssp");
  ASSERT_EQ(o->overrides.size(), 1u);
  EXPECT_EQ(o->overrides[0].variable, "k");
  EXPECT_EQ(o->overrides[0].value, "2");
  EXPECT_EQ(o->csv_file, "r.csv");
  EXPECT_EQ(*o->start_time, -1.0);
  EXPECT_EQ(*o->stop_time, 2.5);
  EXPECT_EQ(*o->step_size, 1e-3);
  EXPECT_EQ(*o->algorithm, Algorithm::Jacobi);
  EXPECT_EQ(o->order, (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(o->delays[0].value, "0.01");
  EXPECT_EQ(o->outputs, (std::vector<std::string>{"c.y"}));
  EXPECT_EQ(o->input_file, std::filesystem::path("in.csv"));
  EXPECT_EQ(*o->lcm_url, "memq://");
  EXPECT_EQ(o->lcm_rate_hz, 10.0);
  EXPECT_EQ(o->lcm_prefix, "P_");
  EXPECT_TRUE(o->zero_initial_inputs);
  EXPECT_EQ(parse({"-or.csv", "sys.ssp"})->csv_file, "r.csv");
  const auto plugin = parse_with_plugins({"sys.ssp", "--lcm=memq://", "--lcm-extra=a"});
  EXPECT_EQ(dynamic_cast<RecordingExtension&>(*plugin->telemetry[0].extension).value, "a");
  const std::string cwd = std::filesystem::current_path().string();
  EXPECT_EQ(parse_with_files({"sys.ssp", "--model-file=m.json"})->file_settings[0].path,
            cwd + "/m.json");
}

TEST(MasterOptions, ValuesMayStartWithADashAndArgumentsAfterTwoDashesAreFiles) {
  const auto o = parse({"sys.ssp", "--lcm-prefix", "-P_", "-o", "-", "--start", "-.5"});
  ASSERT_TRUE(o);
  EXPECT_EQ(o->lcm_prefix, "-P_");
  EXPECT_EQ(o->csv_file, "-");
  EXPECT_EQ(*o->start_time, -0.5);
  EXPECT_EQ(parse({"--stop", "1", "--", "-odd.ssp"})->system_file, "-odd.ssp");
  EXPECT_EQ(parse({"--lcm-prefix=", "sys.ssp"})->lcm_prefix, "");  // the value left empty
  EXPECT_EQ(parse({"--lcm-prefix", "", "sys.ssp"})->lcm_prefix, "");
}

TEST(MasterOptions, NumbersKeepFullPrecision) {
  const auto o = parse({"sys.ssp", "--start", "0.1", "--stop", "1.2345678901234567", "--step",
                        "3.0000000000000004e-5", "--realtime", "1.0000000000000002"});
  ASSERT_TRUE(o);
  EXPECT_EQ(*o->start_time, 0.1);
  EXPECT_EQ(*o->stop_time, 1.2345678901234567);
  EXPECT_EQ(*o->step_size, 3.0000000000000004e-5);
  EXPECT_EQ(*o->realtime_factor, 1.0000000000000002);
}

TEST(MasterOptions, RepeatedOptionsKeepTheirOrderAcrossOptions) {
  const auto o = parse_with_plugins({"sys.ssp", "--lcm-once", "x", "--set", "a.p=1", "--output",
                                     "a.y", "--lcm", "memq://", "--set", "b.q=2", "--lcm-extra",
                                     "y", "--output", "b.y,a.z", "--set=c.r=3", "--lcm-extra=z"});
  ASSERT_TRUE(o);
  ASSERT_EQ(o->overrides.size(), 3u);
  EXPECT_EQ(o->overrides[0].component, "a");
  EXPECT_EQ(o->overrides[1].component, "b");
  EXPECT_EQ(o->overrides[2].component, "c");
  EXPECT_EQ(o->outputs, (std::vector<std::string>{"a.y", "b.y", "a.z"}));
  ASSERT_EQ(o->telemetry.size(), 3u);
  EXPECT_EQ(o->telemetry[0].option, "--lcm-once");
  EXPECT_EQ(dynamic_cast<RecordingExtension&>(*o->telemetry[1].extension).value, "y");
  EXPECT_EQ(dynamic_cast<RecordingExtension&>(*o->telemetry[2].extension).value, "z");
  EXPECT_EQ(error_of([] {
              parse_with_plugins({"sys.ssp", "--lcm-once", "a", "--lcm-extra", "b"});
            }),
            "--lcm-once needs --lcm");
}
