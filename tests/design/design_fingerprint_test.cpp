#include "aerowrench/design/design_fingerprint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "reference_designs.hpp"

namespace aerowrench {
namespace {

TEST(DesignFingerprint, IgnoresWhatIsNotPhysical) {
  const Design original = test::reference_design("tognon_n7_optimised");
  Design copy = parse_design(design_to_json(original), "copy");
  copy.name = "another name";
  copy.provenance_json = R"({"by": "hand"})";
  copy.analysis_json = "{}";
  copy.extra_json = R"({"note": 1})";
  copy.hover_thrust_N.setZero(copy.rotor_count());
  EXPECT_EQ(design_fingerprint(copy), design_fingerprint(original));
  copy.rotors[0].position_B_m.z() = -0.0;
  Design zero = copy;
  zero.rotors[0].position_B_m.z() = 0.0;
  EXPECT_EQ(design_fingerprint(copy), design_fingerprint(zero));
}

TEST(DesignFingerprint, ChangesWithEveryPhysicalField) {
  const Design base = test::reference_design("tognon_n7_optimised");
  const std::vector<std::function<void(Design&)>> changes = {
      [](Design& d) { d.mass_kg = std::nextafter(d.mass_kg, 10.0); },
      [](Design& d) { d.gravity_mps2 = 9.80665; },
      [](Design& d) { d.inertia_B_kgm2(2, 2) *= 1.001; },
      [](Design& d) { d.rotors[6].position_B_m.x() += 1e-9; },
      [](Design& d) { d.rotors[3].direction_B = -d.rotors[3].direction_B; },
      [](Design& d) { d.rotors[2].spin = -d.rotors[2].spin; },
      [](Design& d) { d.rotors[1].drag_ratio_m *= 2.0; },
      [](Design& d) { d.rotors[0].thrust_min_N += 0.1; },
      [](Design& d) { d.rotors[0].thrust_max_N += 0.1; },
      [](Design& d) { d.rotors[5].thrust_coefficient *= 1.5; },
      [](Design& d) { std::swap(d.rotors[0], d.rotors[1]); },
      [](Design& d) { d.rotors.pop_back(); },
  };
  std::set<std::int32_t> seen{design_fingerprint(base)};
  for (size_t i = 0; i < changes.size(); ++i) {
    Design d = base;
    changes[i](d);
    const std::int32_t f = design_fingerprint(d);
    EXPECT_TRUE(seen.insert(f).second) << "change " << i;
    EXPECT_GE(f, 1) << "change " << i;
  }
}

// The documented rule (design_fingerprint.hpp), computed independently in
// tests/fmu/drone/test_design_switch.py from the JSON files.
TEST(DesignFingerprint, ReferenceDesignsKeepTheirFingerprints) {
  EXPECT_EQ(design_fingerprint(test::reference_design("tognon_n7_optimised")), 1187942351);
  EXPECT_EQ(design_fingerprint(test::reference_design("tognon_n8_optimised")), 65478762);
}

}  // namespace
}  // namespace aerowrench
