#include "aerowrench/plant/plant.hpp"

#include "aerowrench/plant/measurement_noise.hpp"
#include "aerowrench/plant/model_errors.hpp"
#include "aerowrench/plant/wall_contact.hpp"
#include "checks.hpp"
#include "ode_library.hpp"
#include "plant_state_checks.hpp"

#include <ode/ode.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>

namespace aerowrench {
namespace {

constexpr double kMaxPhysicsSteps = 9007199254740992.0;  // 2^53: time() stays exact

RotorVector initial_thrust(const Design& design, const InitialState& initial) {
  if (initial.thrust_N.size() > 0) {
    return initial.thrust_N;
  }
  if (design.hover_thrust_N.size() == design.rotor_count()) {
    return design.hover_thrust_N;
  }
  return RotorVector::Zero(design.rotor_count());
}

Eigen::Vector3d to_eigen(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

}  // namespace

struct Plant::Impl {
  OdeLibrary ode;  // first member: ODE stays initialised until every handle below is gone
  Design design;
  PlantParams params;
  AllocationMatrix allocation;
  RotorDynamics rotors;
  RotorFaults faults;
  RotorVector produced_N;  // the rotors' thrust over the last physics step, faults applied
  FtSensor ft_sensor;
  MeasurementNoise noise;
  GaussianRandom random;
  std::optional<Wall> wall;
  double step_s;

  dThreadingImplementationID threading = nullptr;  // per plant: ODE's default one is shared
  dWorldID world = nullptr;
  dBodyID body = nullptr;
  dGeomID tip_geom = nullptr;
  dGeomID wall_geom = nullptr;
  dJointGroupID contact_group = nullptr;
  dJointFeedback feedback{};
  dSurfaceParameters surface{};

  RotorVector command_N;
  DisturbanceParams disturbance;
  std::int64_t step_index = 0;  // whole physics steps taken
  double open_step_s = 0.0;     // time taken of the step under way, in [0, step_s)
  PlantStatus status = PlantStatus::ok;
  std::string error_message;
  Divergence divergence;
  ToolWrench last_tool;  // the last physics step's contact, for the outputs
  bool last_in_contact = false;
  double last_penetration_m = 0.0;
  PlantOutputs outputs;

  Impl(const Design& d, const PlantParams& p)
      : design(d),
        params(p),
        allocation(wrench_about(p.com_offset_B_m) * allocation_matrix(with_direction_errors(
                                                        d, p.rotor_direction_error_rad, p.seed))),
        rotors(d, p.physics_step_s, p.motor_time_constant_s, p.motor_delay_s,
               initial_thrust(d, p.initial), p.motor_model),
        faults(d, p.faults, p.physics_step_s),
        produced_N(rotors.applied_thrust_N()),
        ft_sensor(p.ft_sensor, p.physics_step_s),
        noise(p.noise),
        random(p.seed),
        step_s(p.physics_step_s),
        command_N(initial_thrust(d, p.initial)),
        disturbance(p.disturbance) {
    if (p.wall.enabled) {
      wall.emplace(p.wall, p.initial.p_W);
    }
    create_world();
    faults.apply_thrust(0.0, produced_N);
    update_outputs(produced_N, false, 0.0, ToolWrench{});
  }

  ~Impl() {
    if (contact_group != nullptr) dJointGroupDestroy(contact_group);
    if (tip_geom != nullptr) dGeomDestroy(tip_geom);
    if (wall_geom != nullptr) dGeomDestroy(wall_geom);
    if (world != nullptr) {
      dWorldSetStepThreadingImplementation(world, nullptr, nullptr);
      dWorldDestroy(world);  // destroys the body
    }
    if (threading != nullptr) dThreadingFreeImplementation(threading);
  }

