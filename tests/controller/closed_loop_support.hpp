// Closed-loop test helpers: the rigid body of a design and the controller's sensors read from it.
#pragma once

#include "aerowrench/controller/flight_controller.hpp"
#include "rigid_body.hpp"

namespace aerowrench::controller::test {

inline RigidBody body_of(const Design& d) {
  RigidBody b;
  b.mass = d.mass_kg;
  b.gravity = d.gravity_mps2;
  b.inertia = d.inertia_B_kgm2;
  return b;
}

// Exact pose and twist, no contact wrench.
inline ControllerSensors sense(const BodyState& s) {
  ControllerSensors c;
  c.p_W = s.p_W;
  c.v_W = s.v_W;
  c.q_WB = s.q_WB;
  c.omega_B = s.omega_B;
  return c;
}

}  // namespace aerowrench::controller::test
