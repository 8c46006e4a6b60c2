// Tests for tools/campaign/runner/provenance.cc: the hashes follow the bytes of the knowledge,
// outcome model and scene files, not where the checkout lies nor its notes, and a difference is
// named.
#include "tools/campaign/runner/provenance.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace mend::campaign {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A copy of the shipped mjcf/ and core/knowledge/ under a fresh temporary directory.
fs::path CopyOfData(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mend_provenance_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir / "core");
  fs::copy(fs::path(MEND_TEST_DATA_DIR) / "mjcf", dir / "mjcf", fs::copy_options::recursive);
  fs::copy(fs::path(MEND_TEST_DATA_DIR) / "core" / "knowledge", dir / "core" / "knowledge",
           fs::copy_options::recursive);
  return dir;
}

void Append(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::app) << text;
}

TEST(ProvenanceTest, SameFilesElsewhereGiveTheSameProvenance) {
  const nlohmann::json shipped = Provenance(MEND_TEST_DATA_DIR);
  EXPECT_EQ(Provenance(CopyOfData("copy")), shipped);
  EXPECT_EQ(shipped["mujoco"], "2.2.2");
  EXPECT_EQ(shipped["knowledge"].get<std::string>().size(), 16u);
}

TEST(ProvenanceTest, EachHashFollowsItsOwnFiles) {
  const fs::path base = CopyOfData("base");
  const nlohmann::json before = Provenance(base);
  const fs::path kb = CopyOfData("kb");
  Append(kb / "core/knowledge/actions.kb", "\n; one more comment\n");
  const nlohmann::json after_kb = Provenance(kb);
  EXPECT_NE(after_kb["knowledge"], before["knowledge"]);
  EXPECT_EQ(after_kb["outcome_models"], before["outcome_models"]);
  EXPECT_EQ(after_kb["scene"], before["scene"]);

  const fs::path models = CopyOfData("models");
  Append(models / "core/knowledge/outcomes/move_hand_to_grasp.kb", "\n");
  EXPECT_NE(Provenance(models)["outcome_models"], before["outcome_models"]);
  EXPECT_EQ(Provenance(models)["knowledge"], before["knowledge"]);

  const fs::path scene = CopyOfData("scene");
  Append(scene / "mjcf/jpl_robot.xml", "<!-- -->\n");
  EXPECT_NE(Provenance(scene)["scene"], before["scene"]);
}

TEST(ProvenanceTest, NotesDoNotChangeIt) {
  const fs::path dir = CopyOfData("notes");
  const nlohmann::json before = Provenance(dir);
  Append(dir / "mjcf/README.md", "another line of notes\n");
  EXPECT_EQ(Provenance(dir), before);
}

TEST(ProvenanceTest, AConfigsOwnSceneIsHashedByItsBytes) {
  const fs::path dir = CopyOfData("own_scene");
  const fs::path scene = dir / "my_scene.xml";
  std::ofstream(scene) << "<mujoco/>\n";
  const nlohmann::json first = Provenance(dir, scene.string());
  EXPECT_NE(first["scene"], Provenance(dir)["scene"]);
  Append(scene, "<!-- changed -->\n");
  EXPECT_NE(Provenance(dir, scene.string())["scene"], first["scene"]);
}

TEST(ProvenanceTest, DifferenceNamesTheFirstKeyThatDiffers) {
  nlohmann::json expected = {{"mend", "0.1.0"}, {"knowledge", "aaaa"}};
  EXPECT_EQ(ProvenanceDifference(expected, expected), "");
  nlohmann::json found = expected;
  found["knowledge"] = "bbbb";
  EXPECT_EQ(ProvenanceDifference(found, expected),
            "knowledge: \"bbbb\" there, \"aaaa\" in this build");
  EXPECT_THAT(ProvenanceDifference(nlohmann::json::object(), expected),
              HasSubstr("knowledge: missing there"));  // keys in name order
}

TEST(ProvenanceTest, Fnv1aMatchesTheReferenceValues) {
  // the FNV-1a 64 test vectors of the reference implementation
  EXPECT_EQ(Fnv1a(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(Fnv1a("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(Fnv1a("foobar"), 0x85944171f73967e8ull);
}

}  // namespace
}  // namespace mend::campaign