  void create_world() {
    world = dWorldCreate();
    threading = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading),
                                         threading);
    dWorldSetGravity(world, 0.0, 0.0, -design.gravity_mps2);
    // The contact's normal row has its own soft ERP/CFM; this CFM only softens the friction
    // rows, kept tiny so that static friction holds without creep.
    dWorldSetCFM(world, 1e-10);
    body = dBodyCreate(world);
    const Eigen::Matrix3d J = params.inertia_scale * design.inertia_B_kgm2;
    dMass mass;
    dMassSetParameters(&mass, params.mass_scale * design.mass_kg, 0.0, 0.0, 0.0, J(0, 0), J(1, 1),
                       J(2, 2), J(0, 1), J(0, 2), J(1, 2));
    dBodySetMass(body, &mass);
    const InitialState& init = params.initial;
    const Eigen::Quaterniond q = init.q_WB.normalized();
    const dQuaternion q_ode = {q.w(), q.x(), q.y(), q.z()};
    const Eigen::Vector3d omega_W = q * init.omega_B;
    // ODE's body frame is at the true centre of mass, com_offset_B_m from the design's centre.
    const Eigen::Vector3d c_W = q * params.com_offset_B_m;
    const Eigen::Vector3d p_com_W = init.p_W + c_W;
    const Eigen::Vector3d v_com_W = init.v_W + omega_W.cross(c_W);
    dBodySetPosition(body, p_com_W.x(), p_com_W.y(), p_com_W.z());
    dBodySetQuaternion(body, q_ode);
    dBodySetLinearVel(body, v_com_W.x(), v_com_W.y(), v_com_W.z());
    dBodySetAngularVel(body, omega_W.x(), omega_W.y(), omega_W.z());
    contact_group = dJointGroupCreate(0);
    if (params.tool.enabled) {
      tip_geom = dCreateSphere(nullptr, params.tool.tip_radius_m);
      dGeomSetBody(tip_geom, body);
      const Eigen::Vector3d tip = params.tool.tip_offset_B_m - params.com_offset_B_m;
      dGeomSetOffsetPosition(tip_geom, tip.x(), tip.y(), tip.z());
    }
    if (wall) {
      const Eigen::Vector3d& n = wall->normal_W();
      wall_geom = dCreatePlane(nullptr, n.x(), n.y(), n.z(), wall->offset_m());
      const ContactSoftness soft =
          contact_softness(params.wall.stiffness_Npm, params.wall.damping_Nspm, step_s);
      surface.mode = dContactSoftERP | dContactSoftCFM;
      if (params.wall.friction_coefficient > 0.0) {
        surface.mode |= dContactApprox1;
      }
      surface.mu = params.wall.friction_coefficient;
      surface.soft_erp = soft.erp;
      surface.soft_cfm = soft.cfm;
    }
  }

  // The state of the design's centre (com_offset_B_m from ODE's body frame at the centre of mass).
  RigidBodyState true_state() const {
    RigidBodyState s;
    const dReal* q = dBodyGetQuaternion(body);
    s.q_WB = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    const Eigen::Vector3d omega_W = to_eigen(dBodyGetAngularVel(body));
    const Eigen::Vector3d c_W = s.q_WB * params.com_offset_B_m;
    s.p_W = to_eigen(dBodyGetPosition(body)) - c_W;
    s.v_W = to_eigen(dBodyGetLinearVel(body)) - omega_W.cross(c_W);
    s.omega_B = s.q_WB.conjugate() * omega_W;
    return s;
  }

  void update_outputs(const RotorVector& applied_N, bool in_contact, double penetration_m,
                      const ToolWrench& tool) {
    outputs.truth = true_state();
    outputs.measured = noise.measure(outputs.truth, random);
    outputs.ft_force_B_N = ft_sensor.force_B_N();
    outputs.ft_torque_B_Nm = ft_sensor.torque_B_Nm();
    outputs.ft_true_force_B_N = tool.force_B_N;
    outputs.ft_true_torque_B_Nm = tool.torque_B_Nm;
    const double t_s = static_cast<double>(step_index) * step_s + open_step_s;
    outputs.thrust_N = rotors.thrust_N();
    faults.apply_thrust(t_s, outputs.thrust_N);
    outputs.rotor_speed_radps = rotors.rotor_speed_radps();
    faults.apply_speed(t_s, outputs.thrust_N, outputs.rotor_speed_radps);
    faults.health(t_s, outputs.rotor_health);
    const Wrench w = allocation * applied_N;
    outputs.body_force_B_N = w.head<3>();
    outputs.body_torque_B_Nm = w.tail<3>();
    outputs.tip_position_W_m = outputs.truth.p_W + outputs.truth.q_WB * params.tool.tip_offset_B_m;
    outputs.in_contact = in_contact;
    outputs.penetration_m = penetration_m;
  }

