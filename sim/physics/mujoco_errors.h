// MuJoCo's error and warning handlers, replaced so that nothing waits on stdin, writes
// MUJOCO_LOG.TXT, or exits the process (platform.md, pitfall 3).
#ifndef MEND_SIM_PHYSICS_MUJOCO_ERRORS_H_
#define MEND_SIM_PHYSICS_MUJOCO_ERRORS_H_

#include <stdexcept>
#include <string>
#include <vector>

namespace mend::sim {

// Thrown (from MuJoCo's error callback) when MuJoCo reports a fatal error.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs the handlers; idempotent and thread-safe. Every sim entry point calls it.
void InstallMujocoHandlers();

// The MuJoCo warnings reported on this thread since the last call, oldest first.
std::vector<std::string> TakeMujocoWarnings();

}  // namespace mend::sim

#endif  // MEND_SIM_PHYSICS_MUJOCO_ERRORS_H_
