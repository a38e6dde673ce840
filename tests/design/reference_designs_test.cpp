// The checked-in reference designs against the papers' printed numbers.
#include "reference_designs.hpp"
#include "aerowrench/design/allocation_matrix.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace aerowrench {
namespace {

TEST(ParkKimTableOne, HoverThrustAndEfficienciesMatchThePaper) {
  const Design d = read_design(source_path("design/designs/park_kim_table1.json"));
  const AllocationMatrix F = allocation_matrix(d);
  const Eigen::Matrix<double, 6, 6> A = F;
  // n = 6: the allocation is unique (Park & Kim Sec. III-B).
  const Eigen::VectorXd u_hover = A.fullPivLu().solve(d.hover_wrench_B());
  EXPECT_NEAR((u_hover - d.hover_thrust_N).cwiseAbs().maxCoeff(), 0.0,
              5e-4);  // printed to 4 decimals
  const double mg = d.mass_kg * d.gravity_mps2;
  EXPECT_NEAR(mg / u_hover.sum(), 0.7610, 5e-5);  // eq. 24, hover
  Wrench contact = d.hover_wrench_B();
  contact[0] = 45.0;
  const Eigen::VectorXd u_contact = A.fullPivLu().solve(contact);
  EXPECT_NEAR(std::hypot(45.0, mg) / u_contact.sum(), 0.8245, 1e-4);  // eq. 24, contact
  EXPECT_GE(u_contact.minCoeff(), -1e-3);
  // Rotors 2 and 5 sit at the 25.3095 N limit at the contact point (the design is tight).
  EXPECT_NEAR(u_contact[1], 25.3095, 1e-3);
  EXPECT_NEAR(condition_number(F), 4.4037, 1e-4);
  EXPECT_NEAR(d.rotors[0].drag_ratio_m, 3.5765e-7 / 2.2718e-5, 1e-15);
}

TEST(TognonPrintedDesign, PrintedVectorsGiveThePapersConditionNumber) {
  const Design d = read_design(source_path("design/designs/tognon_n7_paper.json"));
  const AllocationMatrix F = allocation_matrix(d);
  // The two-decimal vectors on arms d_i = 0.4 R_z(2 pi i / 7) e_1 with c_1 = +1 give the
  // paper's cond(F) = 3.59 (Sec. VII, Fig. 4); the rounding leaves |F 1| = 0.013.
  for (int i = 0; i < 7; ++i) {
    const double psi = 2.0 * M_PI * (i + 1) / 7.0;
    EXPECT_NEAR(
        (d.rotors[i].position_B_m - 0.4 * Eigen::Vector3d(std::cos(psi), std::sin(psi), 0)).norm(),
        0.0, 1e-12);
    EXPECT_EQ(d.rotors[i].spin, i % 2 == 0 ? 1 : -1);
  }
  // Singular values from the eigenvalues of F F^T, not the SVD condition_number uses.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(F * F.transpose());
  EXPECT_NEAR(std::sqrt(eig.eigenvalues()(5) / eig.eigenvalues()(0)), 3.5960, 1e-4);
  EXPECT_NEAR(condition_number(F), 3.5960, 1e-4);
  EXPECT_NEAR((F * Eigen::VectorXd::Ones(7)).norm(), 0.0132, 1e-4);
  EXPECT_FALSE(is_balanced(F, 1e-3));
  const OmniplusReport report = check_omniplus(F);
  EXPECT_TRUE(report.omniplus) << report.reason;
  // Limits: 16 Hz and 130 Hz with v = 9.9e-4 N/Hz^2.
  EXPECT_NEAR(d.rotors[0].thrust_min_N, 9.9e-4 * 16 * 16, 1e-12);
  EXPECT_NEAR(d.rotors[0].thrust_max_N, 9.9e-4 * 130 * 130, 1e-12);
  // T = c_f omega^2 at omega = 2 pi 130 rad/s gives the same 16.731 N.
  const double omega = 2 * M_PI * 130.0;
  EXPECT_NEAR(d.rotors[0].thrust_coefficient * omega * omega, 16.731, 1e-9);
  EXPECT_NEAR((Wrench(F * d.hover_thrust_N) - d.hover_wrench_B()).norm(), 0.0, 1e-9);
  EXPECT_GE(d.hover_thrust_N.minCoeff(), d.rotors[0].thrust_min_N - 1e-12);
}

}  // namespace
}  // namespace aerowrench
