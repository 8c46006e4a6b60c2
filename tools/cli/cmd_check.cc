#include "tools/cli/cmd_check.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "core/check.h"
#include "core/knowledge_loader.h"
#include "core/text_file.h"
#include "recovery/outcome_model_parser.h"
#include "tools/campaign/io/data_dir.h"
#include "tools/cli/global_options.h"

namespace mend::tools {
namespace {

struct CheckOptions {
  std::vector<std::string> files;
  std::string kb;  // --kb: the actions plans are checked against when no FILE is a .kb
};

// True for an outcome-model file (core/knowledge/outcomes/*.kb): a .kb file whose text has an
// OUTCOME-MODEL form.
bool IsOutcomeModelFile(const core::SourceText& file) {
  return std::filesystem::path(file.path).extension() == ".kb" &&
         file.text.find("(OUTCOME-MODEL") != std::string::npos;
}

bool HasKnowledgeBase(const std::vector<core::SourceText>& files) {
  return std::any_of(files.begin(), files.end(), [](const core::SourceText& f) {
    return std::filesystem::path(f.path).extension() == ".kb";
  });
}

// The shipped knowledge files and outcome models, for `mend check` with no FILE.
std::vector<std::string> ShippedFiles(const GlobalOptions& global) {
  const std::string data_dir = campaign::FindDataDir(global.data_dir).string();
  std::vector<std::string> files = core::DefaultKnowledgeFiles(data_dir);
  for (std::string& path : recovery::DefaultOutcomeModelFiles(data_dir)) {
    files.push_back(std::move(path));
  }
  return files;
}

// The knowledge `outcome_files` are checked against: that of the files given, or the shipped
// knowledge when only outcome models were given.
core::Parsed<core::Knowledge> OutcomeKnowledge(const GlobalOptions& global,
                                               const std::vector<core::SourceText>& knowledge_files,
                                               core::Parsed<core::Knowledge> checked) {
  if (!knowledge_files.empty()) return checked;
  return core::LoadDefaultKnowledge(campaign::FindDataDir(global.data_dir).string());
}

int RunCheck(const GlobalOptions& global, const CheckOptions& options) {
  const std::vector<std::string> paths =
      options.files.empty() ? ShippedFiles(global) : options.files;
  // each file is read once, here
  std::vector<core::Diagnostic> diagnostics;
  std::vector<core::SourceText> knowledge_files;
  std::vector<core::SourceText> outcome_files;
  for (core::SourceText& file : core::ReadKnowledgeFiles(paths, &diagnostics)) {
    (IsOutcomeModelFile(file) ? outcome_files : knowledge_files).push_back(std::move(file));
  }
  // plans alone are checked against the shipped actions.kb, or --kb
  std::string reference = options.kb;
  if (reference.empty() && !knowledge_files.empty() && !HasKnowledgeBase(knowledge_files)) {
    reference =
        (campaign::FindDataDir(global.data_dir) / "core" / "knowledge" / "actions.kb").string();
  }
  // nothing left to check (only outcome models, or files that could not be read): no note
  core::Parsed<core::Knowledge> knowledge;
  if (!knowledge_files.empty()) {
    knowledge = core::CheckTexts(knowledge_files, reference);
    diagnostics.insert(diagnostics.end(), knowledge.diagnostics.begin(),
                       knowledge.diagnostics.end());
  }
  if (!outcome_files.empty()) {
    const core::Parsed<core::Knowledge> against =
        OutcomeKnowledge(global, knowledge_files, std::move(knowledge));
    if (against.ok()) {  // else: already reported
      for (core::Diagnostic& d :
           recovery::LoadOutcomeModelTexts(outcome_files, *against.value).diagnostics) {
        diagnostics.push_back(std::move(d));
      }
    }
  }
  const std::size_t checked = paths.size();
  std::cerr << core::FormatDiagnostics(diagnostics);
  if (core::HasErrors(diagnostics)) {
    const std::size_t errors = core::CountErrors(diagnostics);
    // the count is the command's result, on stdout like "N files valid": stderr holds only
    // the diagnostics
    std::cout << "mend check: " << errors << (errors == 1 ? " error" : " errors") << " in "
              << checked << (checked == 1 ? " file\n" : " files\n");
    return kExitBadInput;
  }
  std::cout << "mend check: " << checked << (checked == 1 ? " file" : " files") << " valid\n";
  return kExitOk;
}

}  // namespace

void AddCheckCommand(CLI::App* app, const GlobalOptions* global, int* exit_code) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* command = app->add_subcommand(
      "check",
      "Validate knowledge-base (.kb) and plan (.plan) files together, without running "
      "anything: plans are checked against the actions of the .kb files (when no FILE is a "
      ".kb file, against the shipped core/knowledge/actions.kb, or --kb). Prints every "
      "diagnostic as FILE:LINE:COL: error: MESSAGE (the first 20, then how many more); exits 0 "
      "when all are valid, 2 otherwise. Outcome-model files (.kb files of OUTCOME-MODEL forms) "
      "are checked against the actions and plans of the others (the shipped ones when no "
      "other is given). With no FILE, checks the shipped core/knowledge/actions.kb, "
      "plans/*.plan and outcomes/*.kb.");
  command->add_option("FILE", options->files, "Files to check (.kb, .plan and outcome-model .kb)");
  command->add_option("--kb", options->kb,
                      "Knowledge file the plans are checked against when no FILE is a .kb file "
                      "(default: the shipped core/knowledge/actions.kb)");
  command->callback([=] { *exit_code = RunCheck(*global, *options); });
}

}  // namespace mend::tools
