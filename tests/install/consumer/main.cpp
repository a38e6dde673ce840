// Allocates the hover wrench of Park & Kim's Table I design with the installed library and checks
// it against the paper's u_h (n = 6: the allocation is unique).
#include <aerowrench/controller/allocator.hpp>
#include <aerowrench/design/allocation_matrix.hpp>

#include <cmath>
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
  const double printed[6] = {9.3109, 5.3271, 7.9202, 9.3109, 5.3271, 7.9202};
  double worst = 0.0;
  for (int i = 0; i < 6; ++i) worst = std::fmax(worst, std::fabs(result.thrust_N[i] - printed[i]));
  const double residual = (result.wrench_B - design.hover_wrench_B()).norm();
  std::printf("hover thrust deviation from Table I: %.2e N, wrench residual %.2e\n", worst,
              residual);
  return worst < 5e-4 && residual < 1e-9 ? 0 : 1;
}
