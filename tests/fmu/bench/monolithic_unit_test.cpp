// The in-process host (fmu/bench) on build/systems/pk_contact.ssp: its columns are the FMUs'
// outputs in model-description order, a row holds the models' outputs, and the loop runs once.
#include "monolithic_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace aerowrench::bench {
namespace {

LoopOptions pk_contact(double stop) {
  LoopOptions o;
  o.system_file = std::string(AEROWRENCH_BUILD_DIR) + "/systems/pk_contact.ssp";
  o.stop_time = stop;
  return o;
}

TEST(MonolithicLoop, ColumnsAreEveryOutputOfEveryComponentInOrder) {
  MonolithicLoop loop(pk_contact(0.002));
  const std::vector<std::string>& names = loop.column_names();
  ASSERT_EQ(names.size(), 121u);  // 45 controller outputs, then 76 plant outputs
  EXPECT_EQ(names.front(), "controller.thrust_cmd[1]");
  EXPECT_EQ(names[25], "controller.actuation_state");
  EXPECT_EQ(names[45], "plant.design_fingerprint");
  EXPECT_EQ(names[46], "plant.p_W[1]");
  EXPECT_EQ(names.back(), "plant.in_contact");
  EXPECT_EQ(loop.step_count(), 2);
}

TEST(MonolithicLoop, RowsHoldTheModelsOutputsAndTheLoopRunsOnce) {
  LoopOptions options = pk_contact(0.002);
  options.outputs = {"plant.q_WB[1]", "plant.thrust[7]", "controller.ref_contact_force_W[1]"};
  MonolithicLoop loop(options);
  std::vector<std::vector<double>> rows;
  std::vector<double> times;
  loop.run([&](double t, const double* v) {
    times.push_back(t);
    rows.emplace_back(v, v + 3);
  });
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(times, (std::vector<double>{0.0, 0.001, 0.002}));
  for (const auto& row : rows) {
    EXPECT_NEAR(row[0], 1.0, 1e-6);  // w of the hovering attitude
    EXPECT_EQ(row[1], 0.0);          // beyond the design's six rotors
    EXPECT_EQ(row[2], 0.0);          // the contact ramp starts at 5 s
  }
  EXPECT_THROW(loop.run(nullptr), std::logic_error);
}

TEST(MonolithicLoop, RefusesUnknownOutputs) {
  LoopOptions options = pk_contact(0.002);
  options.outputs = {"plant.thrust_cmd[1]"};  // an input
  try {
    MonolithicLoop loop(options);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the monolithic loop has no DronePlant output 'thrust_cmd[1]'");
  }
}

TEST(MonolithicLoop, RefusesStopTimesThatAreNotFiniteOrTooManySteps) {
  const std::pair<double, const char*> cases[] = {
      {std::numeric_limits<double>::infinity(), "the start and stop times must be finite"},
      {1e300, "stop - start is more than 2^53 steps"}};
  for (const auto& [stop, message] : cases) {
    try {
      MonolithicLoop loop(pk_contact(stop));
      ADD_FAILURE() << "accepted stop " << stop;
    } catch (const std::invalid_argument& e) {
      EXPECT_STREQ(e.what(), message);
    }
  }
}

}  // namespace
}  // namespace aerowrench::bench
