#include "aerowrench/design/design.hpp"
#include "aerowrench/design/output_file.hpp"
#include "reference_designs.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <functional>

namespace aerowrench {
namespace {

using nlohmann::json;

std::string table1_text() {
  std::ifstream in(source_path("design/designs/park_kim_table1.json"));
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(DesignIo, ReadsTheTextOfADesignFileOrNamesTheFile) {
  EXPECT_EQ(read_design_text(source_path("design/designs/park_kim_table1.json")), table1_text());
  try {
    read_design_text("/no/such/design.json");
    ADD_FAILURE() << "no error";
  } catch (const DesignError& e) {
    EXPECT_STREQ(e.what(), "/no/such/design.json: cannot open the design file");
  }
  for (const char* special : {"/dev/zero", "/tmp"}) {  // would read forever / is a folder
    try {
      read_design_text(special);
      ADD_FAILURE() << special;
    } catch (const DesignError& e) {
      EXPECT_EQ(std::string(e.what()), std::string(special) + ": not a regular file");
    }
  }
  const std::string big = testing::TempDir() + "aerowrench_big_design.json";
  std::ofstream(big, std::ios::binary) << std::string((16u << 20) + 1, ' ');
  try {
    read_design(big);
    ADD_FAILURE() << "no error for a 16 MiB + 1 file";
  } catch (const DesignError& e) {
    EXPECT_EQ(std::string(e.what()), big + ": larger than 16 MiB, not a design file");
  }
  std::remove(big.c_str());
}

TEST(DesignIo, ReadsTableOneWithNormalisedDirections) {
  const Design d = read_design(source_path("design/designs/park_kim_table1.json"));
  ASSERT_EQ(d.rotor_count(), 6);
  EXPECT_DOUBLE_EQ(d.mass_kg, 3.5);
  EXPECT_DOUBLE_EQ(d.rotors[1].thrust_max_N, 25.3095);
  EXPECT_EQ(d.rotors[0].spin, -1);
  EXPECT_EQ(d.rotors[1].spin, 1);
  // Printed v_1 = [-0.4412, 0.2485, 0.8623] has norm 1.000036...; the reader normalises it.
  const Eigen::Vector3d printed(-0.4412, 0.2485, 0.8623);
  EXPECT_NEAR((d.rotors[0].direction_B - printed / printed.norm()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(d.rotors[0].direction_B.norm(), 1.0, 1e-15);
  // eq. 22: r_1 = R_z(pi/6) [0.4, 0, 0].
  EXPECT_NEAR(d.rotors[0].position_B_m.x(), 0.4 * std::cos(M_PI / 6), 1e-12);
  EXPECT_NEAR(d.rotors[0].position_B_m.y(), 0.4 * std::sin(M_PI / 6), 1e-12);
  EXPECT_NEAR(d.hover_wrench_B()[2], 3.5 * 9.81, 1e-12);
  EXPECT_EQ(d.thrust_max_N().size(), 6);
  EXPECT_DOUBLE_EQ(d.thrust_min_N()[3], 0.0);
}

TEST(DesignIo, RoundTripKeepsValuesAndUnknownKeys) {
  json j = json::parse(table1_text());
  j["colour"] = "red";
  j["rotors"][2]["motor"] = {{"kv", 400}};
  const Design first = parse_design(j.dump(), "mem.json");
  const Design second = parse_design(design_to_json(first), "again.json");
  ASSERT_EQ(second.rotor_count(), first.rotor_count());
  for (int i = 0; i < first.rotor_count(); ++i) {
    EXPECT_EQ(second.rotors[i].position_B_m, first.rotors[i].position_B_m);
    EXPECT_EQ(second.rotors[i].direction_B, first.rotors[i].direction_B);
    EXPECT_EQ(second.rotors[i].thrust_coefficient, first.rotors[i].thrust_coefficient);
  }
  EXPECT_EQ(second.inertia_B_kgm2, first.inertia_B_kgm2);
  EXPECT_EQ(second.hover_thrust_N, first.hover_thrust_N);
  const json out = json::parse(design_to_json(second));
  EXPECT_EQ(out["colour"], "red");
  EXPECT_EQ(out["rotors"][2]["motor"]["kv"], 400);
  EXPECT_EQ(out["provenance"]["problem"], "park-kim-nonisotropic");
}

TEST(DesignIo, WriteThenReadGivesTheSameDesign) {
  const Design d = read_design(source_path("design/designs/tognon_n7_paper.json"));
  const std::string path = testing::TempDir() + "aerowrench_write_test.json";
  write_design(d, path);
  const Design back = read_design(path);
  EXPECT_EQ(back.rotor_count(), 7);
  EXPECT_EQ(back.rotors[6].direction_B, d.rotors[6].direction_B);
  EXPECT_EQ(back.name, "tognon-n7-paper");
  std::remove(path.c_str());
}

// Through a symlink to a regular file the target is replaced and the link stays; the temporary
// file is gone; a dangling symlink is refused.
TEST(OutputFile, WritesThroughASymlinkToARegularFileAndLeavesNoTemporary) {
  const std::string dir = testing::TempDir() + "aerowrench_output_file/";
  std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str());
  std::ofstream(dir + "target.json") << "old";
  ASSERT_EQ(symlink((dir + "target.json").c_str(), (dir + "link.json").c_str()), 0);
  write_output_file(dir + "link.json", "new");
  std::ifstream in(dir + "target.json");
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "new");
  struct stat st {};
  ASSERT_EQ(lstat((dir + "link.json").c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_NE(
      std::system(("ls " + dir + " | grep -q -v -e '^target.json$' -e '^link.json$'").c_str()), 0);
  ASSERT_EQ(symlink((dir + "nowhere").c_str(), (dir + "dangling.json").c_str()), 0);
  EXPECT_THROW(write_output_file(dir + "dangling.json", "x"), OutputError);
  EXPECT_THROW(write_output_file("/dev/full", "x"), OutputError);
  try {
    write_output_file(dir + "target.json", "x", {dir + "link.json"});
    FAIL() << "the input was overwritten";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir + "target.json: is the input " + dir + "link.json; refusing to overwrite it");
  }
  std::system(("rm -rf " + dir).c_str());
}

TEST(DesignIo, MissingFileNamesThePath) {
  try {
    read_design("/nonexistent/dir/d.json");
    FAIL();
  } catch (const DesignError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/d.json"), std::string::npos);
  }
}

struct BadCase {
  const char* name;
  std::function<void(json&)> mutate;
  const char* expected;  // substring of the message, after the file name
};

class BadDesign : public testing::TestWithParam<BadCase> {};

TEST_P(BadDesign, IsRejectedWithFileAndKey) {
  json j = json::parse(table1_text());
  GetParam().mutate(j);
  try {
    parse_design(j.dump(), "bad.json");
    FAIL() << "accepted: " << GetParam().name;
  } catch (const DesignError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("bad.json: ", 0), 0u) << message;
    EXPECT_NE(message.find(GetParam().expected), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Validation, BadDesign,
    testing::Values(
        BadCase{"schema", [](json& j) { j["schema"] = "other/2"; }, "schema: unknown schema"},
        BadCase{"no rotors", [](json& j) { j["rotors"] = json::array(); }, "rotors: has 0 rotors"},
        BadCase{"13 rotors",
                [](json& j) {
                  while (j["rotors"].size() < 13) j["rotors"].push_back(j["rotors"][0]);
                  j.erase("hover_thrust");
                },
                "rotors: has 13 rotors"},
        BadCase{"zero direction",
                [](json& j) {
                  j["rotors"][3]["direction"] = {0, 0, 0};
                },
                "rotors[3].direction: has zero length"},
        BadCase{"spin", [](json& j) { j["rotors"][1]["spin"] = 0; },
                "rotors[1].spin: must be -1 or +1"},
        BadCase{"spin type", [](json& j) { j["rotors"][1]["spin"] = 1.5; }, "rotors[1].spin"},
        BadCase{"min >= max", [](json& j) { j["rotors"][0]["thrust_min"] = 30.0; },
                "rotors[0].thrust_min: must be below"},
        BadCase{"negative min", [](json& j) { j["rotors"][0]["thrust_min"] = -1.0; },
                "rotors[0].thrust_min: must not be negative"},
        BadCase{"asymmetric inertia", [](json& j) { j["inertia"][0][1] = 0.01; },
                "inertia: must be symmetric"},
        BadCase{"indefinite inertia", [](json& j) { j["inertia"][2][2] = -0.1; },
                "inertia: must be positive definite"},
        BadCase{"missing key", [](json& j) { j["rotors"][4].erase("drag_ratio"); },
                "rotors[4].drag_ratio: missing key"},
        BadCase{"missing mass", [](json& j) { j.erase("mass"); }, "mass: missing key"},
        BadCase{"string mass", [](json& j) { j["mass"] = "3.5"; }, "mass: must be a number"},
        BadCase{"negative mass", [](json& j) { j["mass"] = -3.5; }, "mass: must be positive"},
        BadCase{"short vector",
                [](json& j) {
                  j["rotors"][0]["position"] = {1, 2};
                },
                "rotors[0].position: must be an array of 3"},
        BadCase{"hover size",
                [](json& j) {
                  j["hover_thrust"] = {1, 2};
                },
                "hover_thrust: must be an array"},
        BadCase{"hover above max", [](json& j) { j["hover_thrust"][0] = 40.0; },
                "hover_thrust[0]: lies outside"},
        BadCase{"zero c_f", [](json& j) { j["rotors"][5]["thrust_coefficient"] = 0.0; },
                "rotors[5].thrust_coefficient: must be positive"}),
    [](const testing::TestParamInfo<BadCase>& info) {
      std::string s = info.param.name;
      for (char& c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return s;
    });

TEST(DesignIo, OverflowingNumberIsRejected) {
  std::string text = table1_text();
  text.replace(text.find("\"mass\": 3.5"), 11, "\"mass\": 1e400");
  try {
    parse_design(text, "huge.json");
    FAIL();
  } catch (const DesignError& e) {
    EXPECT_NE(std::string(e.what()).find("huge.json: not valid JSON"), std::string::npos)
        << e.what();
  }
}

TEST(DesignIo, DeepNestingIsRefusedBeforeAnyRecursion) {
  // Fuzzing found these: a value or an unknown key nested tens of thousands deep overflowed the
  // stack in nlohmann's recursive dump and copy (tests/fuzz/corpus/fuzz_design_json/crash-*).
  const std::string deep = std::string(60000, '[') + std::string(60000, ']');
  for (const std::string& text :
       {"{\"mass\": " + deep + "}", "{\"schema\": \"aerowrench-design/1\", \"x\": " + deep + "}"}) {
    try {
      parse_design(text, "deep.json");
      FAIL();
    } catch (const DesignError& e) {
      EXPECT_NE(
          std::string(e.what()).find("deep.json: not valid JSON: nested deeper than 64 levels"),
          std::string::npos)
          << e.what();
    }
  }
  // 64 levels are fine (an unknown key that deep survives a round trip).
  nlohmann::json j = nlohmann::json::parse(table1_text());
  j["deep"] = nlohmann::json::parse(std::string(63, '[') + std::string(63, ']'));
  EXPECT_NO_THROW(parse_design(design_to_json(parse_design(j.dump(), "ok.json")), "ok.json"));
}

TEST(DesignIo, NotJsonIsNamed) {
  try {
    parse_design("{ not json", "broken.json");
    FAIL();
  } catch (const DesignError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json: not valid JSON"), std::string::npos);
  }
}

}  // namespace
}  // namespace aerowrench
