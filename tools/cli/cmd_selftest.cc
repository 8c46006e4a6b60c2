#include "tools/cli/cmd_selftest.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "sim/episodes/selftest.h"
#include "sim/physics/robot_index.h"
#include "tools/campaign/io/data_dir.h"
#include "tools/cli/global_options.h"
#include "tools/cli/option_checks.h"

namespace mend::tools {
namespace {

struct SelftestOptions {
  std::string scene = "mjcf/pickup.xml";
  std::string rock = "rock1";
  double lift = 0.2;
};

int RunSelftest(const GlobalOptions& global, const SelftestOptions& options) {
  auto data_dir = campaign::FindDataDir(global.data_dir);
  auto scene = campaign::ResolveDataFile(data_dir, options.scene);
  sim::World world(scene.string());  // a bad scene is refused before anything is printed
  sim::RequireRock(world.model(), options.rock, world.path());
  std::cout << "mend selftest: scripted pick (no MEND, no injected error) in " << scene.string()
            << "\n";
  sim::SelftestResult result = sim::RunScriptedPick(&world, options.rock, options.lift, std::cout);
  std::printf("rock lift height: %.3f m (hand raised %.3f m)\n", result.lift_height, options.lift);
  std::printf("touch sensors: left %.2f N, right %.2f N\n", result.left_touch, result.right_touch);
  if (!result.lifted) {
    std::cout << "selftest: FAIL: " << result.failure << "\n";
    return kExitNotAchieved;
  }
  std::cout << "selftest: PASS: the rock was lifted\n";
  return kExitOk;
}

}  // namespace

void AddSelftestCommand(CLI::App* app, const GlobalOptions* global, int* exit_code) {
  auto options = std::make_shared<SelftestOptions>();
  CLI::App* command = app->add_subcommand(
      "selftest",
      "Physics self-test: load a scene, pick up the rock with a scripted move-over, descend, "
      "grasp and lift (no MEND, no injected error). Prints the lift height and the touch "
      "readings; exits 0 only if the rock was lifted.");
  command
      ->add_option("--scene", options->scene, "Scene file (relative to the data dir if not found)")
      ->capture_default_str();
  command->add_option("--rock", options->rock, "Body name of the rock to pick up")
      ->capture_default_str();
  command->add_option("--lift", options->lift, "How far to raise the hand, in metres")
      ->check(NumberIn(0.05, 0.5))
      ->capture_default_str();
  command->callback([=] { *exit_code = RunSelftest(*global, *options); });
}

}  // namespace mend::tools
