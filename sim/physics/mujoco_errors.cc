#include "sim/physics/mujoco_errors.h"

#include <mujoco/mujoco.h>

#include <mutex>

namespace mend::sim {
namespace {

thread_local std::vector<std::string> warnings;

void OnError(const char* message) {
  throw MujocoError(std::string("MuJoCo error: ") + message);
}

void OnWarning(const char* message) {
  if (warnings.size() < 100) warnings.emplace_back(message);
}

}  // namespace

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = OnError;
    mju_user_warning = OnWarning;
  });
}

std::vector<std::string> TakeMujocoWarnings() {
  std::vector<std::string> taken;
  taken.swap(warnings);
  return taken;
}

}  // namespace mend::sim
