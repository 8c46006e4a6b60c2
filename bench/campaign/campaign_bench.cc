// Whole-campaign benchmarks: a trial's overhead over its physics and renders, and the
// throughput of the worker threads (--jobs 1 against --jobs 2).
//   build/bench/campaign/bench_campaign --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <filesystem>
#include <thread>

#include "bench/campaign/stopwatch.h"
#include "bench/campaign/trial_physics.h"
#include "core/knowledge_loader.h"
#include "recovery/outcome_model_parser.h"
#include "render/gl_context.h"
#include "sim/physics/world.h"
#include "sim/units/mujoco_arm.h"
#include "sim/units/mujoco_eye.h"
#include "tools/campaign/records/trial_record.h"
#include "tools/campaign/runner/campaign_dir.h"
#include "tools/campaign/runner/campaign_runner.h"
#include "tools/campaign/runner/campaign_trial.h"

namespace {

using namespace mend;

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

// The EYE primitives a trial sent, by kind (the two cost different renders).
class EyeCalls : public core::ExecutiveObserver {
 public:
  void OnEvent(const core::TraceEvent& event) override {
    if (event.kind != core::EventKind::kPrimitiveSent) return;
    if (event.text.rfind("(EYE LOCATE-RELATIVE-TO-HAND ", 0) == 0) {
      ++relative;
    } else if (event.text.rfind("(EYE ", 0) == 0) {
      ++locate;
    }
  }
  long locate = 0, relative = 0;
};

// Raw costs on pickup.xml at the home pose: one mj_step, one LOCATE and one
// LOCATE-RELATIVE-TO-HAND (stereo renders + vision).
struct RawCosts {
  bench::Elapsed home_step, locate, relative;
};

bench::Elapsed Per(const bench::Elapsed& total, int count) {
  return {total.wall_s / count, total.cpu_s / count};
}

RawCosts MeasureRawCosts() {
  render::EnsureThreadGlContext();
  sim::World world(kData + "/mjcf/pickup.xml");
  RawCosts costs;
  bench::Stopwatch stopwatch;
  for (int i = 0; i < 5000; ++i) mj_step(world.model(), world.data());
  costs.home_step = Per(stopwatch.Read(), 5000);
  world.ResetToHome();
  sim::ErrorSources errors;
  sim::MujocoArm arm(&world, &errors);
  sim::CameraCalibrationError calibration;
  sim::MujocoEye eye(&world, &arm, &calibration);
  eye.Locate("ROCK1");  // the renderer's first use makes its context
  stopwatch = {};
  for (int i = 0; i < 10; ++i) benchmark::DoNotOptimize(eye.Locate("ROCK1"));
  costs.locate = Per(stopwatch.Read(), 10);
  stopwatch = {};
  for (int i = 0; i < 5; ++i) benchmark::DoNotOptimize(eye.LocateRelativeToHand("ROCK1"));
  costs.relative = Per(stopwatch.Read(), 5);
  return costs;
}

// Trials 0..5 of the smoke campaign under mend: wall time against physics + renders. The
// physics is each trial's step count at the raw cost of mj_step on that trial's own states
// (bench/campaign/trial_physics.h); ratio_home_step prices it at a resting arm's step instead.
// ratio_cpu is ratio in the process's CPU time, which others' load on the machine leaves alone.
void BM_TrialOverhead(benchmark::State& state) {
  const Shipped& shipped = Load();
  constexpr int kTrials = 6;
  // warm up as a campaign does after its first trials: each scene compiled and given its
  // renderer on this thread, the thread's mjData pool filled
  for (int trial = 0; trial < kTrials; ++trial) {
    campaign::RunCampaignTrial(shipped.smoke, trial, "mend", kData, shipped.knowledge,
                               &shipped.models);
  }
  bench::Elapsed trials;
  long steps = 0, vision = 0;
  EyeCalls eye_calls;
  bench::TrialPhysics physics;
  for (auto _ : state) {
    for (int trial = 0; trial < kTrials; ++trial) {
      long trial_steps = 0;
      const sim::StepHook sample = physics.NextTrial();
      const sim::StepHook count = [&](sim::World& world) {
        ++trial_steps;
        sample(world);
      };
      const bench::Stopwatch stopwatch;
      campaign::CampaignTrial run =
          campaign::RunCampaignTrial(shipped.smoke, trial, "mend", kData, shipped.knowledge,
                                     &shipped.models, {&eye_calls}, count);
      trials += stopwatch.Read();
      steps += trial_steps;
      vision += run.record["vision_calls"].get<int>();
    }
  }
  // measured after the trials, so that they run as in a campaign process
  const RawCosts raw = MeasureRawCosts();
  const bench::Elapsed step = physics.MeanStep();
  const auto floor = [&](double step_s, double locate_s, double relative_s) {
    return steps * step_s + eye_calls.locate * locate_s + eye_calls.relative * relative_s;
  };
  const double wall_floor = floor(step.wall_s, raw.locate.wall_s, raw.relative.wall_s);
  const double n = static_cast<double>(state.iterations());
  state.counters["wall_s"] = trials.wall_s / n;
  state.counters["physics_and_renders_s"] = wall_floor / n;
  state.counters["ratio"] = trials.wall_s / wall_floor;
  state.counters["ratio_cpu"] =
      trials.cpu_s / floor(step.cpu_s, raw.locate.cpu_s, raw.relative.cpu_s);
  state.counters["ratio_home_step"] =
      trials.wall_s / floor(raw.home_step.wall_s, raw.locate.wall_s, raw.relative.wall_s);
  state.counters["steps"] = steps / n;
  state.counters["vision_calls"] = vision / n;
  state.counters["relative_calls"] = eye_calls.relative / n;
  state.counters["step_us"] = step.wall_s * 1e6;
  state.counters["home_step_us"] = raw.home_step.wall_s * 1e6;
  state.counters["locate_ms"] = raw.locate.wall_s * 1e3;
  state.counters["relative_ms"] = raw.relative.wall_s * 1e3;
}
BENCHMARK(BM_TrialOverhead)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// Items per second of BM_CampaignJobs with one job, for the speed-up of the runs after it.
double jobs1_items_per_s = 0;

// 40 trials of the smoke campaign under none and mend, with state.range(0) worker threads;
// jobs2_over_jobs1 is the throughput against the one-job run's. Each run starts on a new
// thread, as `mend campaign` starts in a new process: one job runs on the calling thread, and
// this one's GL context, renderers and mjData pool (warm from BM_TrialOverhead) would give it
// a start that the workers of two jobs do not have.
void BM_CampaignJobs(benchmark::State& state) {
  const Shipped& shipped = Load();
  campaign::CampaignConfig config = shipped.smoke;
  config.trials = 40;
  config.policies = {"none", "mend"};
  const std::string dir = std::filesystem::temp_directory_path() / "mend_bench_campaign";
  const int jobs = static_cast<int>(state.range(0));
  double wall = 0;
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    const auto claim = campaign::ClaimCampaignDir("--out", dir, campaign::Claim::kCreate);
    claim->Keep();
    campaign::CampaignRunOptions options;
    options.out_dir = dir;
    options.data_dir = kData;
    options.jobs = jobs;
    const bench::Stopwatch stopwatch;
    std::thread run(
        [&] { campaign::RunCampaign(config, options, shipped.knowledge, &shipped.models); });
    run.join();
    wall += stopwatch.Read().wall_s;
  }
  const double items = static_cast<double>(state.iterations()) * config.trials * 2;
  state.SetItemsProcessed(static_cast<int64_t>(items));
  const double items_per_s = items / wall;
  if (jobs == 1) jobs1_items_per_s = items_per_s;
  if (jobs > 1 && jobs1_items_per_s > 0) {
    state.counters["jobs" + std::to_string(jobs) + "_over_jobs1"] = items_per_s / jobs1_items_per_s;
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_CampaignJobs)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
