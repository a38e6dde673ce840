// The facade an FMU adapter (or any host loop) calls at its control rate:
// sensors -> reference -> wrench controller -> allocator -> rotor thrust commands.
#pragma once

#include "aerowrench/controller/allocator.hpp"
#include "aerowrench/controller/controller_factory.hpp"
#include "aerowrench/controller/fault_tolerant_allocator.hpp"
#include "aerowrench/controller/reference.hpp"
#include "aerowrench/design/design.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

namespace aerowrench::controller {

struct ControllerSensors {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB =
      Eigen::Quaterniond::Identity();  // normalised inside; |q| must be in [0.5, 2]
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();
  // Force/torque sensor at the tool tip: the wrench the tool exerts ON the environment, body axes.
  Eigen::Vector3d ft_force_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d ft_torque_B = Eigen::Vector3d::Zero();
};

// A reference supplied by the host (e.g. FMU inputs), used instead of the built-in generator when
// `use` is true.
struct ExternalReference {
  bool use = false;
  Reference reference;
};

struct ControllerCommand {
  RotorVector thrust_cmd_N;  // one entry per rotor of the design, within its thrust limits
  Wrench wrench_cmd_B;       // the wrench the controller asked for, [f_B; tau_B]
  Wrench wrench_alloc_B;     // the wrench the thrusts produce, F u
  bool saturated = false;    // the allocator could not produce wrench_cmd_B exactly
  ActuationState actuation = ActuationState::kFull;  // of the rotors' health (set_rotor_health)
  Reference reference;                               // the reference used at this step
};

struct FlightControllerParams {
  ControllerKind controller = ControllerKind::kPose;
  AllocatorKind allocator = AllocatorKind::kBoundedMinNorm;
  AllocatorParams allocator_params;
  PoseGains pose_gains;
  HybridGains hybrid_gains;
  ReferenceParams reference;
};

class FlightController {
 public:
  // Validates everything up front; throws ControllerError (bad params, naming the parameter) or
  // aerowrench::DesignError (invalid design).
  FlightController(const Design& design, const FlightControllerParams& params);

  // One control step at time t_s with integration step dt_s >= 0 (0: integrators hold).
  // Throws ControllerError naming the input when t_s, dt_s or a sensor value is not finite, dt_s < 0
  // or the quaternion is degenerate; the state is then unchanged. No heap allocation.
  ControllerCommand step(double t_s, double dt_s, const ControllerSensors& sensors,
                         const ExternalReference& external = ExternalReference());
  // The command before any measurement: the reference at t_s taken as the state (zero tracking
  // error, no contact), integrators held. Throws ControllerError like step.
  ControllerCommand step_on_reference(double t_s, const ExternalReference& external = {});
  void reset();  // clears the integrators
  // Per-rotor health in [0, 1] for the following steps (fault_tolerant_allocator.hpp: the model,
  // the degradation priority and the ControllerError naming rotor_health[i]). Starts all 1.
  void set_rotor_health(const RotorVector& health) { allocator_.set_rotor_health(health); }
  const RotorVector& rotor_health() const { return allocator_.rotor_health(); }
  // The whole mutable state (FMI get/set FMU state): the controller's integrators. Setting throws
  // ControllerError when an entry is not finite or beyond its anti-windup limit.
  IntegratorState integrators() const;
  void set_integrators(const IntegratorState& integrators);

  const Design& design() const { return design_; }
  const FlightControllerParams& params() const { return params_; }
  int rotor_count() const { return design_.rotor_count(); }

 private:
  Reference reference_at(double t_s, const ExternalReference& external) const;
  ControllerCommand command_for(const Reference& reference, const VehicleState& state, double dt_s);

  const Design design_;
  const FlightControllerParams params_;
  std::unique_ptr<ReferenceGenerator> reference_;
  std::unique_ptr<WrenchController> controller_;
  FaultTolerantAllocator allocator_;
  AllocationResult allocation_;
};

}  // namespace aerowrench::controller
