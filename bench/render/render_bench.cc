// Benchmarks of the EYE: stereo capture (render + read-back of both head cameras) and the
// image processing of LOCATE and LOCATE-RELATIVE-TO-HAND on a captured pair.
#include <benchmark/benchmark.h>

#include "render/camera_renderer.h"
#include "render/gl_context.h"
#include "render/hand_locator.h"
#include "render/object_locator.h"
#include "render/stereo_capture.h"
#include "sim/physics/world.h"
#include "sim/units/mujoco_arm.h"
#include "sim/units/mujoco_eye.h"

namespace {

using namespace mend;

std::string Scene() {
  return std::string(MEND_BENCH_DATA_DIR) + "/mjcf/pickup.xml";
}

void StereoCapture(benchmark::State& state, bool shadows) {
  render::EnsureThreadGlContext();
  sim::World world(Scene());
  render::CameraRenderer renderer(world.model(), {.shadows = shadows, .multisamples = -1});
  const render::StereoRig rig{world.index().eye_left, world.index().eye_right, 320, 240};
  for (auto _ : state) {
    render::StereoPair pair = render::CaptureStereo(&renderer, world.data(), world.data(), rig);
    benchmark::DoNotOptimize(pair.left.rgb.data());
  }
}

void BM_StereoCapture320x240(benchmark::State& state) {
  StereoCapture(state, false);
}
BENCHMARK(BM_StereoCapture320x240)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StereoCapture320x240Shadows(benchmark::State& state) {
  StereoCapture(state, true);
}
BENCHMARK(BM_StereoCapture320x240Shadows)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_LocateImageProcessing(benchmark::State& state) {
  render::EnsureThreadGlContext();
  sim::World world(Scene());
  sim::ErrorSources errors;
  sim::MujocoArm arm(&world, &errors);
  sim::MujocoEye eye(&world, &arm);
  const render::StereoPair pair = eye.Capture();
  const render::ColourClass colour = render::SaturatedColourClass({0.85, 0.32, 0.1});
  for (auto _ : state) {
    render::ObjectEstimate estimate = render::LocateObject(pair, colour, "ROCK1");
    benchmark::DoNotOptimize(estimate.result.location.data());
  }
}
BENCHMARK(BM_LocateImageProcessing)->Unit(benchmark::kMillisecond);

void BM_HandOffsetImageProcessing(benchmark::State& state) {
  render::EnsureThreadGlContext();
  sim::World world(Scene());
  sim::ErrorSources errors;
  sim::MujocoArm arm(&world, &errors);
  core::HandFrame above;
  above.position = {0.65, -0.06, 0.24};
  arm.MoveTo(above);
  const auto calibration = sim::CameraCalibrationError::Fixed({0, 0.0175, 0}, {0, 0.01, 0});
  sim::MujocoEye eye(&world, &arm, &calibration);
  const render::StereoPair seen = eye.Capture();
  const render::StereoPair expected = eye.CaptureBelief();
  const core::Vec3 hand = arm.Sense().hand.position;
  for (auto _ : state) {
    render::HandOffset offset = render::MeasureHandOffset(seen, expected, hand);
    benchmark::DoNotOptimize(offset.offset.data());
  }
}
BENCHMARK(BM_HandOffsetImageProcessing)->Unit(benchmark::kMillisecond);

void BM_Locate(benchmark::State& state) {
  render::EnsureThreadGlContext();
  sim::World world(Scene());
  sim::ErrorSources errors;
  sim::MujocoArm arm(&world, &errors);
  sim::MujocoEye eye(&world, &arm);
  for (auto _ : state) {
    core::LocateResult result = eye.Locate("ROCK1");
    benchmark::DoNotOptimize(result.location.data());
  }
}
BENCHMARK(BM_Locate)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
