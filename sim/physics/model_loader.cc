#include "sim/physics/model_loader.h"

#include <mujoco/mujoco.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <regex>

#include "core/text_file.h"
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

namespace {

// Compiled models by path, with the file's size and time when compiled: a campaign loads the
// same scene for every trial, and compiling it costs far more than copying it.
class ModelCache {
 public:
  // A copy of the cached model of `path` if the file has not changed since, or null.
  mjModel* Find(const std::string& path, uintmax_t size, std::filesystem::file_time_type time) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = models_.find(path);
    if (it == models_.end() || it->second.size != size || it->second.time != time) return nullptr;
    return mj_copyModel(nullptr, it->second.model.get());
  }
  void Keep(const std::string& path, uintmax_t size, std::filesystem::file_time_type time,
            const mjModel* model) {
    std::lock_guard<std::mutex> lock(mutex_);
    models_[path] = {size, time, ModelPtr(mj_copyModel(nullptr, model))};
  }

 private:
  struct Entry {
    uintmax_t size;
    std::filesystem::file_time_type time;
    ModelPtr model;
  };
  std::mutex mutex_;
  std::map<std::string, Entry> models_;
};

ModelCache& Cache() {
  static ModelCache* cache = new ModelCache;  // never destroyed: used until exit
  return *cache;
}

}  // namespace

ModelPtr LoadModel(const std::string& path) {
  InstallMujocoHandlers();
  // not opened before it is known to be a regular file: a FIFO would block
  if (const std::string why = core::NotRegularFileReason(path); !why.empty()) {
    throw ModelError(path + ": error: cannot open model file: " + why);
  }
  // an included file's change is not seen: scenes change between runs, not within one
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  const auto time = std::filesystem::last_write_time(path, ec);
  if (!ec) {
    if (mjModel* cached = Cache().Find(path, size, time)) return ModelPtr(cached);
  }
  std::array<char, 2048> error{};
  mjModel* model = nullptr;
  try {
    model = mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  } catch (const MujocoError& e) {
    throw ModelError(path + ": error: " + e.what());
  }
  if (model == nullptr) throw ModelError(FormatLoadError(path, error.data()));
  if (!ec) Cache().Keep(path, size, time, model);
  return ModelPtr(model);
}

}  // namespace mend::sim
