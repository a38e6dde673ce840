// Reference generators: the desired pose, its derivatives and the desired contact wrench at time t.
// One interface, one factory.
#pragma once

#include "aerowrench/design/allocation_matrix.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

namespace aerowrench::controller {

struct Reference {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  // desired body-to-world rotation R_d
  Eigen::Vector3d omega_B =
      Eigen::Vector3d::Zero();  // omega_d, in the desired body frame: dR_d/dt = R_d [omega_d]x
  Eigen::Vector3d alpha_B = Eigen::Vector3d::Zero();  // d(omega_d)/dt, in the desired body frame
  // Desired contact wrench exerted on the environment: [f_d in W; tau_d in B] (Park & Kim eq. 26).
  // Only the components selected by S_w are used (hybrid controller).
  Wrench contact_wrench_d = Wrench::Zero();
};

enum class ReferenceKind {
  kHover,            // "hover"
  kContactProfile,   // "park_kim_contact"
  kTognonTrajectory  // "tognon_trajectory"
};
ReferenceKind parse_reference_kind(const std::string& name);  // throws ControllerError
const char* to_string(ReferenceKind kind);

// Constant pose, zero derivatives, zero contact wrench.
struct HoverParams {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
};

// Park & Kim Sec. IV-B: hover until t_ramp_start, quintic ramp of the contact wrench up to
// t_ramp_end, then hold (the paper holds 15-25 s). The pose is held at (p_W, q_WB = R_d = I).
// With the default [45, 0, 0, 0, 0, 0] N the body wrench settles at contact + weight
// = [45, 0, m g, 0, 0, 0] as in the paper.
struct ContactProfileParams {
  double t_ramp_start_s = 5.0;
  double t_ramp_end_s = 15.0;
  Wrench final_contact_wrench = (Wrench() << 45.0, 0.0, 0.0, 0.0, 0.0, 0.0).finished();
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
};

// Tognon Sec. VII: a quintic spline from p_start to p_final over [0, duration], while the body
// z-axis sweeps the unit sphere: R_d = R_z(psi) R_y(theta), psi = 2 pi azimuth_turns s(t),
// theta = polar_amplitude (1 - cos(2 pi polar_cycles s(t))) / 2, s(t) the quintic 0 -> 1 with zero
// velocity and acceleration at both ends (so the vehicle starts and ends at rest). Holds after.
struct TognonTrajectoryParams {
  double duration_s = 40.0;
  Eigen::Vector3d p_start_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_final_W = Eigen::Vector3d(2.0, 1.0, 1.0);
  double azimuth_turns = 4.0;  // revolutions of the z-axis about z_W
  double polar_cycles = 2.0;   // times the z-axis goes from z_W to the polar amplitude and back
  double polar_amplitude_rad =
      3.14159265358979323846 * 0.75;  // 135 deg: far into the lower hemisphere
};

struct ReferenceParams {
  ReferenceKind kind = ReferenceKind::kHover;
  HoverParams hover;
  ContactProfileParams contact;
  TognonTrajectoryParams tognon;
};

class ReferenceGenerator {
 public:
  virtual ~ReferenceGenerator() = default;
  // No heap allocation. Times before 0 give the initial reference.
  virtual void evaluate(double t_s, Reference& out) const = 0;
  virtual ReferenceKind kind() const = 0;
};

// Throws ControllerError naming the parameter (non-finite values, ramp end before start,
// non-positive duration, zero quaternion, ...).
std::unique_ptr<ReferenceGenerator> make_reference(const ReferenceParams& params);

}  // namespace aerowrench::controller
