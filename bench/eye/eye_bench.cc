// The EYE's time budget (a stereo pair plus LOCATE's processing within 25 ms on the
// project's 2-core machine): one LOCATE as MEND calls it (the belief pose, the coarse pair
// and the rock's window rendered with anti-aliasing and read back, the image noise,
// rectification, segmentation, outline matching and the descriptor fit), the same without
// the fovea (the whole full-size pair), and its parts, at both image sizes.
//   build/bench/eye/bench_eye --benchmark_format=json
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "render/gl_context.h"
#include "render/image_noise.h"
#include "render/object_locator.h"
#include "sim/physics/world.h"
#include "sim/units/mujoco_arm.h"
#include "sim/units/mujoco_eye.h"

namespace {

using namespace mend;

constexpr double kBudgetMs = 25.0;

// CPU seconds of the whole process (every thread: llvmpipe renders on its own threads).
double ProcessCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Reports, beside the wall time, the whole process's CPU time per iteration: on a loaded
// machine the wall time counts the waits for other processes, the CPU time does not, and on
// an idle one the wall time is at most this (less where llvmpipe's threads run in parallel).
void ReportProcessCpu(benchmark::State& state, double cpu_before) {
  state.counters["process_cpu_ms"] =
      1000 * (ProcessCpuSeconds() - cpu_before) / static_cast<double>(state.iterations());
  state.counters["budget_ms"] = kBudgetMs;
}

std::string Scene() {
  return std::string(MEND_BENCH_DATA_DIR) + "/mjcf/pickup.xml";
}

sim::EyeConfig Config(int width, int multisamples, bool foveate = true) {
  sim::EyeConfig config;
  config.foveate = foveate;
  config.width = width;
  config.height = width * 3 / 4;
  config.render.multisamples = multisamples;
  return config;
}

// state.range(0): image width (height 3/4 of it); range(1): MSAA samples; range(2): 1 for
// the fovea (MEND's default), 0 for the whole pair.
void BM_PairAndLocate(benchmark::State& state) {
  render::EnsureThreadGlContext();
  sim::World world(Scene());
  sim::ErrorSources errors;
  sim::MujocoArm arm(&world, &errors);
  sim::MujocoEye eye(&world, &arm, nullptr,
                     Config(state.range(0), state.range(1), state.range(2) != 0));
  if (eye.Locate("ROCK1").completion != core::Completion::kCompleted) {
    state.SkipWithError("the rock is not located in the bench scene");
    return;
  }
  const double cpu = ProcessCpuSeconds();
  for (auto _ : state) {
    core::LocateResult result = eye.Locate("ROCK1");
    benchmark::DoNotOptimize(result.location.data());
  }
  ReportProcessCpu(state, cpu);
}
BENCHMARK(BM_PairAndLocate)
    ->ArgNames({"width", "msaa", "fovea"})
    ->Args({640, 4, 1})
    ->Args({640, 4, 0})
    ->Args({640, 0, 0})
    ->Args({320, 4, 1})
    ->Args({320, 4, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The capture alone: belief pose, two renders and read-backs, the noise.
void BM_PairOnly(benchmark::State& state) {
  render::EnsureThreadGlContext();
  sim::World world(Scene());
  sim::ErrorSources errors;
  sim::MujocoArm arm(&world, &errors);
  sim::MujocoEye eye(&world, &arm, nullptr, Config(state.range(0), state.range(1)));
  const double cpu = ProcessCpuSeconds();
  for (auto _ : state) {
    render::StereoPair pair = eye.Capture();
    benchmark::DoNotOptimize(pair.left.rgb.data());
  }
  ReportProcessCpu(state, cpu);
}
BENCHMARK(BM_PairOnly)
    ->ArgNames({"width", "msaa"})
    ->Args({640, 4})
    ->Args({320, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// LOCATE's image processing alone, on one captured pair.
void BM_LocateProcessingOnly(benchmark::State& state) {
  render::EnsureThreadGlContext();
  sim::World world(Scene());
  sim::ErrorSources errors;
  sim::MujocoArm arm(&world, &errors);
  sim::MujocoEye eye(&world, &arm, nullptr, Config(state.range(0), 4));
  const render::StereoPair pair = eye.Capture();
  const render::ColourClass colour = render::SaturatedColourClass({0.85, 0.32, 0.1});
  for (auto _ : state) {
    render::ObjectEstimate estimate = render::LocateObject(pair, colour, "ROCK1");
    benchmark::DoNotOptimize(estimate.result.location.data());
  }
}
BENCHMARK(BM_LocateProcessingOnly)
    ->ArgNames({"width"})
    ->Arg(640)
    ->Arg(320)
    ->Unit(benchmark::kMillisecond);

// The pixel noise of one 640x480 image.
void BM_ImageNoise640x480(benchmark::State& state) {
  render::CameraImage image;
  image.width = 640;
  image.height = 480;
  image.rgb.assign(640 * 480 * 3, 128);
  uint64_t seed = 0;
  for (auto _ : state) {
    render::AddImageNoise(&image, 2.0, ++seed);
    benchmark::DoNotOptimize(image.rgb.data());
  }
}
BENCHMARK(BM_ImageNoise640x480)->Unit(benchmark::kMillisecond);

}  // namespace
