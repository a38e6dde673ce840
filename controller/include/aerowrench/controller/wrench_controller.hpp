// The controllers that turn (reference, measured state) into a desired body wrench
// w = [f_B; tau_B]. One interface, one factory.
#pragma once

#include "aerowrench/controller/reference.hpp"
#include "aerowrench/controller/vehicle_state.hpp"
#include "aerowrench/design/allocation_matrix.hpp"

#include <string>

namespace aerowrench::controller {

enum class ControllerKind {
  kPose,   // "pose": Tognon eq. 18
  kHybrid  // "hybrid": Park & Kim eqs. 25-29
};
ControllerKind parse_controller_kind(const std::string& name);  // throws ControllerError
const char* to_string(ControllerKind kind);

// The integrators of a controller as one flat vector (pose: [int e_p; int e_R], hybrid:
// [int e_f; int e_m]), e.g. for FMI get/set FMU state.
using IntegratorState = Eigen::Matrix<double, 6, 1>;

class WrenchController {
 public:
  virtual ~WrenchController() = default;
  // Advances the integrators by dt_s (>= 0) and returns the desired body wrench. No heap allocation.
  virtual Wrench update(const Reference& ref, const VehicleState& state, double dt_s) = 0;
  virtual void reset() = 0;  // clears the integrators
  virtual IntegratorState integrators() const = 0;
  virtual void set_integrators(const IntegratorState& integrators) = 0;
  virtual ControllerKind kind() const = 0;
};

}  // namespace aerowrench::controller
