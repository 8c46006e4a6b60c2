#include "tools/cli/cmd_snapshot.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "render/camera_renderer.h"
#include "render/gl_context.h"
#include "render/image_io.h"
#include "render/stereo_capture.h"
#include "sim/episodes/outcome_setup.h"
#include "sim/physics/robot_index.h"
#include "tools/campaign/io/atomic_file.h"
#include "tools/campaign/io/data_dir.h"
#include "tools/campaign/pictures/outcome_pictures.h"
#include "tools/cli/global_options.h"

namespace mend::tools {
namespace {

struct SnapshotOptions {
  std::string scene = "mjcf/pickup.xml";
  std::string out;
  bool outcomes = false;
  int width = 640, height = 480;  // overview
};

std::string HtmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

void CreateOutputDir(const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw campaign::UsageError("cannot create the output directory " + dir.string() + ": " +
                               (error ? error.message() : "a file of that name exists"));
  }
}

int RunSnapshot(const GlobalOptions& global, const SnapshotOptions& options) {
  if (!options.outcomes) throw campaign::UsageError("snapshot: nothing to do; give --outcomes");
  if (options.out.empty()) throw campaign::UsageError("snapshot: --out DIR is required");
  const std::filesystem::path dir(options.out);
  campaign::CheckOutputDir("--out", options.out);
  auto scene = campaign::ResolveDataFile(campaign::FindDataDir(global.data_dir), options.scene);
  // a bad scene is refused before DIR is created
  sim::World world(scene.string());
  sim::RequireRock(world.model(), "rock1", world.path());
  CreateOutputDir(dir);
  render::EnsureThreadGlContext();
  render::CameraRenderer renderer(world.model(), {.shadows = true, .multisamples = -1});
  const render::StereoRig rig{world.index().eye_left, world.index().eye_right, 320, 240};
  campaign::OutcomeCamera closeups(world);  // the hand and rock from beside them
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>mend: outcome "
          "snapshots</title></head>\n<body>\n<h1>Outcome cases set up in physics</h1>\n";
  int failed = 0;
  for (sim::OutcomeCase outcome : sim::AllOutcomeCases()) {
    const std::string name = sim::OutcomeName(outcome);
    const sim::OutcomeSetup setup = sim::SetUpOutcome(&world, outcome);
    world.Forward();
    const render::CameraImage overview =
        renderer.Render(world.data(), world.index().overview, options.width, options.height);
    const render::StereoPair pair =
        render::CaptureStereo(&renderer, world.data(), world.data(), rig);
    const render::CameraImage closeup =
        closeups.Take(&world, options.width, options.height).closeup;
    render::WritePngAtomic(dir / (name + "_overview.png"), overview);
    render::WritePngAtomic(dir / (name + "_closeup.png"), closeup);
    render::WritePngAtomic(dir / (name + "_left.png"), pair.left);
    render::WritePngAtomic(dir / (name + "_right.png"), pair.right);
    std::cout << (setup.happened ? "  happened   " : "  NOT SEEN   ") << name << ": "
              << setup.evidence << "\n";
    failed += setup.happened ? 0 : 1;
    html << "<figure id=\"" << name << "\">\n<img src=\"" << name << "_overview.png\" alt=\""
         << name << " overview\">\n<img src=\"" << name << "_closeup.png\" alt=\"" << name
         << " close-up of the hand\">\n<img src=\"" << name << "_left.png\" alt=\"" << name
         << " left eye\">\n<img src=\"" << name << "_right.png\" alt=\"" << name
         << " right eye\">\n<figcaption><b>" << name
         << "</b>: " << HtmlEscape(sim::OutcomeCaption(outcome)) << ". "
         << (setup.happened ? "Checked: " : "NOT confirmed: ") << HtmlEscape(setup.evidence)
         << "</figcaption>\n</figure>\n";
  }
  html << "</body></html>\n";
  render::WriteFileAtomic(dir / "index.html", html.str());
  std::cout << "wrote " << sim::AllOutcomeCases().size() << " cases and "
            << (dir / "index.html").string() << "\n";
  return failed == 0 ? kExitOk : kExitNotAchieved;
}

}  // namespace

void AddSnapshotCommand(CLI::App* app, const GlobalOptions* global, int* exit_code) {
  auto options = std::make_shared<SnapshotOptions>();
  CLI::App* command = app->add_subcommand(
      "snapshot",
      "Render snapshots. With --outcomes: set up each outcome case of MOVE-HAND-TO-GRASP "
      "(left-touch, right-touch, double-touch, palm-touch, in-grasp, outside-grasp) and the "
      "two GRASP SLIDE-OUT cases in physics, check each with the contacts, and write "
      "DIR/<case>_overview.png, _left.png, _right.png and DIR/index.html. Exits 3 if a case "
      "did not happen.");
  command->add_flag("--outcomes", options->outcomes, "Snapshot every outcome case");
  command->add_option("--out", options->out, "Output directory (created if missing)");
  command->add_option("--scene", options->scene, "Scene file holding rock1")->capture_default_str();
  command->callback([=] { *exit_code = RunSnapshot(*global, *options); });
}

}  // namespace mend::tools
