// Stability margins of the loop through the controller/plant interface, predicted from the
// linearisation of the closed loop at hover (controller + allocation + rigid body).
//
// The loop is cut where the thrust commands enter the rotors. With the same first-order lag
// 1 / (1 + tau s) and the same pure delay e^{-s T} on every rotor, the rotor-level loop
// u_cmd = K (sI - A)^-1 B F u_applied has the same non-zero eigenvalues as the wrench-level loop
// L(s) = F K (sI - A)^-1 B (6 x 6, eig(XY) = eig(YX)), so the margins are computed on L:
//   delay margin: smallest T > 0 with det(I - e^{-jwT} L(jw) g(jw)) = 0, i.e. an eigenvalue
//     lambda of L g on the unit circle, T = arg(lambda) mod 2 pi / w   (g: the nominal lag);
//   lag margin: smallest tau > 0 with an eigenvalue lambda of L(jw) e^{-jw T0} equal to
//     1 + j w tau, i.e. Re lambda = 1, tau = Im lambda / w               (T0: the nominal delay).
// Both are found on a logarithmic frequency grid (a crossing is where the count of eigenvalues
// outside |lambda| = 1, resp. right of Re lambda = 1, changes) refined by bisection.
// Per loop (one wrench channel cut, the other five closed: L_j = L_jj + L_jo (I - L_oo)^-1 L_oj)
// the phase margin arg L_j at |L_j| = 1 and its delay margin PM / w_c, and the gain margins
// 1 / |L_j| where L_j is real and positive (upper: the smallest above 1, lower: the largest
// below 1, which the integral action creates).
//
// A lag on the rotor angular velocity and a lag on the thrust give the same small-signal lag: with
// T = c_f w^2, dT = 2 c_f w0 dw, so tau dw' = dw_cmd - dw is tau dT' = dT_cmd - dT. Likewise for a
// delay. The margins hold for either motor model to first order about hover.
//
// Limits: small signals about hover (no saturation: a thrust bound active at hover is seen only
// through the allocator's local Jacobian), the pose controller in free flight (no contact),
// identical lag and delay on every rotor, continuous time (the 1 kHz sampling and the zero-order
// hold add about one step of delay).
#pragma once

#include "aerowrench/controller/flight_controller.hpp"
#include "aerowrench/design/design.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace aerowrench::controller {

// z' = A z + B w_applied, w_cmd = C z: the loop cut at the interface, in any units.
struct InterfaceLoop {
  Eigen::MatrixXd A;
  Eigen::MatrixXd B;                  // states x channels
  Eigen::MatrixXd C;                  // channels x states
  std::vector<std::string> channels;  // one name per channel
  std::vector<std::string> loops;     // which loop a channel closes, e.g. "attitude"
};

// The pose controller (with its allocator) at hover at p = 0 with attitude q_WB, linearised by
// central differences of FlightController::step; the rigid body linearised in closed form:
// states [dp_W, dv_W, dtheta_B, domega_B, integrators], R = R0 exp([dtheta]x), channels the
// body wrench [f_B; tau_B] (loops "position", "attitude"). Integrators the wrench does not
// depend on (zero gain or zero integral limit) are left out. Throws ControllerError for the
// hybrid controller (it needs a contact model) or a controller that does not hover there.
InterfaceLoop linearise_hover(const Design& design, const FlightControllerParams& params,
                              const Eigen::Quaterniond& q_WB = Eigen::Quaterniond::Identity());

struct MarginOptions {
  double motor_time_constant_s = 0.0;  // lag in the loop while the delay margin is computed
  double delay_s = 0.0;                // delay in the loop while the lag margin is computed
  double omega_min_radps = 1e-3;       // frequency grid
  double omega_max_radps = 1e4;
  int grid_points = 4000;
};
void validate(const MarginOptions& options);  // ControllerError naming the option

struct LoopMargins {
  std::string channel;
  std::string loop;
  double crossover_radps = 0.0;  // where |L_j| = 1 with the smallest phase margin (NaN if none)
  double phase_margin_rad = 0.0;
  double delay_margin_s = 0.0;     // phase_margin / crossover (infinity without crossover)
  double gain_margin_upper = 0.0;  // infinity if no gain above 1 destabilises
  double gain_margin_lower = 0.0;  // 0 if no gain below 1 destabilises
};

struct StabilityMargins {
  bool stable = false;  // with the nominal lag and delay of the options
  // All margins are 0 when the loop is unstable with the nominal lag and delay.
  double delay_margin_s = 0.0;  // infinity if no delay destabilises
  double delay_crossover_radps = 0.0;
  std::string delay_limiting_channel;  // the channel taking most part in the critical mode
  double lag_margin_s = 0.0;           // infinity if no time constant destabilises
  double lag_crossover_radps = 0.0;
  std::string lag_limiting_channel;
  std::vector<LoopMargins> loops;  // one per channel
};

StabilityMargins interface_margins(const InterfaceLoop& loop, const MarginOptions& options = {});

// linearise_hover then interface_margins.
StabilityMargins stability_margins(const Design& design, const FlightControllerParams& params,
                                   const MarginOptions& options = {});

}  // namespace aerowrench::controller
