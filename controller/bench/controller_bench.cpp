// Google Benchmark: ns per call of each allocator (wrenches inside AW, and outside for the
// fallback), each wrench controller and the full FlightController step, for n = 6, 7, 8.
#include "aerowrench/controller/flight_controller.hpp"
#include "test_support.hpp"

#include <benchmark/benchmark.h>
#include <vector>

namespace aerowrench::controller {
namespace {

Design design_for(int n) {
  if (n == 6) return test::park_kim();
  if (n == 7) return test::tognon_n7();
  return test::random_omniplus(
      n, 3);  // seed 3: cond(F) = 8.3, hover inside AW (seed 1: 12.8, it cannot hover)
}

// 256 wrenches F u with u uniform in the thrust box (inside AW), or 3x beyond all-rotors force.
std::vector<Wrench> wrenches(const Design& d, bool inside) {
  std::mt19937 rng(42);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::MatrixXd F = allocation_matrix(d);
  std::vector<Wrench> out;
  for (int i = 0; i < 256; ++i) {
    if (inside) {
      out.push_back(Wrench(F * test::random_thrusts(d, rng)));
    } else {
      Wrench w;
      for (int k = 0; k < 6; ++k) w[k] = normal(rng);
      w.head<3>() *= 3.0 * d.thrust_max_N().sum() / w.head<3>().norm();
      out.push_back(w);
    }
  }
  return out;
}

void allocate(benchmark::State& state, AllocatorKind kind, bool inside) {
  const Design d = design_for(static_cast<int>(state.range(0)));
  auto alloc = make_allocator(d, kind);
  const std::vector<Wrench> ws = wrenches(d, inside);
  AllocationResult r;
  std::size_t i = 0;
  for (auto _ : state) {
    alloc->allocate(ws[i++ & 255], r);
    benchmark::DoNotOptimize(r.thrust_N.data());
  }
}

void BM_PseudoInverse(benchmark::State& s) { allocate(s, AllocatorKind::kPseudoInverse, true); }
void BM_NullSpaceShift(benchmark::State& s) { allocate(s, AllocatorKind::kNullSpaceShift, true); }
void BM_BoundedMinNorm(benchmark::State& s) { allocate(s, AllocatorKind::kBoundedMinNorm, true); }
void BM_BoundedMinNormOutsideAW(benchmark::State& s) {
  allocate(s, AllocatorKind::kBoundedMinNorm, false);
}
void BM_WeightedLeastSquares(benchmark::State& s) {
  allocate(s, AllocatorKind::kWeightedLeastSquares, true);
}
BENCHMARK(BM_PseudoInverse)->Arg(6)->Arg(7)->Arg(8);
BENCHMARK(BM_NullSpaceShift)->Arg(7)->Arg(8);  // n = 6 is not omniplus
BENCHMARK(BM_BoundedMinNorm)->Arg(6)->Arg(7)->Arg(8);
BENCHMARK(BM_BoundedMinNormOutsideAW)->Arg(6)->Arg(7)->Arg(8);
BENCHMARK(BM_WeightedLeastSquares)->Arg(6)->Arg(7)->Arg(8);

VehicleState perturbed_state() {
  VehicleState x;
  x.p_W = Eigen::Vector3d(0.02, -0.01, 0.03);
  x.v_W = Eigen::Vector3d(0.1, 0.0, -0.1);
  x.R_WB = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  x.omega_B = Eigen::Vector3d(0.1, -0.2, 0.3);
  x.contact_force_B = Eigen::Vector3d(20, 0, 0);
  return x;
}

void control(benchmark::State& state, ControllerKind kind) {
  const Design d = design_for(static_cast<int>(state.range(0)));
  auto c = make_wrench_controller(kind, d, PoseGains(), HybridGains());
  ReferenceParams rp;
  rp.kind = ReferenceKind::kTognonTrajectory;
  auto g = make_reference(rp);
  Reference ref;
  g->evaluate(12.3, ref);
  const VehicleState x = perturbed_state();
  for (auto _ : state) {
    Wrench w = c->update(ref, x, 1e-3);
    benchmark::DoNotOptimize(w.data());
  }
}
void BM_PoseController(benchmark::State& s) { control(s, ControllerKind::kPose); }
void BM_HybridController(benchmark::State& s) { control(s, ControllerKind::kHybrid); }
BENCHMARK(BM_PoseController)->Arg(6)->Arg(7)->Arg(8);
BENCHMARK(BM_HybridController)->Arg(6)->Arg(7)->Arg(8);

void BM_TognonReference(benchmark::State& state) {
  ReferenceParams rp;
  rp.kind = ReferenceKind::kTognonTrajectory;
  auto g = make_reference(rp);
  Reference ref;
  double t = 0.0;
  for (auto _ : state) {
    g->evaluate(t, ref);
    t += 1e-3;
    benchmark::DoNotOptimize(ref.q_WB.coeffs().data());
  }
}
BENCHMARK(BM_TognonReference);

// Sensors -> hover reference -> pose controller -> bounded min-norm allocation (inside AW).
void BM_FlightControllerStep(benchmark::State& state) {
  const Design d = design_for(static_cast<int>(state.range(0)));
  FlightController fc(d, FlightControllerParams());
  ControllerSensors s;  // on the hover pose (the integrators stay put), moving a little
  s.v_W = Eigen::Vector3d(0.05, 0.0, -0.05);
  s.omega_B = Eigen::Vector3d(0.02, -0.01, 0.03);
  double t = 0.0;
  for (auto _ : state) {
    ControllerCommand c = fc.step(t, 1e-3, s);
    t += 1e-3;
    benchmark::DoNotOptimize(c.thrust_cmd_N.data());
  }
}
BENCHMARK(BM_FlightControllerStep)->Arg(6)->Arg(7)->Arg(8);

}  // namespace
}  // namespace aerowrench::controller

BENCHMARK_MAIN();
