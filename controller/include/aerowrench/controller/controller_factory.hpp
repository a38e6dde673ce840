// The one factory of the wrench controllers.
#pragma once

#include "aerowrench/controller/hybrid_controller.hpp"
#include "aerowrench/controller/pose_controller.hpp"

#include <memory>

namespace aerowrench::controller {

// Validates the gains of the chosen kind (ControllerError naming the gain).
std::unique_ptr<WrenchController> make_wrench_controller(ControllerKind kind, const Design& design,
                                                         const PoseGains& pose_gains,
                                                         const HybridGains& hybrid_gains);

}  // namespace aerowrench::controller
