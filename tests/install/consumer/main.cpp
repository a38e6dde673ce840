// Allocates a design's hover wrench with the installed controller library.
#include <aerowrench/controller/allocator.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer DESIGN.json\n");
    return 2;
  }
  const aerowrench::Design design = aerowrench::read_design(argv[1]);
  auto allocator = aerowrench::controller::make_allocator(
      design, aerowrench::controller::AllocatorKind::kBoundedMinNorm);
  aerowrench::controller::AllocationResult result;
  allocator->allocate(design.hover_wrench_B(), result);
  std::printf("hover thrust [N]:");
  for (int i = 0; i < design.rotor_count(); ++i) std::printf(" %.2f", result.thrust_N[i]);
  std::printf("\n");
  return (result.wrench_B - design.hover_wrench_B()).norm() < 1e-9 ? 0 : 1;
}
