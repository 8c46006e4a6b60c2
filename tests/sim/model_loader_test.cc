// Tests for sim/physics/model_loader.cc and sim/physics/robot_index.cc: the robot loads, every
// documented name resolves, and bad input fails with the file, the line and the missing thing.
#include "sim/physics/model_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <filesystem>

#include "sim/physics/robot_index.h"
#include "sim/physics/world.h"
#include "tests/sim/test_scenes.h"

namespace mend::sim {
namespace {

using ::mend::sim::testing::MjcfPath;
using ::mend::sim::testing::TestDataPath;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string LoadError(const std::string& path) {
  try {
    World world(path);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(loaded without error)";
}

class SceneTest : public ::testing::TestWithParam<const char*> {};

TEST_P(SceneTest, LoadsAndResolvesEveryDocumentedName) {
  World world(MjcfPath(GetParam()));
  const RobotIndex& index = world.index();
  for (int i = 0; i < kServoCount; ++i) {
    EXPECT_GE(index.joint[i], 0) << kJointNames[i];
    EXPECT_GE(index.actuator[i], 0) << kJointNames[i];
    // every servo has a force limit, so a blocked motion saturates
    EXPECT_TRUE(world.model()->actuator_forcelimited[index.actuator[i]]) << kJointNames[i];
  }
  EXPECT_GE(index.grasp_site, 0);
  EXPECT_GE(index.eye_left, 0);
  EXPECT_GE(index.eye_right, 0);
  // the stereo pair is 10 cm apart
  const double* left = world.model()->cam_pos + 3 * index.eye_left;
  const double* right = world.model()->cam_pos + 3 * index.eye_right;
  EXPECT_NEAR(std::hypot(left[0] - right[0], left[1] - right[1], left[2] - right[2]), 0.10, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneTest,
                         ::testing::Values("pickup.xml", "collect.xml", "clutter.xml"));

TEST(SceneNamesTest, ScenesHaveTheirRocksStationsAndObstacles) {
  World pickup(MjcfPath("pickup.xml"));
  EXPECT_GE(RequireBody(pickup.model(), "rock1", pickup.path()), 0);
  World collect(MjcfPath("collect.xml"));
  for (const char* name : {"rock1", "station1", "station2"}) {
    EXPECT_GE(mj_name2id(collect.model(), mjOBJ_BODY, name), 0) << name;
  }
  for (const char* name : {"station1_site", "station2_site"}) {
    EXPECT_GE(mj_name2id(collect.model(), mjOBJ_SITE, name), 0) << name;
  }
  World clutter(MjcfPath("clutter.xml"));
  EXPECT_GE(RequireBody(clutter.model(), "obstacle1", clutter.path()), 0);
}

TEST(ModelLoaderTest, MissingFileNamesTheFile) {
  const std::string path = TestDataPath("no_such_scene.xml");
  EXPECT_THAT(LoadError(path), AllOf(StartsWith(path + ": error: cannot open model file"),
                                     HasSubstr("No such file")));
}

TEST(ModelLoaderTest, MalformedXmlNamesFileAndLine) {
  // tinyxml2 names the line of the element left open (line 4), not where it noticed
  const std::string path = TestDataPath("malformed.xml");
  EXPECT_THAT(LoadError(path),
              AllOf(StartsWith(path + ":4: error: "), HasSubstr("XML_ERROR_MISMATCHED_ELEMENT")));
}

TEST(ModelLoaderTest, SchemaViolationNamesFileLineAndAttribute) {
  const std::string path = TestDataPath("bad_attribute.xml");
  EXPECT_THAT(LoadError(path),
              AllOf(StartsWith(path + ":4: error: "), HasSubstr("unrecognized attribute: 'sise'")));
}

TEST(ModelLoaderTest, SceneWithoutHandSiteNamesTheMissingSite) {
  const std::string path = TestDataPath("no_grasp_site.xml");
  std::string error = LoadError(path);
  EXPECT_THAT(error, AllOf(StartsWith(path + ": error: the model lacks site 'grasp_site'"),
                           HasSubstr("mjcf/README.md")));
  // only the removed site is reported
  EXPECT_THAT(error, ::testing::Not(HasSubstr("camera")));
}

TEST(ModelLoaderTest, MissingBodyIsNamed) {
  World world(MjcfPath("pickup.xml"));
  try {
    RequireBody(world.model(), "rock7", world.path());
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), HasSubstr("has no body 'rock7'"));
  }
}

TEST(ModelLoaderTest, FormatsMujocoMessagesOnOneLine) {
  EXPECT_EQ(FormatLoadError("a.xml", "XML Error: Schema violation: x\n\nElement 'geom', line 3\n"),
            "a.xml:3: error: XML Error: Schema violation: x Element 'geom', line 3");
  EXPECT_EQ(FormatLoadError("a.xml", "something"), "a.xml: error: something");
}

TEST(ModelLoaderTest, LoadingLeavesNoMujocoLog) {
  const auto log = std::filesystem::current_path() / "MUJOCO_LOG.TXT";
  std::filesystem::remove(log);
  LoadError(TestDataPath("malformed.xml"));
  LoadError(TestDataPath("no_such_scene.xml"));
  EXPECT_FALSE(std::filesystem::exists(log));
}

}  // namespace
}  // namespace mend::sim
