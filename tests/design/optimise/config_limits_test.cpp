// Config files that once crashed the reader (fuzzing, tests/fuzz/corpus/fuzz_design_config/).
#include "aerowrench/optimise/config.hpp"
#include "reference_designs.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace aerowrench::optimise {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string config_error(const std::function<void()>& call) {
  try {
    call();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no ConfigError)";
}

TEST(ConfigLimits, NumberBeyondDoubleRangeNamesTheFile) {
  const std::string path = write_temp("overflow_config.json", "{\"mass_kg\": 1e999}");
  const std::string message = config_error([&] { read_config_file(path); });
  EXPECT_NE(message.find(path + ": not valid JSON"), std::string::npos) << message;
  std::remove(path.c_str());
}

TEST(ConfigLimits, DeepNestingIsRefusedBeforeAnyRecursion) {
  const std::string path =
      write_temp("deep_config.json",
                 "{\"mass_kg\": " + std::string(60000, '[') + std::string(60000, ']') + "}");
  const std::string message = config_error([&] { read_config_file(path); });
  EXPECT_NE(message.find("nested deeper than 64 levels"), std::string::npos) << message;
  std::remove(path.c_str());
}

TEST(ConfigLimits, SpecialFoldersAndHugeFilesAreRefusedNamingThePath) {
  EXPECT_EQ(config_error([] { read_config_file("/no/such/config.json"); }),
            "/no/such/config.json: cannot open the config file");
  for (const std::string special : {"/dev/zero", "/tmp"}) {  // would read forever / is a folder
    EXPECT_EQ(config_error([&] { read_config_file(special); }), special + ": not a regular file");
  }
  const std::string big = write_temp("huge_config.json", std::string((16u << 20) + 1, ' '));
  EXPECT_EQ(config_error([&] { read_config_file(big); }),
            big + ": larger than 16 MiB, not a config file");
  std::remove(big.c_str());
  const std::string limit =
      write_temp("limit_config.json", "{}" + std::string((16u << 20) - 2, ' '));
  EXPECT_EQ(read_config_file(limit), nlohmann::json::object());  // 16 MiB exactly is read
  std::remove(limit.c_str());
}

TEST(ConfigLimits, DerivedDesignIsValidated) {
  nlohmann::json j = read_config_file(source_path("design/configs/park_kim_table1.json"));
  j["thrust_coefficient"] = 1e-300;
  j["drag_coefficient"] = 1e12;  // c_d / c_f = inf
  const std::string message = config_error([&] { parse_park_kim_config(j, "inf.json"); });
  EXPECT_NE(message.find("inf.json"), std::string::npos) << message;
  EXPECT_NE(message.find("drag_ratio: must be finite"), std::string::npos) << message;
}

TEST(ConfigLimits, NegativeTognonDragRatioIsRefused) {
  nlohmann::json j = read_config_file(source_path("design/configs/tognon_n7.json"));
  j["drag_ratio_m"] = -0.0192;
  const std::string message = config_error([&] { parse_tognon_config(j, "neg.json"); });
  EXPECT_NE(message.find("drag_ratio_m"), std::string::npos) << message;
}

}  // namespace
}  // namespace aerowrench::optimise
