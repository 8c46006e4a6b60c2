// The robot-eye position error (thesis 2.3.2): the stereo head is not where its calibration
// says. Drawn once per trial; the EYE keeps triangulating with the nominal calibration.
#ifndef MEND_SIM_ERRORS_CAMERA_CALIBRATION_ERROR_H_
#define MEND_SIM_ERRORS_CAMERA_CALIBRATION_ERROR_H_

#include <array>
#include <cstdint>

#include "core/operative/vec3.h"
#include "render/camera_model.h"

struct mjData_;
typedef struct mjData_ mjData;

namespace mend::sim {

struct CalibrationErrorConfig {
  double position_sigma = 0;  // m, per world axis: the head's offset
  double angle_sigma = 0;     // rad, per world axis: the head's rotation (rotation vector)
};

// The config behind `--calibration-error SIGMA_M`: position sigma SIGMA_M per axis and an
// angle sigma of 1 degree per centimetre of it, per axis.
CalibrationErrorConfig ScaledCalibrationError(double sigma_m);

// A rigid displacement of the whole stereo head (both cameras together, about the midpoint
// between them, in world axes): the true camera poses. The default is no error.
class CameraCalibrationError {
 public:
  CameraCalibrationError() = default;

  // Draws the rotation and the offset from `seed`; the same config and seed give the same
  // error.
  CameraCalibrationError(const CalibrationErrorConfig& config, uint64_t seed);

  // A given error: `rotation` a rotation vector (rad), `offset` in m (tests, scenarios).
  static CameraCalibrationError Fixed(const core::Vec3& rotation, const core::Vec3& offset);

  // True when there is no error at all.
  bool none() const;

  const core::Vec3& rotation() const { return rotation_; }
  const core::Vec3& offset() const { return offset_; }

  // The true poses of cameras `left` and `right`, given the nominal ones in `data`.
  std::array<render::CameraPose, 2> TruePoses(const mjData* data, int left, int right) const;

 private:
  core::Vec3 rotation_{0, 0, 0};
  core::Vec3 offset_{0, 0, 0};
};

}  // namespace mend::sim

#endif  // MEND_SIM_ERRORS_CAMERA_CALIBRATION_ERROR_H_
