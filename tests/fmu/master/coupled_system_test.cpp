// The run-time wiring of a system without FMUs: observed slots and their addresses, inputs
// pointed at their sources when the system is sealed, and the delay rings.
#include "coupled_system.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <stdexcept>
#include <vector>

using namespace aerowrench::cosim;

namespace {

ScalarVariable variable(const std::string& name, std::uint32_t vr, VarType type) {
  ScalarVariable v;
  v.name = name;
  v.value_reference = vr;
  v.type = type;
  return v;
}

}  // namespace

// What read_observed() does after a step: the value of each observed value reference, per group.
void fill_observed(Observed& o, const std::map<fmi2ValueReference, double>& value_of_vr) {
  for (size_t i = 0; i < o.real_vr.size(); ++i) o.real[i] = value_of_vr.at(o.real_vr[i]);
  for (size_t i = 0; i < o.int_vr.size(); ++i) o.integer[i] = value_of_vr.at(o.int_vr[i]);
  for (size_t i = 0; i < o.bool_vr.size(); ++i) o.boolean[i] = value_of_vr.at(o.bool_vr[i]);
}

TEST(CoupledSystem, EachObservedVariableIsReadOnceAndSeenThroughItsSlotOnceSealed) {
  CoupledSystem s;
  s.components.resize(1);
  Component& c = s.components[0];
  c.name = "c";
  const Slot a = observe(c, variable("a", 4, VarType::Real));
  const Slot n = observe(c, variable("n", 7, VarType::Enumeration));
  const Slot b = observe(c, variable("b", 9, VarType::Boolean));
  const Slot a2 = observe(c, variable("a2", 5, VarType::Real));
  const Slot a_again = observe(c, variable("a", 4, VarType::Real));
  // One batched get per group, each value reference once; enumerations are read as integers.
  const auto sorted = [](std::vector<fmi2ValueReference> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(sorted(c.observed.real_vr), (std::vector<fmi2ValueReference>{4, 5}));
  EXPECT_EQ(c.observed.int_vr, (std::vector<fmi2ValueReference>{7}));
  EXPECT_EQ(c.observed.bool_vr, (std::vector<fmi2ValueReference>{9}));
  EXPECT_THROW(observe(c, variable("s", 1, VarType::String)), std::invalid_argument);
  EXPECT_THROW(c.observed.address(a), std::logic_error);  // storage may still grow
  seal(s, [](const Link&) { return 0L; });
  EXPECT_THROW(observe(c, variable("late", 11, VarType::Real)), std::logic_error);

  // Every slot reads its own variable's value, step after step.
  const double* seen_a = c.observed.address(a);
  for (const double step : {1.0, 2.0}) {
    fill_observed(c.observed, {{4, 40 * step}, {5, 50 * step}, {7, 70 * step}, {9, step - 1}});
    EXPECT_EQ(*seen_a, 40 * step);
    EXPECT_EQ(*c.observed.address(a_again), 40 * step);
    EXPECT_EQ(*c.observed.address(a2), 50 * step);
    EXPECT_EQ(*c.observed.address(n), 70 * step);
    EXPECT_EQ(*c.observed.address(b), step - 1);
  }
}

TEST(CoupledSystem, SealPointsInputsAtTheirSourcesAndRingsAtTheDelayedOnes) {
  CoupledSystem s;
  s.components.resize(2);
  s.components[0].name = "src";
  s.components[1].name = "dst";
  const Slot y = observe(s.components[0], variable("y", 1, VarType::Real));
  const Slot flag = observe(s.components[0], variable("flag", 2, VarType::Boolean));
  const auto connect = [&](Slot from, const ScalarVariable& to, long delay) {
    Link link;
    link.source = 0;
    link.target = 1;
    link.source_slot = from;
    link.delay_steps = delay;
    add_input(s.components[1], to, s.links.size());
    s.links.push_back(link);
  };
  connect(y, variable("u", 10, VarType::Real), 0);
  connect(y, variable("u_late", 11, VarType::Real), 3);
  connect(flag, variable("on", 12, VarType::Boolean), 0);
  seal(s, [](const Link& link) { return 1 - link.delay_steps; });

  Observed& src = s.components[0].observed;
  fill_observed(src, {{1, 2.5}, {2, 1.0}});
  // Each input reads its source's latest value: u and u_late from y, on from flag.
  const InputGroup<fmi2Real>& real = s.components[1].inputs.real;
  ASSERT_EQ(real.vr.size(), 2u);
  std::map<fmi2ValueReference, double> current;
  for (size_t i = 0; i < real.vr.size(); ++i) current[real.vr[i]] = *real.current[i];
  EXPECT_EQ(current, (std::map<fmi2ValueReference, double>{{10, 2.5}, {11, 2.5}}));
  const InputGroup<fmi2Boolean>& boolean = s.components[1].inputs.boolean;
  ASSERT_EQ(boolean.vr, (std::vector<fmi2ValueReference>{12}));
  EXPECT_EQ(*boolean.current[0], 1.0);
  EXPECT_TRUE(boolean.delayed.empty());
  EXPECT_EQ(real.values.size(), 2u);

  // Only u_late reads a ring: in step k it applies y(t_{k + offset}) with the scheme's offset,
  // 1 - 3 = -2 here. y(t_j) = 10 j + 2.5 stored for j = 0..6: step 6 applies y(t_4).
  ASSERT_EQ(real.delayed.size(), 1u);
  const DelayedInput& late = real.delayed[0];
  EXPECT_EQ(real.vr[late.index], 11u);
  EXPECT_EQ(late.offset, -2);
  for (long j = 0; j <= 6; ++j) {
    src.real[0] = 10.0 * static_cast<double>(j) + 2.5;
    store_outputs(s, 0, j);
  }
  EXPECT_EQ(late.link->at(6 + late.offset), 42.5);
  EXPECT_EQ(late.link->at(-3), 42.5 - 40.0);  // before t_0: y(t_0)
}

TEST(Link, RingHoldsTheLastDelayPlusTwoValuesAndClampsBeforeTheStart) {
  for (long delay = 0; delay <= 9; ++delay) {
    Link link;
    link.delay_steps = delay;
    link.allocate_ring();
    EXPECT_GE(link.ring.size(), static_cast<size_t>(delay + 2));
    EXPECT_LT(link.ring.size(), static_cast<size_t>(2 * (delay + 2)));
    for (long j = 0; j <= 40; ++j) {
      link.store(j, 10.0 * j);
      for (long back = 0; back <= delay + 1; ++back) {
        EXPECT_EQ(link.at(j - back), 10.0 * std::max(j - back, 0L)) << delay << " " << j;
      }
    }
  }
  Link fresh;
  fresh.allocate_ring();
  fresh.store(0, 7.0);
  EXPECT_EQ(fresh.at(-4), 7.0);  // before t_0: y(t_0)
}
