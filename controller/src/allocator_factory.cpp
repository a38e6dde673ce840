#include "aerowrench/controller/error.hpp"
#include "allocators.hpp"

namespace aerowrench::controller {

std::unique_ptr<Allocator> make_allocator(const Design& design, AllocatorKind kind,
                                          const AllocatorParams& params) {
  switch (kind) {
    case AllocatorKind::kPseudoInverse: return std::make_unique<PseudoInverseAllocator>(design);
    case AllocatorKind::kNullSpaceShift: return std::make_unique<NullSpaceShiftAllocator>(design);
    case AllocatorKind::kBoundedMinNorm:
      return std::make_unique<BoundedMinNormAllocator>(design, params);
    case AllocatorKind::kWeightedLeastSquares:
      return std::make_unique<WeightedLeastSquaresAllocator>(design, params);
  }
  throw ControllerError("unknown allocator kind");
}

}  // namespace aerowrench::controller
