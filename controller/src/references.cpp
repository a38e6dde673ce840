// Reference generators (reference.hpp): hover, Park & Kim's contact profile, Tognon's trajectory.
#include "aerowrench/controller/error.hpp"
#include "aerowrench/controller/reference.hpp"
#include "quintic.hpp"

#include <cmath>
#include <string>

namespace aerowrench::controller {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The checks point at the parameter (ControllerError::field): pass the parameter itself.
void require_finite(const double& value, const std::string& name) {
  if (!std::isfinite(value)) throw ControllerError(name, " must be finite", &value);
}
void require_finite(const Eigen::Ref<const Eigen::VectorXd>& value, const std::string& name) {
  for (Eigen::Index i = 0; i < value.size(); ++i) {
    if (!std::isfinite(value[i])) throw ControllerError(name, " must be finite", value.data() + i);
  }
}
Eigen::Quaterniond checked_rotation(const Eigen::Quaterniond& q, const std::string& name) {
  require_finite(q.coeffs(), name);
  if (q.norm() < 1e-6) {
    throw ControllerError(name, " must be a non-zero quaternion", q.coeffs().data(), 4);
  }
  return q.normalized();
}

class HoverReference final : public ReferenceGenerator {
 public:
  explicit HoverReference(const HoverParams& p) {
    require_finite(p.p_W, "reference.hover.p_W");
    ref_.p_W = p.p_W;
    ref_.q_WB = checked_rotation(p.q_WB, "reference.hover.q_WB");
  }
  void evaluate(double, Reference& out) const override { out = ref_; }
  ReferenceKind kind() const override { return ReferenceKind::kHover; }

 private:
  Reference ref_;
};

class ContactProfileReference final : public ReferenceGenerator {
 public:
  explicit ContactProfileReference(const ContactProfileParams& p) : params_(p) {
    require_finite(p.t_ramp_start_s, "reference.contact.t_ramp_start_s");
    require_finite(p.t_ramp_end_s, "reference.contact.t_ramp_end_s");
    if (!(p.t_ramp_end_s > p.t_ramp_start_s)) {
      throw ControllerError(
          "reference.contact.t_ramp_end_s",
          " = " + std::to_string(p.t_ramp_end_s) + " s must be after the ramp start " +
              std::to_string(p.t_ramp_start_s) + " s",
          &p.t_ramp_end_s, 1, &p.t_ramp_start_s, "reference.contact.t_ramp_start_s");
    }
    require_finite(p.final_contact_wrench, "reference.contact.final_contact_wrench");
    require_finite(p.p_W, "reference.contact.p_W");
    hold_.p_W = p.p_W;
    hold_.q_WB = checked_rotation(p.q_WB, "reference.contact.q_WB");
  }
  void evaluate(double t, Reference& out) const override {
    out = hold_;
    const Blend b = quintic_blend(t, params_.t_ramp_start_s, params_.t_ramp_end_s);
    out.contact_wrench_d = b.s * params_.final_contact_wrench;
  }
  ReferenceKind kind() const override { return ReferenceKind::kContactProfile; }

 private:
  const ContactProfileParams params_;
  Reference hold_;
};

class TognonTrajectoryReference final : public ReferenceGenerator {
 public:
  explicit TognonTrajectoryReference(const TognonTrajectoryParams& p) : params_(p) {
    require_finite(p.duration_s, "reference.tognon.duration_s");
    if (!(p.duration_s > 0.0)) {
      throw ControllerError("reference.tognon.duration_s", " must be > 0", &p.duration_s);
    }
    require_finite(p.p_start_W, "reference.tognon.p_start_W");
    require_finite(p.p_final_W, "reference.tognon.p_final_W");
    require_finite(p.azimuth_turns, "reference.tognon.azimuth_turns");
    require_finite(p.polar_cycles, "reference.tognon.polar_cycles");
    require_finite(p.polar_amplitude_rad, "reference.tognon.polar_amplitude_rad");
  }

  void evaluate(double t, Reference& out) const override {
    const Blend b = quintic_blend(t, 0.0, params_.duration_s);
    const Eigen::Vector3d delta = params_.p_final_W - params_.p_start_W;
    out.p_W = params_.p_start_W + b.s * delta;
    out.v_W = b.ds * delta;
    out.a_W = b.dds * delta;

    const double ka = 2.0 * kPi * params_.azimuth_turns;
    const double psi = ka * b.s, dpsi = ka * b.ds, ddpsi = ka * b.dds;
    const double A = params_.polar_amplitude_rad;
    const double kp = 2.0 * kPi * params_.polar_cycles;
    const double c = std::cos(kp * b.s), s = std::sin(kp * b.s);
    const double theta = 0.5 * A * (1.0 - c);
    const double dtheta = 0.5 * A * kp * s * b.ds;
    const double ddtheta = 0.5 * A * kp * (kp * c * b.ds * b.ds + s * b.dds);

    // R_d = R_z(psi) R_y(theta); omega = R_y^T e3 psi' + e2 theta'.
    const Eigen::Vector3d e2 = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d z_in_y(-std::sin(theta), 0.0, std::cos(theta));  // R_y(theta)^T e3
    out.q_WB = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(theta, e2);
    out.omega_B = z_in_y * dpsi + e2 * dtheta;
    out.alpha_B = z_in_y * ddpsi - dtheta * dpsi * e2.cross(z_in_y) + e2 * ddtheta;
    out.contact_wrench_d.setZero();
  }
  ReferenceKind kind() const override { return ReferenceKind::kTognonTrajectory; }

 private:
  const TognonTrajectoryParams params_;
};

}  // namespace

std::unique_ptr<ReferenceGenerator> make_reference(const ReferenceParams& params) {
  switch (params.kind) {
    case ReferenceKind::kHover: return std::make_unique<HoverReference>(params.hover);
    case ReferenceKind::kContactProfile:
      return std::make_unique<ContactProfileReference>(params.contact);
    case ReferenceKind::kTognonTrajectory:
      return std::make_unique<TognonTrajectoryReference>(params.tognon);
  }
  throw ControllerError("unknown reference kind");
}

}  // namespace aerowrench::controller
