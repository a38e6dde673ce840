// The FlightController facade: hover numbers, external reference, input and parameter errors,
// and no heap allocation in step().
#include "aerowrench/controller/flight_controller.hpp"
#include "aerowrench/controller/error.hpp"
#include "allocation_counter.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <limits>
#include <string>

namespace aerowrench::controller {
namespace {

// Park & Kim Table I at hover (R = I, on the reference): u = the printed u_h.
TEST(FlightController, HoverGivesTheDesignHoverThrust) {
  const Design d = test::park_kim();
  FlightControllerParams p;
  p.reference.hover.p_W = Eigen::Vector3d(0, 0, 2);
  FlightController fc(d, p);
  ControllerSensors s;
  s.p_W = Eigen::Vector3d(0, 0, 2);
  const ControllerCommand c = fc.step(0.0, 0.001, s);
  EXPECT_LE((c.wrench_cmd_B - d.hover_wrench_B()).norm(), 1e-12);
  EXPECT_LE((c.wrench_alloc_B - d.hover_wrench_B()).norm(), 1e-9);
  EXPECT_FALSE(c.saturated);
  EXPECT_LE((Eigen::VectorXd(c.thrust_cmd_N) - d.hover_thrust_N).cwiseAbs().maxCoeff(), 0.02);
  EXPECT_EQ(c.reference.p_W, Eigen::Vector3d(0, 0, 2));
  EXPECT_EQ(fc.rotor_count(), 6);
}

TEST(FlightController, ExternalReferenceReplacesTheGenerator) {
  const Design d = test::tognon_n7();
  FlightController fc(d, FlightControllerParams());
  ExternalReference ext;
  ext.use = true;
  ext.reference.p_W = Eigen::Vector3d(0.1, 0, 0);
  ext.reference.a_W = Eigen::Vector3d(0, 0, 1.0);
  const ControllerCommand c = fc.step(0.0, 0.0, ControllerSensors(), ext);
  EXPECT_EQ(c.reference.p_W, ext.reference.p_W);
  // f = m (a + g e3) + kp e_p with the default kp = 40 N/m.
  EXPECT_NEAR(c.wrench_cmd_B[0], 40.0 * 0.1, 1e-12);
  EXPECT_NEAR(c.wrench_cmd_B[2], 1.3 * (1.0 + 9.81), 1e-12);
  ext.reference.alpha_B[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fc.step(0.0, 0.001, ControllerSensors(), ext), ControllerError);
}

TEST(FlightController, BadInputNamesTheCauseAndLeavesTheStateAlone) {
  const Design d = test::tognon_n7();
  FlightController fc(d, FlightControllerParams());
  FlightController fresh(d, FlightControllerParams());
  ControllerSensors s;
  s.p_W = Eigen::Vector3d(0.2, 0, 0);
  auto expect_error = [&](const ControllerSensors& bad, double t, double dt, const char* word) {
    try {
      fc.step(t, dt, bad);
      FAIL() << word;
    } catch (const ControllerError& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  ControllerSensors bad = s;
  bad.omega_B[1] = std::numeric_limits<double>::infinity();
  expect_error(bad, 0.0, 0.001, "omega_B");
  bad = s;
  bad.ft_force_B[0] = std::nan("");
  expect_error(bad, 0.0, 0.001, "ft_force_B");
  bad = s;
  bad.q_WB = Eigen::Quaterniond(0.1, 0, 0, 0);
  expect_error(bad, 0.0, 0.001, "q_WB");
  expect_error(s, 0.0, -0.001, "dt");
  expect_error(s, std::nan(""), 0.001, "time");
  // After the rejected calls both controllers agree (the integrators did not move).
  const ControllerCommand a = fc.step(0.0, 0.01, s), b = fresh.step(0.0, 0.01, s);
  EXPECT_EQ(a.wrench_cmd_B, b.wrench_cmd_B);
  fc.step(0.01, 0.01, s);
  fc.reset();
  fresh.reset();
  EXPECT_EQ(fc.step(0.0, 0.01, s).wrench_cmd_B, fresh.step(0.0, 0.01, s).wrench_cmd_B);
}

TEST(FlightController, ParameterErrorsAtConstruction) {
  FlightControllerParams p;
  p.allocator = AllocatorKind::kNullSpaceShift;
  EXPECT_THROW(FlightController(test::park_kim(), p), ControllerError);  // not omniplus
  p = FlightControllerParams();
  p.hybrid_gains.kp_force[1] = -2.0;
  p.controller = ControllerKind::kHybrid;
  try {
    FlightController fc(test::park_kim(), p);
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_NE(std::string(e.what()).find("hybrid_gains.kp_force[1]"), std::string::npos);
  }
  p = FlightControllerParams();
  p.reference.kind = ReferenceKind::kTognonTrajectory;
  p.reference.tognon.p_final_W[0] = std::nan("");
  EXPECT_THROW(FlightController(test::tognon_n7(), p), ControllerError);
  Design broken = test::tognon_n7();
  broken.mass_kg = -1.0;
  EXPECT_THROW(FlightController(broken, FlightControllerParams()), DesignError);
}

// A parameter error points at the value it refused inside the params the caller passed, so
// that a host can name it (the FMU does); what() keeps the library's name.
TEST(FlightController, ParameterErrorsPointAtTheRefusedValue) {
  FlightControllerParams p;
  p.controller = ControllerKind::kHybrid;
  p.hybrid_gains.selection_pose[4] = 1.5;
  try {
    FlightController fc(test::park_kim(), p);
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_EQ(e.field(), &p.hybrid_gains.selection_pose[4]);
    EXPECT_EQ(e.field_count(), 1);
    EXPECT_EQ(e.see_also(), nullptr);
    EXPECT_EQ(e.reason(), " = 1.500000 must be finite and in [0.000000, 1.000000]");
    EXPECT_EQ(std::string(e.what()), "hybrid_gains.selection_pose[4]" + e.reason());
  }
  p = FlightControllerParams();
  p.reference.kind = ReferenceKind::kContactProfile;
  p.reference.contact.t_ramp_end_s = 1.0;
  try {
    FlightController fc(test::park_kim(), p);
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_EQ(e.field(), &p.reference.contact.t_ramp_end_s);
    EXPECT_EQ(e.see_also(), &p.reference.contact.t_ramp_start_s);
    EXPECT_EQ(std::string(e.what()),
              "reference.contact.t_ramp_end_s = 1.000000 s must be after the ramp start 5.000000 s "
              "(see reference.contact.t_ramp_start_s)");
  }
  p = FlightControllerParams();
  p.reference.hover.q_WB.coeffs().setZero();
  try {
    FlightController fc(test::park_kim(), p);
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_EQ(e.field(), p.reference.hover.q_WB.coeffs().data());
    EXPECT_EQ(e.field_count(), 4);
  }
  FlightController fc(test::park_kim(), FlightControllerParams());
  ExternalReference external;
  external.use = true;
  external.reference.q_WB.coeffs() << 0.1, 0.0, 0.0, 0.1;
  try {
    fc.step(0.0, 0.0, ControllerSensors(), external);
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_EQ(e.field(), external.reference.q_WB.coeffs().data());
    EXPECT_EQ(e.field_count(), 4);
  }
}

// The counter behind StepDoesNotAllocate sees an allocation (a std::string beyond the small buffer).
// Before any measurement: the command at zero tracking error, the same as step() given the
// reference as the sensors with dt = 0; the hover reference gives Table I's hover wrench.
TEST(FlightController, StepOnReferenceIsTheStepAtZeroTrackingError) {
  FlightControllerParams p;
  p.reference.kind = ReferenceKind::kTognonTrajectory;
  p.allocator = AllocatorKind::kNullSpaceShift;
  FlightController on_reference(test::tognon_n7(), p), measured(test::tognon_n7(), p);
  const ControllerCommand a = on_reference.step_on_reference(3.7);
  ControllerSensors s;
  s.p_W = a.reference.p_W;
  s.v_W = a.reference.v_W;
  s.q_WB = a.reference.q_WB;
  s.omega_B = a.reference.omega_B;
  const ControllerCommand b = measured.step(3.7, 0.0, s);
  EXPECT_LE((a.wrench_cmd_B - b.wrench_cmd_B).norm(), 1e-12);
  EXPECT_LE((Eigen::VectorXd(a.thrust_cmd_N) - Eigen::VectorXd(b.thrust_cmd_N)).norm(), 1e-12);
  EXPECT_GT(a.reference.v_W.norm(), 0.01);  // a moving reference, not hover

  FlightControllerParams hover;
  hover.controller = ControllerKind::kHybrid;
  hover.reference.kind = ReferenceKind::kContactProfile;
  FlightController park_kim(test::park_kim(), hover);
  const IntegratorState before = park_kim.integrators();
  const ControllerCommand c = park_kim.step_on_reference(1.0);
  EXPECT_LE((c.wrench_cmd_B - test::park_kim().hover_wrench_B()).norm(), 1e-9);
  EXPECT_EQ(park_kim.integrators(), before);
  EXPECT_THROW(park_kim.step_on_reference(std::nan("")), ControllerError);
}

TEST(FlightController, AllocationCounterCountsOperatorNew) {
  const long before = aerowrench::test::allocation_count();
  const std::string text(100, 'x');
  EXPECT_EQ(aerowrench::test::allocation_count() - before, 1) << text.size();
}

TEST(FlightController, StepDoesNotAllocate) {
  for (ControllerKind controller : {ControllerKind::kPose, ControllerKind::kHybrid}) {
    for (AllocatorKind allocator :
         {AllocatorKind::kPseudoInverse, AllocatorKind::kNullSpaceShift,
          AllocatorKind::kBoundedMinNorm, AllocatorKind::kWeightedLeastSquares}) {
      for (ReferenceKind reference : {ReferenceKind::kHover, ReferenceKind::kContactProfile,
                                      ReferenceKind::kTognonTrajectory}) {
        FlightControllerParams p;
        p.controller = controller;
        p.allocator = allocator;
        p.reference.kind = reference;
        FlightController fc(test::tognon_n7(), p);
        ControllerSensors s;
        s.p_W = Eigen::Vector3d(0.3, -0.2, 0.1);
        s.v_W = Eigen::Vector3d(0.5, 0.0, -0.3);
        s.ft_force_B = Eigen::Vector3d(10.0, 0.0, 0.0);
        s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 1, 0).normalized()));
        const long before = aerowrench::test::allocation_count();
        double sink = 0.0;
        for (int k = 0; k < 200; ++k) {
          s.omega_B = Eigen::Vector3d(0.01 * k, -0.5, 0.2);
          // Every few steps a wrench far outside the available set (the fallback path).
          s.p_W.x() = (k % 7 == 0) ? 50.0 : 0.3;
          sink += fc.step(0.01 * k, 0.001, s).thrust_cmd_N.sum();
        }
        EXPECT_EQ(aerowrench::test::allocation_count() - before, 0)
            << to_string(controller) << " / " << to_string(allocator) << " / "
            << to_string(reference);
        EXPECT_TRUE(std::isfinite(sink));
      }
    }
  }
}

}  // namespace
}  // namespace aerowrench::controller
