// Reference generators (reference.hpp): consistency by numerical differentiation, the printed
// scenario values, validation messages.
#include "aerowrench/controller/reference.hpp"
#include "aerowrench/controller/error.hpp"

#include <gtest/gtest.h>
#include <cmath>

namespace aerowrench::controller {
namespace {

Reference at(const ReferenceGenerator& g, double t) {
  Reference r;
  g.evaluate(t, r);
  return r;
}

Eigen::Vector3d vee_of(const Eigen::Matrix3d& S) {
  return Eigen::Vector3d(S(2, 1), S(0, 2), S(1, 0));
}

// Central differences of p, v, R, omega against v, a, omega, alpha.
void expect_consistent(const ReferenceGenerator& g, double t) {
  const double h = 1e-5;
  const Reference m = at(g, t - h), c = at(g, t), p = at(g, t + h);
  const double tol = 2e-6;
  EXPECT_LE(((p.p_W - m.p_W) / (2 * h) - c.v_W).norm(), tol) << "t = " << t;
  EXPECT_LE(((p.v_W - m.v_W) / (2 * h) - c.a_W).norm(), tol) << "t = " << t;
  const Eigen::Matrix3d R = c.q_WB.toRotationMatrix();
  const Eigen::Matrix3d dR = (p.q_WB.toRotationMatrix() - m.q_WB.toRotationMatrix()) / (2 * h);
  const Eigen::Matrix3d Omega = R.transpose() * dR;  // = hat(omega_B)
  EXPECT_LE((Omega + Omega.transpose()).norm(), 1e-6) << "t = " << t;
  EXPECT_LE((vee_of(Omega) - c.omega_B).norm(), tol) << "t = " << t;
  EXPECT_LE(((p.omega_B - m.omega_B) / (2 * h) - c.alpha_B).norm(), tol) << "t = " << t;
  EXPECT_NEAR(c.q_WB.norm(), 1.0, 1e-12);
}

TEST(ReferenceNames, RoundTrip) {
  for (ReferenceKind k :
       {ReferenceKind::kHover, ReferenceKind::kContactProfile, ReferenceKind::kTognonTrajectory})
    EXPECT_EQ(parse_reference_kind(to_string(k)), k);
  EXPECT_THROW(parse_reference_kind("circle"), ControllerError);
}

TEST(HoverReference, HoldsThePoseWithZeroDerivatives) {
  ReferenceParams p;
  p.hover.p_W = Eigen::Vector3d(1, 2, 3);
  p.hover.q_WB = Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0);  // normalised by the generator
  auto g = make_reference(p);
  EXPECT_EQ(g->kind(), ReferenceKind::kHover);
  for (double t : {-1.0, 0.0, 3.0}) {
    const Reference r = at(*g, t);
    EXPECT_EQ(r.p_W, Eigen::Vector3d(1, 2, 3));
    EXPECT_NEAR(r.q_WB.w(), 1.0, 1e-15);
    EXPECT_EQ(r.v_W.norm() + r.a_W.norm() + r.omega_B.norm() + r.alpha_B.norm() +
                  r.contact_wrench_d.norm(),
              0.0);
  }
}

// Park & Kim Sec. IV-B: hover 0-5 s, quintic 5-15 s, hold [45, 0, 0, 0, 0, 0] N of contact.
TEST(ContactProfile, QuinticRampFiveToFifteenSeconds) {
  ReferenceParams p;
  p.kind = ReferenceKind::kContactProfile;
  auto g = make_reference(p);
  EXPECT_EQ(at(*g, 0.0).contact_wrench_d.norm(), 0.0);
  EXPECT_EQ(at(*g, 5.0).contact_wrench_d.norm(), 0.0);
  EXPECT_NEAR(at(*g, 10.0).contact_wrench_d[0], 22.5, 1e-12);  // s(1/2) = 1/2
  // s(1/4) = 10/64 - 15/256 + 6/1024 = 0.103515625
  EXPECT_NEAR(at(*g, 7.5).contact_wrench_d[0], 45.0 * 0.103515625, 1e-12);
  for (double t : {15.0, 20.0, 25.0}) {
    const Reference r = at(*g, t);
    EXPECT_NEAR(r.contact_wrench_d[0], 45.0, 1e-12);
    EXPECT_EQ(r.contact_wrench_d.tail<5>().norm(), 0.0);
  }
  // Smooth: zero slope at both ends, slope 45 * 15/8 / 10 s at the middle.
  const double h = 1e-6;
  auto fx = [&](double t) { return at(*g, t).contact_wrench_d[0]; };
  EXPECT_NEAR((fx(5.0 + h) - fx(5.0)) / h, 0.0, 1e-4);
  EXPECT_NEAR((fx(15.0) - fx(15.0 - h)) / h, 0.0, 1e-4);
  EXPECT_NEAR((fx(10.0 + h) - fx(10.0 - h)) / (2 * h), 45.0 * 1.875 / 10.0, 1e-6);
  expect_consistent(*g, 10.0);
  p.contact.t_ramp_end_s = 5.0;
  try {
    make_reference(p);
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_NE(std::string(e.what()).find("t_ramp_end_s"), std::string::npos);
  }
}

TEST(TognonTrajectory, DerivativesAreConsistent) {
  ReferenceParams p;
  p.kind = ReferenceKind::kTognonTrajectory;
  auto g = make_reference(p);
  for (double t = 0.37; t < p.tognon.duration_s; t += 1.91) expect_consistent(*g, t);
}

TEST(TognonTrajectory, SplineAndSphereSweep) {
  ReferenceParams p;
  p.kind = ReferenceKind::kTognonTrajectory;
  p.tognon.p_start_W = Eigen::Vector3d(0.5, -1.0, 2.0);
  auto g = make_reference(p);
  const TognonTrajectoryParams& q = p.tognon;
  const Reference r0 = at(*g, 0.0), r1 = at(*g, q.duration_s), r2 = at(*g, q.duration_s + 5.0);
  EXPECT_LE((r0.p_W - q.p_start_W).norm(), 1e-15);
  EXPECT_LE((r1.p_W - q.p_final_W).norm(), 1e-12);
  EXPECT_LE((r2.p_W - q.p_final_W).norm(), 1e-12);
  EXPECT_LE(r0.v_W.norm() + r0.omega_B.norm() + r1.v_W.norm() + r1.omega_B.norm(), 1e-12);
  EXPECT_LE(r0.q_WB.angularDistance(Eigen::Quaterniond::Identity()), 1e-12);
  EXPECT_LE(r1.q_WB.angularDistance(Eigen::Quaterniond::Identity()), 1e-9);  // integer turns
  // The body z-axis: polar angle up to the amplitude, azimuth accumulating azimuth_turns turns.
  double max_polar = 0.0, azimuth = 0.0, previous = 0.0;
  for (double t = 0.0; t <= q.duration_s; t += 1e-3) {
    const Eigen::Vector3d z = at(*g, t).q_WB.toRotationMatrix().col(2);
    max_polar = std::max(max_polar, std::acos(std::min(1.0, z.z())));
    if (std::hypot(z.x(), z.y()) > 1e-3) {
      const double a = std::atan2(z.y(), z.x());
      double step = a - previous;
      step -= 2 * M_PI * std::round(step / (2 * M_PI));
      if (t > 1e-3) azimuth += step;
      previous = a;
    }
  }
  EXPECT_NEAR(max_polar, q.polar_amplitude_rad, 1e-6);
  EXPECT_NEAR(azimuth / (2 * M_PI), q.azimuth_turns, 0.05);
  p.tognon.duration_s = 0.0;
  try {
    make_reference(p);
    FAIL();
  } catch (const ControllerError& e) {
    EXPECT_NE(std::string(e.what()).find("duration_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace aerowrench::controller
