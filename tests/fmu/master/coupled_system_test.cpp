// The run-time wiring of a system without FMUs: observed slots and their addresses, inputs
// pointed at their sources when the system is sealed, and the delay rings.
#include "coupled_system.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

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

TEST(CoupledSystem, SlotsByGroupAddressesOnlyOnceSealed) {
  CoupledSystem s;
  s.components.resize(1);
  Component& c = s.components[0];
  c.name = "c";
  const Slot a = observe(c, variable("a", 4, VarType::Real));
  const Slot n = observe(c, variable("n", 7, VarType::Enumeration));
  const Slot b = observe(c, variable("b", 9, VarType::Boolean));
  const Slot a2 = observe(c, variable("a2", 5, VarType::Real));
  EXPECT_EQ(observe(c, variable("a", 4, VarType::Real)).index, a.index);  // once per name
  EXPECT_EQ(a.group, ValueGroup::Real);
  EXPECT_EQ(a2.index, 1u);
  EXPECT_EQ(n.group, ValueGroup::Integer);
  EXPECT_EQ(b.group, ValueGroup::Boolean);
  EXPECT_EQ(c.observed.real_vr, (std::vector<fmi2ValueReference>{4, 5}));
  EXPECT_EQ(c.observed.int_vr, (std::vector<fmi2ValueReference>{7}));
  EXPECT_EQ(c.observed.bool_vr, (std::vector<fmi2ValueReference>{9}));
  EXPECT_THROW(observe(c, variable("s", 1, VarType::String)), std::invalid_argument);
  EXPECT_THROW(c.observed.address(a), std::logic_error);
  seal(s, [](const Link&) { return 0L; });
  EXPECT_EQ(c.observed.address(a2), &c.observed.real[1]);
  EXPECT_EQ(c.observed.address(n), &c.observed.integer[0]);
  EXPECT_EQ(c.observed.address(b), &c.observed.boolean[0]);
  EXPECT_THROW(observe(c, variable("late", 11, VarType::Real)), std::logic_error);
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

  const Observed& src = s.components[0].observed;
  const InputGroup<fmi2Real>& real = s.components[1].inputs.real;
  EXPECT_EQ(real.vr, (std::vector<fmi2ValueReference>{10, 11}));
  EXPECT_EQ(real.current, (std::vector<const double*>{&src.real[0], &src.real[0]}));
  ASSERT_EQ(real.delayed.size(), 1u);  // only the delayed link reads a ring
  EXPECT_EQ(real.delayed[0].index, 1u);
  EXPECT_EQ(real.delayed[0].link, &s.links[1]);
  EXPECT_EQ(real.delayed[0].offset, -2);
  EXPECT_EQ(real.values.size(), 2u);
  const InputGroup<fmi2Boolean>& boolean = s.components[1].inputs.boolean;
  EXPECT_EQ(boolean.current, (std::vector<const double*>{&src.boolean[0]}));
  EXPECT_TRUE(boolean.delayed.empty());
  EXPECT_EQ(s.components[0].delayed_out, (std::vector<size_t>{1}));
  EXPECT_EQ(s.links[1].source_value, &src.real[0]);
  EXPECT_GE(s.links[1].ring.size(), 5u);

  s.components[0].observed.real[0] = 2.5;
  store_outputs(s, 0, 0);  // y(t_0) into the delayed link's ring only
  EXPECT_EQ(s.links[1].at(-3), 2.5);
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