  // `limit` is the DivergenceLimits field exceeded, `name` its name (both null for a
  // non-finite state).
  void fail(const std::string& reason, double DivergenceLimits::*limit = nullptr,
            const char* name = nullptr) {
    status = PlantStatus::diverged;
    divergence = Divergence{step_index * step_s, reason, limit};
    error_message = "plant diverged at t = " + number_text(divergence.t_s) + " s: " + reason +
                    (name != nullptr ? std::string(" ") + name : std::string());
  }

  void check_divergence(double contact_force_N, double penetration_m) {
    const RigidBodyState s = true_state();
    const DivergenceLimits& limits = params.limits;
    using L = DivergenceLimits;
    if (!(s.p_W.allFinite() && s.v_W.allFinite() && s.q_WB.coeffs().allFinite() &&
          s.omega_B.allFinite() && std::isfinite(contact_force_N))) {
      fail("the state is not finite (NaN or Inf)");
    } else if ((s.p_W - params.initial.p_W).norm() > limits.max_distance_m) {
      fail("the body is far away: |p_W - p0| = " +
               number_text((s.p_W - params.initial.p_W).norm()) + " m >",
           &L::max_distance_m, "limits.max_distance_m");
    } else if (s.v_W.norm() > limits.max_speed_mps) {
      fail("|v_W| = " + number_text(s.v_W.norm()) + " m/s >", &L::max_speed_mps,
           "limits.max_speed_mps");
    } else if (s.omega_B.norm() > limits.max_angular_speed_radps) {
      fail("|omega| = " + number_text(s.omega_B.norm()) + " rad/s >", &L::max_angular_speed_radps,
           "limits.max_angular_speed_radps");
    } else if (contact_force_N > limits.max_contact_force_N) {
      fail("contact explosion: contact force " + number_text(contact_force_N) + " N >",
           &L::max_contact_force_N, "limits.max_contact_force_N");
    } else if (penetration_m > limits.max_penetration_m) {
      fail("contact explosion: tool tip penetration " + number_text(penetration_m) + " m >",
           &L::max_penetration_m, "limits.max_penetration_m");
    }
  }

  // dt_s of a physics step (all of it, or a part): rotors, rotor wrench, disturbance,
  // contact, dWorldStep, F/T sensor. ends_step: the part reaches the next grid point.
  void step_part(double dt_s, bool ends_step) {
    const double t_s = static_cast<double>(step_index) * step_s + open_step_s;
    produced_N = rotors.step(command_N, dt_s, ends_step);
    faults.apply_thrust(t_s, produced_N);
    const Wrench w = allocation * produced_N;
    dBodyAddRelForce(body, w[0], w[1], w[2]);
    dBodyAddRelTorque(body, w[3], w[4], w[5]);
    if (t_s >= disturbance.start_s && t_s < disturbance.end_s) {
      const Eigen::Vector3d& f = disturbance.force_W_N;
      const Eigen::Vector3d r = disturbance.point_B_m - params.com_offset_B_m;
      dBodyAddForceAtRelPos(body, f.x(), f.y(), f.z(), r.x(), r.y(), r.z());
    }
    dContactGeom contact_geom{};
    const int contacts = (tip_geom != nullptr && wall_geom != nullptr)
                             ? dCollide(tip_geom, wall_geom, 1, &contact_geom, sizeof(dContactGeom))
                             : 0;
    RigidBodyState before;
    if (contacts > 0) {
      before = true_state();
      dContact contact{};
      contact.surface = surface;
      contact.geom = contact_geom;
      dJointID joint = dJointCreateContact(world, contact_group, &contact);
      dJointAttach(joint, body, nullptr);
      dJointSetFeedback(joint, &feedback);
    }
    try {
      dWorldStep(world, dt_s);
    } catch (const OdeComplaint& complaint) {  // the body may be half stepped: stop here
      dJointGroupEmpty(contact_group);
      fail(complaint.what());
      return;
    }
    ToolWrench tool;
    double contact_force_N = 0.0;
    if (contacts > 0) {
      const Eigen::Vector3d force_on_drone_W = to_eigen(feedback.f1);
      contact_force_N = force_on_drone_W.norm();
      tool = tool_wrench_B(before.q_WB, before.p_W, to_eigen(contact_geom.pos), force_on_drone_W);
      dJointGroupEmpty(contact_group);
    }
    ft_sensor.update(tool.force_B_N, tool.torque_B_Nm, random, dt_s);
    if (ends_step) {
      ++step_index;
      open_step_s = 0.0;
    } else {
      open_step_s += dt_s;
    }
    last_tool = tool;
    last_in_contact = contacts > 0;
    last_penetration_m = contacts > 0 ? contact_geom.depth : 0.0;
    check_divergence(contact_force_N, last_penetration_m);
  }
};

