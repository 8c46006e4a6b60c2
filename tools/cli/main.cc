// mend: MEND (Srinivas 1977) error recovery on a MuJoCo model of the JPL breadboard robot.
#include <mujoco/mujoco.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "core/diagnostic.h"
#include "core/suggest.h"
#include "render/image_io.h"
#include "sim/physics/model_loader.h"
#include "sim/physics/mujoco_errors.h"
#include "tools/campaign/io/usage_error.h"
#include "tools/cli/cmd_campaign.h"
#include "tools/cli/cmd_check.h"
#include "tools/cli/cmd_discover.h"
#include "tools/cli/cmd_eye_eval.h"
#include "tools/cli/cmd_falsify.h"
#include "tools/cli/cmd_learn.h"
#include "tools/cli/cmd_run.h"
#include "tools/cli/cmd_scenario.h"
#include "tools/cli/cmd_selftest.h"
#include "tools/cli/cmd_snapshot.h"
#include "tools/cli/cmd_tests_min.h"
#include "tools/cli/global_options.h"
#include "tools/cli/option_checks.h"

namespace {

std::string VersionText() {
  int mujoco = mj_version();
  return std::string("mend ") + MEND_VERSION + " (MuJoCo " + std::to_string(mujoco / 100) + "." +
         std::to_string(mujoco / 10 % 10) + "." + std::to_string(mujoco % 10) + ")";
}

// Every command-line error on one line: "mend: error: WHAT (see mend COMMAND --help)"; a word
// where a command belongs is named as the unknown command it is.
std::string FailureMessage(const CLI::App* app, const CLI::Error& error) {
  const std::vector<CLI::App*> used = app->get_subcommands();
  std::string what = error.what();
  const std::vector<std::string> extra = app->remaining();
  if (used.empty() && !extra.empty() && extra.front().rfind('-', 0) != 0) {
    const std::string& word = extra.front();
    std::vector<std::string> commands;
    for (const CLI::App* command : app->get_subcommands([](const CLI::App*) { return true; })) {
      commands.push_back(command->get_name());
    }
    what =
        "unknown command " + mend::core::QuoteInput(word) + mend::core::DidYouMean(word, commands);
  }
  const std::string help =
      used.empty() ? "mend --help" : "mend " + used.front()->get_name() + " --help";
  return "mend: error: " + what + " (see " + help + ")\n";
}

}  // namespace

int main(int argc, char** argv) {
  mend::sim::InstallMujocoHandlers();
  using namespace mend::tools;
  CLI::App app{
      "mend: a physics testbed for MEND, the robot error-recovery system of S. Srinivas'\n"
      "1977 Caltech thesis, on a MuJoCo model of the JPL breadboard robot.\n\n"
      "Exit codes: 0 done (task achieved), 1 internal error, 2 bad input, 3 task not achieved.",
      "mend"};
  app.set_version_flag("--version", VersionText());
  app.require_subcommand(1);
  app.failure_message(FailureMessage);
  GlobalOptions global;
  app.add_option("--data-dir", global.data_dir,
                 "Directory holding mjcf/ and core/knowledge/ (default: $MEND_DATA_DIR, the "
                 "install location, or the source tree mend was built from)");
  int exit_code = kExitOk;
  AddCampaignCommand(&app, &global, &exit_code);
  AddReportCommand(&app, &global, &exit_code);
  AddSelftestCommand(&app, &global, &exit_code);
  AddCheckCommand(&app, &global, &exit_code);
  AddRunCommand(&app, &global, &exit_code);
  AddScenarioCommand(&app, &global, &exit_code);
  AddEyeEvalCommand(&app, &global, &exit_code);
  AddSnapshotCommand(&app, &global, &exit_code);
  AddTestsMinCommand(&app, &global, &exit_code);
  AddDiscoverCommand(&app, &global, &exit_code);
  AddLearnCommand(&app, &global, &exit_code);
  AddFalsifyCommand(&app, &global, &exit_code);
  RefuseEmptyValues(&app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  } catch (const mend::campaign::DiagnosticsError& e) {
    std::cerr << e.what();
    return kExitBadInput;
  } catch (const mend::campaign::UsageError& e) {
    std::cerr << "mend: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const mend::render::WriteError& e) {
    std::cerr << "mend: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const mend::sim::ModelError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "mend: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return exit_code;
}
