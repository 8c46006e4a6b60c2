#include "sim/physics/model_loader.h"

#include <mujoco/mujoco.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>

#include "sim/physics/mujoco_errors.h"

namespace mend::sim {

void ModelDeleter::operator()(mjModel* model) const {
  mj_deleteModel(model);
}

std::string FormatLoadError(const std::string& path, const std::string& mujoco_message) {
  // MuJoCo says "Element 'geom', line 3" for schema errors and "Line number=4" for parse
  // errors; a missing include names its file with "filename=".
  std::smatch match;
  std::string line;
  static const std::regex kLine(R"((?:line |Line number=)(\d+))");
  if (std::regex_search(mujoco_message, match, kLine) && match[1] != "0") line = match[1];
  std::string text;
  bool space = false;
  for (char c : mujoco_message) {
    if (c == '\n' || c == '\r' || c == '\t' || c == ' ') {
      space = !text.empty();
      continue;
    }
    if (space) text += ' ';
    space = false;
    text += c;
  }
  return path + (line.empty() ? "" : ":" + line) + ": error: " + text;
}

ModelPtr LoadModel(const std::string& path) {
  InstallMujocoHandlers();
  std::ifstream probe(path);
  if (!probe) {
    throw ModelError(path + ": error: cannot open model file: " + std::strerror(errno));
  }
  std::array<char, 2048> error{};
  mjModel* model = nullptr;
  try {
    model = mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  } catch (const MujocoError& e) {
    throw ModelError(path + ": error: " + e.what());
  }
  if (model == nullptr) throw ModelError(FormatLoadError(path, error.data()));
  return ModelPtr(model);
}

}  // namespace mend::sim
