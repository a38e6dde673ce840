// Unit tests of the drone FMUs' design parameter (fmu/drone): path resolution and DesignCache.
#include "aerowrench/drone/design_parameter.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace aerowrench::fmu {
namespace {

TEST(DesignPath, EmptyIsThePackagedDesignRelativeIsUnderResources) {
  EXPECT_EQ(design_path("", "/r"), "/r/design.json");
  EXPECT_EQ(design_path("designs/x.json", "/r"), "/r/designs/x.json");
  EXPECT_EQ(design_path("/abs/x.json", "/r"), "/abs/x.json");
}

TEST(SelectedDesign, ANonEmptyPathWinsOverThePackagedDesignWhoseDefaultKeepsTheEmptyPath) {
  EXPECT_EQ(selected_design("", "tognon_n7_optimised"), "designs/tognon_n7_optimised.json");
  EXPECT_EQ(selected_design("", "default"), "");
  EXPECT_EQ(selected_design("/abs/x.json", "tognon_n7_optimised"), "/abs/x.json");
  EXPECT_EQ(selected_design("designs/y.json", "default"), "designs/y.json");
}

// A design in a temporary resources folder, written as text.
class DesignFolder {
 public:
  DesignFolder() : dir_(std::filesystem::path(testing::TempDir()) / "aerowrench_design_cache") {
    std::filesystem::create_directories(dir_);
  }
  ~DesignFolder() { std::filesystem::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  std::string dir() const { return dir_.string(); }

 private:
  std::filesystem::path dir_;
};

std::string design_text(const std::string& name, double mass) {
  const std::string rotor = R"({"position": [0.3, 0, 0], "direction": [0, 0, 1], "spin": 1,)"
                            R"( "drag_ratio": 0.01, "thrust_min": 0, "thrust_max": 10,)"
                            R"( "thrust_coefficient": 2e-5})";
  std::string rotors;
  for (int i = 0; i < 6; ++i) rotors += (i ? ", " : "") + rotor;
  return R"({"schema": "aerowrench-design/1", "name": ")" + name + R"(", "mass": )" +
         std::to_string(mass) +
         R"(, "gravity": 9.81, "inertia": [[0.1, 0, 0], [0, 0.1, 0],)"
         R"( [0, 0, 0.2]], "rotors": [)" +
         rotors + "]}";
}

TEST(DesignCache, ParsesAgainOnlyWhenTheTextDiffers) {
  DesignFolder folder;
  folder.write("design.json", design_text("a", 2.0));
  folder.write("same.json", design_text("a", 2.0));
  DesignCache cache;
  const Design& first = cache.load("", folder.dir());
  EXPECT_EQ(first.name, "a");
  EXPECT_EQ(first.mass_kg, 2.0);
  EXPECT_EQ(cache.parses(), 1);
  EXPECT_EQ(cache.load("same.json", folder.dir()).name, "a");  // another file, the same text
  EXPECT_EQ(cache.load("", folder.dir()).mass_kg, 2.0);
  EXPECT_EQ(cache.parses(), 1);
  folder.write("design.json", design_text("b", 3.0));
  const Design& changed = cache.load("", folder.dir());
  EXPECT_EQ(changed.name, "b");
  EXPECT_EQ(changed.mass_kg, 3.0);
  EXPECT_EQ(cache.parses(), 2);
  EXPECT_EQ(load_design("", folder.dir()).mass_kg, 3.0);
  folder.write("broken.json", "{");
  EXPECT_THROW(cache.load("broken.json", folder.dir()), DesignError);
  EXPECT_EQ(cache.load("", folder.dir()).mass_kg, 3.0);  // a failed parse leaves no stale design
  EXPECT_EQ(cache.parses(), 4);
  try {
    cache.load("missing.json", folder.dir());
    ADD_FAILURE() << "no error";
  } catch (const DesignError& e) {
    EXPECT_EQ(std::string(e.what()), folder.dir() + "/missing.json: cannot open the design file");
  }
}

}  // namespace
}  // namespace aerowrench::fmu
