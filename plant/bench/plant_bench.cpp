// Physics steps per second of the plant at 1 kHz: free flight (hover) and tool-wall contact.
#include "aerowrench/design/design.hpp"
#include "aerowrench/plant/plant.hpp"

#include <benchmark/benchmark.h>
#include <Eigen/Dense>
#include <cstdint>

namespace {

aerowrench::Design park_kim() {
  return aerowrench::read_design(AEROWRENCH_SOURCE_DIR "/design/designs/park_kim_table1.json");
}

// state.range(0) physics steps of 1 ms per advance_to (1 = one call per step, the co-simulation
// worst case; 10 = a 10 ms communication step). Every 10 s of plant time the start snapshot is
// restored (untimed), so that the uncontrolled vehicle stays in its regime.
void run_steps(benchmark::State& state, aerowrench::Plant& plant) {
  const aerowrench::PlantState start = plant.save_state();
  const auto steps_per_call = state.range(0);
  std::int64_t calls = 0;
  for (auto _ : state) {
    if (++calls * steps_per_call % 10000 == 0) {
      state.PauseTiming();
      plant.restore_state(start);
      state.ResumeTiming();
    }
    if (plant.advance_to(plant.time() + 1e-3 * steps_per_call) != aerowrench::PlantStatus::ok) {
      state.SkipWithError(plant.error_message().c_str());
      break;
    }
    benchmark::DoNotOptimize(plant.outputs().truth.p_W.data());
  }
  state.counters["steps_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * steps_per_call), benchmark::Counter::kIsRate);
  state.counters["ns_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations() * steps_per_call),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

aerowrench::RotorVector hover_plus_push(const aerowrench::Design& design, double push_N) {
  aerowrench::Wrench w = design.hover_wrench_B();
  w[0] += push_N;
  const Eigen::MatrixXd F = aerowrench::allocation_matrix(design);
  Eigen::VectorXd u = design.hover_thrust_N;
  u += F.completeOrthogonalDecomposition().solve(w - F * u);
  return u;
}

void BM_FreeFlight(benchmark::State& state) {
  aerowrench::PlantParams params;
  params.wall.enabled = false;
  params.noise = {0.01, 0.02, 0.05236, 0.1};
  params.motor_time_constant_s = 0.03;
  params.motor_delay_s = 0.002;
  const aerowrench::Design design = park_kim();
  params.initial.thrust_N = hover_plus_push(design, 0.0);
  aerowrench::Plant plant(design, params);
  run_steps(state, plant);
}
BENCHMARK(BM_FreeFlight)->Arg(1)->Arg(10);

void BM_Contact(benchmark::State& state) {
  aerowrench::PlantParams params;
  params.wall.distance_m = params.tool.tip_offset_B_m.x() + params.tool.tip_radius_m + 1e-4;
  params.noise = {0.01, 0.02, 0.05236, 0.1};
  params.ft_sensor = {0.1, 0.01, 0.005};
  const aerowrench::Design design = park_kim();
  params.initial.thrust_N = hover_plus_push(design, 40.0);
  aerowrench::Plant plant(design, params);
  plant.advance_to(0.5);
  run_steps(state, plant);
  if (!plant.outputs().in_contact) {
    state.SkipWithError("the tool is not in contact");
  }
}
BENCHMARK(BM_Contact)->Arg(1)->Arg(10);

}  // namespace

BENCHMARK_MAIN();
