// Failure reason analysis benchmarks: the time to build and prune the failure tree of each
// scenario of thesis 4.6 (steps 1-7 of 4.4, FRA-ROUTINE included), and to choose an
// explanation and patch it, from the trace, feedback and belief at the failure. Run with
//   build/bench/recovery/recovery_failure_tree_bench --benchmark_format=json
#include <benchmark/benchmark.h>

#include <optional>
#include <stdexcept>

#include "recovery/failure_tree_builder.h"
#include "recovery/fra_recovery_handler.h"
#include "recovery/plan_patcher.h"
#include "tests/recovery/recovery_scene.h"

namespace mend::recovery {
namespace {

const core::Knowledge& Knowledge() {
  static const core::Parsed<core::Knowledge> loaded =
      core::LoadDefaultKnowledge(MEND_BENCH_DATA_DIR);
  if (!loaded.ok()) throw std::runtime_error("the shipped knowledge does not load");
  return *loaded.value;
}

// What the analysis reads at a failure, copied as the executive handed it over.
struct Snapshot {
  core::ExecutionTrace trace;
  int failed_node = -1;
  core::NodeFailure failure;
  std::vector<core::PrimitiveReply> replies;
  core::WorldModel world;
};

// Policy fra, keeping a copy of the context of the last failure it handled.
class CapturingHandler : public FraRecoveryHandler {
 public:
  core::RecoveryDecision Recover(core::RecoveryContext& context) override {
    last = Snapshot{context.trace, context.failed_node, context.failure, context.replies,
                    context.world};
    return FraRecoveryHandler::Recover(context);
  }
  std::optional<Snapshot> last;
};

// The scenario's last failure, as the analysis saw it.
const Snapshot& ScenarioFailure(int index) {
  static std::vector<Snapshot> snapshots = [] {
    std::vector<Snapshot> all;
    for (const std::string& name : test::ScenarioNames()) {
      test::RecoveryScene scene(Knowledge());
      const test::ScenarioRequest request = test::SetUpScenario(name, &scene);
      CapturingHandler handler;
      core::Executive executive(Knowledge(), scene.actions, scene.faulty_arm, scene.faulty_eye,
                                handler);
      executive.Run({request.plan, request.args, scene.world.StationDescriptors(), {}, {}});
      if (!handler.last) throw std::runtime_error("scenario " + name + " did not fail");
      all.push_back(*handler.last);
    }
    return all;
  }();
  return snapshots.at(static_cast<std::size_t>(index));
}

FailureAnalysisInput InputOf(const Snapshot& s, const core::ActionLibrary& actions) {
  return {Knowledge().kb, actions, s.trace, s.failed_node, s.failure, s.replies, s.world};
}

void BM_BuildFailureTree(benchmark::State& state) {
  const Snapshot& snapshot = ScenarioFailure(static_cast<int>(state.range(0)));
  const core::ActionLibrary actions = core::ActionLibrary::Jpl();
  const FailureAnalysisInput input = InputOf(snapshot, actions);
  std::size_t nodes = 0;
  for (auto _ : state) {
    FailureTree tree = BuildFailureTree(input);
    nodes = tree.failures.size() + tree.actions.size();
    benchmark::DoNotOptimize(tree);
  }
  state.SetLabel(test::ScenarioNames()[static_cast<std::size_t>(state.range(0))]);
  state.counters["tree_nodes"] = static_cast<double>(nodes);
  state.SetItemsProcessed(state.iterations());
}

void BM_AnalyseAndPatch(benchmark::State& state) {
  const Snapshot& snapshot = ScenarioFailure(static_cast<int>(state.range(0)));
  const core::ActionLibrary actions = core::ActionLibrary::Jpl();
  const FailureAnalysisInput input = InputOf(snapshot, actions);
  for (auto _ : state) {
    const FailureTree tree = BuildFailureTree(input);
    const ExplanationChoice choice = ChooseExplanation(tree);
    if (choice.chosen) benchmark::DoNotOptimize(PatchFor(tree, *choice.chosen, Knowledge()));
    benchmark::DoNotOptimize(choice);
  }
  state.SetLabel(test::ScenarioNames()[static_cast<std::size_t>(state.range(0))]);
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_BuildFailureTree)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AnalyseAndPatch)->DenseRange(0, 4)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mend::recovery
