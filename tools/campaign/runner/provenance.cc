#include "tools/campaign/runner/provenance.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstdio>

#include "core/text_file.h"

namespace mend::campaign {
namespace fs = std::filesystem;

namespace {

// Every regular file under `root` (itself, if it is one), sorted by path; notes (*.md) do not
// change what a model computes and are left out.
std::vector<fs::path> FilesUnder(const fs::path& root) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_regular_file(root, ec)) return {root};
  if (!fs::is_directory(root, ec)) return {};
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->is_regular_file(ec) && it->path().extension() != ".md") files.push_back(it->path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// `file`'s name as hashed: relative to `base` when under it, else its file name alone, so that
// the hash does not depend on where the checkout lies.
std::string HashedName(const fs::path& file, const fs::path& base) {
  std::error_code ec;
  const fs::path relative = fs::absolute(file, ec).lexically_normal().lexically_relative(
      fs::absolute(base, ec).lexically_normal());
  if (relative.empty() || *relative.begin() == "..") return file.filename().generic_string();
  return relative.generic_string();
}

std::string Hex(uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

std::string MujocoVersion() {
  const int v = mj_version();
  return std::to_string(v / 100) + "." + std::to_string(v / 10 % 10) + "." + std::to_string(v % 10);
}

std::string Compiler() {
#if defined(__clang__)
  return "clang " __clang_version__;
#elif defined(__GNUC__)
  return "gcc " __VERSION__;
#else
  return "unknown";
#endif
}

}  // namespace

uint64_t Fnv1a(std::string_view bytes, uint64_t hash) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::string HashFiles(const std::vector<fs::path>& roots, const fs::path& base) {
  uint64_t hash = Fnv1a("");
  for (const fs::path& root : roots) {
    const std::vector<fs::path> files = FilesUnder(root);
    if (files.empty()) hash = Fnv1a(HashedName(root, base) + '\0', hash);
    for (const fs::path& file : files) {
      hash = Fnv1a(HashedName(file, base) + '\0', hash);
      core::Parsed<std::string> bytes =
          core::ReadTextFile(file.string(), core::kMaxRecordFileBytes, core::TextMode::kBytes);
      hash = Fnv1a(bytes.ok() ? *bytes.value : std::string("\x01unreadable"), hash);
      hash = Fnv1a(std::string_view("\0", 1), hash);
    }
  }
  return Hex(hash);
}

nlohmann::json Provenance(const fs::path& data_dir, const std::string& scene) {
  const fs::path knowledge = data_dir / "core" / "knowledge";
  std::vector<fs::path> scenes = {data_dir / "mjcf"};
  if (!scene.empty()) scenes.push_back(fs::path(scene));
  return {{"mend", MEND_VERSION},
          {"mujoco", MujocoVersion()},
          {"compiler", Compiler()},
          {"knowledge", HashFiles({knowledge / "actions.kb", knowledge / "plans"}, data_dir)},
          {"outcome_models", HashFiles({knowledge / "outcomes"}, data_dir)},
          {"scene", HashFiles(scenes, data_dir)}};
}

nlohmann::json CampaignProvenance(const CampaignConfig& config, const std::string& data_dir) {
  std::string scene = config.scene;
  if (!scene.empty() && scene.front() != '/') scene = data_dir + "/" + scene;
  nlohmann::json provenance = Provenance(data_dir, scene);
  if (!config.outcome_model.empty()) {
    const fs::path file(config.outcome_model);
    provenance["outcome_model_file"] = HashFiles({file}, file.parent_path());
  }
  return provenance;
}

nlohmann::json ReadProvenance(const std::string& dir) {
  core::Parsed<std::string> text =
      core::ReadTextFile(dir + "/provenance.json", 1 << 20, core::TextMode::kBytes);
  if (!text.ok()) return nullptr;
  return nlohmann::json::parse(*text.value, nullptr, /*allow_exceptions=*/false);
}

std::string ProvenanceDifference(const nlohmann::json& found, const nlohmann::json& expected) {
  for (const auto& [key, value] : expected.items()) {
    const auto it = found.find(key);
    const std::string there = it == found.end() ? "missing" : it->dump();
    if (it == found.end() || *it != value)
      return key + ": " + there + " there, " + value.dump() + " in this build";
  }
  return "";
}

}  // namespace mend::campaign
