// mj_step on pickup.xml, with the servos holding the home pose (as the ARM does between
// primitives). Compare with `mujoco-testspeed mjcf/pickup.xml 20000` (README).
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include "sim/physics/world.h"

namespace mend::sim {
namespace {

void BM_MjStepPickup(benchmark::State& state) {
  World world(MEND_BENCH_DATA_DIR "/mjcf/pickup.xml");
  for (auto _ : state) {
    mj_step(world.model(), world.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MjStepPickup);

void BM_WorldStepPickup(benchmark::State& state) {
  // the same, plus the gravity-compensating servo update and the fault check of World::Step
  World world(MEND_BENCH_DATA_DIR "/mjcf/pickup.xml");
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.Step());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WorldStepPickup);

}  // namespace
}  // namespace mend::sim
