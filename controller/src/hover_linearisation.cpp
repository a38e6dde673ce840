// linearise_hover (stability_margins.hpp): the pose controller and its allocator by central
// differences of FlightController::step, the rigid body in closed form:
//   dp' = dv,  dv' = R0 (df_B - [f_B0]x dtheta) / m,  dtheta' = domega,  domega' = J^-1 dtau_B,
// with f_B0 = R0^T m g e3 the hover force (R = R0 exp([dtheta]x): d(R f_B) = R0 (df_B + dtheta x
// f_B0)); the gyroscopic term omega x J omega is of second order at omega = 0.
#include "aerowrench/controller/error.hpp"
#include "aerowrench/controller/stability_margins.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <string>
#include <vector>

namespace aerowrench::controller {
namespace {

constexpr int kPlantStates = 12;
constexpr int kIntegrators = 6;
constexpr double kStep = 1e-6;  // central-difference step (m, m/s, rad, rad/s, m s, rad s)

struct HoverPoint {
  FlightController& controller;
  ExternalReference reference;
  Eigen::Quaterniond q0_WB;
  AllocationMatrix F;

  ControllerSensors sensors(const Eigen::Matrix<double, kPlantStates, 1>& x) const {
    ControllerSensors s;
    s.p_W = x.segment<3>(0);
    s.v_W = x.segment<3>(3);
    const Eigen::Vector3d dtheta = x.segment<3>(6);
    const double angle = dtheta.norm();
    const Eigen::Quaterniond dq = angle > 0.0
                                      ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, dtheta / angle))
                                      : Eigen::Quaterniond::Identity();
    s.q_WB = q0_WB * dq;
    s.omega_B = x.segment<3>(9);
    return s;
  }
  // The commanded wrench F u_cmd at plant state x and integrators xi (integrators held).
  Wrench wrench(const Eigen::Matrix<double, kPlantStates, 1>& x, const IntegratorState& xi) {
    controller.set_integrators(xi);
    return F * controller.step(0.0, 0.0, sensors(x), reference).thrust_cmd_N;
  }
  // d xi / dt at plant state x: one step of 1 s from xi = 0.
  IntegratorState integrator_rate(const Eigen::Matrix<double, kPlantStates, 1>& x) {
    controller.set_integrators(IntegratorState::Zero());
    controller.step(0.0, 1.0, sensors(x), reference);
    return controller.integrators();
  }
};

}  // namespace

InterfaceLoop linearise_hover(const Design& design, const FlightControllerParams& params,
                              const Eigen::Quaterniond& q_WB) {
  if (params.controller != ControllerKind::kPose) {
    throw ControllerError(std::string("the margin tool linearises the pose controller in free "
                                      "flight; controller '") +
                          to_string(params.controller) + "' needs a contact model");
  }
  if (!q_WB.coeffs().allFinite() || std::abs(q_WB.norm() - 1.0) > 1e-6)
    throw ControllerError("hover attitude q_WB must be a finite unit quaternion");
  FlightController controller(design, params);
  HoverPoint hover{controller, {}, q_WB, allocation_matrix(design)};
  hover.reference.use = true;
  hover.reference.reference.q_WB = q_WB;

  const Eigen::Matrix3d R0 = q_WB.toRotationMatrix();
  const double m = design.mass_kg;
  const Eigen::Vector3d f_B0 = R0.transpose() * Eigen::Vector3d(0.0, 0.0, m * design.gravity_mps2);
  using State = Eigen::Matrix<double, kPlantStates, 1>;
  const State x0 = State::Zero();
  const IntegratorState xi0 = IntegratorState::Zero();
  controller.set_integrators(xi0);
  const ControllerCommand at_hover = controller.step(0.0, 0.0, hover.sensors(x0), hover.reference);
  Wrench hover_wrench;
  hover_wrench << f_B0, Eigen::Vector3d::Zero();
  if (at_hover.saturated || !(hover.F * at_hover.thrust_cmd_N).isApprox(hover_wrench, 1e-6)) {
    throw ControllerError(
        "the design cannot hover at this attitude without saturating: the thrusts produce f_B = [" +
        std::to_string(at_hover.wrench_alloc_B(0)) + ", " +
        std::to_string(at_hover.wrench_alloc_B(1)) + ", " +
        std::to_string(at_hover.wrench_alloc_B(2)) + "] N for a hover force of " +
        std::to_string(f_B0.norm()) + " N");
  }

  Eigen::Matrix<double, 6, kPlantStates> K_x;
  Eigen::Matrix<double, kIntegrators, kPlantStates> E;  // xi' = E x
  for (int j = 0; j < kPlantStates; ++j) {
    const State h = State::Unit(j) * kStep;
    K_x.col(j) = (hover.wrench(x0 + h, xi0) - hover.wrench(x0 - h, xi0)) / (2.0 * kStep);
    E.col(j) = (hover.integrator_rate(x0 + h) - hover.integrator_rate(x0 - h)) / (2.0 * kStep);
  }
  // An integrator whose anti-windup limit is 0 is held at 0: it is not a state of the loop.
  IntegratorState limit;
  limit << params.pose_gains.integral_limit_position, params.pose_gains.integral_limit_attitude;
  std::vector<int> live;  // integrators the wrench depends on
  Eigen::Matrix<double, 6, kIntegrators> K_xi = Eigen::Matrix<double, 6, kIntegrators>::Zero();
  for (int j = 0; j < kIntegrators; ++j) {
    if (!(limit[j] > 0.0)) continue;
    const double step = std::min(kStep, limit[j]);
    const IntegratorState h = IntegratorState::Unit(j) * step;
    K_xi.col(j) = (hover.wrench(x0, xi0 + h) - hover.wrench(x0, xi0 - h)) / (2.0 * step);
    if (K_xi.col(j).norm() > 1e-9) live.push_back(j);
  }

  const int nz = kPlantStates + static_cast<int>(live.size());
  InterfaceLoop loop;
  loop.A = Eigen::MatrixXd::Zero(nz, nz);
  loop.B = Eigen::MatrixXd::Zero(nz, 6);
  loop.C = Eigen::MatrixXd::Zero(6, nz);
  loop.A.block<3, 3>(0, 3).setIdentity();
  Eigen::Matrix3d f_cross;
  f_cross << 0.0, -f_B0.z(), f_B0.y(), f_B0.z(), 0.0, -f_B0.x(), -f_B0.y(), f_B0.x(), 0.0;
  loop.A.block<3, 3>(3, 6) = -R0 * f_cross / m;
  loop.A.block<3, 3>(6, 9).setIdentity();
  loop.B.block<3, 3>(3, 0) = R0 / m;
  loop.B.block<3, 3>(9, 3) = design.inertia_B_kgm2.inverse();
  loop.C.leftCols<kPlantStates>() = K_x;
  for (size_t k = 0; k < live.size(); ++k) {
    loop.A.block<1, kPlantStates>(kPlantStates + k, 0) = E.row(live[k]);
    loop.C.col(kPlantStates + k) = K_xi.col(live[k]);
  }
  loop.channels = {"f_B[1]", "f_B[2]", "f_B[3]", "tau_B[1]", "tau_B[2]", "tau_B[3]"};
  loop.loops = {"position", "position", "position", "attitude", "attitude", "attitude"};
  return loop;
}

}  // namespace aerowrench::controller