Plant::Plant(const Design& design, const PlantParams& params) {
  validate_plant_params(design, params);
  impl_ = std::make_unique<Impl>(design, params);
}

Plant::~Plant() = default;
Plant::Plant(Plant&&) noexcept = default;
Plant& Plant::operator=(Plant&&) noexcept = default;

void Plant::set_thrust_commands(const RotorVector& command_N) {
  if (command_N.size() != rotor_count()) {
    throw PlantError("thrust commands: " + std::to_string(command_N.size()) +
                     " entries for a design with " + std::to_string(rotor_count()) + " rotors");
  }
  for (int i = 0; i < command_N.size(); ++i) {
    if (!std::isfinite(command_N[i])) {
      throw PlantError("thrust command " + std::to_string(i + 1) + " is not finite");
    }
  }
  impl_->command_N = command_N;
}

void Plant::set_disturbance(const DisturbanceParams& disturbance) {
  require_finite(disturbance.force_W_N, "disturbance.force_W_N");
  require_finite(disturbance.point_B_m, "disturbance.point_B_m");
  if (!(std::isfinite(disturbance.start_s) && std::isfinite(disturbance.end_s))) {
    throw PlantError("disturbance.start_s and disturbance.end_s must be finite");
  }
  impl_->disturbance = disturbance;
}

PlantStatus Plant::advance_by(double h_s) {
  Impl& p = *impl_;
  if (!(h_s >= 0.0) || !std::isfinite(h_s)) {
    throw PlantError("advance_by: step " + number_text(h_s) + " s is not finite and >= 0");
  }
  const double steps = h_s / p.step_s;
  if (!(steps + 1.0 <= kMaxPhysicsSteps - static_cast<double>(p.step_index))) {
    throw PlantError("a step of " + number_text(h_s) + " s is " + number_text(steps) +
                     " physics steps of " + number_text(p.step_s) + " s, more than the " +
                     number_text(kMaxPhysicsSteps) + " the plant counts");
  }
  const double tolerance_s = 1e-6 * p.step_s;
  if (p.status != PlantStatus::ok || h_s <= tolerance_s) {
    return p.status;
  }
  OdeLibrary::prepare_thread();
  double remaining_s = h_s;
  if (p.open_step_s > 0.0) {  // finish the step under way, or take a further part of it
    const double room_s = p.step_s - p.open_step_s;
    const bool ends_step = remaining_s >= room_s - tolerance_s;
    p.step_part(ends_step ? room_s : remaining_s, ends_step);
    remaining_s = ends_step ? std::max(0.0, remaining_s - room_s) : 0.0;
  }
  const auto whole = static_cast<std::int64_t>(std::floor(remaining_s / p.step_s + 1e-6));
  const double rest_s = remaining_s - static_cast<double>(whole) * p.step_s;
  for (std::int64_t k = 0; k < whole && p.status == PlantStatus::ok; ++k) {
    p.step_part(p.step_s, true);
  }
  if (rest_s > tolerance_s && p.status == PlantStatus::ok) {
    p.step_part(rest_s, false);
  }
  p.update_outputs(p.produced_N, p.last_in_contact, p.last_penetration_m, p.last_tool);
  return p.status;
}

PlantStatus Plant::advance_to(double t_s) {
  if (!std::isfinite(t_s)) {
    throw PlantError("advance_to: time " + number_text(t_s) + " is not finite");
  }
  return advance_by(std::max(0.0, t_s - time()));
}

