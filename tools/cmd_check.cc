#include "tools/cmd_check.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "core/check.h"
#include "tools/data_dir.h"
#include "tools/global_options.h"

namespace mend::tools {
namespace {

int RunCheck(const GlobalOptions& global, const std::vector<std::string>& files) {
  std::vector<std::string> paths = files;
  if (paths.empty()) {
    // the shipped knowledge: actions.kb and every plan beside it
    auto dir = FindDataDir(global.data_dir) / "core" / "knowledge";
    paths.push_back((dir / "actions.kb").string());
    std::vector<std::string> plans;
    for (const auto& entry : std::filesystem::directory_iterator(dir / "plans")) {
      if (entry.path().extension() == ".plan") plans.push_back(entry.path().string());
    }
    std::sort(plans.begin(), plans.end());
    paths.insert(paths.end(), plans.begin(), plans.end());
  }
  std::vector<core::Diagnostic> diagnostics = core::CheckFiles(paths);
  std::cerr << core::FormatDiagnostics(diagnostics);
  if (core::HasErrors(diagnostics)) {
    int errors = 0;
    for (const auto& d : diagnostics) errors += d.severity == core::DiagnosticSeverity::kError;
    std::cerr << "mend check: " << errors << (errors == 1 ? " error" : " errors") << " in "
              << paths.size() << (paths.size() == 1 ? " file\n" : " files\n");
    return kExitBadInput;
  }
  std::cout << "mend check: " << paths.size() << (paths.size() == 1 ? " file" : " files")
            << " valid\n";
  return kExitOk;
}

}  // namespace

void AddCheckCommand(CLI::App* app, const GlobalOptions* global, int* exit_code) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* command = app->add_subcommand(
      "check",
      "Validate knowledge-base (.kb) and plan (.plan) files together, without running "
      "anything: plans are checked against the actions of the .kb files. Prints every "
      "diagnostic as FILE:LINE:COL: error: MESSAGE; exits 0 when all are valid, 2 otherwise. "
      "With no FILE, checks the shipped core/knowledge/actions.kb and plans/*.plan.");
  command->add_option("FILE", *files, "Files to check (.kb and .plan)");
  command->callback([=] { *exit_code = RunCheck(*global, *files); });
}

}  // namespace mend::tools
