// Test-only rigid body (independent of plant/): Newton-Euler with body wrench and an optional
// state-dependent external force at a body point, RK4 with the inputs held over the step.
#pragma once

#include <Eigen/Geometry>
#include <functional>

namespace aerowrench::controller::test {

struct BodyState {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();
};

struct RigidBody {
  double mass = 1.0;
  double gravity = 9.81;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();
  Eigen::Vector3d contact_point_B = Eigen::Vector3d::Zero();
  // Force on the body (world axes) at contact_point_B, as a function of the state.
  std::function<Eigen::Vector3d(const BodyState&)> contact_force_W;

  struct Derivative {
    Eigen::Vector3d dp, dv;
    Eigen::Vector4d dq;  // (w, x, y, z)
    Eigen::Vector3d domega;
  };

  Derivative derivative(const BodyState& s, const Eigen::Matrix<double, 6, 1>& w_B) const {
    const Eigen::Matrix3d R = s.q_WB.normalized().toRotationMatrix();
    Eigen::Vector3d f_W = R * w_B.head<3>() - mass * gravity * Eigen::Vector3d::UnitZ();
    Eigen::Vector3d tau_B = w_B.tail<3>();
    if (contact_force_W) {
      const Eigen::Vector3d fc_W = contact_force_W(s);
      f_W += fc_W;
      tau_B += contact_point_B.cross(R.transpose() * fc_W);
    }
    Derivative d;
    d.dp = s.v_W;
    d.dv = f_W / mass;
    const Eigen::Quaterniond q_dot =
        s.q_WB *
        Eigen::Quaterniond(0.0, 0.5 * s.omega_B.x(), 0.5 * s.omega_B.y(), 0.5 * s.omega_B.z());
    d.dq << q_dot.w(), q_dot.x(), q_dot.y(), q_dot.z();
    d.domega = inertia.ldlt().solve(tau_B - s.omega_B.cross(inertia * s.omega_B));
    return d;
  }

  static BodyState advance(const BodyState& s, const Derivative& d, double h) {
    BodyState r;
    r.p_W = s.p_W + h * d.dp;
    r.v_W = s.v_W + h * d.dv;
    r.q_WB = Eigen::Quaterniond(s.q_WB.w() + h * d.dq[0], s.q_WB.x() + h * d.dq[1],
                                s.q_WB.y() + h * d.dq[2], s.q_WB.z() + h * d.dq[3]);
    r.omega_B = s.omega_B + h * d.domega;
    return r;
  }

  BodyState step(const BodyState& s, const Eigen::Matrix<double, 6, 1>& w_B, double h) const {
    const Derivative k1 = derivative(s, w_B);
    const Derivative k2 = derivative(advance(s, k1, h / 2), w_B);
    const Derivative k3 = derivative(advance(s, k2, h / 2), w_B);
    const Derivative k4 = derivative(advance(s, k3, h), w_B);
    Derivative k;
    k.dp = (k1.dp + 2 * k2.dp + 2 * k3.dp + k4.dp) / 6;
    k.dv = (k1.dv + 2 * k2.dv + 2 * k3.dv + k4.dv) / 6;
    k.dq = (k1.dq + 2 * k2.dq + 2 * k3.dq + k4.dq) / 6;
    k.domega = (k1.domega + 2 * k2.domega + 2 * k3.domega + k4.domega) / 6;
    BodyState r = advance(s, k, h);
    r.q_WB.normalize();
    return r;
  }
};

}  // namespace aerowrench::controller::test
