// The EYE operative module in physics: LOCATE and LOCATE-RELATIVE-TO-HAND from the rendered
// stereo pair only (no ground truth in the estimate).
#ifndef MEND_SIM_UNITS_MUJOCO_EYE_H_
#define MEND_SIM_UNITS_MUJOCO_EYE_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/operative/eye_unit.h"
#include "core/world/descriptors.h"
#include "render/camera_renderer.h"
#include "render/hand_locator.h"
#include "render/object_locator.h"
#include "render/object_window.h"
#include "render/stereo_capture.h"
#include "sim/errors/camera_calibration_error.h"
#include "sim/physics/data_pool.h"
#include "sim/physics/world.h"
#include "sim/units/mujoco_arm.h"

namespace mend::sim {

// Measured with `mend eye-eval --placements 50 --seed 3` (2026-12-16; LOCATE's position error,
// no calibration error): 640x480 with 4x anti-aliasing p95 4.8-7.5 mm over noise draws;
// 320x240 with it p95 11.9 mm (depth per pixel of disparity doubles, 58 mm at 1.3 m);
// 640x480 without it p95 18.9 mm (edges quantised to whole pixels). Hence 640x480, 4x.
struct EyeConfig {
  int width = 640;  // image size of the stereo pair
  int height = 480;
  // shadows off (3x slower); 4x anti-aliasing on: each pixel integrates the scene over its
  // area as a camera's does, so that the outline's edges can be placed to a quarter pixel
  // (llvmpipe gives 4 samples for 2 as well)
  render::RenderOptions render{.shadows = false, .multisamples = 4};
  // pixel-intensity noise added to every captured image before any analysis: standard
  // deviation in grey levels of 255 per channel (2: a machine-vision camera's read and shot
  // noise in daylight, about 0.8% of full scale, SNR ~40 dB); 0: none
  double noise_sigma = 2.0;
  // the noise's seed (a trial passes StreamSeed(seed, RandomStream::kImageNoise)); capture k
  // of this eye draws from (noise_seed, k) whatever else ran before or beside it
  uint64_t noise_seed = 0;
  render::LocatorOptions locator;
  // LOCATE renders the full-scale pair only in the object's window, found in a coarse pair
  // (render/object_window.h): the same estimate, since the window holds the object and its
  // surround at the same pixels, for a quarter of the time (bench/eye); false: the whole pair
  bool foveate = true;
  render::ObjectWindowOptions window;
  render::HandLocatorOptions hand;
};

// Implements core::EyeUnit on a World. The head's two cameras give RGB images only (no
// depth), with pixel noise. LOCATE segments the object by its colour (the rgba of geom
// <object>_geom: the "distinguishing feature" the thesis allows) in both images and fits its
// descriptor from the stereo matching of its outline, through the nominal calibration. With
// a CameraCalibrationError the images come from the true (displaced) head, so the estimate
// carries that persistent bias.
// LOCATE-RELATIVE-TO-HAND also renders what the head would see with the arm where its
// potentiometers say and only what MEND knows in the scene (the robot, the known stations,
// the ground): the hand's 3-D offset between the observed and the predicted pair is the
// eye's error at the hand, and the object is placed relative to the hand.
// Uses the GL context current on the constructing thread (made if there is none,
// render::EnsureThreadGlContext); use it on that thread only.
class MujocoEye : public core::EyeUnit {
 public:
  // `world`, `arm` and `calibration` (may be null: no error) must outlive the eye.
  MujocoEye(World* world, MujocoArm* arm, const CameraCalibrationError* calibration = nullptr,
            const EyeConfig& config = {});
  ~MujocoEye() override;
  MujocoEye(const MujocoEye&) = delete;
  MujocoEye& operator=(const MujocoEye&) = delete;

  core::LocateResult Locate(const std::string& object) override;
  core::LocateResult LocateRelativeToHand(const std::string& object) override;

  // LOCATE with what the images showed (visible-surface centroid, pixel counts). With
  // config.foveate, from a coarse pair and the object's window at full scale.
  render::ObjectEstimate LocateDetailed(const std::string& object);

  // The stereo pair as the head sees it now (true head pose, believed calibration): RGB
  // with noise, no depth.
  render::StereoPair Capture();

  // What the head would see if the arm were where its potentiometers say and nothing but
  // the robot, the known stations and the ground were in the scene, through the nominal
  // calibration: MEND's prediction, rendered with its depth and without noise.
  render::StereoPair CaptureBelief();

  // By body id: the bodies the belief render leaves out (neither the robot, nor a known
  // station, nor the world body's ground).
  const std::vector<bool>& unknown_bodies() const { return belief_frame_.hidden_bodies; }

  // The stations as MEND knows them (surveyed, e.g. sim/errors/station_survey.h): the belief
  // render draws each where its descriptor puts it, not where it is. Until this is called,
  // the model's places (a survey without error).
  void set_known_stations(const std::vector<core::StationDescriptor>& stations);

 private:
  void UpdateBelief();
  // An observed pair through `rig` (only `window` of it when given), with its noise.
  render::StereoPair CaptureObserved(const render::StereoRig& rig,
                                     const std::optional<render::PixelWindow>& window);
  // The colour of `object`'s geom, or a reason why it has none.
  bool ObjectColour(const std::string& object, render::ColourClass* colour, std::string* why);

  World* world_;
  MujocoArm* arm_;
  const CameraCalibrationError* calibration_;
  EyeConfig config_;
  render::StereoRig rig_;
  // this thread's renderer of the scene (not owned), bound to this world's model before each use
  render::CameraRenderer* renderer_ = nullptr;
  render::CameraRenderer* Renderer();
  PooledData belief_;                    // the model posed as the robot believes
  render::FrameOptions belief_frame_;    // depth, the unknown bodies hidden, stations surveyed
  render::FrameOptions observed_frame_;  // no depth, the head's housing hidden
  uint64_t captures_ = 0;                // observed pairs so far: the noise's draw index
};

}  // namespace mend::sim

#endif  // MEND_SIM_UNITS_MUJOCO_EYE_H_
