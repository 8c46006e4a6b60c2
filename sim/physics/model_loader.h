// Loading an MJCF file into an mjModel, with errors that name the file and the line.
#ifndef MEND_SIM_PHYSICS_MODEL_LOADER_H_
#define MEND_SIM_PHYSICS_MODEL_LOADER_H_

#include <memory>
#include <stdexcept>
#include <string>

struct mjModel_;
typedef struct mjModel_ mjModel;

namespace mend::sim {

// Bad input: a model file that is missing, malformed, or lacks a required element. The
// message reads `FILE:LINE: error: ...` (or `FILE: error: ...` when there is no line).
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ModelDeleter {
  void operator()(mjModel* model) const;
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;

// Loads and compiles `path`. Throws ModelError with the file, the line MuJoCo gives, and
// MuJoCo's message on one line.
ModelPtr LoadModel(const std::string& path);

// Turns MuJoCo's multi-line loader message into `PATH:LINE: error: message`.
std::string FormatLoadError(const std::string& path, const std::string& mujoco_message);

}  // namespace mend::sim

#endif  // MEND_SIM_PHYSICS_MODEL_LOADER_H_
