#include "tools/cli/cmd_check.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "core/check.h"
#include "core/kb/kb_parser.h"
#include "core/knowledge_loader.h"
#include "recovery/outcome_model_parser.h"
#include "tools/campaign/data_dir.h"
#include "tools/cli/global_options.h"

namespace mend::tools {
namespace {

// True for an outcome-model file (core/knowledge/outcomes/*.kb): a .kb file whose text has an
// OUTCOME-MODEL form.
bool IsOutcomeModelFile(const std::string& path) {
  std::string text;
  return std::filesystem::path(path).extension() == ".kb" && core::ReadTextFile(path, &text) &&
         text.find("(OUTCOME-MODEL") != std::string::npos;
}

// The outcome models of `outcome_files` checked against the knowledge of `paths`.
std::vector<core::Diagnostic> CheckOutcomeFiles(const std::vector<std::string>& outcome_files,
                                                const std::vector<std::string>& paths) {
  if (outcome_files.empty()) return {};
  core::Parsed<core::Knowledge> knowledge = core::LoadKnowledgeFiles(paths, /*require_kb=*/false);
  if (!knowledge.ok()) return {};  // already reported by CheckFiles
  return recovery::LoadOutcomeModelFiles(outcome_files, *knowledge.value).diagnostics;
}

int RunCheck(const GlobalOptions& global, const std::vector<std::string>& files) {
  std::vector<std::string> paths;
  std::vector<std::string> outcome_files;
  for (const std::string& file : files) {
    (IsOutcomeModelFile(file) ? outcome_files : paths).push_back(file);
  }
  if (files.empty()) {
    // the shipped knowledge: actions.kb and every plan beside it
    auto dir = campaign::FindDataDir(global.data_dir) / "core" / "knowledge";
    paths.push_back((dir / "actions.kb").string());
    std::vector<std::string> plans;
    for (const auto& entry : std::filesystem::directory_iterator(dir / "plans")) {
      if (entry.path().extension() == ".plan") plans.push_back(entry.path().string());
    }
    std::sort(plans.begin(), plans.end());
    paths.insert(paths.end(), plans.begin(), plans.end());
    outcome_files =
        recovery::DefaultOutcomeModelFiles(campaign::FindDataDir(global.data_dir).string());
  }
  std::vector<core::Diagnostic> diagnostics = core::CheckFiles(paths);
  for (core::Diagnostic& d : CheckOutcomeFiles(outcome_files, paths)) {
    diagnostics.push_back(std::move(d));
  }
  const std::size_t checked = paths.size() + outcome_files.size();
  std::cerr << core::FormatDiagnostics(diagnostics);
  if (core::HasErrors(diagnostics)) {
    int errors = 0;
    for (const auto& d : diagnostics) errors += d.severity == core::DiagnosticSeverity::kError;
    std::cerr << "mend check: " << errors << (errors == 1 ? " error" : " errors") << " in "
              << checked << (checked == 1 ? " file\n" : " files\n");
    return kExitBadInput;
  }
  std::cout << "mend check: " << checked << (checked == 1 ? " file" : " files") << " valid\n";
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
      "Outcome-model files (.kb files of OUTCOME-MODEL forms) are checked against the actions "
      "and plans of the others. With no FILE, checks the shipped core/knowledge/actions.kb, "
      "plans/*.plan and outcomes/*.kb.");
  command->add_option("FILE", *files, "Files to check (.kb, .plan and outcome-model .kb)");
  command->callback([=] { *exit_code = RunCheck(*global, *files); });
}

}  // namespace mend::tools
