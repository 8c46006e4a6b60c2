// Whole-campaign benchmarks: a trial's overhead over its physics and renders, and the
// throughput of the worker threads (--jobs 1 against --jobs 2).
//   build/bench/campaign/bench_campaign --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <chrono>
#include <filesystem>

#include "core/knowledge_loader.h"
#include "recovery/outcome_model_parser.h"
#include "render/gl_context.h"
#include "sim/physics/world.h"
#include "sim/units/mujoco_arm.h"
#include "sim/units/mujoco_eye.h"
#include "tools/campaign/records/trial_record.h"
#include "tools/campaign/runner/campaign_runner.h"
#include "tools/campaign/runner/campaign_trial.h"

namespace {

using namespace mend;
using Clock = std::chrono::steady_clock;

const std::string kData = MEND_BENCH_DATA_DIR;

struct Shipped {
  core::Knowledge knowledge;
  recovery::OutcomeModels models;
  campaign::CampaignConfig smoke;
};

const Shipped& Load() {
  static const Shipped* shipped = [] {
    auto knowledge = core::LoadDefaultKnowledge(kData);
    auto models = recovery::LoadOutcomeModelFiles(recovery::DefaultOutcomeModelFiles(kData),
                                                  *knowledge.value);
    std::vector<campaign::ConfigError> errors;
    auto smoke = campaign::LoadCampaignConfig(kData + "/bench/campaigns/smoke.toml", &errors);
    return new Shipped{std::move(*knowledge.value), std::move(*models.value), *smoke};
  }();
  return *shipped;
}

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// The cost of one raw mj_step on pickup.xml and of one LOCATE (stereo render + vision).
std::pair<double, double> RawCosts() {
  render::EnsureThreadGlContext();
  sim::World world(kData + "/mjcf/pickup.xml");
  Clock::time_point t0 = Clock::now();
  for (int i = 0; i < 5000; ++i) mj_step(world.model(), world.data());
  const double step = Seconds(t0) / 5000;
  world.ResetToHome();
  sim::ErrorSources errors;
  sim::MujocoArm arm(&world, &errors);
  sim::CameraCalibrationError calibration;
  sim::MujocoEye eye(&world, &arm, &calibration);
  eye.Locate("ROCK1");  // the renderer's first use makes its context
  t0 = Clock::now();
  for (int i = 0; i < 10; ++i) benchmark::DoNotOptimize(eye.Locate("ROCK1"));
  return {step, Seconds(t0) / 10};
}

// Trials 0..5 of the smoke campaign under mend: wall time against physics + renders.
void BM_TrialOverhead(benchmark::State& state) {
  const Shipped& shipped = Load();
  // warm up as a campaign does after its first trial: the scene compiled, the GL context made
  campaign::RunCampaignTrial(shipped.smoke, 0, "mend", kData, shipped.knowledge, &shipped.models);
  double wall = 0;
  long steps = 0, vision = 0;
  for (auto _ : state) {
    for (int trial = 0; trial < 6; ++trial) {
      long trial_steps = 0;
      const sim::StepHook count = [&](sim::World&) { ++trial_steps; };
      const Clock::time_point t0 = Clock::now();
      campaign::CampaignTrial run = campaign::RunCampaignTrial(
          shipped.smoke, trial, "mend", kData, shipped.knowledge, &shipped.models, {}, count);
      wall += Seconds(t0);
      const int calls = run.record["vision_calls"].get<int>();
      steps += trial_steps;
      vision += calls;
    }
  }
  // measured after the trials, so that they run as in a campaign process
  const auto [step_s, locate_s] = RawCosts();
  const double floor = steps * step_s + vision * locate_s;
  state.counters["wall_s"] = wall / state.iterations();
  state.counters["physics_and_renders_s"] = floor / state.iterations();
  state.counters["ratio"] = wall / floor;
  state.counters["steps"] = double(steps) / state.iterations();
  state.counters["vision_calls"] = double(vision) / state.iterations();
  state.counters["step_us"] = step_s * 1e6;
  state.counters["locate_ms"] = locate_s * 1e3;
}
BENCHMARK(BM_TrialOverhead)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// 40 trials of the smoke campaign under none and mend, with state.range(0) worker threads.
void BM_CampaignJobs(benchmark::State& state) {
  const Shipped& shipped = Load();
  campaign::CampaignConfig config = shipped.smoke;
  config.trials = 40;
  config.policies = {"none", "mend"};
  const std::string dir = std::filesystem::temp_directory_path() / "mend_bench_campaign";
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    campaign::CampaignRunOptions options;
    options.out_dir = dir;
    options.data_dir = kData;
    options.jobs = static_cast<int>(state.range(0));
    campaign::RunCampaign(config, options, shipped.knowledge, &shipped.models);
  }
  state.SetItemsProcessed(state.iterations() * config.trials * 2);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_CampaignJobs)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
