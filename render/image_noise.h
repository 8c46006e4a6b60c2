// Pixel-intensity noise of a camera: what a real sensor adds to every captured image (read
// and shot noise), drawn reproducibly from a seed.
#ifndef MEND_RENDER_IMAGE_NOISE_H_
#define MEND_RENDER_IMAGE_NOISE_H_

#include <cstdint>

#include "render/camera_renderer.h"

namespace mend::render {

// Adds zero-mean Gaussian noise of standard deviation `sigma` (grey levels of 255) to every
// channel of every pixel of `image`, rounded to whole levels and clipped to [0, 255]. Each
// sample is a byte of the raw output of std::mt19937_64 (eight per draw) looked up in a
// table of the rounded Gaussian's 256 quantiles (its probabilities to 1/256, tails to 2.9
// sigma): no library distribution, so the pixels are a pure function of `seed` on every
// thread and standard library. sigma <= 0: no change.
void AddImageNoise(CameraImage* image, double sigma, uint64_t seed);

}  // namespace mend::render

#endif  // MEND_RENDER_IMAGE_NOISE_H_
