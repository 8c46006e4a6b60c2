// Benchmarks for core/exec/executive.cc: MEND's overhead per action with the scripted
// operative module (whose own cost is a few arithmetic operations), so the time measured is
// the executive's: initiation, interpretation, world-model updates, trace and events.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include "core/actions/action_library.h"
#include "core/exec/executive.h"
#include "core/knowledge_loader.h"
#include "core/testing/scripted_arm.h"
#include "core/testing/scripted_eye.h"

namespace mend::core {
namespace {

const Knowledge& Shipped() {
  static const Knowledge knowledge = [] {
    const char* dir = std::getenv("MEND_DATA_DIR");
    Parsed<Knowledge> loaded = LoadDefaultKnowledge(dir != nullptr ? dir : MEND_BENCH_DATA_DIR);
    if (!loaded.ok()) std::abort();
    return *loaded.value;
  }();
  return knowledge;
}

// Counts events, as a test observer would; keeps the observer path in the measurement.
class CountingObserver : public ExecutiveObserver {
 public:
  void OnEvent(const TraceEvent& /*event*/) override { ++events; }
  long events = 0;
};

void RunPlan(benchmark::State& state, const std::string& plan,
             const std::vector<std::string>& args) {
  const ActionLibrary actions = ActionLibrary::Jpl();
  AbortRecoveryHandler recovery;
  CountingObserver observer;
  long actions_run = 0;
  double run_seconds = 0;  // in Executive::Run only, measured alongside the library's timer
  for (auto _ : state) {
    // restore the scene inside the loop: every iteration runs from the same state
    state.PauseTiming();
    testing::ScriptedWorld world;
    world.AddObject({"ROCK1", {0.5, 0.0, 0.02}, 0.04, 0.04, {0, 1, 0}, true, false});
    world.AddStation({"STATION1", {0.3, 0.3, 0.05}, 0.06, 0.03});
    testing::ScriptedArm arm(&world, HandFrame{{0.3, -0.2, 0.3}, {0, 0, -1}, {0, 1, 0}}, 0.08);
    testing::ScriptedEye eye(&world, &arm);
    Executive executive(Shipped(), actions, arm, eye, recovery);
    executive.AddObserver(&observer);
    const PlanRequest request{plan, args, world.StationDescriptors(), {}};
    state.ResumeTiming();
    const auto start = std::chrono::steady_clock::now();
    const RunResult result = executive.Run(request);
    run_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (result.status != RunStatus::kAchieved) {
      state.SkipWithError(result.report.c_str());
      break;
    }
    actions_run += result.nodes_executed;
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(actions_run);
  const double per_action = actions_run > 0 ? 1.0 / static_cast<double>(actions_run) : 0;
  state.counters["us_per_action"] = run_seconds * 1e6 * per_action;
  state.counters["events_per_action"] = static_cast<double>(observer.events) * per_action;
}

void BM_ExecutivePickup(benchmark::State& state) {
  RunPlan(state, "PICKUP", {"ROCK1"});
}
void BM_ExecutiveCollect(benchmark::State& state) {
  RunPlan(state, "COLLECT", {"ROCK1", "STATION1"});
}

BENCHMARK(BM_ExecutivePickup);
BENCHMARK(BM_ExecutiveCollect);

}  // namespace
}  // namespace mend::core