double Plant::time() const {
  return static_cast<double>(impl_->step_index) * impl_->step_s + impl_->open_step_s;
}
PlantStatus Plant::status() const { return impl_->status; }
const std::string& Plant::error_message() const { return impl_->error_message; }
const Divergence& Plant::divergence() const { return impl_->divergence; }
const double* Plant::exceeded_limit() const {
  const Divergence& d = impl_->divergence;
  return d.limit != nullptr ? &(impl_->params.limits.*d.limit) : nullptr;
}
const PlantOutputs& Plant::outputs() const { return impl_->outputs; }
int Plant::rotor_count() const { return impl_->design.rotor_count(); }
double Plant::motor_delay_s() const { return impl_->rotors.delay_s(); }
const PlantParams& Plant::params() const { return impl_->params; }
const Design& Plant::design() const { return impl_->design; }

PlantState Plant::save_state() const {
  const Impl& p = *impl_;
  PlantState s;
  s.step_index = p.step_index;
  s.open_step_s = p.open_step_s;
  std::memcpy(s.body_p_W, dBodyGetPosition(p.body), sizeof(s.body_p_W));
  std::memcpy(s.body_q_WB, dBodyGetQuaternion(p.body), sizeof(s.body_q_WB));
  std::memcpy(s.body_v_W, dBodyGetLinearVel(p.body), sizeof(s.body_v_W));
  std::memcpy(s.body_omega_W, dBodyGetAngularVel(p.body), sizeof(s.body_omega_W));
  s.rotors = p.rotors.state();
  s.command_N = p.command_N;
  s.ft_sensor = p.ft_sensor.state();
  s.random = p.random.state();
  s.disturbance = p.disturbance;
  s.status = p.status;
  s.error_message = p.error_message;
  s.divergence = p.divergence;
  s.outputs = p.outputs;
  return s;
}

void Plant::restore_state(const PlantState& s) {
  Impl& p = *impl_;
  if (s.command_N.size() != rotor_count()) {
    throw PlantError("restore_state: the snapshot has " + std::to_string(s.command_N.size()) +
                     " rotors, this plant " + std::to_string(rotor_count()));
  }
  if (s.outputs.rotor_health.size() != rotor_count()) {
    throw PlantError(
        "restore_state: the snapshot has " + std::to_string(s.outputs.rotor_health.size()) +
        " rotor health values, this plant " + std::to_string(rotor_count()) + " rotors");
  }
  if (!(s.open_step_s >= 0.0 && s.open_step_s < p.step_s) || s.step_index < 0) {
    throw PlantError("restore_state: the snapshot's time (step " + std::to_string(s.step_index) +
                     " + " + number_text(s.open_step_s) + " s) is not a time of this plant");
  }
  check_plant_state(s);  // before ODE sees a quaternion it would abort on
  p.rotors.set_state(s.rotors);
  p.step_index = s.step_index;
  p.open_step_s = s.open_step_s;
  dBodySetPosition(p.body, s.body_p_W[0], s.body_p_W[1], s.body_p_W[2]);
  dBodySetQuaternion(p.body, s.body_q_WB);  // normalises and marks the tip geometry moved
  // Put back the exact quaternion and its rotation matrix: renormalising could change the last
  // bit, and bit-for-bit resumption is the contract.
  dReal* q = const_cast<dReal*>(dBodyGetQuaternion(p.body));
  std::memcpy(q, s.body_q_WB, sizeof(s.body_q_WB));
  dQtoR(q, const_cast<dReal*>(dBodyGetRotation(p.body)));
  dBodySetLinearVel(p.body, s.body_v_W[0], s.body_v_W[1], s.body_v_W[2]);
  dBodySetAngularVel(p.body, s.body_omega_W[0], s.body_omega_W[1], s.body_omega_W[2]);
  p.command_N = s.command_N;
  p.ft_sensor.set_state(s.ft_sensor);
  p.random.set_state(s.random);
  p.disturbance = s.disturbance;
  p.status = s.status;
  p.error_message = s.error_message;
  p.divergence = s.divergence;
  p.outputs = s.outputs;
  p.last_tool.force_B_N = s.outputs.ft_true_force_B_N;
  p.last_tool.torque_B_Nm = s.outputs.ft_true_torque_B_Nm;
  p.last_in_contact = s.outputs.in_contact;
  p.last_penetration_m = s.outputs.penetration_m;
}

}  // namespace aerowrench
