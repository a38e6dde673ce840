#include "aerowrench/controller/controller_factory.hpp"

#include "aerowrench/controller/error.hpp"

namespace aerowrench::controller {

std::unique_ptr<WrenchController> make_wrench_controller(ControllerKind kind, const Design& design,
                                                         const PoseGains& pose_gains,
                                                         const HybridGains& hybrid_gains) {
  switch (kind) {
    case ControllerKind::kPose: return std::make_unique<PoseController>(design, pose_gains);
    case ControllerKind::kHybrid: return std::make_unique<HybridController>(design, hybrid_gains);
  }
  throw ControllerError("unknown controller kind");
}

}  // namespace aerowrench::controller
