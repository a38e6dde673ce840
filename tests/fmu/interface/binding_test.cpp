// The two FMUs' binding tables (fmu/plant_fmu/src/plant_binding.*, fmu/controller_fmu/src/
// controller_binding.*) against the generated model descriptions and the libraries: every
// variable is in one table, the start values are the library defaults except where a table
// says why not, and library errors reach the user with the FMU's names. The models run
// in-process (drone_plant::make_model, drone_controller::make_model) on a design copied into a
// temporary resources folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "DroneController_variables.hpp"
#include "aerowrench/fmu/enumeration_items.hpp"
#include "controller_binding.hpp"
#include "drone_controller.hpp"
#include "drone_plant.hpp"
#include "plant_binding.hpp"

namespace aerowrench::fmu {
namespace {

namespace plant = drone_plant;
namespace ctrl = drone_controller;

const VariableInfo* by_name(const ModelInfo& info, const std::string& name) {
  for (size_t i = 0; i < info.variable_count; ++i) {
    if (name == info.variables[i].name) return &info.variables[i];
  }
  return nullptr;
}

template <class S>
void collect(const Binding<S>& binding, std::map<fmi2ValueReference, int>& seen) {
  for (const auto& field : binding.fields()) {
    for (int k = 0; k < field.size; ++k) ++seen[field.refs[k]];
  }
}

// Every parameter, input and output is in exactly one table, apart from `outside`.
void expect_every_variable_bound_once(const ModelInfo& info,
                                      const std::map<fmi2ValueReference, int>& seen,
                                      const std::set<std::string>& outside) {
  for (size_t i = 0; i < info.variable_count; ++i) {
    const VariableInfo& v = info.variables[i];
    const auto it = seen.find(v.vr);
    const int count = it == seen.end() ? 0 : it->second;
    EXPECT_EQ(count, outside.count(v.name) ? 0 : 1) << info.model_identifier << " " << v.name;
  }
}

TEST(Bindings, EveryVariableIsInExactlyOneTable) {
  std::map<fmi2ValueReference, int> seen;
  collect(plant::parameters(), seen);
  collect(plant::inputs(), seen);
  collect(plant::outputs(), seen);
  expect_every_variable_bound_once(
      plant::info(), seen,
      {"design", "packaged_design", "rotor_count", "design_fingerprint", "time"});
  seen.clear();
  collect(ctrl::parameters(), seen);
  collect(ctrl::inputs(), seen);
  collect(ctrl::outputs(), seen);
  expect_every_variable_bound_once(ctrl::info(), seen,
                                   {"design", "packaged_design", "rotor_count",
                                    "design_fingerprint", "actuation_state", "time"});
}

// The library defaults written through the binding equal the XML start values, except the
// listed differences (and every listed difference is one).
template <class S, class Difference>
void expect_start_values_are_library_defaults(const Binding<S>& binding,
                                              const Difference* differences, int count) {
  const ModelInfo& info = binding.info();
  ValueStore start(info), library(info);
  binding.write(S{}, library);
  std::set<std::string> listed;
  for (int i = 0; i < count; ++i) {
    listed.insert(differences[i].variable);
    EXPECT_NE(by_name(info, differences[i].variable), nullptr) << differences[i].variable;
    EXPECT_GT(std::string(differences[i].reason).size(), 20u) << differences[i].variable;
  }
  for (const auto& field : binding.fields()) {
    for (int k = 0; k < field.size; ++k) {
      const VariableInfo& v = *find_variable(info, field.refs[k]);
      const bool same =
          start.real(v.vr) == library.real(v.vr) && start.string(v.vr) == library.string(v.vr);
      EXPECT_EQ(same, listed.count(v.name) == 0)
          << info.model_identifier << " " << v.name << ": XML start " << start.real(v.vr) << " '"
          << start.string(v.vr) << "', library default " << library.real(v.vr) << " '"
          << library.string(v.vr) << "'";
    }
  }
}

TEST(Bindings, StartValuesAreTheLibraryDefaultsExceptTheListedOnes) {
  expect_start_values_are_library_defaults(plant::parameters(), plant::kStartValueDifferences,
                                           plant::kStartValueDifferenceCount);
  expect_start_values_are_library_defaults(ctrl::parameters(), ctrl::kStartValueDifferences,
                                           ctrl::kStartValueDifferenceCount);
}

TEST(Bindings, FieldsTheFmusDoNotExposeAreNotFmuVariables) {
  for (int i = 0; i < plant::kNotExposedCount; ++i) {
    EXPECT_EQ(by_name(plant::info(), plant::kNotExposed[i].field), nullptr);
    EXPECT_GT(std::string(plant::kNotExposed[i].reason).size(), 10u);
  }
  for (int i = 0; i < ctrl::kNotExposedCount; ++i) {
    EXPECT_EQ(by_name(ctrl::info(), ctrl::kNotExposed[i].field), nullptr);
    EXPECT_GT(std::string(ctrl::kNotExposed[i].reason).size(), 10u);
  }
}

// A resources folder with Park & Kim's Table I design as design.json.
class Resources {
 public:
  Resources()
      : dir_(std::filesystem::path(testing::TempDir()) /
             (std::string("aerowrench_binding_") +
              testing::UnitTest::GetInstance()->current_test_info()->name())) {
    std::filesystem::create_directories(dir_);
    std::filesystem::copy_file(
        std::string(AEROWRENCH_SOURCE_DIR) + "/design/designs/park_kim_table1.json",
        dir_ / "design.json", std::filesystem::copy_options::overwrite_existing);
  }
  ~Resources() { std::filesystem::remove_all(dir_); }
  std::string dir() const { return dir_.string(); }

 private:
  std::filesystem::path dir_;
};

// The message initialize() fails with after `change`, or "" when it succeeds.
std::string initialisation_error(const ModelInfo& info,
                                 std::unique_ptr<Model> (*make)(const ModelContext&),
                                 const std::function<void(ValueStore&)>& change) {
  Resources resources;
  const Logger logger(nullptr, nullptr, "test", false);
  std::unique_ptr<Model> model = make(ModelContext{resources.dir(), &logger});
  ValueStore values(info);
  change(values);
  try {
    model->initialize(values, 0.0);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

void set(ValueStore& values, const std::string& name, double x) {
  values.set_real(by_name(values.info(), name)->vr, x);
}

TEST(Bindings, PlantErrorsNameTheFmuVariable) {
  // In the contact scene: the wall and the tool bar present.
  auto error = [](const std::function<void(ValueStore&)>& change) {
    return initialisation_error(plant::info(), plant::make_model, [&](ValueStore& v) {
      for (const char* n : {"wall_enabled", "tool_enabled"})
        v.set_boolean(by_name(v.info(), n)->vr, true);
      change(v);
    });
  };
  EXPECT_EQ(error([](ValueStore&) {}), "");
  EXPECT_EQ(error([](ValueStore& v) {
              for (const char* n : {"wall_normal_W[1]", "wall_normal_W[2]", "wall_normal_W[3]"})
                set(v, n, 0.0);
            }),
            "wall_normal_W must be a finite non-zero vector");
  const std::string inside = error([](ValueStore& v) { set(v, "wall_distance", 0.5); });
  EXPECT_EQ(inside.rfind("tool_offset_B: the tool tip starts inside the wall (penetration 0.1", 0),
            0u)
      << inside;
  EXPECT_NE(inside.find(" m) (see wall_distance)"), std::string::npos) << inside;
  EXPECT_EQ(error([](ValueStore& v) { set(v, "divergence_max_penetration", 0.0); }),
            "divergence_max_penetration = 0 must be finite and positive");
  EXPECT_EQ(error([](ValueStore& v) { set(v, "motor_delay", -0.5); }),
            "motor_delay = -0.5 must be finite and >= 0");
  EXPECT_EQ(error([](ValueStore& v) { set(v, "wall_damping", -1.0); }),
            "wall_damping = -1 must be finite and >= 0");
  EXPECT_EQ(error([](ValueStore& v) {
              for (const char* n :
                   {"initial_q_WB[1]", "initial_q_WB[2]", "initial_q_WB[3]", "initial_q_WB[4]"})
                set(v, n, 0.0);
            }),
            "initial_q_WB must be a non-zero quaternion");
  EXPECT_EQ(error([](ValueStore& v) {
              set(v, "disturbance_start", 10.0);
              set(v, "disturbance_end", 2.0);
            }),
            "disturbance_end must not be before disturbance_start");
  auto fault = [](int kind, const char* value, double x) {
    return [=](ValueStore& v) {
      v.set_integer(by_name(v.info(), "fault_rotor[2]")->vr, 3);
      v.set_integer(by_name(v.info(), "fault_kind[2]")->vr, kind);
      set(v, value, x);
    };
  };
  EXPECT_EQ(error(fault(3, "fault_effectiveness[2]", 1.5)),
            "fault_effectiveness[2] = 1.5 is not in [0, 1]");
  EXPECT_EQ(error(fault(2, "fault_stuck_thrust[2]", 40.0)),
            "fault_stuck_thrust[2] = 40 N is outside rotor 3's limits [0, 25.3095] N");
  EXPECT_EQ(error(fault(1, "fault_start[2]", 0.5)), "");
}

TEST(Bindings, ControllerErrorsNameTheFmuVariableOneBased) {
  auto error = [](const std::function<void(ValueStore&)>& change) {
    return initialisation_error(ctrl::info(), ctrl::make_model, change);
  };
  namespace items = DroneController::vr::items;
  auto with = [](const auto& items, const char* name, const char* item) {
    return [=, &items](ValueStore& v) {
      v.set_integer(by_name(v.info(), name)->vr, item_value(items, item, name));
    };
  };
  EXPECT_EQ(error([](ValueStore&) {}), "");
  EXPECT_EQ(error([](ValueStore& v) { set(v, "pose_kp_position[2]", -1.0); }),
            "pose_kp_position[2] = -1.000000 must be finite and in [0.000000, inf]");
  EXPECT_EQ(error([&](ValueStore& v) {
              with(items::controller, "controller", "hybrid")(v);
              set(v, "hybrid_selection_pose[6]", 2.0);
            }),
            "hybrid_selection_pose[6] = 2.000000 must be finite and in [0.000000, 1.000000]");
  EXPECT_EQ(error([&](ValueStore& v) {
              with(items::reference, "reference", "park_kim_contact")(v);
              set(v, "contact_ramp_end", 4.0);
            }),
            "contact_ramp_end = 4.000000 s must be after the ramp start 5.000000 s (see "
            "contact_ramp_start)");
  EXPECT_EQ(error([&](ValueStore& v) {
              with(items::reference, "reference", "tognon_trajectory")(v);
              set(v, "tognon_duration", 0.0);
            }),
            "tognon_duration must be > 0");
  EXPECT_EQ(
      error([&](ValueStore& v) {
        for (const char* n : {"hover_q_WB[1]", "hover_q_WB[2]", "hover_q_WB[3]", "hover_q_WB[4]"})
          set(v, n, 0.0);
      }),
      "hover_q_WB must be a non-zero quaternion");
  EXPECT_EQ(error([](ValueStore& v) { v.set_integer(by_name(v.info(), "allocator")->vr, 9); }),
            "allocator: 9 is not one of its items (1 pseudo_inverse, 2 null_space_shift, 3 "
            "bounded_min_norm, 4 weighted_least_squares)");
  // Inputs too: the first command is computed when the model is built.
  EXPECT_EQ(error([](ValueStore& v) {
              v.set_boolean(by_name(v.info(), "use_external_reference")->vr, true);
              for (const char* n : {"ext_q_WB[1]", "ext_q_WB[2]", "ext_q_WB[3]", "ext_q_WB[4]"})
                set(v, n, 0.1);
            }),
            "ext_q_WB has norm 0.200000, expected a unit quaternion");
  EXPECT_EQ(error([](ValueStore& v) { set(v, "q_WB[1]", 0.25); }),
            "q_WB has norm 0.250000, expected a unit quaternion");
}

TEST(Bindings, PlantDivergenceNamesTheExceededLimit) {
  Resources resources;
  const Logger logger(nullptr, nullptr, "test", false);
  std::unique_ptr<Model> model = plant::make_model(ModelContext{resources.dir(), &logger});
  ValueStore values(plant::info());
  set(values, "divergence_max_distance", 0.01);  // falling with zero thrust: 1 cm after ~45 ms
  model->initialize(values, 2.0);
  try {
    for (int k = 0; k < 1000; ++k) model->do_step(values, 2.0 + 0.001 * k, 0.001);
    ADD_FAILURE() << "no divergence";
  } catch (const std::runtime_error& e) {
    const std::string text = e.what();
    EXPECT_EQ(text.rfind("DronePlant: plant diverged at t = 2.", 0), 0u) << text;  // the FMU's time
    EXPECT_NE(text.find("the body is far away: |p_W - p0| = "), std::string::npos) << text;
    EXPECT_NE(text.find(" m > divergence_max_distance"), std::string::npos) << text;
    EXPECT_EQ(text.find("limits."), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace aerowrench::fmu
